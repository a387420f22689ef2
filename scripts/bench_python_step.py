#!/usr/bin/env python3
"""The cost of driving a run from Python one step at a time.

Runs the quickstart scene for 1,000 steps with the command (`pdsim run`) and
from Python with sim.step(1) a thousand times, alternately, REPEATS times
each, and prints the overhead of the Python run over the command's:

    overhead = wall(python, step(1) x 1000) / wall(pdsim run) - 1

with wall the run's own wall_seconds of summary.json (set-up, every step,
the outputs; the time Python spends between steps included, since the run
waits there) and, beside it, the whole process or call from start to end.
The best of the repeats is kept for each, as the least disturbed by the
machine's other work.  The target is 3 % or less (docs/python.md).

On a busy machine the two walls differ by more than the overhead, so the
script also measures the overhead itself: the hand-over of one step(1)
call (the run waking, stepping, pausing, the caller waking), as the time
of 2,000 step(1) calls less that of one step(2000) on a scene whose step
costs almost nothing, and prints it as a fraction of a quickstart step.

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench_python_step.py [--repeats 3] [--threads 1]
"""

import argparse
import json
import pathlib
import subprocess
import tempfile
import time

import pdsim

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENE = ROOT / "share" / "scenes" / "quickstart.toml"
STEPS = 1000


def command_run(binary, out, threads):
    t0 = time.perf_counter()
    subprocess.run(
        [binary, "run", SCENE, "--set", f"solver.steps={STEPS}", "--out", out, "--threads", str(threads), "--quiet"],
        check=True,
        stderr=subprocess.DEVNULL,  # its summary line and warnings
    )
    total = time.perf_counter() - t0
    return json.loads((out / "summary.json").read_text())["wall_seconds"], total


def python_run(out, threads):
    t0 = time.perf_counter()
    sim = pdsim.Simulation(pdsim.load_scene(SCENE, overrides={"solver.steps": STEPS}), threads=threads, out=out)
    for _ in range(STEPS):
        sim.step(1)
    summary = sim.run()
    total = time.perf_counter() - t0
    return summary["wall_seconds"], total


# A plate of 50 x 5 points: a step of a few tens of microseconds, so that
# what is measured is the hand-over.
TINY = """
[scene]
name = "tiny"
plane = "stress"
thickness = 1.0e-3
[lattice]
spacing = 4.0e-4
horizon_factor = 3.0
[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [2.0e-2, 2.0e-3]
[material]
type = "osb_isotropic"
youngs_modulus = 2.0e11
poisson_ratio = 0.25
density = 7800.0
fracture_toughness = 5.0e7
[solver]
type = "velocity_verlet"
steps = 100000
"""


def hand_over_seconds(repeats, calls=2000):
    best = None
    for _ in range(repeats):
        sim = pdsim.Simulation(pdsim.scene_from_string(TINY))
        sim.step(1)
        t0 = time.perf_counter()
        sim.step(calls)
        t1 = time.perf_counter()
        for _ in range(calls):
            sim.step(1)
        t2 = time.perf_counter()
        cost = ((t2 - t1) - (t1 - t0)) / calls
        best = cost if best is None else min(best, cost)
    return best


def main():
    ap = argparse.ArgumentParser(description="step(1) from Python against pdsim run, 1,000 quickstart steps")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--binary", default=str(ROOT / "build" / "bin" / "pdsim"))
    args = ap.parse_args()
    cli, py = [], []
    with tempfile.TemporaryDirectory(prefix="pdsim-bench-") as tmp:
        for r in range(args.repeats):
            cli.append(command_run(args.binary, pathlib.Path(tmp) / f"cli{r}", args.threads))
            py.append(python_run(pathlib.Path(tmp) / f"py{r}", args.threads))
            print(f"repeat {r + 1}: pdsim run {cli[-1][0]:.3f} s (process {cli[-1][1]:.3f} s), "
                  f"python step(1) {py[-1][0]:.3f} s (call {py[-1][1]:.3f} s)")
    best_cli = min(c[0] for c in cli)
    best_py = min(p[0] for p in py)
    best_cli_total = min(c[1] for c in cli)
    best_py_total = min(p[1] for p in py)
    med = lambda v: sorted(v)[len(v) // 2]
    print(f"median: pdsim run {med([c[0] for c in cli]):.3f} s, python {med([p[0] for p in py]):.3f} s: "
          f"overhead {100 * (med([p[0] for p in py]) / med([c[0] for c in cli]) - 1):+.2f} %")
    print(f"best: pdsim run {best_cli:.3f} s, python step(1) x {STEPS} {best_py:.3f} s: "
          f"overhead {100 * (best_py / best_cli - 1):+.2f} % "
          f"(start to end: {100 * (best_py_total / best_cli_total - 1):+.2f} %), threads {args.threads}")
    hand_over = hand_over_seconds(args.repeats)
    quickstart_step = best_cli / STEPS
    print(f"hand-over of one step(1): {1e6 * hand_over:.1f} us, {100 * hand_over / quickstart_step:.2f} % of a "
          f"quickstart step ({1e3 * quickstart_step:.2f} ms, its set-up included)")


if __name__ == "__main__":
    main()
