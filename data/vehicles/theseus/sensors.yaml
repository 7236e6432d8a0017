# Theseus's navigation instruments, as the control computer's navigation filter sees them
# (core/sensors.h; every figure a 1-sigma).  The paper gives the outcome, not the
# instruments: "navigational accuracy to better than 0.5% of distance traveled (cross track
# error is much better)" and terminal acoustic homing (s1.0).  The figures below are the
# public datasheet classes of the instruments such a vehicle carried (a navigation-grade
# ring-laser-gyro INS, a 300 kHz Doppler velocity log, a quartz pressure sensor), so the
# paper's 0.5 % is a check on them, not their source.  Flown on the reconstructed Alert route
# (missions/theseus/alert_1996_navigation.yaml) they give the return errors of
# core/README.md, "What the vehicle believes".
depth:
  noise_m: {value: 0.01, source: assumption, note: "per sample at 2 Hz: quartz (Digiquartz-type) pressure sensors resolve better than 1 mm on a 1000 m range; 1 cm allows for the pressure noise of the flow over the hull"}
  bias_m: {value: 0.1, source: public, note: "0.01 % of a 1000 m full scale, the accuracy class of quartz (Digiquartz-type) depth sensors"}
  rate_noise_mps: {value: 0.003, source: assumption, note: "the INS vertical velocity (accelerometers blended with the pressure depth), per sample"}
attitude:
  roll_pitch_noise_deg: {value: 0.01, source: public, note: "navigation-grade INS attitude noise class (better than 0.01 deg)"}
  roll_pitch_bias_deg: {value: 0.02, source: public, note: "navigation-grade INS levelling accuracy class"}
  rate_noise_degps: {value: 0.005, source: assumption, note: "body-rate noise after the INS's own filtering"}
  heading_noise_deg: {value: 0.02, source: assumption, note: "per-sample heading noise of a ring-laser-gyro INS"}
  heading_bias_deg: {value: 0.5, source: assumption, note: "gyrocompass alignment at 82.5 N: a navigation-grade 0.05 deg secant-latitude figure (sec 82.5 deg = 7.7) rounded up for a short alignment through the ice hole"}
  heading_drift_degph: {value: 0.01, source: public, note: "0.01 deg/h, the bias-stability class that defines navigation-grade gyros"}
  heading_random_walk_deg_per_sqrt_h: {value: 0.002, source: public, note: "angle random walk class of navigation-grade ring-laser gyros (about 0.002 deg per root hour)"}
dvl:
  max_altitude_m: {value: 200, source: public, note: "bottom-track range class of a 300 kHz Doppler velocity log"}
  scale_error_pct: {value: 0.4, source: public, note: "long-term accuracy class of 300 kHz DVLs (+-0.4 % of speed), taken as the 1-sigma scale error"}
  misalignment_deg: {value: 0.1, source: assumption, note: "residual yaw misalignment of the DVL to the INS after a calibration run"}
  bottom_track_noise_mps: {value: 0.01, source: assumption, note: "single-ping bottom-track noise at 2 m/s, per axis"}
  water_track_noise_mps: {value: 0.03, source: assumption, note: "water track is noisier than bottom track (a shorter, less coherent return)"}
speed_log:
  noise_mps: {value: 0.02, source: assumption, note: "the speed-through-water log's noise per sample"}
  scale_error_pct: {value: 1.0, source: assumption, note: "a calibrated impeller or electromagnetic log's scale class"}
beacon:
  fix_noise_m: {value: 5, source: assumption, note: "a terminal-homing range-and-bearing fix at a few hundred metres (USBL class: 0.5 to 1 % of slant range), per axis"}
  fix_interval_s: {value: 10, source: assumption, note: "one acoustic interrogation every 10 s within range"}
