#!/usr/bin/env bash
# Input errors under mpirun -np NP: reported once, with the exit code of one
# process: `pdsim run` of one scene on several ranks (not supported yet,
# docs/mpi.md).  `mpirun -np 1 pdsim run` gives the energy.csv and crack.csv
# of a plain run, byte for byte.
#   errors_test.sh PDSIM MPIRUN NP
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/pdsim-mpi-errors.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp "$here/tiny.toml" "$work/"
cd "$work"
fail() {
  echo "FAIL: $*"
  exit 1
}
on_ranks() {
  "$mpirun" --oversubscribe -np "$1" "${@:2}"
}

# One scene on several ranks: an input error, once.
on_ranks "$np" "$pdsim" run tiny.toml --out run >run.log 2>&1
run_rc=$?
cat run.log
[ "$run_rc" -eq 2 ] || fail "pdsim run on $np ranks exited $run_rc, not 2"
[ "$(grep -c 'not supported on several ranks yet' run.log)" -eq 1 ] || fail "not one message"
[ ! -e run/summary.json ] || fail "pdsim run on $np ranks wrote summary.json"

# One rank: the plain run.
"$pdsim" run tiny.toml --out plain --threads 1 --set solver.steps=60 >plain.log 2>&1 || fail "plain run"
on_ranks 1 "$pdsim" run tiny.toml --out one --threads 1 --set solver.steps=60 >one.log 2>&1 || fail "run on one rank"
for f in energy.csv crack.csv; do
  cmp plain/$f one/$f || fail "$f of mpirun -np 1 differs from a plain run"
done
echo "PASS: input errors on $np ranks"
