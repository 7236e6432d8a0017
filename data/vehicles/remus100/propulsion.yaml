# REMUS 100 propulsion.  Prestero (2001) gives the propeller only as a constant thrust and
# torque, X_prop = 3.86 N and K_prop = -0.543 N m, for the vehicle at about 1500 rpm and
# 1.51 m/s (his trials).  Screw geometry, motor and gearing are not published.  The screw
# is therefore a Wageningen B3-50 whose pitch ratio is the best open-water efficiency of
# that family at this loading and whose diameter is calibrated so that trim at 1.51 m/s
# turns 1500 rpm.  Its torque there is about 0.063 N m, not 0.543: the README's REMUS
# section explains why Prestero's K_prop is not a shaft torque a screw of this thrust can
# have (85 W of shaft power for 5.8 W of thrust power; the 22 h on 1 kWh endurance allows
# at most 45 W in all).
propeller:
  diameter_m: {value: 0.0880, source: calibration, note: "calibrated so that simauv trim at 1.51 m/s, rho 1030, turns 1500 rpm (Prestero 2001 trial figures); the MSS/PythonVehicleSimulator remus100 screw of 0.14 m belongs to Fossen's 1.6 m model (2.5 m/s at 1525 rpm, so about 920 rpm at 1.51 m/s if rpm scales with speed), not to Prestero's trial figures"}
  blades: {value: 3, source: assumption, note: "three-bladed, as the MSS remus100 screw (B3-71.8 oracle of propulsion.md s1.2); the REMUS 100 blade count is not published"}
  area_ratio: {value: 0.50, source: assumption, note: "B3-50, a mid-range blade area for a lightly loaded small screw"}
  pitch_ratio: {value: 0.85, source: assumption, note: "the highest open-water efficiency of the B3-50 family at this loading (scan over P/D 0.5-1.4 with the diameter re-fitted to 1500 rpm: eta0 0.673 at P/D 0.85, within 0.015 over 0.75-1.0)"}
  position_m: {value: [-0.74, 0.0, 0.0], source: assumption, note: "just aft of the 0.032 m tail cap at x = -0.7227 m (geometry.yaml)"}
  rotation: {value: right, source: public, note: "Prestero's K_prop is negative (the hull rolls to port), which a right-handed screw gives in simauv's sign convention"}
hull_interaction:
  wake_fraction: {value: 0.056, source: public, note: "Allen, Vorus & Prestero (OCEANS 2000) as used by MSS remus100.m and PythonVehicleSimulator (propulsion.md s2)"}
  thrust_deduction: {value: 0.10, source: public, note: "Allen, Vorus & Prestero (OCEANS 2000) and the DSTO-TR-2576 REMUS file (propulsion.md s2)"}
  crossflow_thrust_coeff: {value: 0.0, source: assumption, note: "no crossflow thrust effect is published for REMUS"}
gearbox:
  ratio: {value: 1.0, source: assumption, note: "direct drive: a small brushless motor turns 1500 rpm without a gearbox"}
  efficiency: {value: 0.98, source: assumption, note: "shaft seal and bearings only, propulsion.md s3 table (0.97-0.99)"}
  shaft_inertia_kgm2: {value: 0.0001, source: assumption, note: "motor rotor plus a 0.09 m screw and its entrained water, about 1e-4 kg m^2"}
motor:
  torque_max_Nm: {value: 0.6, source: assumption, note: "enough for 2.5 m/s (trim: 0.17 N m there) with margin for accelerations"}
  base_speed_rpm: {value: 2000, source: assumption, note: "end of the constant-torque range"}
  power_max_W: {value: 120, source: assumption, note: "0.6 N m x 2000 rpm = 126 W; a top speed of about 2.5 m/s (the MSS remus100 model's figure) needs 44 W of shaft power here (trim)"}
  speed_max_rpm: {value: 3000, source: assumption, note: "top of the constant-power range; 2.5 m/s needs about 2500 rpm with this screw"}
  efficiency: {value: 0.75, source: assumption, note: "brushless DC motor of about 20 W at part load: below the 0.85-0.94 of large motors (propulsion.md s3: efficiency falls steeply below 20 % load)"}
  rpm_natural_frequency_radps: {value: 10.0, source: assumption, note: "second-order rpm response; a small direct drive answers within a fraction of a second"}
  rpm_damping_ratio: {value: 0.9, source: assumption, note: "well damped speed loop"}
