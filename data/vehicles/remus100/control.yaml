# REMUS 100 control computer, in simauv's set-point law (core/controller.h).  Hydroid does
# not publish its autopilot gains; these are PD(+I) assumptions for Prestero's 1.33 m,
# 30.5 kg vehicle at 1.5 m/s with 13.6 deg fins.  The rate gains are set by the vehicle's
# open-loop instability (Munk moment against little rate damping, see the rudder note):
# flown with them (missions/remus100/step_depth_heading.yaml) a 10 m depth step overshoots
# 0.08 m and settles within 0.2 m 42 s after the order, a 30 deg heading step overshoots
# 2.5 deg and settles within 1 deg in 10 s, and both stay stable from 0.8 to 2.5 m/s and at
# 2 to 50 Hz.  REMUS has no bow planes and no
# roll control: depth is held by the stern planes through pitch (negative depth gains on the
# sternplane row: too deep wants nose up, a negative sternplane).
# Row order [yaw, pitch, roll, yaw_rate, pitch_rate, roll_rate, depth, depth_rate].
rate_hz: {value: 10, source: assumption, note: "a small vehicle's autopilot runs faster than Theseus's"}
mode: {value: standard, source: assumption, note: "the one REMUS mode: rudder pair for yaw, stern-plane pair for pitch"}
feedback:
  rudder: {value: [1.0, 0, 0, 2.0, 0, 0, 0, 0], source: assumption, note: "yaw P 1 rad/rad, yaw-rate D 2 s. Prestero's REMUS is directionally unstable with the rudder fixed (C = Y_v N_r - N_v (Y_r - m u) = -550 u^2 < 0 from Y_uv -28.6, N_uv -24.0, Y_ur 5.22, N_ur -2.00, m 30.51); the yaw-rate gain K adds -6.15 u^2 K to N_r and +9.64 u^2 K to Y_r, and C > 0 needs u K > 1.35 m, K > 0.90 s at 1.5 m/s (1.35 s at 1 m/s). With the earlier 0.5 s the loop was linearly unstable and the heading swung +-6 deg with a 6.6 s period, held by the quadratic yaw damping (a limit cycle); 2 s is stable from 0.8 to 2.5 m/s"}
  sternplane: {value: [0, 2.0, 0, 0, 2.0, 0, -0.2, -0.4], source: assumption, note: "pitch P 2 rad/rad, pitch-rate D 2 s (the vertical plane has the same instability as the horizontal, M_uw +24.0 against a small BG moment, 5.9 N m/rad: with D 0.6 s pitch rang +-1.5 deg at a 12 s period after a depth step); depth through pitch: -0.2 rad/m (0.1 rad of pitch per m of error), depth rate -0.4 rad per m/s (0.2 rad of pitch per m/s)"}
  bowplane: {value: [0, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "no bow planes"}
  roll: {value: [0, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "no roll control: roll is left to the metacentric height"}
integral:
  rudder: {value: [0.02, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "slow heading integral against currents"}
  sternplane: {value: [0, 0, 0, 0, 0, 0, -0.002, 0], source: assumption, note: "slow depth integral against residual buoyancy; -0.01 wound up during the 0.5 m/s rate-limited ramp of a depth order (3 m behind the set point for 20 s) and overshot a 10 m step by 0.43 m, -0.002 by 0.08 m"}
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
