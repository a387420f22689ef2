# Ctrl-C while a run steps: KeyboardInterrupt at the end of the step under
# way, and the run goes on afterwards from there.
import json
import os
import signal
import threading

import pytest

import pdsim


def test_ctrl_c_stops_a_run_at_a_step_and_it_can_go_on(source, tmp_path):
    scene = pdsim.load_scene(source / "share/scenes/quickstart.toml", overrides={"solver.steps": 100000})
    sim = pdsim.Simulation(scene, out=tmp_path / "out")
    timer = threading.Timer(1.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sim.run()
    finally:
        timer.cancel()
    stopped = sim.current_step
    assert 0 <= stopped < 100000 and not sim.done  # step 0 is the initial state: a slow set-up may stop there
    sim.step(3)
    assert sim.current_step == stopped + 3
    del sim  # stops the run at its next step: its summary says so
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["steps_completed"] >= stopped + 3
