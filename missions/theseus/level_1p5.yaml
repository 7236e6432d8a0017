# Table 1 (1996 Nanoose endurance trials): steady level flight at depth under closed-loop
# speed-over-ground control at a 1.5 m/s set point.  The trials averaged 80 runs of over
# 20 minutes in many directions (currents averaged out), so: still water, 5 min to settle,
# then 20 min averaged by the steady analysis.  Depth and heading are not given for those
# runs: 50 m and north are assumptions; ballast is the vehicle's half-full trials state.
name: level_1p5
description: "Table 1 level flight, 1.5 m/s speed-over-ground set point, 50 m"
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 50, heading_deg: 0, stw_mps: 1.5}
environment:
  water_density_kgpm3: 1025
  current: {north_mps: 0, east_mps: 0}
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 50, heading_deg: 0, sog_mps: 1.5}
output: {interval_s: 1}
stop: {max_time_s: 1500}
analysis:
  steady: {from_s: 300, to_s: 1500}
