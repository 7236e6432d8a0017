# Table 2 (1995 Indian Arm manoeuvring trials): level flight at 5 m, a dive to 15 m, hold,
# a climb back to 5 m, at a 1.5 m/s speed-over-ground set point, in pilot mode (timed
# depth orders at constant heading).  The order times are not published: 60 s of level
# flight, 240 s for the dive and the hold at 15 m, 240 s after the climb order.  The tank
# contents were logged in the trials but are not published: the vehicle's half-full state.
# The analysis block reports Table 2's quantities between the 6 and 12 m crossings.
name: dive_climb_1p5
description: "Table 2 dive and climb, 5 -> 15 -> 5 m at 1.5 m/s"
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 5, heading_deg: 0, stw_mps: 1.5}
environment:
  water_density_kgpm3: 1025
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 5, heading_deg: 0, sog_mps: 1.5}
    - {t_s: 60, depth_m: 15}
    - {t_s: 300, depth_m: 5}
output: {interval_s: 0.5}
stop: {max_time_s: 540, max_depth_m: 40}
analysis:
  dive_climb: {dive_order_s: 60, climb_order_s: 300}
