#!/usr/bin/env bash
# SIGTERM to mpirun during a scene split over NP ranks (docs/mpi.md
# "Subdomains"): OpenMPI passes it on to every rank, the ranks stop at the
# same step, and rank 0 writes the outputs of an interrupted run.  Then
# summary.json says "interrupted", every frame the .pvd lists is there with
# every piece its .pvtu names, energy.csv holds whole rows only, and no
# half-written (.partial) file is left.
#   split_signal_test.sh PDSIM MPIRUN NP
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" split-signal
sed -e 's/spacing = 1.0e-3/spacing = 0.5e-3/' -e '/^\[damage\]/,/^$/d' tiny.toml >plate.toml

"$mpirun" --oversubscribe -np "$np" "$pdsim" run plate.toml --out ranks --set solver.steps=100000000 \
  --set output.every=200 --set output.energy_every=50 --threads 1 --quiet >ranks.log 2>&1 &
job=$!
# Wait for a few frames, so that the stop comes in the middle of the run.
for _ in $(seq 200); do
  [ "$(grep -c '<DataSet' ranks/plate.pvd 2>/dev/null)" -ge 3 ] && break
  sleep 0.1
done
[ "$(grep -c '<DataSet' ranks/plate.pvd 2>/dev/null)" -ge 3 ] || { kill -9 $job; cat ranks.log; fail "no frames written"; }
kill -TERM $job
for _ in $(seq 300); do
  kill -0 $job 2>/dev/null || break
  sleep 0.1
done
if kill -0 $job 2>/dev/null; then
  kill -9 $job
  fail "the ranks did not stop within 30 s of SIGTERM"
fi
cat ranks.log
grep -q '"status": "interrupted"' ranks/summary.json || fail "summary.json does not say interrupted"
grep -q "pdsim: interrupted:" ranks.log || fail "no interrupted message"
for frame in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' ranks/plate.pvd); do
  [ -f "ranks/$frame" ] || fail "the .pvd lists $frame, which is not there"
  for piece in $(sed -n 's/.*Source="\([^"]*\)".*/\1/p' "ranks/$frame"); do
    [ -s "ranks/$piece" ] || fail "$frame names the piece $piece, which is not there"
  done
done
[ "$(find ranks -name '*.partial' | wc -l)" = 0 ] || fail "half-written files are left: $(find ranks -name '*.partial')"
fields=$(head -1 ranks/energy.csv | awk -F, '{print NF}')
awk -F, -v n="$fields" 'NF != n {bad = 1} END {exit bad}' ranks/energy.csv || fail "energy.csv holds a partial row"
[ "$(wc -l <ranks/energy.csv)" -gt 2 ] || fail "energy.csv holds no rows"
echo "PASS: SIGTERM on $np ranks"
