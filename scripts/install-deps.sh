#!/usr/bin/env bash
# Installs the Debian 12 packages pdsim needs, if any are missing.
# Runs apt-get as root, or through sudo.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev                       # linear algebra (FEM reference, CG, small dense problems)
  libboost-dev libboost-program-options-dev   # Boost.DLL (plugins), Random (Sobol), Program_options (CLI)
  libtomlplusplus-dev                 # scene files
  libvtk9-dev                         # .vtu/.pvd output, PNG pictures
  nlohmann-json3-dev                  # summary.json, compare.json
  libnanoflann-dev                    # nearest-seed search of the Voronoi generator
  libgtest-dev libbenchmark-dev       # tests and benchmarks
  libopenmpi-dev openmpi-bin          # studies over MPI ranks (PDSIM_MPI, docs/mpi.md)
  gnuplot-nox                         # plots of study reports
  python3 python3-pytest              # the study scripts and their tests (tests/scripts/)
  pybind11-dev python3-dev python3-numpy   # the Python module (python/, docs/python.md) and its tests
  python3-matplotlib                  # the plots of examples/python/
  clang libclang-rt-14-dev            # the libFuzzer scene fuzzer
  clang-format                        # one C++ style (.clang-format, scripts/format_check.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
as_root=()
[ "$(id -u)" -ne 0 ] && as_root=(sudo)
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
