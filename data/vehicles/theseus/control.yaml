# Theseus control computer: the set-point law {delta} = [G]{dY} + [I]{dYm} + [F]{dYp} of the
# paper (s2.0, Control and Navigation) and the speed-over-ground feed-forward plus PID.
# The paper publishes the law and the pitch correction, not the gains.  These gains are
# assumptions, chosen for well-damped loops at the 2 Hz update rate (the yaw-rate and
# pitch-rate gains are kept low enough that the sampled loops do not ring at the sample
# rate) and a weak pitch loop, as the paper says Theseus had; they were not fitted to the
# trials (Table 2 is validation data).
# Each gain row is one virtual command; its 8 numbers are in the ControlChannel order
# [yaw, pitch, roll, yaw_rate, pitch_rate, roll_rate, depth, depth_rate] in rad per rad,
# rad per rad/s, rad per m and rad per m/s (integral rows: the same per second).  Errors
# are measured minus set point; sign senses in core/controller.h.
rate_hz: {value: 2, source: assumption, note: "control computer update rate; not published, a rate typical of mid-1990s AUV computers"}
mode: {value: trials, source: paper, note: "bow planes for depth and roll, aft planes for pitch and yaw: the mode of the trials (s2.0)"}
feedback:
  rudder: {value: [1.0, 0, 0, 6, 0, 0, 0, 0], source: assumption, note: "yaw P 1.0 rad/rad, yaw-rate D 6 s: D 15 s rings at the 2 Hz sample rate"}
  sternplane: {value: [0, 0.5, 0, 0, 3, 0, 0, 0], source: assumption, note: "pitch P 0.5 rad/rad, pitch-rate D 3 s, no integral: a weak pitch loop, as the paper says (gains not high enough to zero the pitch, s4.0)"}
  bowplane: {value: [0, 0, 0, 0, 0, 0, 0.10, 1.0], source: assumption, note: "depth P 0.10 rad/m (a 4.4 m error saturates the 25 deg virtual limit), depth-rate D 1.0 rad per m/s"}
  roll: {value: [0, 0, -2, 0, 0, -3, 0, 0], source: assumption, note: "roll P -2 rad/rad, roll-rate D -3 s, no integral: the bow planes only partly neutralise the propeller torque (s4.0)"}
integral:
  rudder: {value: [0.01, 0, 0, 0, 0, 0, 0, 0], source: assumption, note: "yaw I 0.01 rad/(rad s), removes the steady heading error of a cross current"}
  bowplane: {value: [0, 0, 0, 0, 0, 0, 0.002, 0], source: assumption, note: "depth I 0.002 rad/(m s), removes the steady depth error of a residual buoyancy"}
pitch_correction_deg: {value: 1, source: paper, note: "one degree of pitch corrected by a preset virtual sternplane deflection, regardless of speed (s4.0)"}
virtual_limit_deg: {value: 25, source: assumption, note: "the plane stops (planes.yaml max_deflection_deg)"}
integrator_limit: {value: 50, source: assumption, note: "rad s or m s per channel: lets the depth integral reach 0.1 rad (5.7 deg) of bowplane and the yaw integral 0.5 rad of rudder"}
speed:
  kp_rpm_per_mps: {value: 60, source: assumption, note: "PID on speed-over-ground error about the feed-forward rpm (paper s4.0: minor fluctuations addressed by a PID); 0.1 m/s error gives 6 rpm, enough to hold speed against the planes' drag in a dive"}
  ki_rpm_per_m: {value: 2, source: assumption, note: "a 0.1 m/s current is taken out in about a minute"}
  kd_rpm_s_per_mps: {value: 0, source: assumption, note: "no derivative: speed over ground is noisy on the vehicle"}
  integrator_limit_m: {value: 200, source: assumption, note: "caps the integral at 100 rpm of correction"}
set_point_limits:
  depth_rate_mps: {value: 0.5, source: assumption, note: "faster than the vehicle dives or climbs (Table 2: at most 0.32 m/s), so a depth order acts as a step"}
  heading_rate_degps: {value: 3, source: assumption, note: "about the turn rate of a 10.5 m AUV at 2 m/s with 25 deg of rudder"}
  speed_rate_mps2: {value: 0.02, source: assumption, note: "gentle speed changes: 0.5 m/s in 25 s"}
# The emergency logic (core/faults.h EmergencyPlan).  The paper says Theseus had
# "fault-tolerant control software" and a working depth of 1000 m, and lists "investigating
# emergency scenarios" among SIMAUV's uses, but publishes no emergency logic and no drop
# weight: every number below but the depth is an assumption.  Any trigger runs every action
# once; they hold to the end, and the depth set point goes to 0 (the surface).
emergency:
  max_depth_m: {value: 1000, source: paper, note: "the working depth of 1000 m (s1.0): deeper starts the reaction"}
  max_pitch_deg: {value: 30, source: assumption, note: "twice the steepest trials pitch (Table 2, about 15 deg): a runaway dive or climb"}
  no_thrust_s: {value: 60, source: assumption, note: "a minute of log speed below no_thrust_speed_mps with the screw commanded to turn: a lost blade or a dead motor"}
  no_thrust_speed_mps: {value: 0.5, source: assumption, note: "a quarter of the 2 m/s cruise"}
  leak_kg: {value: 20, source: assumption, note: "a bilge leak detector that reports 20 kg (20 L) of water aboard"}
  blow_rate_kgps: {value: 0, source: assumption, note: "no high-pressure air: the pumps empty the tanks at their 0.5 kg/s (mass.yaml)"}
  drop_weight_kg: {value: 100, source: assumption, note: "a 100 kg lead drop weight (8.8 L) carried in the hull's mass; released it gives 100 kg of buoyancy"}
  drop_weight_position_m: {value: [0.0, 0.0, 0.5], source: assumption, note: "under the centre of buoyancy, in the keel: its release leaves the trim and raises the cg 4 mm"}
  actions:
    blow_tanks: {value: true, source: assumption, note: "empty both trim tanks: 250 kg of buoyancy when half full"}
    drop_weight: {value: true, source: assumption}
    planes_full_rise: {value: false, source: assumption, note: "not used: with full-rise planes at 2 m/s (sternplane 17 kN m nose-up against 1.2 kN m of BG restoring) the emergency_flood mission pitched past 85 deg and CVODE stopped; the depth loop, ordered to the surface, climbs within its own limits"}
    stop_propeller: {value: true, source: assumption, note: "stop the screw: at speed a jammed plane drives the vehicle deeper"}
