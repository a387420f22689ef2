#!/usr/bin/env bash
# One scene on 1 and on N MPI ranks (one thread each), in one go on this
# machine: the speed-up of the stepping loop and of the force, the peak
# memory of each rank, and the halo figures of summary.json (docs/mpi.md,
# docs/performance.md "Over MPI ranks").
#
#   scripts/bench_mpi.sh [BUILD_DIR]           default build/
#
# The scene is issue 14's benchmark: s43 (share/scenes/paper) at 5 um, i.e.
# 1000 x 1000 = 10^6 points, m = 3, osb_cubic with damage, STEPS steps
# (default 100), frames and the picture off.  RANKS (default 2) ranks run it
# after one process does, REPEAT (default 2) times alternating; the best
# run of each counts (these machines are shared).  Each rank's peak resident
# set comes from /usr/bin/time.  SCENE and EXTRA (more --set options) change
# the case.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
pdsim="$build/bin/pdsim"
ranks="${RANKS:-2}"
repeat="${REPEAT:-2}"
steps="${STEPS:-100}"
scene="${SCENE:-share/scenes/paper/s43_fe_poly_dynamic.toml}"
[ -x "$pdsim" ] || { echo "bench_mpi: $pdsim not found: build first" >&2; exit 1; }
command -v mpirun >/dev/null || { echo "bench_mpi: mpirun not found: apt-get install openmpi-bin" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "bench_mpi: /usr/bin/time not found: apt-get install time" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/pdsim-bench-mpi.XXXXXX")"
trap 'rm -rf "$work"' EXIT
echo "bench_mpi: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
# shellcheck disable=SC2206
case_args=("$scene" --set lattice.spacing=5.0e-6 --set lattice.horizon_factor=3 --set material.type=osb_cubic
  --set "solver.steps=$steps" --set output.frames=false --set output.picture=false
  --set "output.energy_every=$steps" ${EXTRA:-})

run_case() {  # run_case NP TAG
  local np="$1" out="$work/$2"
  if [ "$np" = 1 ]; then
    /usr/bin/time -f 'peak_rss_kb %M' "$pdsim" run "${case_args[@]}" --threads 1 --out "$out" --overwrite \
      >"$out.log" 2>&1 || { cat "$out.log" >&2; exit 1; }
  else
    # Each rank's peak resident set, labelled with its rank (OpenMPI's
    # OMPI_COMM_WORLD_RANK), so that rank 0's share shows.
    # shellcheck disable=SC2016
    mpirun --oversubscribe -np "$np" bash -c \
      'exec /usr/bin/time -f "peak_rss_kb %M rank $OMPI_COMM_WORLD_RANK" "$@"' rss "$pdsim" run "${case_args[@]}" \
      --threads 1 --out "$out" --overwrite >"$out.log" 2>&1 || { cat "$out.log" >&2; exit 1; }
  fi
  python3 - "$out/summary.json" "$out.log" "$np" <<'PY'
import json, re, sys
d = json.load(open(sys.argv[1]))
found = re.findall(r"peak_rss_kb (\d+)(?: rank (\d+))?", open(sys.argv[2]).read())
rss = [int(kb) / 1024 for kb, _ in sorted(found, key=lambda f: int(f[1] or 0))]  # rank order
loop = d["wall_seconds"] - d["setup_seconds"]
sub = d.get("subdomains", {})
print(f"bench_mpi: {sys.argv[3]} rank(s): {d['points']} points, {d['bonds']} bonds, set-up {d['setup_seconds']:.2f} s, "
      f"loop {loop:.2f} s, force {d['force_seconds']:.2f} s ({d['bond_visits_per_second'] / 1e6:.0f} M visits/s), "
      f"peak RSS per rank (rank order) {', '.join(f'{r:.0f}' for r in rss)} MB, ghost fraction {sub.get('ghost_fraction', 0)}, "
      f"halo {sub.get('halo_bytes_per_step', 0) / 1e3:.0f} kB/step, max damage {d['max_damage']:.4g}")
print(f"RESULT {loop} {d['force_seconds']} {max(rss)}")
PY
}

best1=1e30; bestn=1e30; force1=1e30; forcen=1e30; rss1=0; rssn=0
for r in $(seq "$repeat"); do
  for np in 1 "$ranks"; do
    line="$(run_case "$np" "np${np}_r$r" | tee /dev/stderr | sed -n 's/^RESULT //p')"
    read -r loop force rss <<<"$line"
    if [ "$np" = 1 ]; then
      best1="$(awk -v a="$best1" -v b="$loop" 'BEGIN{print (b<a)?b:a}')"
      force1="$(awk -v a="$force1" -v b="$force" 'BEGIN{print (b<a)?b:a}')"
      rss1="$rss"
    else
      bestn="$(awk -v a="$bestn" -v b="$loop" 'BEGIN{print (b<a)?b:a}')"
      forcen="$(awk -v a="$forcen" -v b="$force" 'BEGIN{print (b<a)?b:a}')"
      rssn="$rss"
    fi
  done
done
# Every rank count must give the numbers of one process (docs/mpi.md).
python3 - "$work/np1_r1/summary.json" "$work/np${ranks}_r1/summary.json" <<'PY'
import json, sys
skip = {"wall_seconds", "setup_seconds", "force_seconds", "bond_visits_per_second", "linear_seconds", "threads",
        "ranks", "subdomains", "memory", "scene_file"}
a, b = (json.load(open(p)) for p in sys.argv[1:])
diff = [k for k in a if k not in skip and not k.endswith("_seconds") and a[k] != b.get(k)]
print("bench_mpi: summary numbers " + ("identical to one process" if not diff else "DIFFER from one process: " + ", ".join(diff)))
PY
awk -v l1="$best1" -v ln="$bestn" -v f1="$force1" -v fn="$forcen" -v r1="$rss1" -v rn="$rssn" -v n="$ranks" 'BEGIN{
  printf "bench_mpi: best loop: 1 rank %.2f s, %d ranks %.2f s: speed-up %.2f (force %.2f)\n", l1, n, ln, l1 / ln, f1 / fn
  printf "bench_mpi: peak RSS: 1 rank %.0f MB, largest of %d ranks %.0f MB: %.2f of one rank\n", r1, n, rn, rn / r1
}'
