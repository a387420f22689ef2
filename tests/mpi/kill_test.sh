#!/usr/bin/env bash
# A study on 2 ranks whose working rank is killed (kill -9) in the middle of
# case 2: the whole job ends, without a hang, and --resume then gives the
# results of one process.
#   kill_test.sh PDSIM MPIRUN
set -uo pipefail
pdsim=$1 mpirun=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" kill
printf '[study]\nscene = "tiny.toml"\n[set]\n"solver.steps" = 2000\n"output.every" = 1000\n[sweep]\n"lattice.horizon_factor" = [2, 3, 4]\n' >kill.toml

"$pdsim" study kill.toml --out serial --threads 1 >serial.log 2>&1 || fail "serial study: $(cat serial.log)"

# timeout: a hang fails the test (exit 124) rather than the whole suite.
timeout 60 "$mpirun" --oversubscribe -np 2 "$pdsim" study kill.toml --out ranks --threads 1 >ranks.log 2>&1 &
job=$!
for _ in $(seq 600); do
  grep -q 'case 2/3 ' ranks.log && break
  sleep 0.05
done
grep -q 'case 2/3 ' ranks.log || fail "case 2 never started: $(cat ranks.log)"
kill_rank "study kill.toml --out ranks" 1 "$job" ranks.log
[ ! -e ranks/cases/002_*/summary.json ] || fail "case 2 finished before it was killed: the test proves nothing"

timeout 60 "$mpirun" --oversubscribe -np 2 "$pdsim" study kill.toml --out ranks --threads 1 --resume >resume.log 2>&1
rc=$?
cat resume.log
[ "$rc" -eq 0 ] || fail "--resume exited $rc"
grep -q 'case 1/3 horizon_factor=2: completed before, kept (--resume)' resume.log || fail "--resume did not keep case 1"
python3 "$here/same_outputs.py" serial ranks || fail "the resumed study differs from one process"
echo "PASS: a killed rank ends the job; --resume completes it"
