#!/usr/bin/env bash
# A study spread over NP ranks (mpirun -np NP pdsim study) gives the
# results.csv of one process, timings aside, with the same exit code, and
# --resume on NP ranks keeps the completed cases and reruns the others to the
# same results.  The expectation is the serial run, not numbers of the code
# under test.
#   study_test.sh PDSIM MPIRUN NP
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" study study.toml

"$pdsim" study study.toml --out serial --threads 1 >serial.log 2>&1
serial_rc=$?
"$mpirun" --oversubscribe -np "$np" "$pdsim" study study.toml --out ranks --threads 1 >ranks.log 2>&1
ranks_rc=$?
cat ranks.log
# One case fails on input and one numerically: the study exits 1 either way.
[ "$serial_rc" -eq 1 ] || fail "serial study exited $serial_rc, not 1"
[ "$ranks_rc" -eq "$serial_rc" ] || fail "study on $np ranks exited $ranks_rc, one process $serial_rc"
python3 "$here/same_outputs.py" serial ranks || fail "study on $np ranks differs from one process"
# The log is rank 0's alone: one summary line.
[ "$(grep -c 'of 5 cases completed' ranks.log)" -eq 1 ] || fail "not one summary line"

# Case 5 as if its rank had been killed: --resume reruns it and the failed
# cases, and keeps cases 1 and 4.
rm ranks/cases/005_*/summary.json || fail "no summary.json in case 5"
"$mpirun" --oversubscribe -np "$np" "$pdsim" study study.toml --out ranks --threads 1 --resume >resume.log 2>&1
resume_rc=$?
cat resume.log
[ "$resume_rc" -eq "$serial_rc" ] || fail "--resume on $np ranks exited $resume_rc"
[ "$(grep -c 'kept (--resume)' resume.log)" -eq 2 ] || fail "--resume did not keep exactly cases 1 and 4"
grep -q 'case 5/5 m2 (' resume.log || fail "--resume did not rerun case 5"
python3 "$here/same_outputs.py" serial ranks || fail "the resumed study differs from one process"
echo "PASS: study on $np ranks"
