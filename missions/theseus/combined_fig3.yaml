# Figure 3: the combined vertical and horizontal manoeuvre at a 2 m/s speed-over-ground
# set point, in waypoint mode.  The paper's waypoints were reconstructed from the logged
# heading and speed over ground; the figure is not reproduced here, so these are rebuilt
# from its description: start at (0, 0) heading north at 5 m; the dive and climb of the
# first 200 s at constant heading (the dive ordered about 30 s in, the climb about 120 s
# in); then a 90 deg starboard turn at about 200 s and a 90 deg port turn at about 300 s,
# ending near 400 s.  At 2 m/s each leg switch is the acceptance radius (20 m) short of its
# waypoint: WP1 at 80 m (switch at ~30 s: the dive), WP2 at 260 m (~120 s: the climb),
# WP3 at 420 m (~200 s: the starboard turn to east), WP4 200 m east (~300 s: the port
# turn back to north), WP5 200 m on (~400 s).
name: combined_fig3
description: "Figure 3 combined manoeuvre: dive and climb, then starboard and port turns, 2 m/s"
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 5, heading_deg: 0, stw_mps: 2.0}
environment:
  water_density_kgpm3: 1025
navigation:
  mode: waypoint
  acceptance_radius_m: 20
  lookahead_m: 40
  waypoints:
    - {north_m: 80, east_m: 0, depth_m: 5, sog_mps: 2.0}
    - {north_m: 260, east_m: 0, depth_m: 15}
    - {north_m: 420, east_m: 0, depth_m: 5}
    - {north_m: 420, east_m: 200}
    - {north_m: 620, east_m: 200}
output: {interval_s: 0.5}
stop: {max_time_s: 600, at_last_waypoint: true, max_depth_m: 40}
analysis:
  dive_climb: {}    # orders taken from the run: the leg changes at WP1 and WP2
