#!/usr/bin/env bash
# Checkpoints of a scene split over 3 ranks (docs/mpi.md "Checkpoints over
# ranks"): one rank killed (kill -9) once a checkpoint is complete ends the
# job without a hang; `mpirun -np 3 ... --resume` then gives the outputs of
# the uninterrupted run bit for bit (energy.csv, crack.csv, damage.png,
# summary.json numbers but the resumed process's own evaluation counts,
# frames; same_run.py against one process).  --resume on another
# rank count, or as one process, is an input error (exit 2).  SIGTERM to
# mpirun part-way: every rank stops at one step with a checkpoint, and
# --resume completes the run, the same again.
#   split_kill_test.sh PDSIM MPIRUN PYTHON3
set -uo pipefail
pdsim=$1 mpirun=$2 python=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" split-kill
# tiny.toml at 40 x 20 points with a notch at its bottom edge, pulled until
# a crack runs up from it: long enough to be killed part-way.
sed -e 's/spacing = 1.0e-3/spacing = 0.5e-3/' -e 's/traction = \[1.0e8, 0.0\]/traction = [4.0e8, 0.0]/' \
  tiny.toml >plate.toml
printf '\n[[body.cutout]]\nshape = "semicircle"\ncenter = [0.01, 0.0]\nsize = 2.0e-3\nopening = "+y"\n' >notch.txt
sed -e '/^\[material\]/e cat notch.txt' plate.toml >notched.toml
run=(run notched.toml --threads 1 --quiet --set solver.steps=6000 --set output.every=1000
  --set output.checkpoint_every=100)

"$pdsim" "${run[@]}" --out one >one.log 2>&1 || fail "one process: $(cat one.log)"

# start_split OUT: the run on 3 ranks into OUT, in the background (its
# job in $job), once it has written a complete checkpoint.  timeout: a hang
# fails the test (exit 124) rather than the whole suite.
start_split() {
  timeout 60 "$mpirun" --oversubscribe -np 3 "$pdsim" "${run[@]}" --out "$1" >"$1.log" 2>&1 &
  job=$!
  for _ in $(seq 1200); do
    compgen -G "$1/checkpoints/*.manifest" >/dev/null && return
    sleep 0.02
  done
  fail "no checkpoint was written: $(cat "$1.log")"
}

start_split ranks
kill_rank "notched.toml --threads 1" 1 "$job" ranks.log
[ ! -e ranks/summary.json ] || fail "the run finished before it was killed: the test proves nothing"

# Another rank count, and one process: refused, nothing run.
timeout 60 "$mpirun" --oversubscribe -np 2 "$pdsim" "${run[@]}" --out ranks --resume >two.log 2>&1
rc=$?
cat two.log
[ "$rc" -eq 2 ] || fail "--resume on 2 ranks exited $rc, not 2"
grep -q 'a checkpoint of a run on 3 ranks; resume it on as many' two.log || fail "--resume on 2 ranks: no message"
"$pdsim" "${run[@]}" --out ranks --resume >single.log 2>&1
rc=$?
cat single.log
[ "$rc" -eq 2 ] || fail "--resume as one process exited $rc, not 2"

timeout 60 "$mpirun" --oversubscribe -np 3 "$pdsim" "${run[@]}" --out ranks --resume >resume.log 2>&1
rc=$?
cat resume.log
[ "$rc" -eq 0 ] || fail "--resume on 3 ranks exited $rc"
grep -q 'resuming from .*manifest (step [1-9]' resume.log || fail "--resume did not resume from a checkpoint"
"$python" "$here/same_run.py" --resumed one ranks || fail "the resumed run differs from one process"

# SIGTERM to mpirun, which passes it on to every rank, once a checkpoint is
# complete: the ranks stop at one step and write its checkpoint; --resume
# completes the run, the same again.
start_split term
# To mpirun itself, not to timeout, which would signal the ranks' group too.
kill -TERM "$(pgrep -P "$job")"
wait "$job"
rc=$?
cat term.log
[ "$rc" -ne 124 ] || fail "the job hung after SIGTERM"
grep -q '"status": "interrupted"' term/summary.json || fail "SIGTERM did not interrupt the run"
timeout 60 "$mpirun" --oversubscribe -np 3 "$pdsim" "${run[@]}" --out term --resume >term_resume.log 2>&1 ||
  fail "--resume after SIGTERM: $(cat term_resume.log)"
grep -q 'resuming from .*manifest (step [1-9]' term_resume.log || fail "--resume after SIGTERM started again"
"$python" "$here/same_run.py" --resumed one term || fail "the run resumed after SIGTERM differs from one process"
echo "PASS: a killed rank, or SIGTERM, ends a split run; --resume on its rank count completes it"
