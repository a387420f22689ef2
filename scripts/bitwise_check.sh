#!/usr/bin/env bash
# Checks that two builds give bitwise the same results on every shipped
# scene: frames (.vtu, .pvd), energy.csv, crack.csv, probes and every number
# of summary.json except the timings.  Use it around a refactor that must
# not change behaviour:
#   scripts/bitwise_check.sh BUILD_BEFORE BUILD_AFTER [SCENE.toml ...]
# Each scene runs short (dynamics: 40 steps, statics: 300 iterations with
# allow_unconverged) on one thread (BITWISE_THREADS=N for N), so the
# whole check takes about a minute.
# BITWISE_IGNORE_MEMORY=1 leaves out summary.json's memory figures (keys
# ending in "bytes"), for a change of the data layout that must not change
# any result.
# Default scenes: every share/scenes/**/*.toml.  Exit 0 when all match,
# 1 when any differs (the differing files are listed) or does not run.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n 2,10p "$0" >&2; exit 2; }
before="$1"; after="$2"; shift 2
for b in "$before" "$after"; do
  [ -x "$b/bin/pdsim" ] || { echo "bitwise_check: $b/bin/pdsim not found" >&2; exit 2; }
done
if [ $# -gt 0 ]; then scenes=("$@"); else mapfile -t scenes < <(find share/scenes -name '*.toml' | sort); fi

work="$(mktemp -d "${TMPDIR:-/tmp}/pdsim-bitwise.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# Short-run overrides for a scene, from its solver type.
short_run() {
  local scene="$1" type
  type="$(awk '/^\[solver\]/{s=1;next} /^\[/{s=0} s&&/^type *=/{gsub(/[" ]/,"",$0); sub(/type=/,""); sub(/#.*/,""); print; exit}' "$scene")"
  case "$type" in
    adr|cg_static) echo "--set solver.max_iterations=300 --set solver.allow_unconverged=true" ;;
    *) echo "--set solver.steps=40 --set output.every=20 --set output.frames=true" ;;
  esac
}
# The 10^7-point benchmark scene runs at a coarser lattice: the check is
# about the code paths, not the size.
extra_for() {
  case "$1" in
    *scale_1e7*) echo "--set lattice.spacing=3.163e-4" ;;  # 100 x 100 cells, its sides on lattice lines
  esac
}

# Everything a run wrote, as "file checksum" lines; summary.json without
# its timing and host fields (they differ from run to run by design).
digest() {
  local dir="$1"
  [ -d "$dir" ] || { echo "no output directory"; return; }
  (cd "$dir" && find . -type f ! -name summary.json ! -name resolved.toml ! -name '*.png' \
       ! -name 'checkpoint*' -print0 | sort -z | xargs -0 -r sha256sum)
  python3 - "$dir/summary.json" <<'EOF'
import json, os, sys
ignore_memory = os.environ.get("BITWISE_IGNORE_MEMORY") == "1"
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items()
                if not any(t in k for t in ("seconds", "wall", "time_per", "rate", "host",
                                             "date", "version", "threads_used", "per_second"))
                and not (ignore_memory and k.endswith("bytes"))}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
try:
    print("summary.json", json.dumps(strip(json.load(open(sys.argv[1]))), sort_keys=True))
except FileNotFoundError:
    print("summary.json missing")
EOF
}

failed=0
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .toml)"
  # shellcheck disable=SC2046
  args=($(short_run "$scene") $(extra_for "$scene"))
  for side in before after; do
    b="$before"; [ "$side" = after ] && b="$after"
    OMP_NUM_THREADS="${BITWISE_THREADS:-1}" "$b/bin/pdsim" run "$scene" --out "$work/$side/$name" --threads "${BITWISE_THREADS:-1}" --quiet \
      "${args[@]}" >"$work/$side.$name.log" 2>&1 || echo "exit $?" >>"$work/$side.$name.log"
    digest "$work/$side/$name" >"$work/$side.$name.digest"
  done
  if grep -q '^exit' "$work/before.$name.log" "$work/after.$name.log"; then
    echo "bitwise_check: $name did not run (exit code not 0):"
    tail -n 3 "$work/before.$name.log" "$work/after.$name.log" | sed 's/^/  /'
    failed=1
  elif cmp -s "$work/before.$name.digest" "$work/after.$name.digest"; then
    echo "bitwise_check: $name identical ($(wc -l <"$work/after.$name.digest") files)"
  else
    echo "bitwise_check: $name DIFFERS:"
    { diff "$work/before.$name.digest" "$work/after.$name.digest" || true; } | sed 's/^/  /' | cut -c1-160 | head -20
    failed=1
  fi
done
[ "$failed" -eq 0 ] && echo "bitwise_check: all ${#scenes[@]} scenes identical"
exit "$failed"
