#!/usr/bin/env bash
# GCC's vectorisation report for the bond kernels (issue "Fast kernels"):
# recompiles the kernel sources with the flags of BUILD_DIR (default build/)
# plus -fopt-info-vec, and lists per source line the loops GCC vectorised and
# the vector width.  The kernel loops are the lines of the `omp simd` loops in
# kernels/bond_traversal.hpp (the bond loop and the fused damage loop of every
# bond term) and kernels/bond_loops.hpp.
#   scripts/vectorisation_report.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="$(cd "${1:-build}" && pwd)"
dir="$build/framework/CMakeFiles/pdsim_core.dir"
[ -f "$dir/flags.make" ] || { echo "vectorisation: $dir/flags.make not found: configure $build first" >&2; exit 1; }
flags="$(sed -n 's/^CXX_FLAGS = //p' "$dir/flags.make")"
defs="$(sed -n 's/^CXX_DEFINES = //p' "$dir/flags.make")"
incs="$(sed -n 's/^CXX_INCLUDES = //p' "$dir/flags.make")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for src in framework/src/materials/state_based_material.cpp framework/src/materials/bond_based_material.cpp; do
  echo "== $src"
  # shellcheck disable=SC2086  # the flag strings are word lists
  (cd "$build" && g++ $flags $defs $incs -fopt-info-vec-optimized -c "$OLDPWD/$src" -o "$tmp/k.o") 2>&1 |
    sed -n 's|^.*/\([a-z_]*\.[ch]pp\):\([0-9]*\):[0-9]*: optimized: loop vectorized using \([0-9]*\) byte vectors.*|\1:\2 \3-byte|p' |
    sort | uniq -c | sort -k2,2 -k3,3n
done
