#!/usr/bin/env bash
# A small risk study run by one process and by `mpirun -n 2` writes the same files, byte for
# byte (issue 16): the samples are seeded by (seed, sample) and gathered by index on rank 0.
set -euo pipefail
simauv=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/study.yaml" <<'YAML'
name: MPI risk check
vehicle: theseus
route_length_km: 450
reserve_fraction: 0.1
sweep:
  stw_mps: [1.8, 2.2]
uncertainty:
  seed: 42
  samples: 300
  sobol: true
  capacity_kWh: {law: normal, cv: 0.02}
  capacity_fraction: {law: uniform, min: 0.85, max: 1.0}
  hotel_W: {law: lognormal, cv: 0.1}
  legs:
    - {length_km: 450, current_mps: 0.15, current_sd_mps: 0.05, direction_deg: 180, direction_sd_deg: 40}
YAML
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
"$simauv" endurance "$work/study.yaml" --out "$work/one" --threads 1 > "$work/one.txt"
mpirun --oversubscribe -n 2 "$simauv" endurance "$work/study.yaml" --out "$work/two" --threads 1 > "$work/two.txt"
for f in risk.json risk_samples.csv cases.csv summary.json; do
  cmp "$work/one/$f" "$work/two/$f" || { echo "FAIL: $f differs between 1 process and mpirun -n 2"; exit 1; }
done
grep -q "on 2 process(es)" "$work/two.txt" || { echo "FAIL: mpirun -n 2 did not run on 2 ranks"; cat "$work/two.txt"; exit 1; }
echo "risk study: the same files from 1 process and mpirun -n 2"
