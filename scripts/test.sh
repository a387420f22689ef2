#!/usr/bin/env bash
# The README's second command (and .ci/run): install what is missing, build,
# and pass every test: the release build, then the address + undefined
# sanitizer build, then a short bounded fuzz of scene parsing and validation
# (scripts/fuzz.sh, clang + libFuzzer; FUZZ_SECONDS, default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs="$(nproc)"
# ctest runs $jobs tests at once: one OpenMP thread each (tests that are
# about threads set their own count), and threads that sleep rather than
# spin at barriers, so that concurrent tests do not starve each other.
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPDSIM_SANITIZE=ON -DPDSIM_BUILD_BENCHMARKS=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan --output-on-failure -j"$jobs"
scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
echo "test: all tests passed (release and sanitizers), fuzzing found nothing"
