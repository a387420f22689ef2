#!/usr/bin/env bash
# The check of the pmb_conical example (scripts/sdk_check.sh): its bulk
# stiffness.  The plugin, built out of tree against the installed SDK and
# loaded with --plugin-path, solves a plate in uniaxial tension
# (bulk_stiffness.toml: E = 70 GPa, nu = 1/3, 40 x 20 points, m = 3) and
# `pdsim compare` measures the field against the built-in FEM reference of
# the stated material.  A micromodulus c0 off by a factor 1 + e scales the
# displacement by 1 / (1 + e), so a 5 % bound on the field error catches a
# calibration error of about 5 % and more; the calibrated plugin gives about
# 2.8 % at this coarse lattice (boundary layers, theory.md §5, §15).
#   check.sh PDSIM PLUGIN_DIR SCRATCH_DIR
set -euo pipefail
pdsim="$1"
plugins="$2"
work="$3"
here="$(cd "$(dirname "$0")" && pwd)"
"$pdsim" compare "$here/bulk_stiffness.toml" --plugin-path "$plugins" --out "$work/compare" --threads 1 --quiet \
  >"$work/compare.log" 2>&1 || { cat "$work/compare.log" >&2; echo "pmb_conical: pdsim compare failed" >&2; exit 1; }
python3 - "$work/compare/compare.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
err = c["field_rel_l2"]
print(f"pmb_conical: field error against FEM {100 * err:.2f} % (bound 5 %)")
sys.exit(0 if err < 0.05 else 1)
PY
