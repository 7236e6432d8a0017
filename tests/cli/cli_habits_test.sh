#!/usr/bin/env bash
# The command's habits: --version, "did you mean" for a mistyped flag or subcommand, --help
# listing the built-in vehicles, and exit codes by error type (cli/command.h).
# Usage: cli_habits_test.sh SIMAUV SOURCE_DIR
SIMAUV=$1
SRC=$2
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0
pass() { echo "PASS: $1"; }
fail() { echo "FAIL: $1"; failures=$((failures + 1)); }
expect() {  # NAME CODE PATTERN COMMAND...: exit CODE, stdout or stderr matches PATTERN
  local name=$1 code=$2 pattern=$3
  shift 3
  "$@" > "$WORK/out.txt" 2>&1
  local rc=$?
  if [ $rc -eq "$code" ] && grep -q -- "$pattern" "$WORK/out.txt"; then pass "$name"; else fail "$name: exit $rc, output: $(cat "$WORK/out.txt")"; fi
}
expect "--version" 0 "^simauv [0-9][0-9.]*" "$SIMAUV" --version
expect "mistyped flag" 2 "unknown flag '--sped': did you mean '--speed'?" "$SIMAUV" trim --sped 2
expect "mistyped flag with =" 2 "did you mean '--vehicle'?" "$SIMAUV" trim --vehicel=theseus
expect "mistyped subcommand" 2 "unknown subcommand 'trm': did you mean 'trim'?" "$SIMAUV" trm --speed 2
expect "--help lists the built-in vehicles" 0 "Built-in vehicles (--vehicle NAME): .*theseus" "$SIMAUV" --help
expect "trim --help lists the built-in vehicles" 0 "Built-in vehicles (--vehicle NAME): .*theseus" "$SIMAUV" trim --help
expect "--help lists remus100 as flyable (it has a vehicle.yaml)" 0 "Built-in vehicles (--vehicle NAME): .*remus100" "$SIMAUV" --help
expect "bad input is 2" 2 "bad input: --vehicle" "$SIMAUV" trim --vehicle nosuch
expect "the --vehicle error lists remus100" 2 "expected a vehicle folder or one of: .*remus100" "$SIMAUV" trim --vehicle nosuch
expect "remus100 trims" 0 "REMUS 100 steady level flight" "$SIMAUV" trim --vehicle remus100 --speed 1.51 --rho 1030 --depth 10
# An --out that cannot be made is refused before the work (exit 2); 4 stays for a write
# that fails during the run (disk full).
expect "an --out that cannot be made is bad input, at once" 2 "bad input: --out: /dev/null/x" \
  "$SIMAUV" simulate "$SRC/missions/theseus/level_2p0.yaml" --out /dev/null/x
if [ $failures -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all checks passed"
