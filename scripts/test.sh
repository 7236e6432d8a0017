#!/usr/bin/env bash
# Builds simauv and runs every test: once optimised (then installs it and builds a consumer
# of the installed package, tests/install/install_test.sh), once under AddressSanitizer and
# UndefinedBehaviorSanitizer.  Warnings are errors in both builds.  Installs missing Debian
# packages first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_format.sh
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSIMAUV_WERROR=ON
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"
bash tests/install/install_test.sh build .
if [ "${SIMAUV_SKIP_SANITIZERS:-0}" != 1 ]; then
  # -O1 -g1: what the sanitizers recommend, and much quicker to compile than -O2 -g
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DSIMAUV_SANITIZE=ON -DSIMAUV_BENCH=OFF -DSIMAUV_WERROR=ON
  cmake --build build-asan -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs"
fi
# The readers under libFuzzer (tests/fuzz/, scripts/fuzz.sh): a short run of each harness from
# the shipped files, when clang++ is there; a crash or an exception other than InputError fails.
if [ "${SIMAUV_SKIP_FUZZ:-0}" != 1 ] && command -v clang++ > /dev/null; then
  FUZZ_JOBS=$jobs bash scripts/fuzz.sh "${SIMAUV_FUZZ_SECONDS:-5}"
fi
