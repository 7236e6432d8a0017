# Emergency 3: the propeller loses its blades (no thrust or torque left) at 200 m and
# 2 m/s.  The vehicle coasts down; a minute below 0.5 m/s with the screw commanded to turn
# (control.yaml no_thrust) starts the reaction: drop weight, blow, depth set point 0.
name: emergency_propeller_loss
description: "propeller loss at 200 m, drop weight and blow, surface"
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 200, heading_deg: 0, stw_mps: 2.0}
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 200, heading_deg: 0, sog_mps: 2.0}
faults:
  - {at_s: 60, kind: propeller_loss, fraction: 0}
# Flown to the end: 1800 s, by when the vehicle floats at rest (README.md, "Emergencies").
output: {interval_s: 1}
stop: {max_time_s: 1800, max_depth_m: 1200}
