#!/usr/bin/env python3
"""Whether two pdsim study folders hold the same results (tests/mpi/).

usage: same_outputs.py EXPECTED ACTUAL

results.csv must match cell for cell, except the timing columns (any
column whose name holds "seconds"); every case's energy.csv and crack.csv
must match byte for byte.  Prints each difference; exit status 1 if any.
"""
import csv
import pathlib
import sys


def rows(folder):
    with open(folder / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def main(expected, actual):
    expected, actual = pathlib.Path(expected), pathlib.Path(actual)
    want, got = rows(expected), rows(actual)
    problems = []
    if len(want) != len(got):
        problems.append(f"results.csv: {len(want)} rows expected, {len(got)} found")
    if want and got and list(want[0]) != list(got[0]):
        problems.append(f"results.csv: columns {list(want[0])} expected, {list(got[0])} found")
    for w, g in zip(want, got):
        for column, cell in w.items():
            if "seconds" in column:
                continue
            if g.get(column) != cell:
                problems.append(f"results.csv case {w['case']} column {column}: {cell!r} expected, {g.get(column)!r} found")
        for name in ("energy.csv", "crack.csv"):
            a, b = expected / w["folder"] / name, actual / w["folder"] / name
            if a.exists() != b.exists():
                problems.append(f"{w['folder']}/{name}: present in one study only")
            elif a.exists() and a.read_bytes() != b.read_bytes():
                problems.append(f"{w['folder']}/{name}: differs")
    for p in problems:
        print("same_outputs:", p)
    return 1 if problems or not want else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
