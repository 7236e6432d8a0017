# REMUS 100 step responses with its own controller (control.yaml, 10 Hz), heading mode:
# level at 10 m and 1.5 m/s, a 10 m depth order at 20 s (the set point ramps at the
# control file's 0.5 m/s depth-rate limit), a 30 deg heading order at 120 s (ramped at
# 10 deg/s).  tests/missions/remus100_test.cc holds the settling times and overshoots.
name: remus_steps
description: "REMUS 100 at 1.5 m/s: a 10 m depth step at 20 s, a 30 deg heading step at 120 s"
vehicle: remus100
start: {north_m: 0, east_m: 0, depth_m: 10, heading_deg: 0, stw_mps: 1.5}
environment:
  water_density_kgpm3: 1030
  current: {north_mps: 0, east_mps: 0}
navigation:
  mode: heading
  schedule:
    - {t_s: 0, depth_m: 10, heading_deg: 0, sog_mps: 1.5}
    - {t_s: 20, depth_m: 20}
    - {t_s: 120, heading_deg: 30}
output: {interval_s: 0.1}
stop: {max_time_s: 250, max_depth_m: 60}
