# A run from Python is the command's run, bit for bit: the same frames,
# energy and crack files from the quickstart scene, stepped in uneven
# pieces, with one thread and with two.
import filecmp
import json

import numpy as np
import pytest

import pdsim
from conftest import pdsim_command

# Short: the crack has not started by step 60, but every field is live.
OVERRIDES = {"solver.steps": 60, "output.every": 20}
SAME_FILES = [
    "quickstart_000000.vtu",
    "quickstart_000020.vtu",
    "quickstart_000040.vtu",
    "quickstart_000060.vtu",
    "quickstart.pvd",
    "energy.csv",
    "crack.csv",
    "resolved.toml",
]


def command_run(source, out, threads):
    args = ["run", source / "share/scenes/quickstart.toml", "--out", out, "--threads", threads, "--quiet"]
    for k, v in OVERRIDES.items():
        args += ["--set", f"{k}={v}"]
    code, _, err = pdsim_command(*args)
    assert code == 0, err


@pytest.mark.parametrize("threads", [1, 2])
def test_stepped_run_writes_the_commands_files(source, tmp_path, threads):
    command_run(source, tmp_path / "cli", threads)
    scene = pdsim.load_scene(source / "share/scenes/quickstart.toml", overrides=OVERRIDES)
    sim = pdsim.Simulation(scene, threads=threads, out=tmp_path / "py")
    sim.step(1)
    sim.step(6)
    assert sim.current_step == 7
    sim.step(25)
    assert sim.current_step == 32 and not sim.done
    sim.step(100)  # past the end: the run ends at its last step, as the command's
    assert sim.done and sim.current_step == 60
    summary = sim.run()  # nothing left to run: the summary
    assert sim.exit_code == 0
    assert summary["status"] == "completed" and summary["steps_completed"] == 60
    for name in SAME_FILES:
        assert filecmp.cmp(tmp_path / "cli" / name, tmp_path / "py" / name, shallow=False), name
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    py = json.loads((tmp_path / "py" / "summary.json").read_text())
    assert py == summary
    for key in ("points", "bonds", "dt", "steps", "max_damage", "threads"):
        assert py[key] == cli[key], key


def test_fields_are_the_frames_values(source):
    scene = pdsim.load_scene(source / "share/scenes/quickstart.toml", overrides={"solver.steps": 10})
    sim = pdsim.Simulation(scene)
    sim.run()
    u = sim.fields["displacement"][sim.points]
    assert u.shape == (sim.summary()["points"], 2)
    # The driven layers above the plate (fictitious points, kind 2) move as
    # prescribed: 0.5 m/s ramped over 1 us, u = v t^2 / (2 ramp).
    kind = sim.fields["kind"]
    y = sim.fields["position"][:, 1]
    top = (kind == 2) & (y > 0)
    assert top.sum() > 0
    t = sim.time
    assert np.allclose(sim.fields["displacement"][top, 1], 0.5 * 0.5 * t * t / 1.0e-6, rtol=1e-12, atol=0)
