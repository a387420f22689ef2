#!/usr/bin/env python3
"""s41 over crystal orientations: the PD displacement against FEM, plotted.

The alpha-Fe plate of paper section 4.1 (docs/theory.md §11, s41), clamped
left and pulled right, solved with cg_static for each orientation of the
[100] axis and compared with the built-in FEM reference, as
`pdsim compare` does; the error of the displacement field (relative L2) is
plotted against the orientation with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/orientation_sweep.py \
        [--spacing 2e-7] [--out out/orientation_sweep]

The default spacing (2e-7 m, 100 x 50 points, m = 6) takes about a minute
with one thread; --spacing 1e-7 is the paper's resolution.
"""

import argparse
import os

import pdsim


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    scene_file = os.path.join(here, "..", "..", "share", "scenes", "paper", "s41_fe_single_static.toml")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spacing", type=float, default=2.0e-7, help="lattice spacing dx (m)")
    ap.add_argument("--angles", type=float, nargs="+", default=[0, 15, 30, 45, 60, 75, 90], help="orientations (deg)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", default="out/orientation_sweep", help="folder for the plot (and nothing else)")
    args = ap.parse_args()

    errors = []
    for gamma in args.angles:
        scene = pdsim.load_scene(
            scene_file,
            overrides={
                "solver.type": "cg_static",
                "solver.tolerance": 1.0e-8,
                "lattice.spacing": args.spacing,
                "material.orientation_deg": gamma,
            },
        )
        report = pdsim.compare(scene, threads=args.threads)  # compare.json's content, nothing written
        errors.append(report["field_rel_l2"])
        print(f"gamma = {gamma:5.1f} deg: displacement error {100 * errors[-1]:.3f} % "
              f"({report['points']} points, {report['iterations']} CG iterations)")

    import matplotlib

    matplotlib.use("Agg")  # files only: no display needed
    import matplotlib.pyplot as plt

    os.makedirs(args.out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(args.angles, [100 * e for e in errors], "o-")
    ax.set_xlabel("orientation of the [100] axis (deg)")
    ax.set_ylabel("relative L2 error of u against FEM (%)")
    ax.set_title(f"s41, cg_static, dx = {args.spacing:g} m")
    ax.grid(True, alpha=0.3)
    path = os.path.join(args.out, "error_vs_orientation.png")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    print(f"plot: {path}")


if __name__ == "__main__":
    main()
