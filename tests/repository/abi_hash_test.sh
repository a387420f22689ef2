#!/usr/bin/env bash
# The plugin ABI is a hash of the core headers and the flags (issue 19,
# cmake/PdsimAbiHash.cmake): a changed header, a renamed header or another
# flag gives another number; the same inputs give the same number, and an
# unchanged number leaves the generated header untouched (no rebuild).
#   tests/repository/abi_hash_test.sh SOURCE_DIR
set -euo pipefail
script="$1/cmake/PdsimAbiHash.cmake"
work="$(mktemp -d "${TMPDIR:-/tmp}/pdsim-abi.XXXXXX")"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/include/pdsim/x"
printf 'struct A { int a; };\n' >"$work/include/pdsim/x/a.hpp"
printf 'struct B { double b; };\n' >"$work/include/pdsim/x/b.hpp"
printf '%s\n' "$work/include/pdsim/x/a.hpp" "$work/include/pdsim/x/b.hpp" >"$work/list.txt"

abi() {  # abi FLAGS -> the number written
  cmake -DHEADER_LIST="$work/list.txt" -DHEADER_ROOT="$work/include" -DDESCRIPTION="$1" \
        -DOUTPUT="$work/abi_hash.hpp" -P "$script"
  sed -n 's/.*kGeneratedPluginAbi = \([0-9]*\);/\1/p' "$work/abi_hash.hpp"
}
fail() { echo "abi_hash: $*" >&2; exit 1; }

base="$(abi "GNU-12 -ffp-contract=off -march=native")"
[[ "$base" =~ ^[0-9]+$ ]] || fail "no number in the generated header"
sleep 0.1
touch "$work/before"
[ "$(abi "GNU-12 -ffp-contract=off -march=native")" = "$base" ] || fail "the same inputs give another number"
[ ! "$work/abi_hash.hpp" -nt "$work/before" ] || fail "an unchanged number rewrote the header"
[ "$(abi "GNU-12 -ffp-contract=fast -march=native")" != "$base" ] || fail "another flag gives the same number"
[ "$(abi "GNU-13 -ffp-contract=off -march=native")" != "$base" ] || fail "another compiler gives the same number"
printf 'struct A { long a; };\n' >"$work/include/pdsim/x/a.hpp"
[ "$(abi "GNU-12 -ffp-contract=off -march=native")" != "$base" ] || fail "a changed header gives the same number"
printf 'struct A { int a; };\n' >"$work/include/pdsim/x/a.hpp"
[ "$(abi "GNU-12 -ffp-contract=off -march=native")" = "$base" ] || fail "the restored header gives another number"
mv "$work/include/pdsim/x/b.hpp" "$work/include/pdsim/x/c.hpp"
printf '%s\n' "$work/include/pdsim/x/a.hpp" "$work/include/pdsim/x/c.hpp" >"$work/list.txt"
[ "$(abi "GNU-12 -ffp-contract=off -march=native")" != "$base" ] || fail "a renamed header gives the same number"
echo "abi_hash: headers, their names, the compiler and the flags each change the plugin ABI"
