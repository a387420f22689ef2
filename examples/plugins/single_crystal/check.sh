#!/usr/bin/env bash
# The check of the single_crystal example (scripts/sdk_check.sh): a plate of
# alpha-Fe turned 30 degrees, clamped and pulled, solved statically once with
# this plugin (built out of tree, loaded with --plugin-path) and once with
# the in-tree `layers` with one band of the same orientation.  Both describe
# the same crystal, so the displacement along the centre line must agree to
# the last digit; a plugin that did not load, or that was built with other
# flags than pdsim, shows here.
#   check.sh PDSIM PLUGIN_DIR SCRATCH_DIR
set -euo pipefail
pdsim="$1"
plugins="$2"
work="$3"

scene() {  # scene MICROSTRUCTURE_TOML -> the scene text
  cat <<TOML
[scene]
name = "single_crystal check"
thickness = 1.0e-4
[lattice]
spacing = 1.0e-4
horizon_factor = 3.0
[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [3.0e-3, 1.5e-3]
[material]
type = "osb_cubic"
C11 = 231.4e9
C12 = 134.7e9
C44 = 116.4e9
density = 7870.0
[microstructure]
$1
[[boundary]]
name = "clamp"
type = "fixed"
side = "left"
[[boundary]]
name = "pull"
type = "traction"
side = "right"
traction = [100.0e6, 0.0]
[solver]
type = "cg_static"
[output]
frames = false
[[output.probe]]
name = "centre"
from = [0.0, 0.75e-3]
to = [3.0e-3, 0.75e-3]
points = 31
TOML
}
scene $'type = "single_crystal"\norientation_deg = 30.0' >"$work/plugin.toml"
scene $'type = "layers"\ncount = 1\norientation_deg = [30.0]' >"$work/layers.toml"
run() {  # run NAME [ARGS...]: pdsim run NAME.toml, its messages in NAME.log
  local name="$1"
  shift
  "$pdsim" run "$work/$name.toml" --out "$work/$name" --quiet "$@" >"$work/$name.log" 2>&1 ||
    { cat "$work/$name.log" >&2; echo "single_crystal: pdsim run $name.toml failed" >&2; exit 1; }
}
run plugin --plugin-path "$plugins"
run layers
probe=probes/centre.csv
[ "$(wc -l <"$work/plugin/$probe")" -gt 30 ] || { echo "single_crystal: no probe in $work/plugin" >&2; exit 1; }
# The plate stretches: the far end moves, by more than the near end.
awk -F, 'NR == 2 { first = $3 } END { exit !($3 > 1e-9 && $3 > first) }' "$work/plugin/$probe" ||
  { echo "single_crystal: the pulled plate did not stretch ($work/plugin/$probe)" >&2; exit 1; }
cmp "$work/plugin/$probe" "$work/layers/$probe" ||
  { echo "single_crystal: the plugin and layers disagree ($work/plugin/$probe, $work/layers/$probe)" >&2; exit 1; }
echo "single_crystal: the out-of-tree plugin gives the displacement of the in-tree layers, to the last digit"
