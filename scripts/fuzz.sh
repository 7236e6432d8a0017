#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/, one per reader) with clang++ into build-fuzz/,
# seeds each from the shipped files (data/, missions/, tests/fuzz/seeds/) and runs it for a
# while under ASan and UBSan.  A reader that crashes, throws anything but InputError, leaks,
# or takes over 10 s or 2 GB on one input is a finding: the input is kept in
# build-fuzz/findings/ and the script exits 1.
#
# Usage: scripts/fuzz.sh [SECONDS_PER_HARNESS] [HARNESS...]
#   SECONDS_PER_HARNESS  default 15 (CI); a long run: scripts/fuzz.sh 3600
#   HARNESS              e.g. fuzz_vehicle; default all of tests/fuzz/fuzz_*.cc
# Environment: FUZZ_JOBS (parallel harnesses, default 1), FUZZ_BUILD (default build-fuzz).
# The corpus each run grows is kept in build-fuzz/corpus/HARNESS/ and reused by the next run.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
seconds=${1:-15}
shift || true
build=${FUZZ_BUILD:-build-fuzz}
command -v clang++ > /dev/null || { echo "fuzz: clang++ not found (apt-get install clang libclang-rt-14-dev)"; exit 2; }

if [ ! -f "$build/build.ninja" ]; then
  # -O1 -g1 as the sanitizers recommend; asserts stay on (a failed assert is a finding).
  cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DSIMAUV_FUZZ=ON -DSIMAUV_TESTS=OFF -DSIMAUV_BENCH=OFF \
    -DSIMAUV_PYTHON=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} > /dev/null
fi
cmake --build "$build" -j "$(nproc)" --target fuzz_harnesses

if [ $# -gt 0 ]; then
  harnesses=("$@")
else
  harnesses=()
  for f in tests/fuzz/fuzz_*.cc; do harnesses+=("$(basename "$f" .cc)"); done
fi

marker=$'\n%%simauv-fuzz-next-file%%\n'  # tests/fuzz/fuzz_files.h, kFileMarker
seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus" "$build/findings"
join() {  # OUT FILE...: the files joined by the marker (a missing file: an empty part)
  local out=$1 first=1
  shift
  : > "$out"
  for f in "$@"; do
    [ $first -eq 1 ] || printf '%s' "$marker" >> "$out"
    first=0
    if [ -f "$f" ]; then head -c 60000 "$f" >> "$out"; fi
  done
}
seed() {  # HARNESS FILE...: each file a seed of HARNESS (large ones cut to 60 kB)
  local h=$1
  shift
  mkdir -p "$seeds/$h"
  for f in "$@"; do [ -f "$f" ] && head -c 60000 "$f" > "$seeds/$h/$(echo "$f" | tr / _)"; done
  return 0
}
for m in missions/*/*.yaml; do
  if grep -q '^navigation:' "$m"; then seed fuzz_mission "$m"; fi
done
seed fuzz_problem missions/*/problem_*.yaml
seed fuzz_study missions/*/endurance_study.yaml
seed fuzz_trials_suite missions/*/trials.yaml
seed fuzz_trials_log data/trials/*.csv data/reference/*.csv
seed fuzz_pilot tests/fuzz/seeds/pilot/*
mkdir -p "$seeds/fuzz_vehicle" "$seeds/fuzz_mapped_log" "$seeds/fuzz_identification" "$seeds/fuzz_run_folders"
for v in data/vehicles/* tests/data/vehicles/*; do
  [ -d "$v" ] || continue
  files=()
  for f in vehicle hydrodynamics planes propulsion mass power control geometry; do files+=("$v/$f.yaml"); done
  join "$seeds/fuzz_vehicle/$(echo "$v" | tr / _)" "${files[@]}"
done
head -c 30000 data/trials/theseus_synthetic.alog > "$build/seed_log.alog"
join "$seeds/fuzz_mapped_log/alog" data/trials/theseus_synthetic.map.yaml "$build/seed_log.alog"
for d in tests/fuzz/seeds/identification/* tests/fuzz/seeds/run_folders/*; do
  [ -d "$d" ] || continue
  h=fuzz_$(basename "$(dirname "$d")")
  if [ "$h" = fuzz_identification ]; then
    join "$seeds/$h/$(basename "$d")" "$d/report.json" "$d/predictions.csv"
  else
    join "$seeds/$h/$(basename "$d")" "$d/summary.json" "$(ls "$d"/*.csv | head -1)"
  fi
done

jobs=${FUZZ_JOBS:-1}
status=0
summary=$build/fuzz_summary.txt
: > "$summary"
run_one() {
  local h=$1
  mkdir -p "$build/corpus/$h" "$seeds/$h"
  local log=$build/$h.log
  # -rss_limit_mb: a reader that needs 2 GB for a file of at most 60 kB is a finding too.
  if SIMAUV_DATA_DIR=$src/data ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build/findings/$h-" "$build/corpus/$h" "$seeds/$h" > "$log" 2>&1; then
    local result=ok
  else
    local result="FINDING (see $log)"
  fi
  local execs rate
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  printf '%-22s %10s execs %8s exec/s  %s\n' "$h" "${execs:-?}" "${rate:-?}" "$result"
  [ "$result" = ok ]
}
pids=()
for h in "${harnesses[@]}"; do
  run_one "$h" >> "$summary" &
  pids+=($!)
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
cat "$summary"
if [ $status -ne 0 ]; then
  echo "fuzz: findings kept in $build/findings/"
fi
exit $status
