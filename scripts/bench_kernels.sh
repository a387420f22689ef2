#!/usr/bin/env bash
# Google Benchmark cases of the bond kernels (benchmarks/kernels_bench.cpp)
# with 1 and 2 OpenMP threads, printed as a markdown table of bond visits per
# second (the best of REPEAT repetitions, default 5: on a shared machine the
# best run is the least disturbed) and the two-thread speed-up.
#   scripts/bench_kernels.sh [BUILD_DIR] [FILTER]   defaults: build/, 'BM_Force|BM_S43|BM_LinearForce'
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
filter="${2:-BM_Force|BM_S43|BM_LinearForce}"
repeat="${REPEAT:-5}"
bench="$build/bin/pdsim_bench"
[ -x "$bench" ] || { echo "bench_kernels: $bench not found (configure with -DPDSIM_BUILD_BENCHMARKS=ON, the default)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "bench_kernels: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for t in 1 2; do
  OMP_NUM_THREADS=$t OMP_PROC_BIND=false "$bench" --benchmark_filter="$filter" --benchmark_repetitions="$repeat" \
    --benchmark_format=json --benchmark_out="$work/t$t.json" --benchmark_out_format=json >/dev/null
done
python3 - "$work/t1.json" "$work/t2.json" <<'PY'
import json, sys
def best(path):
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        name = b["run_name"]
        previous = out.get(name, (0.0,))[0]
        out[name] = (max(previous, b["bond_visits_per_s"]), b.get("label", ""), b["bonds"])
    return out
one, two = best(sys.argv[1]), best(sys.argv[2])
print("| case | model | bonds | 1 thread (visits/s) | 2 threads (visits/s) | speed-up |")
print("|---|---|---|---|---|---|")
for name, (v1, label, bonds) in one.items():
    v2 = two.get(name, (0,))[0]
    print(f"| {name.split('/real_time')[0]} | {label} | {bonds:.3g} | {v1:.3g} | {v2:.3g} | {v2 / v1:.2f} |")
PY
