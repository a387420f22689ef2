#!/usr/bin/env python3
"""Whether two pdsim run folders hold the same results (tests/mpi/).

usage: same_run.py [--resumed] EXPECTED ACTUAL

energy.csv, crack.csv, crack_path.csv, damage.png and every probe's csv must
match byte for byte (where either run wrote them); summary.json key for key
except the timings, the rank count and its subdomain figures, and the memory
(per rank), and bond_visits_per_second of ACTUAL over the whole lattice's
bonds; every frame the .pvd lists (a .vtu, or the .pvtu of a split run,
read through VTK as ParaView reads it) must hold the same points and arrays,
bit for bit.  --resumed: ACTUAL was resumed from a checkpoint, so its
force_evaluations and linear_evaluations count the resumed process's work
only (they go with its force_seconds), and are not compared either.  Prints
each difference; exit status 1 if any.
"""
import json
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

SKIPPED = {"ranks", "subdomains", "memory", "bond_visits_per_second", "threads"}


def summary(folder, skipped):
    s = json.loads((folder / "summary.json").read_text())
    return {k: v for k, v in s.items() if k not in skipped and "seconds" not in k}


def frames(folder):
    pvd = next(folder.glob("*.pvd"), None)
    if pvd is None:
        return []
    return [(d.get("timestep"), d.get("file")) for d in ET.parse(pvd).getroot().iter("DataSet")]


def read_frame(path):
    reader = vtk.vtkXMLPUnstructuredGridReader() if path.suffix == ".pvtu" else vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    out = {"points": vtk_to_numpy(grid.GetPoints().GetData())}
    pd = grid.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        out[pd.GetArrayName(i)] = vtk_to_numpy(pd.GetArray(i))
    return out


def main(expected, actual, resumed=False):
    expected, actual = pathlib.Path(expected), pathlib.Path(actual)
    skipped = SKIPPED | ({"force_evaluations", "linear_evaluations"} if resumed else set())
    problems = []
    probes = sorted({p.relative_to(expected) for p in expected.glob("probes/*.csv")} |
                    {p.relative_to(actual) for p in actual.glob("probes/*.csv")})
    for name in ["energy.csv", "crack.csv", "crack_path.csv", "damage.png"] + [str(p) for p in probes]:
        a, b = expected / name, actual / name
        if a.exists() != b.exists():
            problems.append(f"{name}: present in one run only")
        elif a.exists() and a.read_bytes() != b.read_bytes():
            problems.append(f"{name}: differs")
    want, got = summary(expected, skipped), summary(actual, skipped)
    for key in sorted(set(want) | set(got)):
        if want.get(key) != got.get(key):
            problems.append(f"summary.json {key}: {want.get(key)!r} expected, {got.get(key)!r} found")
    # The visits figure counts the whole lattice's bonds, on any rank count.
    raw = json.loads((actual / "summary.json").read_text())
    if raw.get("force_seconds", 0) > 0:
        bonds = raw["bond_visits_per_second"] * raw["force_seconds"] / raw["force_evaluations"]
        if abs(bonds - raw["bonds"]) > 1e-9 * raw["bonds"]:
            problems.append(f"summary.json bond_visits_per_second: counts {bonds:.6g} bonds, not {raw['bonds']}")
    fw, fg = frames(expected), frames(actual)
    if len(fw) != len(fg) or not fw:
        problems.append(f"{len(fw)} frames expected, {len(fg)} found")
    for (tw, w), (tg, g) in zip(fw, fg):
        if tw != tg:
            problems.append(f"frame {w}: time {tw} expected, {tg} found")
        a, b = read_frame(expected / w), read_frame(actual / g)
        if sorted(a) != sorted(b):
            problems.append(f"frame {g}: arrays {sorted(a)} expected, {sorted(b)} found")
            continue
        for k in a:
            if a[k].shape != b[k].shape or not np.array_equal(a[k], b[k]):
                problems.append(f"frame {g}: {k} differs")
    for p in problems:
        print("same_run:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    args = sys.argv[1:]
    resumed = "--resumed" in args
    sys.exit(main(*[a for a in args if a != "--resumed"], resumed=resumed))
