#!/usr/bin/env bash
# Runs every command behind the README's validation and bench tables and keeps what each
# printed (wall and CPU times masked), so that two builds can be compared line by line:
#   bash scripts/validation_figures.sh BUILD_DIR OUT_DIR
#   diff -r OUT_BEFORE OUT_AFTER
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-out/validation}
simauv="$build/cli/simauv"
mkdir -p "$out"
run() {  # name, then the command's arguments
  local name=$1; shift
  "$simauv" "$@" --out "$out/$name.d" > "$out/$name.txt" 2> "$out/$name.err"
  echo "exit $?" >> "$out/$name.txt"
  # times differ from run to run: mask them
  sed -i -E 's/[0-9.]+ s wall[^;,)]*/<wall>/g; s/[0-9.]+ s CPU/<cpu>/g; s/in [0-9.]+ s/in <t> s/g; s/[0-9.]+ cases\/s/<rate>/g; s/[0-9]+x real time/<rtf>/g; s/[0-9]+ iterations, [0-9.]+ s/<iter>/g' "$out/$name.txt"
}
"$simauv" trim --vehicle theseus --speed 1.534,2.064 > "$out/trim_table1.txt" 2>&1
for m in level_1p5 level_2p0 dive_climb_1p5 dive_climb_2p0 dive_climb_2p3 alert_1996; do
  run "simulate_$m" simulate "missions/theseus/$m.yaml"
done
for p in still_water head_current following_current alert_round_trip; do
  run "optimize_$p" optimize "missions/theseus/problem_$p.yaml" --fly
done
run identify_synthetic identify --vehicle theseus --log data/trials/theseus_synthetic.csv
run identify_clean identify --vehicle theseus --log data/trials/theseus_clean.csv
run identify_table1 identify --vehicle theseus --steady data/trials/theseus_table1.csv --fit friction_area_m2
run endurance endurance missions/theseus/endurance_study.yaml
echo "validation figures in $out"
