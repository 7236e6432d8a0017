# REMUS 100's navigation instruments (core/sensors.h; every figure a 1-sigma).  The base
# vehicle dead reckons with a 1200 kHz Doppler velocity log and a magnetic compass / AHRS,
# fixes its position by long-baseline acoustics or USBL and by GPS at the surface (Hydroid's
# published configuration; the INS is an option not modelled here).  Figures are the public
# datasheet classes of such instruments, or assumptions where none is published.
depth:
  noise_m: {value: 0.02, source: assumption, note: "per sample at 10 Hz"}
  bias_m: {value: 0.1, source: public, note: "0.1 % of a 100 m full scale, the accuracy class of a strain-gauge pressure sensor"}
  rate_noise_mps: {value: 0.005, source: assumption, note: "the AHRS/DVL vertical velocity, per sample"}
attitude:
  roll_pitch_noise_deg: {value: 0.1, source: public, note: "MEMS/fluxgate AHRS attitude noise class"}
  roll_pitch_bias_deg: {value: 0.2, source: public, note: "MEMS/fluxgate AHRS attitude accuracy class"}
  rate_noise_degps: {value: 0.05, source: public, note: "MEMS rate gyro noise class at 10 Hz"}
  heading_noise_deg: {value: 0.3, source: assumption, note: "per-sample compass heading noise (motor and battery fields)"}
  heading_bias_deg: {value: 1.0, source: public, note: "heading accuracy class of a calibrated fluxgate compass, +-1 deg"}
  heading_drift_degph: {value: 0, source: assumption, note: "a magnetic heading does not drift; its error is the bias above"}
  heading_random_walk_deg_per_sqrt_h: {value: 0, source: assumption, note: "none for a magnetic heading"}
dvl:
  max_altitude_m: {value: 30, source: public, note: "bottom-track range class of a 1200 kHz DVL"}
  scale_error_pct: {value: 0.2, source: public, note: "long-term accuracy class of 1200 kHz DVLs (+-0.2 % of speed), taken as the 1-sigma scale error"}
  misalignment_deg: {value: 0.5, source: assumption, note: "DVL to compass yaw misalignment without an in-water calibration"}
  bottom_track_noise_mps: {value: 0.005, source: assumption, note: "single-ping bottom-track noise at 1.5 m/s, per axis"}
  water_track_noise_mps: {value: 0.02, source: assumption, note: "water track is noisier than bottom track"}
speed_log:
  noise_mps: {value: 0.02, source: assumption, note: "the log is the DVL's water track here; its noise"}
  scale_error_pct: {value: 0.5, source: assumption, note: "water-track scale class"}
beacon:
  fix_noise_m: {value: 2, source: assumption, note: "long-baseline acoustic fix at a few hundred metres, per axis"}
  fix_interval_s: {value: 10, source: assumption, note: "one LBL cycle every 10 s"}
gps:
  noise_m: {value: 3, source: public, note: "standalone GPS horizontal accuracy class, per axis"}
  max_depth_m: {value: 0.3, source: assumption, note: "the antenna in the tail fin clears the water when the vehicle is at the surface"}
  fix_interval_s: {value: 1, source: public, note: "a 1 Hz GPS receiver"}
