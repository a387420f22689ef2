#!/usr/bin/env python3
"""A body force ramped from Python: the quickstart plate pulled by a load
that the script, not the scene, decides.

The scene's driven edges are stopped (set_boundary_velocity) and a body
force density along y, +b on the upper half and -b on the lower, rises
linearly over the first half of the run and is then held.  The body force
array is a view of the run's own memory (sim.body_force): writing into it
between steps is the whole interface.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/custom_load.py \
        [--steps 1000] [--peak 1e11] [--out out/custom_load]
"""

import argparse
import os

import numpy as np

import pdsim


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--peak", type=float, default=1.0e11, help="peak body force density (N/m^3)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", default="out/custom_load", help="output directory (frames, summary.json)")
    args = ap.parse_args()

    scene = pdsim.load_scene(
        os.path.join(here, "..", "..", "share", "scenes", "quickstart.toml"),
        overrides={"solver.steps": args.steps, "output.every": max(1, args.steps // 4)},
    )
    sim = pdsim.Simulation(scene, threads=args.threads, out=args.out, overwrite=True)
    for edge in ("top", "bottom"):
        sim.set_boundary_velocity(edge, [0.0, 0.0])  # the script loads the plate instead

    body = sim.body_force  # (cells, 2), zero; touched before the first step
    y = sim.fields["position"][:, 1]
    sign = np.where(y > 0, 1.0, -1.0)
    material = sim.fields["kind"] == 1
    ramp_steps = args.steps // 2
    for n in range(args.steps):
        scale = min(1.0, (n + 1) / ramp_steps)
        body[material, 1] = scale * args.peak * sign[material]
        sim.step(1)
        if (n + 1) % (args.steps // 10 or 1) == 0:
            damage = sim.fields["damage"][sim.points]
            print(f"step {sim.current_step:5d}  t = {sim.time:.3e} s  load {100 * scale:5.1f} %  "
                  f"max damage {damage.max():.3f}")
    summary = sim.run()  # writes the last frame and summary.json
    crack = summary["crack"]
    when = f"initiated at t = {crack['initiation_time']:.3e} s, length {crack['length']:.3e} m" if crack["initiated"] else "none"
    print(f"{summary['status']}: crack {when}; outputs in {args.out}")


if __name__ == "__main__":
    main()
