# Emergency 1: the tail planes jam at 10 deg of virtual sternplane, nose down, at 2 m/s and
# 100 m (a plane runaway: every X-tail plane at its sternplane share, so the rudder is lost
# too).  The control computer's reaction is control.yaml's `emergency:` section: the pitch
# passing 30 deg starts it (stop the screw, blow the tanks, drop the weight, depth set point
# 0).  README.md, "Emergencies", has the outcome.
name: emergency_jam_dive
description: "sternplane jammed dive-down at 2 m/s, 100 m: reaction on pitch"
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 100, heading_deg: 0, stw_mps: 2.0}
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 100, heading_deg: 0, sog_mps: 2.0}
faults:
  - {at_s: 60, kind: plane_jam, group: sternplane, angle_deg: 10}
# Flown to the end: 1800 s, by when the vehicle floats at rest (README.md, "Emergencies").
output: {interval_s: 1}
stop: {max_time_s: 1800, max_depth_m: 1200}
