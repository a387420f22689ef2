# Sourced by the split-scene tests, after scratch.sh: `check NAME SCENE
# [ARGS...]` runs the scene as one process and on $np ranks (--threads 1)
# and fails unless same_run.py finds them the same.  A function named in
# $check_one_run, when set, is called with NAME after the one-process run
# (to see that the run is worth comparing).  Expects $pdsim, $mpirun, $np,
# $python and $here.
check_one_run=${check_one_run:-}
check() {
  local name=$1 scene=$2
  shift 2
  "$pdsim" run "$scene" --out "one_$name" --threads 1 --quiet "$@" >"one_$name.log" 2>&1 || {
    cat "one_$name.log"
    fail "$name: one process"
  }
  [ -z "$check_one_run" ] || "$check_one_run" "$name"
  "$mpirun" --oversubscribe -np "$np" "$pdsim" run "$scene" --out "ranks_$name" --threads 1 --quiet "$@" \
    >"ranks_$name.log" 2>&1 || {
    cat "ranks_$name.log"
    fail "$name: $np ranks"
  }
  "$python" "$here/same_run.py" "one_$name" "ranks_$name" || fail "$name: $np ranks differ from one process"
  echo "same: $name on $np ranks"
}
