#!/usr/bin/env bash
# End to end through the `simauv` executable: each subcommand on the shipped examples, the
# figures its outputs carry against the physics, and bad input giving exit 2 with a message
# that names the file, line and key.  Usage: cli_end_to_end_test.sh SIMAUV SOURCE_DIR
set -uo pipefail
SIMAUV=$1
SRC=$2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# json FILE EXPR: evaluates a Python expression on the parsed JSON as `j`.
json() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"; }
near() { python3 -c "import sys; a,b,t=map(float,sys.argv[1:]); sys.exit(0 if abs(a-b)<=t else 1)" "$1" "$2" "$3"; }

# trim at the trials' speeds: inside Table 1's one-sigma rpm band (173.9 and 230.2, sigma 2.1).
if "$SIMAUV" trim --vehicle theseus --speed 1.534,2.064 --json > "$WORK/trim.json"; then
  rpm1=$(json "$WORK/trim.json" "j['rows'][0]['rpm']")
  rpm2=$(json "$WORK/trim.json" "j['rows'][1]['rpm']")
  near "$rpm1" 173.9 2.1 && near "$rpm2" 230.2 2.1 && pass "trim rpm $rpm1 $rpm2" || fail "trim rpm $rpm1 $rpm2"
else
  fail "trim exited $?"
fi
# trim --json has one shape: one speed is a table of one row, under the same conditions.
if "$SIMAUV" trim --vehicle theseus --speed 1.534 --json > "$WORK/trim1.json"; then
  same=$(python3 -c "import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); print(a['rows'][0]==b['rows'][0] and a['conditions']==b['conditions'] and len(a['rows'])==1)" "$WORK/trim1.json" "$WORK/trim.json")
  [ "$same" = True ] && pass "trim --json one shape" || fail "trim --json shapes differ"
else
  fail "trim one speed exited $?"
fi

# simulate: level flight at 2 m/s for 1500 s: 3 km over the ground within 1 %, energy equal
# to the battery's drop (SOC), status done.
if "$SIMAUV" simulate "$SRC/missions/theseus/level_2p0.yaml" --out "$WORK/level" > "$WORK/level.txt"; then
  d=$(json "$WORK/level/summary.json" "j['distance_over_ground_m']")
  st=$(json "$WORK/level/summary.json" "j['status']")
  near "$d" 3000 30 && [ "$st" = done ] && pass "simulate distance $d m" || fail "simulate distance $d status $st"
  [ -s "$WORK/level/timeseries.csv" ] && head -1 "$WORK/level/timeseries.csv" | grep -q "t_s" && pass "timeseries.csv" || fail "timeseries.csv"
else
  fail "simulate exited $?"
fi

# REMUS 100 flies (issue 13): the survey box in waypoint mode reaches its last waypoint, and
# the optimiser's transit on one charge is the best constant speed (no current: one speed).
if "$SIMAUV" simulate "$SRC/missions/remus100/survey_lawnmower.yaml" --out "$WORK/remus" > "$WORK/remus.txt"; then
  st=$(json "$WORK/remus/summary.json" "j['status'] + ' ' + str(j['waypoints_reached'])")
  [ "$st" = "done 8" ] && pass "remus100 survey: $st" || fail "remus100 survey: $st"
else
  fail "remus100 simulate exited $?"
fi
if "$SIMAUV" optimize "$SRC/missions/remus100/problem_survey_transit.yaml" --nodes 50 --out "$WORK/ropt" > "$WORK/ropt.txt"; then
  r=$(json "$WORK/ropt/summary.json" "j['range_m']")
  rc=$(json "$WORK/ropt/summary.json" "j['constant_speed']['range_m']")
  near "$r" "$rc" 1 && pass "remus100 optimize range $r m" || fail "remus100 optimize range $r against $rc"
else
  fail "remus100 optimize exited $?"
fi

# simulate open loop: a pilot file from the trim at 2 m/s, then its report from the folder.
printf 't_s,rpm,sternplane_deg\n0,224,0\n30,224,2\n' > "$WORK/pilot.csv"
if "$SIMAUV" simulate --vehicle theseus --pilot "$WORK/pilot.csv" --duration 60 --interval 0.5 --out "$WORK/pilot" > "$WORK/pilot.txt" &&
   "$SIMAUV" report "$WORK/pilot" > "$WORK/pilot_report.txt"; then
  k=$(json "$WORK/pilot/summary.json" "j['kind'] + ' ' + str(j['open_loop'])")
  t=$(json "$WORK/pilot/summary.json" "j['duration_s']")
  rows=$(($(wc -l < "$WORK/pilot/timeseries.csv") - 1))
  [ "$k" = "simulation True" ] && near "$t" 60 1e-9 && [ "$rows" -eq 121 ] && [ -s "$WORK/pilot/report/report.html" ] &&
    pass "simulate open loop + report ($rows rows)" || fail "simulate open loop: kind '$k', duration $t, $rows rows"
else
  fail "simulate open loop or its report exited $?"
fi

# optimize still water: the optimum is one constant speed, equal to the best constant speed.
if "$SIMAUV" optimize "$SRC/missions/theseus/problem_still_water.yaml" --nodes 50 --out "$WORK/opt" --json > "$WORK/opt.json"; then
  v=$(json "$WORK/opt/summary.json" "j['constant_speed']['stw_mps']")
  r=$(json "$WORK/opt/summary.json" "j['range_m']")
  rc=$(json "$WORK/opt/summary.json" "j['constant_speed']['range_m']")
  near "$r" "$rc" 1 && pass "optimize range $r m = constant speed $v m/s" || fail "optimize range $r against $rc"
  [ -s "$WORK/opt/schedule.csv" ] && pass "schedule.csv" || fail "schedule.csv"
  [ "$(json "$WORK/opt/summary.json" "j['kind']")" = schedule ] && pass "schedule summary kind" || fail "schedule summary kind"
  # The report reads the folder back through the I/O layer.
  "$SIMAUV" report "$WORK/opt" > "$WORK/opt_report.txt" && [ -s "$WORK/opt/report/report.html" ] &&
    pass "optimize + report" || fail "optimize + report"
  # A copy with a wrong-kind summary, for the bad-input checks below.
  mkdir -p "$WORK/wrong_kind" && cp "$WORK/opt/schedule.csv" "$WORK/wrong_kind/" &&
    sed 's/"kind": "schedule"/"kind": "endurance"/' "$WORK/opt/summary.json" > "$WORK/wrong_kind/summary.json"
else
  fail "optimize exited $?"
fi

# identify on Table 1: the pitch residual traced to one effect.
if "$SIMAUV" identify --vehicle theseus --steady "$SRC/data/trials/theseus_table1.csv" --out "$WORK/id" --json > "$WORK/id.json"; then
  n=$(json "$WORK/id/report.json" "len(j['effects_added'])")
  [ "$n" -ge 1 ] && [ -s "$WORK/id/report.md" ] && [ -f "$WORK/id/vehicle/vehicle.yaml" ] && pass "identify: $n effect(s)" || fail "identify effects $n"
else
  fail "identify exited $?"
fi

# identify a control.yaml quantity on Table 1 (the pitch correction): the pitch residual
# falls, and the corrected folder's control.yaml holds the fitted value as a calibration.
if "$SIMAUV" identify --vehicle theseus --steady "$SRC/data/trials/theseus_table1.csv" \
    --fit control.pitch_correction_deg --no-effects --out "$WORK/idc" > "$WORK/idc.txt"; then
  ok=$(python3 - "$WORK/idc" <<'PY'
import json, re, sys
j = json.load(open(sys.argv[1] + "/report.json"))
f = j["steady"]["fitted"][0]
line = [l for l in open(sys.argv[1] + "/vehicle/control.yaml") if l.startswith("pitch_correction_deg:")][0]
value = float(re.search(r"value: ([-0-9.e]+)", line).group(1))
print(f["name"] == "control.pitch_correction_deg" and abs(value - f["value"]) < 1e-9 and
      "source: calibration" in line and "control.yaml:pitch_correction_deg" in j["calibrated_quantities"] and
      j["steady"]["rms_after"]["pitch_deg"] < j["steady"]["rms_before"]["pitch_deg"])
PY
)
  [ "$ok" = True ] && pass "identify --fit control.pitch_correction_deg" || fail "identify control quantity: $ok"
else
  fail "identify --fit control.pitch_correction_deg exited $?"
fi

# trials: the suite on the declared vehicle beside the folder identify just wrote; the
# identified vehicle's level-flight pitch is inside Table 1's two-sigma band (the effect flows
# into prediction), the declared one's is not (its sign is wrong).  Two sigma, not one: the
# suite flies Table 1 at the measured speeds (1.534, 2.064 m/s), while identify fits the
# speeds as uncertain (1.490, 2.039 m/s) and matches the pitch there; at the measured speeds
# the identified pitch is -1.93 and -0.82 deg against -2.08 +- 0.12 and -0.90 +- 0.18.
if "$SIMAUV" trials --vehicle theseus --compare "$WORK/id/vehicle" --suite "$SRC/missions/theseus/trials.yaml" --out "$WORK/trials" > "$WORK/trials.txt"; then
  kind=$(json "$WORK/trials/summary.json" "j['kind']")
  ok=$(json "$WORK/trials/summary.json" "all(abs(r['compare']-r['trials'])<=2*r['trials_sigma'] and abs(r['simauv']-r['trials'])>2*r['trials_sigma'] for r in j['rows'] if r['table']=='Table 1' and r['quantity']=='pitch')")
  [ "$kind" = trials ] && [ "$ok" = True ] && [ -s "$WORK/trials/scoreboard.md" ] && pass "trials: Table 1 pitch inside its 2-sigma band with the identified vehicle" || fail "trials kind $kind pitch check $ok"
else
  fail "trials exited $?"
fi

# endurance and report: the study's table, then an HTML page with its figures.
if "$SIMAUV" endurance "$SRC/missions/theseus/endurance_study.yaml" --out "$WORK/end" > "$WORK/end.txt" &&
   "$SIMAUV" report "$WORK/end" > "$WORK/report.txt"; then
  [ -s "$WORK/end/cases.csv" ] && [ -s "$WORK/end/report/report.html" ] && ls "$WORK/end/report/figures/"*.png > /dev/null &&
    pass "endurance + report" || fail "endurance + report outputs"
else
  fail "endurance or report exited $?"
fi

# Bad input: exit 2, and the message names what is wrong.
expect_bad() {  # NAME PATTERN COMMAND...
  local name=$1 pattern=$2
  shift 2
  "$@" > "$WORK/out.txt" 2> "$WORK/err.txt"
  local rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$pattern" "$WORK/err.txt"; then pass "$name"; else fail "$name: exit $rc, stderr: $(cat "$WORK/err.txt")"; fi
}
sed 's/^output:/outptu:/' "$SRC/missions/theseus/level_2p0.yaml" > "$WORK/misspelt.yaml"
expect_bad "misspelt mission key" "misspelt.yaml:[0-9]*: key 'outptu'.*did you mean 'output'" \
  "$SIMAUV" simulate "$WORK/misspelt.yaml" --out "$WORK/bad1"
[ ! -e "$WORK/bad1" ] && pass "no output folder after bad input" || fail "output written after bad input"
sed 's/max_time_s/max_tim_s/' "$SRC/missions/theseus/level_2p0.yaml" > "$WORK/missing.yaml"
expect_bad "misspelt required key" "key 'stop.max_time_s' is missing.*is 'max_tim_s' on line [0-9]* a misspelling" \
  "$SIMAUV" simulate "$WORK/missing.yaml" --out "$WORK/bad4"
sed 's/vehicle: theseus/vehicle: thesues/' "$SRC/missions/theseus/level_2p0.yaml" > "$WORK/badveh.yaml"
expect_bad "unknown vehicle" "key 'vehicle' = thesues" "$SIMAUV" simulate "$WORK/badveh.yaml" --out "$WORK/bad2"
expect_bad "simulate with no mission" "needs a mission file.*--pilot" "$SIMAUV" simulate --out "$WORK/bad5"
[ ! -e "$WORK/bad5" ] && pass "no output folder without a mission" || fail "output written without a mission"
printf 't_s,rpm,stenplane_deg\n0,200,1\n' > "$WORK/badpilot.csv"
expect_bad "unknown pilot column" "badpilot.csv:1: unknown column 'stenplane_deg'" \
  "$SIMAUV" simulate --vehicle theseus --pilot "$WORK/badpilot.csv" --out "$WORK/bad6"
expect_bad "bad speed list" "speed" "$SIMAUV" trim --vehicle theseus --speed 1.0,abc
[ -d "$WORK/wrong_kind" ] && expect_bad "wrong-kind summary" "summary.json: key 'kind' = endurance" \
  "$SIMAUV" report "$WORK/wrong_kind"
printf 't_s,depth_m,pitch_deg\n0,5,0\n0.5,5,nan\n' > "$WORK/nan.csv"
expect_bad "NaN in a log" "nan.csv:3" "$SIMAUV" identify --vehicle theseus --log "$WORK/nan.csv" --out "$WORK/bad3"
printf 'name: x\nlevel_flight: {table: nope.csv, calibration: true, cases: []}\n' > "$WORK/badsuite.yaml"
expect_bad "trials suite with a missing table" "badsuite.yaml:2: key 'level_flight.table' = nope.csv" \
  "$SIMAUV" trials --suite "$WORK/badsuite.yaml" --out "$WORK/bad6"

if [ $failures -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all checks passed"
