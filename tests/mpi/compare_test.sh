#!/usr/bin/env bash
# `pdsim compare` with its PD run split over NP ranks (docs/mpi.md "Compare
# over ranks"): the reference runs on rank 0 on the whole lattice with the
# gathered PD displacements, so compare.json (its timings aside), error.png,
# the reference's frames and the probes are those of one process, byte for
# byte; the PD run's own outputs are checked by same_run.py as for pdsim run
# (its frames are the .pvtu pieces, which hold no reference fields).  Then an
# error of the reference on rank 0 (a mesh of more dofs than max_dofs) ends every rank
# with one message and exit 2.
#   compare_test.sh PDSIM MPIRUN NP PYTHON3 SOURCE_DIR
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3 python=$4 source_dir=$5
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" compare
cp "$source_dir/share/scenes/paper/s41_fe_single_static.toml" s41.toml
args=(s41.toml --linear --set lattice.spacing=2.0e-7 --threads 1 --quiet)

"$pdsim" compare "${args[@]}" --out one >one.log 2>&1 || { cat one.log; fail "one process"; }
"$mpirun" --oversubscribe -np "$np" "$pdsim" compare "${args[@]}" --out ranks >ranks.log 2>&1 || {
  cat ranks.log
  fail "$np ranks"
}
grep -q "pdsim: compare: displacement error" ranks.log || { cat ranks.log; fail "no comparison reported"; }
[ "$(grep -c "pdsim: compare:" ranks.log)" = 1 ] || { cat ranks.log; fail "the comparison is reported more than once"; }
cmp one/error.png ranks/error.png || fail "error.png differs"
diff -r one/fem ranks/fem >/dev/null || fail "the reference's frames differ"
diff -r one/probes ranks/probes >/dev/null || fail "the probes differ"
"$python" - one/compare.json ranks/compare.json <<'PY' || fail "compare.json differs"
import json, sys
def flat(d, p=""):
    if isinstance(d, dict):
        return {k: v for key, val in d.items() for k, v in flat(val, f"{p}.{key}").items()}
    if isinstance(d, list):
        return {k: v for i, val in enumerate(d) for k, v in flat(val, f"{p}[{i}]").items()}
    return {p: d}
a, b = (flat(json.load(open(f))) for f in sys.argv[1:])
diff = sorted(k for k in set(a) | set(b) if "seconds" not in k and a.get(k) != b.get(k))
for k in diff:
    print(f"compare.json {k}: {a.get(k)!r} expected, {b.get(k)!r} found")
sys.exit(1 if diff else 0)
PY
"$python" "$here/same_run.py" one ranks | grep -v "arrays .* expected" | grep . && fail "the PD run differs from one process"
echo "same: compare on $np ranks"

# The reference refuses its mesh on rank 0 alone: one message, exit 2 everywhere.
"$mpirun" --oversubscribe -np "$np" "$pdsim" compare "${args[@]}" --set reference.max_dofs=10 --out refused \
  >refused.log 2>&1
code=$?
[ "$code" = 2 ] || { cat refused.log; fail "a reference error on rank 0 gave exit $code, not 2"; }
[ "$(grep -c "max_dofs" refused.log)" = 1 ] || { cat refused.log; fail "the reference's error is not reported once"; }
echo "PASS: compare on $np ranks"
