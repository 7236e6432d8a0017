# Control computer of the test vehicle: PD loops with one integral each.
# Rows [yaw, pitch, roll, yaw_rate, pitch_rate, roll_rate, depth, depth_rate].
# In this fixture's planes.yaml a positive sternplane command pitches the nose UP (its
# starboard plane, n = +z, deflects +1), the opposite of core/controller.h's sense, so the
# vertical plane is flown in mode stern_depth through the bowplane command (mixed onto the
# sternplanes at 0.5, nose-up as a bowplane should be): pitch and depth both on that row.
rate_hz: {value: 5, source: assumption}
mode: {value: stern_depth, source: assumption, note: "bowplane command on the sternplanes; see the header"}
feedback:
  rudder: {value: [1.0, 0, 0, 0.5, 0, 0, 0, 0], source: assumption}
  sternplane: {value: [0, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "unused: its sense is reversed in this fixture"}
  bowplane: {value: [0, -2.0, 0, 0, -1.0, 0, 0.3, 0.6], source: assumption, note: "nose too high wants nose down (negative); too deep wants nose up"}
  roll: {value: [0, 0, -0.5, 0, 0, -0.2, 0, 0], source: assumption, note: "stern_depth mixes no roll"}
integral:
  rudder: {value: [0.02, 0, 0, 0, 0, 0, 0, 0], source: assumption}
  bowplane: {value: [0, 0, 0, 0, 0, 0, 0.01, 0], source: assumption}
feedforward:
  sternplane: {value: [0, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "none: shows the optional matrix"}
pitch_correction_deg: {value: 0, source: assumption}
virtual_limit_deg: {value: 25, source: assumption}
integrator_limit: {value: 5, source: assumption}
speed:
  kp_rpm_per_mps: {value: 200, source: assumption}
  ki_rpm_per_m: {value: 20, source: assumption}
  kd_rpm_s_per_mps: {value: 0, source: assumption}
  integrator_limit_m: {value: 10, source: assumption}
set_point_limits:
  depth_rate_mps: {value: 0.3, source: assumption}
  heading_rate_degps: {value: 10, source: assumption}
  speed_rate_mps2: {value: 0.1, source: assumption}
