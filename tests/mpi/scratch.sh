# Sourced by the MPI test scripts: moves into a scratch folder, removed at
# exit, holding tiny.toml and the other files of tests/mpi/ named; defines
# fail() and kill_rank().  Expects $here, the folder of the scripts.
#   source "$here/scratch.sh" NAME [FILE...]
work=$(mktemp -d "${TMPDIR:-/tmp}/pdsim-mpi-$1.XXXXXX")
trap 'rm -rf "$work"' EXIT
for f in tiny.toml "${@:2}"; do cp "$here/$f" "$work/"; done
cd "$work" || exit 1
fail() {
  echo "FAIL: $*"
  exit 1
}
# kill_rank PATTERN RANK JOB LOG: kill -9 of the rank RANK process whose
# command line matches PATTERN; the mpirun job JOB (under timeout) must then
# end, without a hang (timeout's 124) and not with 0.  Prints LOG.
kill_rank() {
  local pattern=$1 rank=$2 job=$3 log=$4 victim="" p rc
  for p in $(pgrep -f "$pattern"); do
    if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$rank"; then victim=$p; fi
  done
  [ -n "$victim" ] || fail "no rank $rank to kill"
  kill -9 "$victim"
  wait "$job"
  rc=$?
  cat "$log"
  [ "$rc" -ne 124 ] || fail "the job hung after rank $rank was killed"
  [ "$rc" -ne 0 ] || fail "the job exited 0 after rank $rank was killed"
}
