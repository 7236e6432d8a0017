#!/usr/bin/env bash
# An alog read through a mapping file identifies the same effects as the equivalent simauv
# CSV (issue 15): a synthetic log with a hidden cg offset and current is converted by
# scripts/log_to_alog.py (latitude/longitude, radians, knots, the DVL at half rate, a late
# encoder clock, flipped fin signs, NaN depth samples, runs as stretches between gaps) and
# both are identified.  Usage: cli_mapped_log_test.sh SIMAUV SOURCE_DIR
set -uo pipefail
SIMAUV=$1
SRC=$2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

"$SIMAUV" identify --vehicle theseus --make-synthetic "$WORK/log.csv" --duration 150 --seed 11 \
  --truth cg_x=0.004,current_north_mps=0.08 > /dev/null || fail "make-synthetic exited $?"
python3 "$SRC/scripts/log_to_alog.py" "$WORK/log.csv" "$WORK/log.alog" --map "$WORK/log.map.yaml" > /dev/null \
  || fail "log_to_alog.py exited $?"
"$SIMAUV" identify --log "$WORK/log.csv" --out "$WORK/csv" --json > "$WORK/csv.json" 2> "$WORK/csv.err" \
  || fail "identify on the CSV exited $? ($(tail -1 "$WORK/csv.err"))"
"$SIMAUV" identify --log "$WORK/log.alog" --log-map "$WORK/log.map.yaml" --out "$WORK/alog" > "$WORK/alog.txt" 2>&1 \
  || fail "identify on the alog exited $? ($(tail -1 "$WORK/alog.txt"))"
grep -q "depth_m *<- NAV_DEPTH (m)" "$WORK/alog.txt" && grep -q "4 run(s)" "$WORK/alog.txt" \
  && pass "the reader says what it found" || fail "no channel summary: $(head -5 "$WORK/alog.txt")"
# The same effects, and each parameter within three sigma of the CSV's value.
python3 - "$WORK/csv/report.json" "$WORK/alog/report.json" <<'PY' && pass "same effects from the alog" || fail "effects differ"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
ea = [e["name"] for e in a["effects_added"]]
eb = [e["name"] for e in b["effects_added"]]
print("csv:", ea, "alog:", eb)
assert sorted(ea) == sorted(eb) and ea, "effect names"
assert any("cg" in n for n in ea) and any("current" in n for n in ea), "the hidden effects"
pa = {p["name"]: p for e in a["effects_added"] for p in e["parameters"]}
pb = {p["name"]: p for e in b["effects_added"] for p in e["parameters"]}
for name, p in pa.items():
    name_b = next(k for k in pb if k.split("[")[0] == name.split("[")[0] and k.split("]")[0][-5:] == name.split("]")[0][-5:])
    q = pb[name_b]
    s = max(p["sigma_inflated"], q["sigma_inflated"])
    print(f"{name}: csv {p['value']:.6g} alog {q['value']:.6g} sigma {s:.3g}")
    assert abs(p["value"] - q["value"]) <= 3 * s, name
PY
# An alog without its mapping is refused with the flag named.
out=$("$SIMAUV" identify --log "$WORK/log.alog" 2>&1); rc=$?
[ $rc -eq 2 ] && [[ "$out" == *"--log-map"* ]] && pass "alog without mapping: exit 2" || fail "alog without mapping: exit $rc: $out"
[ $failures -eq 0 ] && echo "all passed" || { echo "$failures failed"; exit 1; }
