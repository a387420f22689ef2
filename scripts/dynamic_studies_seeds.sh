#!/usr/bin/env bash
# Regenerates the seed ensembles of docs/results/dynamic/ (paper sections
# 4.3 and 5.2 on eight Voronoi microstructures, both surface corrections):
#   s43_seeds   8 seeds x GBC 0.5 / 1 / 2 x energy / moment   (48 runs)
#   s52_seeds   8 seeds x [-45, 45] / [-10, 10] deg x energy / moment (32 runs)
# then scripts/ensemble_stats.py writes each study's ensemble.md (means,
# 95 % intervals, verdicts) from results.csv and the cases' crack.csv.
# Any other dynamic study named on the command line runs the same way, with
# its CPU time recorded; it gets an ensemble.md where
# share/studies/claims/<study>.toml exists:
#   s43_delta_fine  the s43 delta series at delta <= 0.3 mm (24 runs)
#
#   scripts/dynamic_studies_seeds.sh [STUDY...]     default: the two ensembles
#
# Environment: BUILD (default build), THREADS (per run, default 1).
# Kept per case: damage.png, summary.json, crack.csv, crack_path.csv,
# case.json, resolved.toml; the VTK frames are dropped.  Each study's wall
# and CPU time go to its wall_time.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
THREADS=${THREADS:-1}
[[ -x "$BUILD/bin/pdsim" ]] || { echo "no $BUILD/bin/pdsim: build first" >&2; exit 2; }
studies=("$@")
[[ ${#studies[@]} -eq 0 ]] && studies=(s43_seeds s52_seeds)
results=docs/results/dynamic
status=0
for s in "${studies[@]}"; do
  out="$results/$s"
  echo "== $s -> $out"
  # The study under a small Python wrapper that records its wall and CPU
  # time (children's user + system), since GNU time is not always there.
  python3 - "$out/wall_time.txt" "$s" "$BUILD/bin/pdsim" study "share/studies/$s.toml" --out "$out" \
      --threads "$THREADS" --resume <<'PY' || status=$?
import datetime, os, resource, subprocess, sys, time
log, name, cmd = sys.argv[1], sys.argv[2], sys.argv[3:]
start = time.time()
rc = subprocess.call(cmd)
use = resource.getrusage(resource.RUSAGE_CHILDREN)
os.makedirs(os.path.dirname(log), exist_ok=True)
line = (f"{name}: {time.time() - start:.0f} s wall, {use.ru_utime + use.ru_stime:.0f} s CPU "
        f"({datetime.date.today()}, exit {rc})")
print(line)
with open(log, "a") as f:
    f.write(line + "\n")
sys.exit(rc)
PY
  find "$out/cases" -type f ! -name damage.png ! -name summary.json ! -name crack.csv ! -name crack_path.csv \
    ! -name case.json ! -name resolved.toml -delete
  if [[ -f "share/studies/claims/${s}.toml" ]]; then
    python3 scripts/ensemble_stats.py "$out" "share/studies/claims/${s}.toml"
  fi
done
[[ "$status" -le 1 ]] && exit 0 || exit "$status"
