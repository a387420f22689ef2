#!/usr/bin/env bash
# One scene split over NP ranks (docs/mpi.md "Subdomains"): energy.csv,
# summary.json (timings, memory and the rank figures aside) and every frame
# (the .pvtu of the pieces, read through VTK) bit for bit those of one
# process, for velocity_verlet with bond-based and state-based materials (the
# moment and the energy surface corrections), a pre-cracked plate, and the
# static solvers cg_static and adr on s41 (with its probes), and the
# neighbour_list kernel; the pre-cracked plate's damage.png too.  same_run.py compares.
#   split_test.sh PDSIM MPIRUN NP PYTHON3 SOURCE_DIR
set -uo pipefail
pdsim=$1 mpirun=$2 np=$3 python=$4 source_dir=$5
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=scratch.sh
source "$here/scratch.sh" split
cp "$source_dir/share/scenes/paper/s41_fe_single_static.toml" s41.toml
# tiny.toml without [damage], finer: 40 x 20 points.
sed -e 's/spacing = 1.0e-3/spacing = 0.5e-3/' -e '/^\[damage\]/,/^$/d' tiny.toml >plate.toml
printf '\n[[crack]]\nfrom = [0.01, 0.0]\nto = [0.01, 0.004]\n' >cracked_body.toml
# A pre-crack from the bottom edge, inserted before [material].
sed -e '/^\[material\]/e cat cracked_body.toml' plate.toml >cracked.toml

# shellcheck source=split_check.sh
source "$here/split_check.sh"

check bb_moment plate.toml --set solver.steps=40
check osb_energy plate.toml --set material.type=osb_isotropic --set material.poisson_ratio=0.3 --set corrections.surface=energy --set solver.steps=40
check osb_moment plate.toml --set material.type=osb_isotropic --set material.poisson_ratio=0.3 --set solver.steps=40
check precracked cracked.toml --set solver.steps=40
check neighbour_list plate.toml --set lattice.kernel=neighbour_list --set material.type=osb_isotropic --set material.poisson_ratio=0.3 --set solver.steps=40
check cg_static s41.toml --set solver.type=cg_static --set lattice.spacing=2.0e-7
check adr s41.toml --set lattice.spacing=2.5e-7 --set solver.max_iterations=300 --set solver.allow_unconverged=true
echo "PASS: one scene on $np ranks"
