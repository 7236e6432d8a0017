# REMUS 100 survey box in waypoint mode: four 400 m survey lines 50 m apart at 15 m,
# 1.5 m/s, with a 0.2 m/s cross current from the west (flowing east) that the ILOS
# guidance has to crab against.  A typical REMUS 100 side-scan pattern (the line spacing
# is an assumption, about twice a 900 kHz side-scan's 25 m range).
name: remus_survey
description: "REMUS 100 four-line survey box, 15 m, 1.5 m/s, 0.2 m/s cross current"
vehicle: remus100
start: {north_m: 0, east_m: 0, depth_m: 2, heading_deg: 0, stw_mps: 1.5}
environment:
  water_density_kgpm3: 1025
  current: {north_mps: 0, east_mps: 0.2}
navigation:
  mode: waypoint
  acceptance_radius_m: 10
  lookahead_m: 8
  waypoints:
    - {north_m: 50, east_m: 0, depth_m: 15, sog_mps: 1.5}
    - {north_m: 450, east_m: 0, depth_m: 15}
    - {north_m: 450, east_m: 50, depth_m: 15}
    - {north_m: 50, east_m: 50, depth_m: 15}
    - {north_m: 50, east_m: 100, depth_m: 15}
    - {north_m: 450, east_m: 100, depth_m: 15}
    - {north_m: 450, east_m: 150, depth_m: 15}
    - {north_m: 50, east_m: 150, depth_m: 15}
output: {interval_s: 1}
stop: {max_time_s: 2400, at_last_waypoint: true, max_depth_m: 40}
