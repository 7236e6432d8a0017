#!/usr/bin/env bash
# The installed package without the source tree: installs the build to a temporary prefix,
# copies that prefix elsewhere (so no path into the source or build tree can help), then
#  1. the installed `simauv trim --vehicle theseus --speed 2` finds its own data, with
#     SIMAUV_DATA_DIR unset and the working directory outside both trees;
#  2. tests/install/consumer (find_package(simauv), simauv::core + simauv::missions) builds
#     against the copy and prints the same trim rpm as `simauv trim --json` (which rounds to
#     3 decimals), within 1e-3 rpm.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$work/staged" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
cp -a "$work/staged" "$work/moved"   # a relocated install: nothing points back to the staging prefix
rm -rf "$work/staged"
prefix="$work/moved"
for f in bin/simauv lib/libsimauv_core.a lib/libsimauv_missions.a lib/cmake/simauv/simauvConfig.cmake \
         lib/cmake/simauv/simauvConfigVersion.cmake include/simauv/core/vehicle.h share/simauv/vehicles/theseus \
         share/simauv/reference/wageningen_b_series.csv share/simauv/trials share/simauv/missions/theseus; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done

cd "$work"
unset SIMAUV_DATA_DIR
"$prefix/bin/simauv" trim --vehicle theseus --speed 2 > trim.txt || fail "installed simauv trim exited $?"
"$prefix/bin/simauv" trim --vehicle theseus --speed 2 --json > trim.json || fail "installed simauv trim --json exited $?"
"$prefix/bin/simauv" --help | grep -q "theseus" || fail "--help does not list the built-in vehicles"
echo "PASS: installed simauv trims theseus from its own share/simauv"

generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S "$src/tests/install/consumer" -B "$work/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "consumer configure"; }
cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "consumer build"; }
"$work/consumer/simauv_consumer" > consumer.txt || fail "consumer exited $?"
python3 - "$work/trim.json" "$work/consumer.txt" <<'PY' || fail "consumer rpm differs from simauv trim --json"
import json, sys
cli = json.load(open(sys.argv[1]))["rows"][0]["rpm"]
consumer = float(open(sys.argv[2]).read().split()[1])
print(f"simauv trim --json rpm {cli}, consumer rpm {consumer:.6f}")
sys.exit(0 if abs(cli - consumer) <= 1e-3 else 1)
PY
echo "PASS: find_package(simauv) consumer builds and trims theseus at 2 m/s"
