#!/usr/bin/env bash
# The README's second command (and .ci/run): install what is missing, check
# the C++ format (scripts/format_check.sh), build, and pass every test: the
# release build (run on a bare copy of the
# repository) and the plugin SDK out of tree (scripts/sdk_check.sh), then the
# address + undefined sanitizer build, then a short
# bounded fuzz of scene parsing and validation (scripts/fuzz.sh, clang +
# libFuzzer; FUZZ_SECONDS, default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# One C++ style (.clang-format): fails in a second, before any build.
scripts/format_check.sh
jobs="$(nproc)"
# ctest runs $jobs tests at once: one OpenMP thread each (tests that are
# about threads set their own count), and threads that sleep rather than
# spin at barriers, so that concurrent tests do not starve each other.
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
# The release suite runs on a bare copy of the tracked files, in an empty
# temporary folder with nothing beside it: the tests find their scenes and
# reference data through PDSIM_SOURCE_DIR (tests/support/), so a test that
# needs a file outside the repository, or one that is not committed, fails
# here as it would in a fresh clone.  The build is reused: the copy costs a
# second, not a second build.
alone="$(mktemp -d "${TMPDIR:-/tmp}/pdsim-alone.XXXXXX")"
trap 'rm -rf "$alone"' EXIT
mkdir "$alone/pdsim"
git ls-files -z | tar --null -T - -cf - | tar -xf - -C "$alone/pdsim"
echo "test: the release suite on a bare copy of the repository, $alone/pdsim"
PDSIM_SOURCE_DIR="$alone/pdsim" ctest --test-dir build --output-on-failure -j"$jobs"
# The plugin SDK out of tree: install the core into build/sdk, build
# examples/plugins/* against it, load them with --plugin-path, check results.
scripts/sdk_check.sh build

# The sanitizer build is also the build without MPI (PDSIM_MPI=OFF): the
# suite must pass where MPI is absent, and OpenMPI's own allocations would
# only add noise to the address sanitizer.  The MPI tests run in the release
# build above.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPDSIM_SANITIZE=ON -DPDSIM_BUILD_BENCHMARKS=OFF \
  -DPDSIM_MPI=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan --output-on-failure -j"$jobs"
scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
echo "test: all tests passed (release and sanitizers), fuzzing found nothing"
