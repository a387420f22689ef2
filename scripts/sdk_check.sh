#!/usr/bin/env bash
# The plugin SDK, out of tree (issue 19; scripts/test.sh runs it after the
# release suite): install the core into BUILD/sdk, build every example under
# examples/plugins/ against that prefix in a build folder of its own, and load
# the plugins with `pdsim --plugin-path`.  Each example's check.sh then checks
# a result of its plugin:
#   examples/plugins/NAME/check.sh PDSIM PLUGIN_DIR SCRATCH_DIR
# Any failure stops the script with a message and a non-zero exit.
#   scripts/sdk_check.sh [BUILD]   default: build
set -euo pipefail
cd "$(dirname "$0")/.."
build="$(cd "${1:-build}" && pwd)"
sdk="$build/sdk"
out="$build/examples"
pdsim="$build/bin/pdsim"
fail() { echo "sdk_check: FAILED: $*" >&2; exit 1; }

rm -rf "$sdk" "$out"
cmake --install "$build" --prefix "$sdk" >"$build/sdk-install.log" || fail "cmake --install (see $build/sdk-install.log)"
[ -f "$sdk/lib/cmake/pdsim/pdsimConfig.cmake" ] || fail "the SDK has no pdsimConfig.cmake"
! ls "$sdk/include/pdsim" | grep -Eq '^(run|study|compare|output|scene)$' || fail "the SDK installs headers above the core"

plugins="$out/plugins"
mkdir -p "$plugins"
checked=0
for dir in examples/plugins/*/; do
  name="$(basename "$dir")"
  log="$out/$name.log"
  { cmake -S "$dir" -B "$out/$name" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$sdk" \
          -DPDSIM_PLUGIN_OUTPUT_DIR="$plugins" && cmake --build "$out/$name" -j"$(nproc)"; } >"$log" 2>&1 ||
    { cat "$log" >&2; fail "$name does not build against the SDK in $sdk"; }
  echo "sdk_check: $name built out of tree against $sdk"
done
for lib in "$plugins"/*.so; do
  ! ldd "$lib" | grep -E 'libvtk|libpdsim_run|libpdsim_study' || fail "$lib links more than the core"
done
"$pdsim" plugins --plugin-path "$plugins" >"$out/plugins.txt" 2>&1 || { cat "$out/plugins.txt" >&2; fail "pdsim refuses the plugins"; }
for dir in examples/plugins/*/; do
  name="$(basename "$dir")"
  [ -f "$dir/check.sh" ] || continue
  mkdir -p "$out/$name-check"
  bash "$dir/check.sh" "$pdsim" "$plugins" "$out/$name-check" || fail "the check of $name ($dir/check.sh)"
  checked=$((checked + 1))
done
[ "$checked" -gt 0 ] || fail "no example has a check.sh"
echo "sdk_check: $checked out-of-tree plugin(s) built, loaded and checked"
