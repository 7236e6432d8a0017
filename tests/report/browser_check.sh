#!/usr/bin/env bash
# Each kind of report rendered in a real browser (headless Chromium): every <img> decodes at
# its declared size, the page does not overflow its width, each figure's PNG has the size
# figures.json declares, and a screenshot of each page is taken.
# Usage: browser_check.sh SIMAUV SOURCE_DIR [SCREENSHOT_DIR]
# Exit 77 (ctest: skipped) without Chromium; set BROWSER_CHECK_OUT or pass SCREENSHOT_DIR to
# keep the screenshots (else they go with the scratch folder).
set -uo pipefail
SIMAUV=$1
SRC=$2
SHOTS=${3:-${BROWSER_CHECK_OUT:-}}
CHROMIUM=""
for c in chromium chromium-browser google-chrome; do
  if command -v "$c" > /dev/null 2>&1; then CHROMIUM=$c; break; fi
done
if [ -z "$CHROMIUM" ]; then
  echo "SKIP: no chromium in PATH (scripts/setup.sh installs Debian's chromium)"
  exit 77
fi
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
[ -n "$SHOTS" ] || SHOTS="$WORK/shots"
mkdir -p "$SHOTS"
SHOTS=$(cd "$SHOTS" && pwd)
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
export DBUS_SESSION_BUS_ADDRESS=disabled:
browser() { "$CHROMIUM" --headless --disable-gpu --no-sandbox --no-first-run --disable-extensions \
  --hide-scrollbars "$@" 2> "$WORK/chromium-stderr.txt"; }

# The runs: one of each kind, small and fast.
run() { local name=$1; shift; "$@" > "$WORK/$name.log" 2>&1 || fail "$name: '$*' exited $?"; }
run simulation "$SIMAUV" simulate "$SRC/missions/theseus/combined_fig3.yaml" --out "$WORK/simulation"
run schedule "$SIMAUV" optimize "$SRC/missions/theseus/problem_still_water.yaml" --out "$WORK/schedule"
run endurance "$SIMAUV" endurance "$SRC/missions/theseus/endurance_study.yaml" --out "$WORK/endurance"
# The risk study (issue 16): its page adds the range band, histograms, risk against speed and
# sensitivity bars (about 25 s of Monte Carlo on a loaded machine).
run risk "$SIMAUV" endurance "$SRC/missions/theseus/risk_study.yaml" --out "$WORK/risk"
run synthetic "$SIMAUV" identify --vehicle theseus --make-synthetic "$WORK/synthetic.csv" --truth cg_x=0.008 \
  --duration 60 --seed 3
run identification "$SIMAUV" identify --vehicle theseus --log "$WORK/synthetic.csv" --fit cg_x --no-effects \
  --out "$WORK/identification"
run identification_steady "$SIMAUV" identify --vehicle theseus --steady "$SRC/data/trials/theseus_table1.csv" \
  --fit friction_area_m2 --out "$WORK/identification_steady"

# In the page, after load: every image decoded at its declared size, no horizontal overflow.
CHECK='<script>window.addEventListener("load",function(){var bad=[],im=document.images;
for(var k=0;k<im.length;k++){var i=im[k];
if(!i.complete||i.naturalWidth===0){bad.push(i.alt+": not decoded");continue;}
if(i.naturalWidth!=i.getAttribute("width")||i.naturalHeight!=i.getAttribute("height"))
bad.push(i.alt+": "+i.naturalWidth+"x"+i.naturalHeight+" declared "+i.getAttribute("width")+"x"+i.getAttribute("height"));}
var w=document.documentElement.scrollWidth,v=window.innerWidth;
var p=document.createElement("pre");p.id="browser-check";
p.textContent="IMAGES "+im.length+" BROKEN "+bad.length+" OVERFLOW "+(w>v?w-v:0)+" | "+bad.join("; ");
document.body.appendChild(p);});</script>'

for kind in simulation schedule endurance risk identification identification_steady; do
  dir="$WORK/$kind"
  if ! "$SIMAUV" report "$dir" > "$WORK/$kind-report.txt" 2>&1; then
    fail "$kind: simauv report exited $?"; continue
  fi
  html="$dir/report/report.html"
  figures=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['figures']))" "$dir/report/figures/figures.json")
  # Each PNG's IHDR size is the size figures.json declares.
  sizes=$(python3 - "$dir/report/figures" <<'PY'
import json, struct, sys, os
d = sys.argv[1]
bad = []
for f in json.load(open(os.path.join(d, "figures.json")))["figures"]:
    b = open(os.path.join(d, f["png"]), "rb").read(24)
    w, h = struct.unpack(">II", b[16:24])
    if b[:8] != b"\x89PNG\r\n\x1a\n" or (w, h) != (f["width_px"], f["height_px"]):
        bad.append("%s %dx%d declared %dx%d" % (f["png"], w, h, f["width_px"], f["height_px"]))
print("; ".join(bad))
PY
)
  [ -z "$sizes" ] && pass "$kind: $figures PNGs of their declared sizes" || fail "$kind: $sizes"
  python3 - "$html" "$WORK/$kind-check.html" "$CHECK" <<'PY'
import sys
page = open(sys.argv[1], encoding="utf-8").read()
open(sys.argv[2], "w", encoding="utf-8").write(page.replace("</body>", sys.argv[3] + "\n</body>"))
PY
  browser --virtual-time-budget=10000 --dump-dom "file://$WORK/$kind-check.html" > "$WORK/$kind-dom.html"
  result=$(grep -o 'IMAGES [0-9]* BROKEN [0-9]* OVERFLOW [0-9]* |[^<]*' "$WORK/$kind-dom.html" | head -1)
  if [ -z "$result" ]; then
    fail "$kind: the page's check did not run ($(tail -2 "$WORK/chromium-stderr.txt"))"
  elif [[ "$result" == "IMAGES $figures BROKEN 0 OVERFLOW 0 |"* ]]; then
    pass "$kind: $figures images decoded in Chromium at their declared sizes, no overflow"
  else
    fail "$kind: $result (figures.json lists $figures)"
  fi
  # A screenshot of the page's top (the summary and the first figure), 1280 px wide.
  shot="$SHOTS/$kind.png"
  browser --window-size=1280,2000 --screenshot="$shot" "file://$html" > /dev/null
  if [ -s "$shot" ]; then
    wh=$(python3 -c "import struct,sys; b=open(sys.argv[1],'rb').read(24); print('%dx%d' % struct.unpack('>II', b[16:24]))" "$shot")
    [ "$wh" = 1280x2000 ] && pass "$kind: screenshot $shot" || fail "$kind: screenshot $wh, not 1280x2000"
  else
    fail "$kind: no screenshot"
  fi
done
[ "$failures" -eq 0 ] && echo "browser check: all passed" || echo "browser check: $failures failure(s)"
exit $((failures > 0))
