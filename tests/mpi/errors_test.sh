#!/usr/bin/env bash
# Input errors under mpirun -np NP: reported once, with the text and the exit
# code of one process: an invalid study, and `pdsim run` on more ranks than
# a lattice has rows for (docs/mpi.md "Subdomains").  `mpirun -np 1 pdsim run`
# gives the energy.csv and crack.csv of a plain run, byte for byte.
#   errors_test.sh PDSIM MPIRUN NP
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" errors
on_ranks() {
  "$mpirun" --oversubscribe -np "$1" "${@:2}"
}

# A misspelt study key: file:line:column, nothing run.
printf '[study]\nscene = "tiny.toml"\n[sweep]\n"lattice.horizon_factor" = [2, 3]\n[[plott]]\n' >bad.toml
"$pdsim" study bad.toml --out serial >serial.log 2>&1
serial_rc=$?
on_ranks "$np" "$pdsim" study bad.toml --out ranks >ranks.log 2>&1
ranks_rc=$?
cat serial.log ranks.log
[ "$serial_rc" -eq 2 ] || fail "invalid study exited $serial_rc, not 2"
[ "$ranks_rc" -eq 2 ] || fail "invalid study on $np ranks exited $ranks_rc, not 2"
while IFS= read -r line; do
  [ "$(grep -cxF -- "$line" ranks.log)" -eq 1 ] || fail "not once on $np ranks: $line"
done <serial.log
[ ! -e ranks/results.csv ] || fail "an invalid study wrote results.csv"

# Every case of the study invalid: the same.
printf '[study]\nscene = "tiny.toml"\n[sweep]\n"lattice.horizon_factr" = [2, 3]\n' >keys.toml
"$pdsim" study keys.toml --out serial2 >serial2.log 2>&1
serial_rc=$?
on_ranks "$np" "$pdsim" study keys.toml --out ranks2 >ranks2.log 2>&1
ranks_rc=$?
[ "$serial_rc" -eq 2 ] && [ "$ranks_rc" -eq 2 ] || fail "every case invalid: exit $serial_rc / $ranks_rc, not 2 / 2"
while IFS= read -r line; do
  [ "$(grep -cxF -- "$line" ranks2.log)" -eq 1 ] || fail "not once on $np ranks: $line"
done <serial2.log

# A lattice of 4 rows on several ranks (each needs a horizon of rows, in
# 4-row blocks): an input error at the key, once.
on_ranks "$np" "$pdsim" run tiny.toml --out run --set lattice.spacing=2.5e-3 >run.log 2>&1
run_rc=$?
cat run.log
[ "$run_rc" -eq 2 ] || fail "pdsim run on $np ranks exited $run_rc, not 2"
[ "$(grep -c "key 'lattice.spacing': the lattice has 4 rows, too few for $np ranks" run.log)" -eq 1 ] || fail "not one message"
[ ! -e run/summary.json ] || fail "pdsim run on $np ranks wrote summary.json"

# One rank: the plain run.
"$pdsim" run tiny.toml --out plain --threads 1 --set solver.steps=60 >plain.log 2>&1 || fail "plain run"
on_ranks 1 "$pdsim" run tiny.toml --out one --threads 1 --set solver.steps=60 >one.log 2>&1 || fail "run on one rank"
for f in energy.csv crack.csv; do
  cmp plain/$f one/$f || fail "$f of mpirun -np 1 differs from a plain run"
done
echo "PASS: input errors on $np ranks"
