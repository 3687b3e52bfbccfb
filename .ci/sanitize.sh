#!/usr/bin/env bash
# Debug build with AddressSanitizer + UndefinedBehaviorSanitizer, then the unit suites
# (numerics, materials, scene, output), the CLI tests and the extremes (the Debug shard binary
# run by the Python checkers). The scene runs and the pvpython scripts are left out. Not part
# of .ci/run: on the 2-core machine the two ElasticPlateImpact tests alone take ~11 min here,
# against 3.5 s in Release. Run by hand:
#   bash .ci/sanitize.sh            (build dir: build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup-debian.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DSHARD_SANITIZE=ON -DSHARD_NATIVE=OFF \
      -DSHARD_BUILD_BENCHMARKS=OFF
cmake --build build-asan -j2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
OMP_WAIT_POLICY=passive OMP_NUM_THREADS=2 ctest --test-dir build-asan --output-on-failure -j2 \
    -L "numerics|materials|scene|output|cli|extremes" --timeout 3600
