#!/usr/bin/env bash
# Times simauv's 1000 s REMUS 100 depth-and-heading manoeuvre and, when pointed at a copy,
# the peer PythonVehicleSimulator's remus100 over the same simulated time, in one run so
# both see the same machine load.  Fetches nothing: without a copy it times simauv alone.
#
#   bench/peer_remus100.sh [--simauv BUILD/cli/simauv] [--vehicle DIR] [--peer DIR]
#     --peer DIR     a PythonVehicleSimulator checkout (the folder holding src/); also
#                    PVS_DIR=DIR in the environment.  Needs a python3 with numpy
#                    (PYTHON=/usr/bin/python3 picks one, e.g. Debian's python3-numpy).
#     --vehicle DIR  fly this REMUS 100 folder instead of the built-in data/vehicles/remus100
#     --peer-seconds S  fly the peer over S simulated seconds (default 1000).  Its loop
#                    appends each sample to its arrays (np.vstack), so its cost per step
#                    grows with the run: 1000 s / S times a shorter run's time is a lower
#                    bound on its 1000 s time, and its real-time factor an upper bound.
#
# The peer flies its own remus100 ('depthHeadingAutopilot', 30 m, 50 deg, 1525 rpm, current
# 0.5 m/s from 170 deg) with its own forward-Euler loop at 50 Hz (its main.py's sample time)
# for 50 000 samples = 1000 s; simauv flies bench/missions/remus100_depth_heading_1000s.yaml
# with CVODE under the 10 Hz control computer of the vehicle's control.yaml.  The two are the
# same vehicle class over the same simulated time, not the same trajectory.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
simauv="$root/build/cli/simauv"
peer="${PVS_DIR:-}"
python="${PYTHON:-python3}"
vehicle=""
peer_seconds=1000
while [[ $# -gt 0 ]]; do
  case "$1" in
    --simauv) simauv="$2"; shift 2 ;;
    --peer) peer="$2"; shift 2 ;;
    --vehicle) vehicle="$2"; shift 2 ;;
    --peer-seconds) peer_seconds="$2"; shift 2 ;;
    *) echo "peer_remus100.sh: unknown argument '$1' (expected --simauv, --peer, --vehicle or --peer-seconds)" >&2; exit 2 ;;
  esac
done
[[ "$peer_seconds" =~ ^[0-9]+$ && "$peer_seconds" -ge 1 && "$peer_seconds" -le 1000 ]] || { echo "peer_remus100.sh: --peer-seconds '$peer_seconds': expected a whole number of seconds in [1, 1000]" >&2; exit 2; }
[[ -x "$simauv" ]] || { echo "peer_remus100.sh: '$simauv' is not an executable simauv (build it, or pass --simauv)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mission="$here/missions/remus100_depth_heading_1000s.yaml"
if [[ -n "$vehicle" ]]; then
  vehicle="$(cd "$vehicle" && pwd)"
  sed "s#^vehicle: .*#vehicle: $vehicle#" "$mission" > "$work/mission.yaml"
  mission="$work/mission.yaml"
fi

echo "load: $(uptime | sed 's/.*load average/load average/')"
"$simauv" simulate "$mission" --out "$work/simauv" | grep -E "wall|CVODE|stopped" || true

if [[ -z "$peer" ]]; then
  echo "peer: not run (point --peer or PVS_DIR at a PythonVehicleSimulator copy to time it)"
  exit 0
fi
[[ -d "$peer/src/python_vehicle_simulator" ]] || { echo "peer_remus100.sh: '$peer' has no src/python_vehicle_simulator" >&2; exit 2; }
PEER_SECONDS="$peer_seconds" PYTHONPATH="$peer/src" "$python" - <<'PY'
import importlib.util, os, sys, time, types
# The peer's package imports matplotlib for its plots, which the timed loop never calls: a
# stand-in module lets it run where matplotlib is not installed.
if importlib.util.find_spec("matplotlib") is None:
    class _Stub(types.ModuleType):
        def __getattr__(self, name):
            return _Stub(name)
        def __call__(self, *a, **k):
            return _Stub("call")
    for name in ("matplotlib", "matplotlib.pyplot", "matplotlib.animation", "mpl_toolkits",
                 "mpl_toolkits.mplot3d", "mpl_toolkits.mplot3d.axes3d"):
        sys.modules[name] = _Stub(name)
from python_vehicle_simulator.lib.mainLoop import simulate
from python_vehicle_simulator.vehicles import remus100
vehicle = remus100('depthHeadingAutopilot', 30, 50, 1525, 0.5, 170)
dt = 0.02
n = int(round(float(os.environ["PEER_SECONDS"]) / dt))
c0, w0 = time.process_time(), time.perf_counter()
sim_time, sim_data = simulate(n, dt, vehicle)
cpu, wall = time.process_time() - c0, time.perf_counter() - w0
print("peer PythonVehicleSimulator remus100: %.0f s simulated at %.0f Hz, %.2f s wall (%.0fx real time), %.2f s CPU (%.0fx real time)"
      % (n * dt, 1 / dt, wall, n * dt / wall, cpu, n * dt / cpu))
if n * dt < 1000:
    print("  (a %.0f s run: its per-step cost grows with the run, so 1000 s takes more than %.1f s CPU, under %.0fx real time)"
          % (n * dt, cpu * 1000 / (n * dt), n * dt / cpu))
PY
