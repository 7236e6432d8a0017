# The speed bench of issue 13: 1000 s of REMUS 100 depth and heading steps at 1.5 m/s under
# the vehicle's own control computer (control.yaml: 10 Hz), the manoeuvre bench/peer_remus100.sh
# times beside the peer simulator's remus100 depth-and-heading autopilot.  Not a validation
# case: the set points only keep the fins and the propeller busy for the whole run.
name: remus100_depth_heading_1000s
description: "REMUS 100: depth 10 -> 20 -> 10 -> 15 m and heading 0 -> 90 -> 0 -> -90 deg in 1000 s at 1.5 m/s"
vehicle: remus100
start: {north_m: 0, east_m: 0, depth_m: 10, heading_deg: 0, stw_mps: 1.5}
environment:
  water_density_kgpm3: 1025
navigation:
  mode: heading
  schedule:
    - {t_s: 0, depth_m: 10, heading_deg: 0, sog_mps: 1.5}
    - {t_s: 100, depth_m: 20}
    - {t_s: 300, heading_deg: 90}
    - {t_s: 500, depth_m: 10, heading_deg: 0}
    - {t_s: 700, heading_deg: -90}
    - {t_s: 850, depth_m: 15}
output: {interval_s: 1.0}
stop: {max_time_s: 1000, max_depth_m: 100}
# The fins (15 rad/s, zeta 0.8) settle in 0.08 s after every 0.1 s tick: at the default
# actuator tolerance (1e-4 rad, rad/s, rev/s) CVODE resolves each transient in 2.2 steps a
# tick.  1e-2 halves the steps; against a tight reference run (rtol 1e-9, actuator 1e-7)
# it moves the track by at most 3.5 mm and the energy by 5.6e-6 over the 1000 s, against
# 0.7 mm and 3.1e-7 at the default (bench/README.md, issue 13).
integrator: {abs_tol_actuator: 1.0e-2}
