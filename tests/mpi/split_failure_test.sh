#!/usr/bin/env bash
# A numerical failure in a scene split over NP ranks (docs/mpi.md
# "Subdomains"): a dt far above the stable step blows the plate up, with
# and without damage, and a plate pulled at its top edge, which fails first
# in the top rows, on the last rank; every rank ends, without a hang, with
# exit 3 and one message naming the step that one process names, and rank 0
# writes the summary.json of a failed run with the error one process
# records, the failing rank's.
#   split_failure_test.sh PDSIM MPIRUN NP
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" split-failure
sed -e 's/spacing = 1.0e-3/spacing = 0.5e-3/' -e '/^\[damage\]/,/^$/d' tiny.toml >plate.toml
# With damage, the whole plate a no-fail zone: broken bonds would let it fly
# apart, finite, before it blows up.
sed -e 's/spacing = 1.0e-3/spacing = 0.5e-3/' tiny.toml >damaged.toml
printf '\n[[damage.no_fail]]\nside = "bottom"\nwidth = 0.02\n' >>damaged.toml
sed -e 's/side = "left"/side = "bottom"/' -e 's/side = "right"/side = "top"/' \
  -e 's/traction = \[1.0e8, 0.0\]/traction = [0.0, 1.0e8]/' plate.toml >pulled_up.toml
unstable=(--set solver.steps=400 --set solver.dt=1.0e-6 --set solver.allow_unstable=true --threads 1 --quiet)

for scene in plate damaged pulled_up; do
  "$pdsim" run $scene.toml --out one_$scene "${unstable[@]}" >one_$scene.log 2>&1
  one_rc=$?
  timeout 60 "$mpirun" --oversubscribe -np "$np" "$pdsim" run $scene.toml --out ranks_$scene "${unstable[@]}" \
    >ranks_$scene.log 2>&1
  ranks_rc=$?
  cat one_$scene.log ranks_$scene.log
  [ "$one_rc" -eq 3 ] || fail "$scene: one process exited $one_rc, not 3"
  [ "$ranks_rc" -ne 124 ] || fail "$scene: the ranks hung after the failure"
  [ "$ranks_rc" -eq 3 ] || fail "$scene: $np ranks exited $ranks_rc, not 3"
  step=$(grep -o 'numerical failure at step [0-9]*' one_$scene.log | head -1)
  [ -n "$step" ] || fail "$scene: one process named no step"
  [ "$(grep -c 'numerical failure at step' ranks_$scene.log)" -eq 1 ] || fail "$scene: not one message on $np ranks"
  grep -q "$step " ranks_$scene.log || fail "$scene: $np ranks did not fail at the step of one process ($step)"
  if [ $scene = pulled_up ]; then
    grep -q "pdsim: rank [1-9][0-9]*: $step " ranks_$scene.log || fail "$scene: rank 0 failed first; the test needs another rank"
  fi
  [ -f ranks_$scene/summary.json ] || fail "$scene: no summary.json on $np ranks"
  grep -q '"status": "failed"' ranks_$scene/summary.json || fail "$scene: the summary on $np ranks does not say failed"
  [ "$(grep '"error"' ranks_$scene/summary.json)" = "$(grep '"error"' one_$scene/summary.json)" ] ||
    fail "$scene: the summary's error on $np ranks is not one process's"
done
echo "PASS: a numerical failure on $np ranks, with and without damage, on rank 0 and on another rank"
