#!/usr/bin/env bash
# Bond visits per second of pdsim against LAMMPS peri/lps, in one go, on this
# machine (issue "Fast kernels"; docs/performance.md quotes its output).
#
#   scripts/bench_vs_lammps.sh [BUILD_DIR]        default build/
#
# LAMMPS: benchmarks/peers/lammps_peri_lps.in with -var n 40 -var s 50, one
# OpenMP thread, one process; visits = its peridynamic bonds ("total # of
# bonds", 112 partners per point, each direction counted as in pdsim) x steps
# / loop time (its pair time is almost all of the loop).  Its neighbour list
# ("Total # of neighbors", 9.2 M) also holds the skin beyond the horizon and
# is not the bond count.
# pdsim: the s43 benchmark configuration, share/scenes/paper/s43 at 250 x 250
# points (spacing 2e-5 m), m = 6, osb_cubic with damage, 200 steps, frames
# off (and energy.csv every 20 steps: by default a 200-step run records it
# every step), with 1 and then 2 threads; the figure is summary.json's
# bond_visits_per_second (existing bonds x force evaluations / seconds in
# the force), and beside it the stepping loop (outputs included, set-up not)
# as bonds x steps / (wall - set-up seconds).
# Each side runs REPEAT times (default 3, env REPEAT) and the best run counts:
# these machines are shared, and the best of several runs is the one least
# disturbed by others.  With MPI (mpirun on the PATH, RANKS ranks, default
# 2) both codes also run as RANKS processes of one thread each: LAMMPS with
# its spatial decomposition, pdsim with its bands of rows (docs/mpi.md);
# pdsim's figure is then the whole lattice's bonds x evaluations / rank 0's
# seconds in the force.  The ratios are printed last.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
repeat="${REPEAT:-3}"
ranks="${RANKS:-2}"
pdsim="$build/bin/pdsim"
peers="${PDSIM_PEERS:-benchmarks/peers}"
work="$(mktemp -d "${TMPDIR:-/tmp}/pdsim-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT

[ -x "$pdsim" ] || { echo "bench: $pdsim not found: build first (cmake -S . -B $build && cmake --build $build)" >&2; exit 1; }
command -v lmp >/dev/null || { echo "bench: LAMMPS (lmp) not found: apt-get install lammps" >&2; exit 1; }
[ -f "$peers/lammps_peri_lps.in" ] || { echo "bench: $peers/lammps_peri_lps.in not found (set PDSIM_PEERS)" >&2; exit 1; }

echo "bench: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"

mpi=0
if command -v mpirun >/dev/null && [ "$ranks" -gt 1 ]; then
  mpi=1
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# lammps_rate NP RUN: one LAMMPS run on NP processes, its visits/s
lammps_rate() {
  local launch=()
  [ "$1" = 1 ] || launch=(mpirun --oversubscribe -np "$1")
  (cd "$work" && OMP_NUM_THREADS=1 "${launch[@]}" lmp -in "$OLDPWD/$peers/lammps_peri_lps.in" -var n 40 -var s 50 \
    -log none -echo none >lammps.txt 2>&1) || { cat "$work/lammps.txt" >&2; echo "bench: LAMMPS failed" >&2; exit 1; }
  local loop bonds rate
  loop="$(sed -n 's/^Loop time of \([0-9.e+-]*\) on .* for \([0-9]*\) steps.*/\1 \2/p' "$work/lammps.txt")"
  bonds="$(sed -n 's/^ *total # of bonds = *\([0-9]*\).*/\1/p' "$work/lammps.txt")"
  rate="$(awk -v l="$loop" -v n="$bonds" 'BEGIN{split(l,a," "); printf "%.6g", n*a[2]/a[1]}')"
  echo "bench: lammps peri/lps $1 process(es) run $2: $bonds bonds x ${loop#* } steps in ${loop%% *} s = $rate visits/s" >&2
  echo "$rate"
}

declare -A lammps
lammps[1]=0
lammps[mpi]=0
for r in $(seq "$repeat"); do
  rate="$(lammps_rate 1 "$r")"
  lammps[1]="$(awk -v a="${lammps[1]}" -v b="$rate" 'BEGIN{print (b>a)?b:a}')"
  if [ "$mpi" = 1 ]; then
    rate="$(lammps_rate "$ranks" "$r")"
    lammps[mpi]="$(awk -v a="${lammps[mpi]}" -v b="$rate" 'BEGIN{print (b>a)?b:a}')"
  fi
done

s43=(share/scenes/paper/s43_fe_poly_dynamic.toml --set lattice.spacing=2.0e-5 --set lattice.horizon_factor=6
     --set material.type=osb_cubic --set solver.steps=200 --set output.frames=false --set output.picture=false
     --set output.energy_every=20)
declare -A best best_run
cases=(1 2)
[ "$mpi" = 1 ] && cases+=(mpi)
for c in "${cases[@]}"; do
  best[$c]=0
  best_run[$c]=0
  for r in $(seq "$repeat"); do
    out="$work/pdsim_${c}_r$r"
    if [ "$c" = mpi ]; then
      OMP_NUM_THREADS=1 mpirun --oversubscribe -np "$ranks" "$pdsim" run "${s43[@]}" --threads 1 --out "$out" --overwrite \
        >"$out.log" 2>&1 || { cat "$out.log" >&2; echo "bench: pdsim failed" >&2; exit 1; }
      what="$ranks ranks x 1 thread"
    else
      "$pdsim" run "${s43[@]}" --threads "$c" --out "$out" --overwrite >"$out.log" 2>&1 ||
        { cat "$out.log" >&2; echo "bench: pdsim failed" >&2; exit 1; }
      what="$c thread(s)"
    fi
    read -r rate whole points bonds <<<"$(python3 -c "
import json, sys
d = json.load(open('$out/summary.json'))
print(d['bonds'] * d['force_evaluations'] / d['force_seconds'], d['bonds'] * d['steps_completed'] / (d['wall_seconds'] - d['setup_seconds']), d['points'], d['bonds'])")"
    printf 'bench: pdsim s43 %s run %s: %s points, %s bonds: %.4g visits/s in the force, %.4g over the stepping loop\n' \
      "$what" "$r" "$points" "$bonds" "$rate" "$whole"
    best[$c]="$(awk -v a="${best[$c]}" -v b="$rate" 'BEGIN{print (b>a)?b:a}')"
    best_run[$c]="$(awk -v a="${best_run[$c]}" -v b="$whole" 'BEGIN{print (b>a)?b:a}')"
  done
done

awk -v l="${lammps[1]}" -v p1="${best[1]}" -v p2="${best[2]}" -v w1="${best_run[1]}" -v w2="${best_run[2]}" 'BEGIN{
  printf "bench: best of each: lammps %.4g, pdsim 1 thread %.4g (loop %.4g), 2 threads %.4g (loop %.4g) visits/s\n", l, p1, w1, p2, w2
  printf "bench: ratio pdsim 1 thread / lammps 1 thread = %.2f (target >= 15)\n", p1 / l
  printf "bench: ratio pdsim 2 threads / 1 thread = %.2f (target >= 1.7)\n", p2 / p1
}'
if [ "$mpi" = 1 ]; then
  awk -v l1="${lammps[1]}" -v ln="${lammps[mpi]}" -v p1="${best[1]}" -v pn="${best[mpi]}" -v wn="${best_run[mpi]}" -v n="$ranks" 'BEGIN{
    printf "bench: mpirun -np %d, 1 thread each: lammps %.4g (%.2f x its 1 process), pdsim %.4g (loop %.4g; %.2f x its 1 process) visits/s\n", n, ln, ln / l1, pn, wn, pn / p1
    printf "bench: ratio pdsim / lammps, both mpirun -np %d = %.2f\n", n, pn / ln
  }'
fi
