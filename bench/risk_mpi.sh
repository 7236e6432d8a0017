#!/usr/bin/env bash
# Risk study wall times (issue 16): one process on 1 and 2 threads against `mpirun -n 2` (one
# thread per rank), for a quick-model study and a full-mission one; prints the parallel
# efficiency and the load average, since the machine may be shared.
# Usage: bench/risk_mpi.sh build/cli/simauv [full_samples]
set -euo pipefail
simauv=${1:-build/cli/simauv}
full=${2:-16}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
study() {  # $1 samples, $2 full samples, $3 file
  cat > "$3" <<YAML
name: risk bench
vehicle: theseus
route_length_km: 450
reserve_fraction: 0.1
cases:
  - {label: plan, stw_mps: 2.0, confirm: $([ "$2" -gt 0 ] && echo true || echo false)}
confirmation: {settle_s: 300, length_km: 10}
uncertainty:
  samples: $1
  full_samples: $2
  capacity_kWh: {law: normal, cv: 0.02}
  hotel_W: {law: lognormal, cv: 0.1}
  water_density_kgpm3: {law: normal, sd: 1.5}
YAML
}
wall() { grep -o "evaluations in [0-9.]* s" "$1" | awk '{print $3}'; }
study 20000 0 "$work/quick.yaml"
study "$full" "$full" "$work/full.yaml"
for kind in quick full; do
  "$simauv" endurance "$work/$kind.yaml" --out "$work/o1" --threads 1 > "$work/t1.txt"
  "$simauv" endurance "$work/$kind.yaml" --out "$work/o2" --threads 2 > "$work/t2.txt"
  mpirun --oversubscribe -n 2 "$simauv" endurance "$work/$kind.yaml" --out "$work/om" --threads 1 > "$work/tm.txt"
  n=$([ $kind = quick ] && echo 20000 || echo "$full")
  t1=$(wall "$work/t1.txt"); t2=$(wall "$work/t2.txt"); tm=$(wall "$work/tm.txt")
  awk -v k=$kind -v n=$n -v a=$t1 -v b=$t2 -v c=$tm 'BEGIN {
    printf "%s: %d cases  1 thread %.2f s (%.1f /s)  2 threads %.2f s (%.1f /s, efficiency %.0f %%)  mpirun -n 2 %.2f s (%.1f /s, efficiency %.0f %%)\n",
      k, n, a, n / a, b, n / b, 100 * a / (2 * b), c, n / c, 100 * a / (2 * c) }'
  cmp -s "$work/o1/risk.json" "$work/om/risk.json" && echo "  risk.json identical (1 process, mpirun -n 2)"
done
echo "load: $(uptime)"
