#!/usr/bin/env bash
# Damage in a scene split over NP ranks (docs/mpi.md "Damage over ranks"):
# energy.csv, crack.csv, crack_path.csv, damage.png, summary.json (timings,
# memory and the rank figures aside) and every frame bit for bit those of
# one process, for
#   - a fracturing polycrystal: s43 coarsened, osb_cubic with a Voronoi
#     microstructure, cracks from two edge pre-cracks growing across the
#     rows, so across the band edges of the ranks, until they link up at
#     the centre;
#   - the same plate as a bb_cubic single crystal (its type2_bonds, counted
#     over the points, summed over the ranks);
#   - a bb_isotropic plate with a notch at its bottom edge, pulled until a
#     crack runs up from the notch;
#   - a plate with a pre-crack from its bottom edge, pulled until it grows;
#   - the notched plate with the neighbour_list kernel;
#   - a strip 10 points wide and 800 rows tall with a pre-crack half across:
#     its 800 rows are drawn on 700 pixel rows, so the picture samples the
#     rows, and the ranks' bands each give the pixel rows over them
#     (docs/mpi.md "Damage over ranks").
# Every crack must grow (crack.csv holds a non-zero length), so that the
# metrics compared are those of a crack.  same_run.py compares.
#   split_damage_test.sh PDSIM MPIRUN NP PYTHON3 SOURCE_DIR
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3 python=$4 source_dir=$5
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" split-damage
cp "$source_dir/share/scenes/paper/s43_fe_poly_dynamic.toml" s43.toml
sed '/^\[microstructure\]/,/^$/d' s43.toml >crystal.toml
# tiny.toml at 40 x 20 points, pulled harder: bonds break within 200 steps.
sed -e 's/spacing = 1.0e-3/spacing = 0.5e-3/' -e 's/traction = \[1.0e8, 0.0\]/traction = [4.0e8, 0.0]/' \
  tiny.toml >plate.toml
printf '\n[[body.cutout]]\nshape = "semicircle"\ncenter = [0.01, 0.0]\nsize = 2.0e-3\nopening = "+y"\n' >notch.txt
printf '\n[[crack]]\nfrom = [0.01, 0.0]\nto = [0.01, 0.004]\n' >crack.txt
sed -e '/^\[material\]/e cat notch.txt' plate.toml >notched.toml
sed -e '/^\[material\]/e cat crack.txt' plate.toml >cracked.toml
sed -e 's/spacing = 0.5e-3/spacing = 2.5e-5/' -e 's/max = \[0.02, 0.01\]/max = [0.00025, 0.02]/' plate.toml >strip.toml
printf '\n[[crack]]\nfrom = [0.0, 0.0101]\nto = [0.00015, 0.0101]\n' >strip_crack.txt
sed -i -e '/^\[material\]/e cat strip_crack.txt' strip.toml

# The crack must have grown: some row of crack.csv with a length above 0.
crack_grew() {
  awk -F, 'NR > 1 && $2 > 0 { grew = 1 } END { exit !grew }' "one_$1/crack.csv" ||
    fail "$1: no crack grew in one process; the test compares nothing"
}
check_one_run=crack_grew
# shellcheck source=split_check.sh
source "$here/split_check.sh"

check polycrystal s43.toml --set lattice.spacing=1.25e-4 --set lattice.horizon_factor=3 --set solver.steps=900 \
  --set solver.dt=4.0e-9 --set microstructure.grains=12 --set output.every=300
check bb_cubic_crystal crystal.toml --set material.type=bb_cubic --set lattice.spacing=1.25e-4 \
  --set lattice.horizon_factor=3 --set solver.steps=600 --set solver.dt=4.0e-9 --set output.every=300
check notch notched.toml --set solver.steps=200 --set output.every=50
check precracked cracked.toml --set solver.steps=200 --set output.every=50
check notch_neighbour_list notched.toml --set lattice.kernel=neighbour_list --set solver.steps=200 --set output.every=50
# The strip's crack need not grow: its picture is what is compared.
picture_drawn() {
  [ -f "one_$1/damage.png" ] || fail "$1: one process drew no damage.png"
  ! grep -q '"max_damage": 0.0,' "one_$1/summary.json" || fail "$1: no damage in one process; the picture shows none"
}
check_one_run=picture_drawn
check sampled_strip strip.toml --set solver.steps=100 --set output.every=100
echo "PASS: damage on $np ranks"
