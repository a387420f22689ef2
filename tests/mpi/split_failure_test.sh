#!/usr/bin/env bash
# A numerical failure in a scene split over NP ranks (docs/mpi.md
# "Subdomains"): a dt far above the stable step blows the plate up; every
# rank ends, without a hang, with exit 3 and one message naming the step
# that one process names, and rank 0 writes the summary.json of a failed
# run with the error one process records.
#   split_failure_test.sh PDSIM MPIRUN NP
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" split-failure
sed -e 's/spacing = 1.0e-3/spacing = 0.5e-3/' -e '/^\[damage\]/,/^$/d' tiny.toml >plate.toml
unstable=(--set solver.steps=400 --set solver.dt=1.0e-6 --set solver.allow_unstable=true --threads 1 --quiet)

"$pdsim" run plate.toml --out one "${unstable[@]}" >one.log 2>&1
one_rc=$?
timeout 60 "$mpirun" --oversubscribe -np "$np" "$pdsim" run plate.toml --out ranks "${unstable[@]}" >ranks.log 2>&1
ranks_rc=$?
cat one.log ranks.log
[ "$one_rc" -eq 3 ] || fail "one process exited $one_rc, not 3"
[ "$ranks_rc" -ne 124 ] || fail "the ranks hung after the failure"
[ "$ranks_rc" -eq 3 ] || fail "$np ranks exited $ranks_rc, not 3"
step=$(grep -o 'numerical failure at step [0-9]*' one.log | head -1)
[ -n "$step" ] || fail "one process named no step"
[ "$(grep -c 'numerical failure at step' ranks.log)" -eq 1 ] || fail "not one message on $np ranks"
grep -q "$step " ranks.log || fail "$np ranks did not fail at the step of one process ($step)"
[ -f ranks/summary.json ] || fail "no summary.json on $np ranks"
grep -q '"status": "failed"' ranks/summary.json || fail "the summary on $np ranks does not say failed"
[ "$(grep '"error"' ranks/summary.json)" = "$(grep '"error"' one/summary.json)" ] ||
  fail "the summary's error on $np ranks is not one process's"
echo "PASS: a numerical failure on $np ranks"
