# The paper's trials as one suite (Watt et al. 2000, s4.0): `simauv trials` flies each case
# on a vehicle folder and prints the scoreboard against the trials and the paper's SIMAUV.
# The trial conditions the paper states (speed set points, depths, the manoeuvre) are in the
# mission files; what it does not state (order times, tank contents, gains) is an assumption
# there, or an unknown of the manoeuvre fit below.
name: theseus_trials
level_flight:
  table: ../../data/reference/theseus_table1.csv
  calibration: true   # drag (Xuu) was fitted to these rows, and identify's net weight to their pitch
  cases:
    - {mission: level_1p5.yaml, sog_setpoint_mps: 1.5}
    - {mission: level_2p0.yaml, sog_setpoint_mps: 2.0}
dive_climb:
  table: ../../data/reference/theseus_table2.csv
  calibration: false  # validation data; the manoeuvre fit uses them only under cross-validation
  cases:
    - {mission: dive_climb_1p5.yaml, sog_setpoint_mps: 1.5, column: 1p5}
    - {mission: dive_climb_2p0.yaml, sog_setpoint_mps: 2.0, column: 2p0}
    - {mission: dive_climb_2p3.yaml, sog_setpoint_mps: 2.3, column: 2p3}
figure3:
  mission: combined_fig3.yaml   # the figure is not tabulated: simauv's figures only
# The manoeuvre-metric identification (simauv trials --cross-validate): fit on one speed,
# predict the other two, for each choice; a candidate is kept only if it lowers the mean
# held-out error.  The paper gives no uncertainty for Table 2: the sigmas are assumptions
# (the rates' last printed digit, the pitches' half degree, trajectories in between).
# The depth set point's rate limit (0.5 m/s) is not a candidate: the set point reaches 15 m
# 20 s after the order, while the vehicle is still near 7 m with its bow planes at the stop
# (dive_climb_2p0 flown), so the limit does not bound the manoeuvre.  Nor is the virtual
# command limit (25 deg): the planes' stops are at 25 deg, so raising it changes no metric
# (a zero Jacobian column, measured: "does not affect any residual"), and a run that kept it
# on a 0.3 % drop of the held-out error is why a candidate must now lower it by 2 %.
manoeuvre_fit:
  sigmas: {rate_mps: 0.01, trajectory_deg: 0.3, pitch_deg: 0.5}
  max_iterations: 12
  candidates:
    - {name: net_weight_kg, note: "a static force: the trials' tank contents were logged, not published"}
    - {name: cg_x, note: "fore/aft trim: the tanks' split between fore and aft"}
    - {name: control.feedback.bowplane.depth, note: "depth P, rad per m (control.yaml: 0.10, an assumption)"}
    - {name: control.feedback.bowplane.depth_rate, note: "depth-rate D, rad per m/s (1.0, an assumption)"}
    - {name: control.feedback.sternplane.pitch, note: "pitch P, rad per rad (0.5, an assumption)"}
    - {name: control.feedback.sternplane.pitch_rate, note: "pitch-rate D, rad per rad/s (3, an assumption)"}
    - {name: control.pitch_correction_deg, note: "the preset virtual sternplane (paper: 1 deg)"}
    - {name: bow.effectiveness, note: "bow-plane effectiveness (reconstructed plane size)"}
