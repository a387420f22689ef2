#!/usr/bin/env bash
# The C++ sources follow .clang-format (issue 19).  Checks every tracked
# .cpp and .hpp file with `clang-format --dry-run -Werror` and names the
# files that differ; with --fix, formats them in place instead.
#   scripts/format_check.sh [--fix]
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "format_check: clang-format not found (scripts/install-deps.sh installs it)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [[ "${1:-}" == --fix ]]; then
  clang-format -i "${files[@]}"
  echo "format_check: formatted ${#files[@]} files"
  exit 0
fi
# One clang-format process for all files; its diagnostics name each file
# that differs ("file:line:col: error: code should be clang-formatted").
if out="$(clang-format --dry-run -Werror "${files[@]}" 2>&1)"; then
  echo "format_check: all ${#files[@]} C++ files follow .clang-format"
  exit 0
fi
mapfile -t bad < <(grep -oE '^[^:]+\.(cpp|hpp):[0-9]+:[0-9]+: error' <<<"$out" | cut -d: -f1 | sort -u)
echo "format_check: ${#bad[@]} of ${#files[@]} files differ from .clang-format (scripts/format_check.sh --fix):" >&2
printf '  %s\n' "${bad[@]}" >&2
exit 1
