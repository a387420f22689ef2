#!/usr/bin/env bash
# Regenerates docs/results/dynamic/ for paper section 5.1 (issue 6): the
# notched silicon single crystal (share/scenes/paper/s51_si_notch.toml).
# Runs, in this order,
#   s51_convergence  the resolution check (initiation time on refinement)
#   s51_notches      3 shapes x 3 sizes x 4 orientations (Figs. 16-20)
#   s51_notches_m4   its b = 1 mm cases at the scene's own m = 4
#   bb_vs_osb_s51    bb_cubic against osb_cubic, plane stress and strain
# and, named on the command line only (they cost 20 CPU-minutes to 3 CPU-hours):
#   s51_notches_m6       the 36 cases at m = 6, delta = 0.3 mm
#   s51_notches_m6_asym  the same with a 1e-3 load asymmetry
#   s51_notches_m6_fine  the 36 cases at m = 6, delta = 0.15 mm
# into docs/results/dynamic/<study>/, and keeps each study's report.md,
# results.csv, plots and contact sheet, plus per case the small files the
# report links to (damage.png, summary.json, crack.csv, case.json,
# resolved.toml).  Frames are off in every study; energy.csv is dropped.
#
#   scripts/dynamic_studies_s51.sh                 # every study
#   scripts/dynamic_studies_s51.sh s51_notches     # some of them
#
# Environment: BUILD (default build-dyn51), THREADS (OpenMP threads per
# run, default 1, so that wall times compare), RESUME=1 goes on with the
# cases already done in an interrupted study instead of starting it afresh
# (its wall time is then that of the rest only), KEEP_ALL=1 keeps every
# per-case file.  Cost on one idle core, roughly: 10 min (convergence, most
# of it the two m = 6 runs), 5 min (notches), 3 min (m = 4 check), 1.5 min
# (bb against osb); on the shared 2-core machine they took 33, 26, 4.7 and
# 1.5 min of wall time (docs/results/dynamic/sections/s51.md).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build-dyn51}
THREADS=${THREADS:-1}
if [[ ! -x "$BUILD/bin/pdsim" ]]; then
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DPDSIM_BUILD_BENCHMARKS=OFF
  cmake --build "$BUILD" -j"$(nproc)"
fi
studies=("$@")
if [[ ${#studies[@]} -eq 0 ]]; then
  studies=(s51_convergence s51_notches s51_notches_m4 bb_vs_osb_s51)
fi
results=docs/results/dynamic
mkdir -p "$results"
status=0
for s in "${studies[@]}"; do
  out="$results/$s"
  echo "== $s -> $out"
  resume=()
  if [[ "${RESUME:-0}" == 1 ]]; then resume=(--resume); else rm -rf "$out"; fi
  start=$(date +%s)
  # Exit 1: the study ran, some case failed (recorded in its report; the
  # bb_cubic plane-stress cases at 0 and 45 deg fail by design).
  "$BUILD/bin/pdsim" study "share/studies/$s.toml" --out "$out" --threads "$THREADS" "${resume[@]}" || status=$?
  echo "== $s: $(( $(date +%s) - start )) s wall"
  if [[ "${KEEP_ALL:-0}" != 1 ]]; then
    find "$out/cases" -type f ! -path '*/probes/*' ! -name damage.png ! -name summary.json \
      ! -name crack.csv ! -name case.json ! -name resolved.toml -delete
  fi
done
# Crack routes: for every case with probes (the s51 scene's route_x0 and
# route_x2 lines at x = 0 and x = 2 mm), count the separate runs of cracked
# samples (damage >= 0.4, theory.md §10), merging runs less than one horizon
# (150 um) apart, and give their mid-points: <study>/routes.csv.
for s in "${studies[@]}"; do
  out="$results/$s"
  [[ -f "$out/results.csv" ]] || continue
  python3 - "$out" <<'PY'
import csv, os, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
def routes(path, threshold=0.4, merge=1.5e-4):
    if not os.path.exists(path):
        return None, ""
    ys = [(float(r["y"]), float(r["damage"])) for r in csv.DictReader(open(path))]
    runs = []
    for y, d in ys:
        if d < threshold:
            continue
        if runs and y - runs[-1][1] <= merge:
            runs[-1][1] = y
        else:
            runs.append([y, y])
    return len(runs), " ".join("%.2f" % (0.5e3 * (a + b)) for a, b in runs)
table = []
for r in rows:
    if r.get("status") != "completed":
        continue
    n0, y0 = routes(os.path.join(out, r["folder"], "probes", "route_x0.csv"))
    n2, y2 = routes(os.path.join(out, r["folder"], "probes", "route_x2.csv"))
    if n0 is None:
        continue
    table.append([r["case"], r["name"], n0, y0, n2, y2])
if table:
    with open(os.path.join(out, "routes.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "name", "routes_x0", "y_mm_x0", "routes_x2", "y_mm_x2"])
        w.writerows(table)
    print("==", os.path.join(out, "routes.csv"), len(table), "cases")
PY
  if [[ "${KEEP_ALL:-0}" != 1 ]]; then rm -rf "$out"/cases/*/probes; fi
done
# Exit 1 from a study only means some case failed; that is part of the result.
[[ "$status" -le 1 ]] && exit 0 || exit "$status"
