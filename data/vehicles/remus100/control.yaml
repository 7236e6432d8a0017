# REMUS 100 control computer, in simauv's set-point law (core/controller.h).  Hydroid does
# not publish its autopilot gains; these are plausible PD(+I) values for a 1.6 m, 37 kg
# vehicle at 1.5 m/s with 13.6 deg fins, all assumptions.  REMUS has no bow planes and no
# roll control: depth is held by the stern planes through pitch (negative depth gains on the
# sternplane row: too deep wants nose up, a negative sternplane).
# Row order [yaw, pitch, roll, yaw_rate, pitch_rate, roll_rate, depth, depth_rate].
rate_hz: {value: 10, source: assumption, note: "a small vehicle's autopilot runs faster than Theseus's"}
mode: {value: standard, source: assumption, note: "the one REMUS mode: rudder pair for yaw, stern-plane pair for pitch"}
feedback:
  rudder: {value: [1.0, 0, 0, 0.5, 0, 0, 0, 0], source: assumption, note: "yaw P 1 rad/rad, yaw-rate D 0.5 s"}
  sternplane: {value: [0, 1.5, 0, 0, 0.6, 0, -0.15, -0.3], source: assumption, note: "pitch P 1.5, pitch-rate D 0.6 s; depth through pitch: -0.15 rad/m (0.1 rad of pitch per m of error), depth rate -0.3 rad per m/s"}
  bowplane: {value: [0, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "no bow planes"}
  roll: {value: [0, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "no roll control: roll is left to the metacentric height"}
integral:
  rudder: {value: [0.02, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "slow heading integral against currents"}
  sternplane: {value: [0, 0, 0, 0, 0, 0, -0.01, 0], source: assumption, note: "slow depth integral against residual buoyancy"}
pitch_correction_deg: {value: 0, source: assumption, note: "no preset pitch correction on REMUS"}
virtual_limit_deg: {value: 13.6, source: assumption, note: "the fin stop of planes.yaml"}
integrator_limit: {value: 10, source: assumption, note: "rad s or m s: 0.1 rad of fin from the depth integral"}
speed:
  kp_rpm_per_mps: {value: 100, source: assumption, note: "REMUS turns about 1000 rpm per m/s: 0.1 m/s error gives 10 rpm"}
  ki_rpm_per_m: {value: 10, source: assumption, note: "removes a steady speed error in about a minute"}
  kd_rpm_s_per_mps: {value: 0, source: assumption, note: "no derivative"}
  integrator_limit_m: {value: 20, source: assumption, note: "200 rpm of correction at most"}
set_point_limits:
  depth_rate_mps: {value: 0.5, source: assumption, note: "about the vehicle's own climb rate at 1.5 m/s"}
  heading_rate_degps: {value: 10, source: assumption, note: "a small vehicle turns fast"}
  speed_rate_mps2: {value: 0.1, source: assumption, note: "1 m/s in 10 s"}
