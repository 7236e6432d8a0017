# The Alert mission (alert_1996.yaml) flown on what the vehicle believes: the control
# computer and the waypoint guidance act on the navigation filter's estimate (core/navigation.h),
# dead reckoned from the instruments of data/vehicles/theseus/sensors.yaml, instead of on the
# true state.  The route, payload and stops are alert_1996.yaml's; what is added:
# - the sea floor at 500 m (assumption: the shelf under the route is not published; the
#   reconstructed route deepens to 425 m, so the DVL's 200 m bottom lock holds only on the
#   deep legs, below 300 m, and the shallow legs dead reckon on water track; in still water
#   the two differ only in noise);
# - the homing beacon under the launch hole (the paper's "terminal acoustic homing"), 10 m
#   below the ice, fixes within 3 km slant range;
# - the recovery point at the hole with a 10 m capture radius (assumption: the hole is 2 m by
#   13 m, and the vehicle is recovered when it surfaces under it), and the waypoints'
#   acceptance radius cut from 100 m to 1 m so that the run ends where the vehicle believes
#   the hole is: a leg also ends when the vehicle passes the perpendicular through its
#   waypoint (core/guidance.h), so a small radius makes no orbit.  With 10 m (session 7) the
#   run stopped on entering the circle, 9.6 m short of the hole on the truth, and the capture
#   within 10 m was decided by tens of centimetres of guidance, not by the navigation.
# Delete navigation_aids.beacon to see the return error without homing (core/README.md).
name: alert_1996_navigation
description: "Alert 1996 on the estimated navigation solution: INS + DVL dead reckoning, homing beacon at the hole"
vehicle: theseus
start: {latitude_deg: 82.52, longitude_deg: -62.30, depth_m: 20, heading_deg: 340, stw_mps: 2.0}
environment:
  water_density_kgpm3: 1027
  current: {north_mps: 0, east_mps: 0}
navigation:
  mode: waypoint
  acceptance_radius_m: 1
  lookahead_m: 60
  waypoints:
    - {latitude_deg: 82.56206, longitude_deg: -62.41828, depth_m: 50, sog_mps: 2.0}
    - {latitude_deg: 82.72996, longitude_deg: -62.90498, depth_m: 150}
    - {latitude_deg: 83.02246, longitude_deg: -63.81263, depth_m: 250}
    - {latitude_deg: 83.35442, longitude_deg: -64.94693, depth_m: 350}
    - {latitude_deg: 83.68352, longitude_deg: -66.19938, depth_m: 425}
    - {latitude_deg: 83.96878, longitude_deg: -67.40642, depth_m: 425}
    - {latitude_deg: 83.68352, longitude_deg: -66.19938, depth_m: 425}
    - {latitude_deg: 83.35442, longitude_deg: -64.94693, depth_m: 425}
    - {latitude_deg: 83.02246, longitude_deg: -63.81263, depth_m: 350}
    - {latitude_deg: 82.72996, longitude_deg: -62.90498, depth_m: 250}
    - {latitude_deg: 82.56206, longitude_deg: -62.41828, depth_m: 150}
    - {latitude_deg: 82.52, longitude_deg: -62.30, depth_m: 50}
ballast:
  - {t_s: 0, fore_kg: 0, aft_kg: 30}
payload:
  initial_kg: 220
  until_km: 175        # evenly over the outbound 175 km: 1.257 kg/km
  compensate: true
output: {interval_s: 60}
stop: {max_time_h: 60, at_last_waypoint: true, battery_reserve_soc: 0.10, max_depth_m: 1000}
navigation_solution: estimated
navigation_seed: 1
navigation_aids:
  bottom_depth_m: 500
  start_position_sigma_m: 1
  beacon: {latitude_deg: 82.52, longitude_deg: -62.30, depth_m: 10, range_m: 3000}
recovery: {latitude_deg: 82.52, longitude_deg: -62.30, capture_radius_m: 10}
