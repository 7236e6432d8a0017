# The April 1996 Alert mission (paper s1.0): launched through a hole in the 1.7 m ice off
# Alert, Canada, Theseus laid 175 km of fibre-optic cable under the ice at depths of up to
# 425 m and flew back to the launch site: 350 km, 54 h, autonomous in waypoint mode except
# for the manual delivery of the cable's far end (not modelled: the vehicle turns at the
# far waypoint).  Reconstructed route (the real one is not published): a straight line out
# on a 340 deg geodesic from 82.52 N 62.30 W, waypoints at 5, 25, 60, 100, 140 and 175 km
# (GeographicLib Geodesic::Direct), deepening with the shelf to 425 m, and back through the
# same points.  Cable: 220 kg net in-water aboard (data/vehicles/theseus/mass.yaml), paid
# out evenly over the 175 km outbound (1.257 kg/km), the tanks taking up the same water
# mass; to start neutral with the cable aboard the tanks start 220 kg below their half-full
# trim (fore 0, aft 30 kg: the fore tank cannot go lower, so the cg sits 2 mm forward).
# 2 m/s speed over ground (the design cruise speed); still water under the ice.
name: alert_1996
description: "Alert 1996: 175 km out under the ice laying cable, and back (about 350 km)"
vehicle: theseus
start: {latitude_deg: 82.52, longitude_deg: -62.30, depth_m: 20, heading_deg: 340, stw_mps: 2.0}
environment:
  water_density_kgpm3: 1027
  current: {north_mps: 0, east_mps: 0}
navigation:
  mode: waypoint
  acceptance_radius_m: 100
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
