#!/usr/bin/env bash
# Runs are whole or absent, flags are range-checked, requests beyond the resource limits are
# refused (issue 14).  A long run interrupted by SIGINT while it flies, and by SIGTERM while it
# writes its files, leaves the previous run's folder exactly as it was (same files, same
# bytes), no temporary folder and no lock; a second run into a busy --out is refused; --out as
# a file or a read-only folder is refused at once (exit 2) before any work.
# Usage: cli_reliability_test.sh SIMAUV SOURCE_DIR
set -uo pipefail
SIMAUV=$1
SRC=$2
WORK=$(mktemp -d)
trap 'chmod -R u+w "$WORK"; rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
expect() {  # NAME CODE PATTERN COMMAND...: exit CODE, stderr or stdout matches PATTERN
  local name=$1 code=$2 pattern=$3
  shift 3
  "$@" > "$WORK/msg.txt" 2>&1
  local rc=$?
  if [ $rc -eq "$code" ] && grep -q -- "$pattern" "$WORK/msg.txt"; then pass "$name"; else fail "$name: exit $rc, output: $(head -c 600 "$WORK/msg.txt")"; fi
}
# The level-flight mission, flown for T seconds sampled every DT, with the built-in vehicle.
mission() {  # FILE T DT
  sed -e "s/max_time_s: 1500/max_time_s: $2/" -e "s/interval_s: 1}/interval_s: $3}/" -e '/^analysis:/,$d' \
    "$SRC/missions/theseus/level_2p0.yaml" > "$1"
}
digest() { (cd "$1" && find . -type f | sort | xargs md5sum); }
leftovers() { find "$WORK" -maxdepth 1 -name '.run.*' | wc -l; }

mission "$WORK/short.yaml" 60 1
mission "$WORK/long.yaml" 20000 0.25
OUT=$WORK/run

# --- The previous run.
"$SIMAUV" simulate "$WORK/short.yaml" --out "$OUT" > /dev/null 2>&1 || fail "the short run failed"
digest "$OUT" > "$WORK/before.txt"

# --- SIGINT while it flies; a second run into the busy folder meanwhile.
"$SIMAUV" simulate "$WORK/long.yaml" --out "$OUT" > "$WORK/long1.txt" 2>&1 &
pid=$!
for _ in $(seq 200); do [ -e "$WORK/.run.lock" ] && break; sleep 0.02; done
expect "a second run into a busy --out is refused" 2 "another simauv run (pid $pid) is writing it" \
  "$SIMAUV" simulate "$WORK/short.yaml" --out "$OUT"
sleep 0.3
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] && grep -q "interrupted by SIGINT" "$WORK/long1.txt" && pass "SIGINT: exit 130" ||
  fail "SIGINT: exit $rc: $(cat "$WORK/long1.txt")"
digest "$OUT" | cmp -s - "$WORK/before.txt" && pass "SIGINT: the previous run is intact" ||
  fail "SIGINT: the previous run changed"
[ "$(leftovers)" -eq 0 ] && pass "SIGINT: no temporary folder or lock left" ||
  fail "SIGINT: left $(find "$WORK" -maxdepth 1 -name '.run.*')"

# --- SIGTERM once it has started writing its files (the staging folder has one).
"$SIMAUV" simulate "$WORK/long.yaml" --out "$OUT" > "$WORK/long2.txt" 2>&1 &
pid=$!
caught=0
for _ in $(seq 1500); do
  if compgen -G "$WORK/.run.tmp-*/*" > /dev/null; then caught=1; break; fi
  sleep 0.02
done
kill -TERM $pid
wait $pid
rc=$?
if [ $caught -eq 1 ]; then
  [ $rc -eq 143 ] && pass "SIGTERM while writing: exit 143" || fail "SIGTERM while writing: exit $rc: $(cat "$WORK/long2.txt")"
  digest "$OUT" | cmp -s - "$WORK/before.txt" && pass "SIGTERM while writing: the previous run is intact" ||
    fail "SIGTERM while writing: the previous run changed"
else
  fail "the long run never started writing (exit $rc)"
fi
[ "$(leftovers)" -eq 0 ] && pass "SIGTERM: no temporary folder or lock left" ||
  fail "SIGTERM: left $(find "$WORK" -maxdepth 1 -name '.run.*')"

# --- A finished run replaces the folder whole: the new summary, none of the old files.
mission "$WORK/other.yaml" 30 1
"$SIMAUV" simulate "$WORK/other.yaml" --out "$OUT" > /dev/null 2>&1 || fail "the replacing run failed"
rows=$(($(grep -vc '^#' "$OUT/timeseries.csv") - 1))
[ "$rows" -eq 31 ] && [ "$(find "$OUT" -type f ! -name '.*' | wc -l)" -eq 2 ] && pass "a finished run replaces the folder whole" ||
  fail "after the replacing run: $rows rows, files $(find "$OUT" -type f)"

# --- --out refused at once.
touch "$WORK/afile"
expect "--out a file" 2 "afile: is a file, not a folder" "$SIMAUV" simulate "$WORK/long.yaml" --out "$WORK/afile"
mkdir "$WORK/ro" && chmod 555 "$WORK/ro"
expect "--out a read-only folder" 2 "ro: is a read-only folder" "$SIMAUV" simulate "$WORK/long.yaml" --out "$WORK/ro"
expect "--out in a read-only folder" 2 "its parent folder .*ro is read-only" "$SIMAUV" simulate "$WORK/long.yaml" --out "$WORK/ro/x"
mkdir "$WORK/mine" && echo "my notes" > "$WORK/mine/notes.txt"
expect "--out a folder of other files is refused" 2 "mine: holds files no simauv run wrote" \
  "$SIMAUV" simulate "$WORK/short.yaml" --out "$WORK/mine"
[ -f "$WORK/mine/notes.txt" ] && pass "the user's folder is untouched" || fail "the user's folder was replaced"
expect "--out . is refused" 2 "not a folder name of its own" "$SIMAUV" simulate "$WORK/short.yaml" --out .

# --- Numeric flags: the flag, the value and what was expected.
expect "trim --speed 0" 2 "bad input: --speed 0: expected a speed through the water in (0.05, 20) m/s" \
  "$SIMAUV" trim --speed 0
expect "trim --speed 0.05 (trim's open end)" 2 "--speed 0.05: expected a speed through the water in (0.05, 20)" \
  "$SIMAUV" trim --speed 0.05
expect "trim --depth nan" 2 "--depth nan: expected a depth in \[0, 11000\] m" "$SIMAUV" trim --depth nan
expect "trim --rho inf" 2 "--rho inf: expected a water density" "$SIMAUV" trim --rho inf
expect "simulate --heading nan" 2 "--heading nan: expected a heading in \[-360, 360\] deg" \
  "$SIMAUV" simulate --hold-trim --heading nan --out "$WORK/x"
expect "simulate --current-north 1e300" 2 "--current-north 1e300: expected a current component in \[-5, 5\] m/s" \
  "$SIMAUV" simulate --hold-trim --current-north 1e300 --out "$WORK/x"
expect "simulate --mode 2.5" 2 "--mode 2.5: expected a whole number" "$SIMAUV" simulate --hold-trim --mode 2.5 --out "$WORK/x"
expect "optimize --nodes 1e300" 2 "--nodes 1e300: expected a whole number: a node count" \
  "$SIMAUV" optimize "$SRC/missions/theseus/problem_still_water.yaml" --nodes 1e300
expect "endurance --threads -1" 2 "--threads -1: expected a whole number: a thread count in \[0, 1024\]" \
  "$SIMAUV" endurance "$SRC/missions/theseus/endurance_study.yaml" --threads -1
expect "identify --segment-s nan" 2 "--segment-s nan: expected a segment length" \
  "$SIMAUV" identify --steady x.csv --segment-s nan
# --- Resource limits: estimated before the work, refused with the estimate and the limit.
expect "simulate --duration 1e7 --interval 1e-3 is refused" 2 \
  "1e+10 rows): expected at most 4 GB (--max-memory-gb raises the limit)" \
  "$SIMAUV" simulate --hold-trim --duration 1e7 --interval 1e-3 --out "$WORK/x"
# 100,001 rows of MissionSample (815 bytes today) and CSV (500) doubled: 0.263 GB (max RSS
# measured 0.184 GB), 0.05 GB of CSV (measured 0.040 GB).
mission "$WORK/wide.yaml" 100000 1
expect "a mission beyond --max-memory-gb is refused" 2 "needs about 0.2[0-9]* GB of memory (1e+05 rows): expected at most 0.2 GB" \
  "$SIMAUV" simulate "$WORK/wide.yaml" --out "$WORK/x" --max-memory-gb 0.2 --max-output-gb 0.5
expect "a mission beyond --max-output-gb is refused" 2 "would write about 0.05 GB of files (1e+05 rows): expected at most 0.04 GB (--max-output-gb" \
  "$SIMAUV" simulate "$WORK/wide.yaml" --out "$WORK/x" --max-output-gb 0.04
expect "optimize --nodes 1000000 is refused (16 GB)" 2 "1000000 collocation nodes: needs about 16 GB of memory" \
  "$SIMAUV" optimize "$SRC/missions/theseus/problem_still_water.yaml" --nodes 1000000 --out "$WORK/x"
head -c 2000000 /dev/zero > "$WORK/log.csv"
# 20 MB + 1.8 x 2 MB read + 24 x 2 MB x (12 + 4 effects) / 12 fit: 0.0876 GB.
expect "identify: a log beyond the memory limit is refused" 2 "2 MB of --log files: needs about 0.0876 GB of memory: expected at most 0.05 GB" \
  "$SIMAUV" identify --log "$WORK/log.csv" --max-memory-gb 0.05 --out "$WORK/x"
# SLSQP's QP step grows as the variables cubed: 1,000 pieces on each of the Alert round trip's
# 6 segments is 6,000 speeds, 4e-9 x 6,001^3 = 864 s a step (measured: 3.2 s at 1,200).
expect "optimize --solver nlopt --pieces 1000 is refused (864 s a QP step)" 2 \
  "6000 variables, 1 inequality rows: one solver step takes about 864 s, and a stop (Ctrl-C) is seen only between steps: expected at most 10 s a step (--max-step-s raises the limit" \
  "$SIMAUV" optimize "$SRC/missions/theseus/problem_alert_round_trip.yaml" --solver nlopt --pieces 1000 --out "$WORK/x"
expect "--max-memory-gb nan" 2 "--max-memory-gb nan: expected a memory limit" \
  "$SIMAUV" simulate --hold-trim --max-memory-gb nan --out "$WORK/x"
[ ! -e "$WORK/x" ] && pass "no output folder left by refused flags" || fail "a refused run left $WORK/x"

# --- Every long loop stops (issue 14): optimize --fly with a full-model Monte Carlo (Ipopt's
# iterations, the flight check and the Monte Carlo's worker threads check the stop flag) and
# an endurance risk study (its workers and full simulations).  SIGTERM while the workers run:
# exit 143 within seconds, nothing of the run kept, the previous run byte-identical, no
# staging folder or lock.
interrupt() {  # NAME COMMAND...: SIGTERM 0.5 s after its worker threads start (at most 60 s)
  local name=$1
  shift
  digest "$OUT" > "$WORK/before2.txt"
  "$@" --out "$OUT" > "$WORK/int.txt" 2>&1 &
  local pid=$!
  for _ in $(seq 1200); do
    [ "$(ls "/proc/$pid/task" 2> /dev/null | wc -l)" -ge 3 ] && break
    kill -0 $pid 2> /dev/null || break
    sleep 0.05
  done
  sleep 0.5
  if ! kill -0 $pid 2> /dev/null; then
    wait $pid
    fail "$name: ended (exit $?) before the signal: $(tail -c 400 "$WORK/int.txt")"
    return
  fi
  local t0
  t0=$(date +%s%N)
  kill -TERM $pid
  for _ in $(seq 500); do kill -0 $pid 2> /dev/null || break; sleep 0.02; done
  if kill -0 $pid 2> /dev/null; then
    fail "$name: still running 10 s after SIGTERM"
    kill -KILL $pid
    wait $pid
    return
  fi
  wait $pid
  local rc=$? ms=$((($(date +%s%N) - t0) / 1000000))
  [ $rc -eq 143 ] && grep -q "interrupted by SIGTERM" "$WORK/int.txt" &&
    pass "$name: SIGTERM while its workers run: exit 143, ${ms} ms after the signal" ||
    fail "$name: exit $rc: $(tail -c 400 "$WORK/int.txt")"
  digest "$OUT" | cmp -s - "$WORK/before2.txt" && pass "$name: the previous run is intact" ||
    fail "$name: the previous run changed"
  [ "$(leftovers)" -eq 0 ] && pass "$name: no temporary folder or lock left" ||
    fail "$name: left $(find "$WORK" -maxdepth 1 -name '.run.*')"
}
# The chance problem on 2 km legs (its flights take a moment) with 100,000 full-model samples:
# the Monte Carlo's pool starts about a second in and would run for hours.
sed -e 's/seed: 16,/seed: 16, full_samples: 100000,/' -e 's/length_km: [0-9]*/length_km: 2/' \
  -e "s|vehicle: theseus|vehicle: $SRC/data/vehicles/theseus|" \
  "$SRC/missions/theseus/problem_alert_round_trip_chance.yaml" > "$WORK/chance.yaml"
interrupt "optimize --fly, full-model Monte Carlo" "$SIMAUV" optimize "$WORK/chance.yaml" --fly
interrupt "endurance risk study" "$SIMAUV" endurance "$SRC/missions/theseus/risk_study.yaml"

# --- report and derive --out are staged as every run is (missions/output_files.h).
"$SIMAUV" report "$OUT" --out "$WORK/rep" > "$WORK/rep.txt" 2>&1 || fail "report failed: $(tail -c 400 "$WORK/rep.txt")"
[ -f "$WORK/rep/report.html" ] && [ -f "$WORK/rep/.simauv_run" ] && ! grep -q "tmp-" "$WORK/rep/report.md" &&
  grep -q "wrote $WORK/rep/report.html" "$WORK/rep.txt" && pass "report: written whole, in place" ||
  fail "report: $(ls -a "$WORK/rep" 2>&1) $(cat "$WORK/rep.txt")"
[ "$(find "$WORK" -maxdepth 1 -name '.rep.*' | wc -l)" -eq 0 ] && pass "report: no staging folder or lock left" ||
  fail "report: left $(find "$WORK" -maxdepth 1 -name '.rep.*')"
expect "report --out the run folder itself is refused" 2 "holds the run folder" \
  "$SIMAUV" report "$OUT" --out "$OUT"
echo x > "$WORK/afile"
expect "report --out a file is refused" 2 "afile: is a file, not a folder" "$SIMAUV" report "$OUT" --out "$WORK/afile"
expect "derive --out a file is refused" 2 "afile: is a file, not a folder" \
  "$SIMAUV" derive --vehicle theseus --out "$WORK/afile"
"$SIMAUV" derive --vehicle theseus --out "$WORK/der" > /dev/null 2>&1 && [ -f "$WORK/der/hydrodynamics.yaml" ] &&
  [ "$(find "$WORK" -maxdepth 1 -name '.der.*' | wc -l)" -eq 0 ] && pass "derive --out: written whole, nothing left beside it" ||
  fail "derive --out: $(ls -a "$WORK/der" 2>&1)"
mkdir -p "$WORK/mine" && echo mine > "$WORK/mine/notes.txt"
expect "derive --out a folder of the user's own files is refused" 2 "holds files no simauv run wrote" \
  "$SIMAUV" derive --vehicle theseus --out "$WORK/mine"

if [ $failures -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all checks passed"
