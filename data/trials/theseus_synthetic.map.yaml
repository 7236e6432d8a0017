# How simauv reads theseus_synthetic.alog (missions/mapped_log.h; made by scripts/log_to_alog.py).
format: alog
grid_s: 0.5            # the fit's grid: the navigation rate
max_gap_s: 1.5          # a longer silence in any channel ends a run
clock_offset_s:
  iEncoder: -0.4      # the encoder's stamps are 0.4 s late
origin: {latitude_deg: 44, longitude_deg: -68}
channels:
  latitude_deg: {name: NAV_LAT, unit: deg}
  longitude_deg: {name: NAV_LONG, unit: deg}
  depth_m: {name: NAV_DEPTH, unit: m}
  roll_deg: {name: NAV_ROLL, unit: rad}
  pitch_deg: {name: NAV_PITCH, unit: rad}
  heading_deg: {name: NAV_HEADING, unit: deg}
  p_dps: {name: AHRS_P, unit: rad/s}
  q_dps: {name: AHRS_Q, unit: rad/s}
  r_dps: {name: AHRS_R, unit: rad/s}
  u_mps: {name: DVL_U, unit: m/s}
  v_mps: {name: DVL_V, unit: m/s}
  w_mps: {name: DVL_W, unit: m/s}
  stw_mps: {name: DVL_STW_KN, unit: knots}
  sog_mps: {name: NAV_SPEED_OG, unit: m/s}
  rpm: {name: PROP_RPM, unit: rpm}
  bow_starboard_deg: {name: FIN_BOW_STARBOARD, unit: deg, sign: -1}
  bow_port_deg: {name: FIN_BOW_PORT, unit: deg, sign: -1}
  tail_starboard_lower_deg: {name: FIN_TAIL_STARBOARD_LOWER, unit: deg, sign: -1}
  tail_port_lower_deg: {name: FIN_TAIL_PORT_LOWER, unit: deg, sign: -1}
  tail_port_upper_deg: {name: FIN_TAIL_PORT_UPPER, unit: deg, sign: -1}
  tail_starboard_upper_deg: {name: FIN_TAIL_STARBOARD_UPPER, unit: deg, sign: -1}
  fore_kg: {name: TANK_FORE, unit: kg}
  aft_kg: {name: TANK_AFT, unit: kg}
