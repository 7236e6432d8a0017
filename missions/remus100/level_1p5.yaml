# REMUS 100 straight and level at 1.5 m/s over ground and 10 m, pilot mode: the cruise of
# the Hydroid brochure (3 kn) and Prestero's trial condition (1.51 m/s at about 1500 rpm).
# Still water, 1030 kg/m^3 (Prestero's density); 60 s to settle, then 540 s averaged.
name: remus_level_1p5
description: "REMUS 100 level flight, 1.5 m/s speed-over-ground set point, 10 m, pilot mode"
vehicle: remus100
start: {north_m: 0, east_m: 0, depth_m: 10, heading_deg: 0, stw_mps: 1.5}
environment:
  water_density_kgpm3: 1030
  current: {north_mps: 0, east_mps: 0}
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 10, heading_deg: 0, sog_mps: 1.5}
output: {interval_s: 1}
stop: {max_time_s: 600}
analysis:
  steady: {from_s: 60, to_s: 600}
