# Theseus propulsion chain.  The paper gives the motor envelope (30 N m from 0 to 1500 rpm,
# 5 kW) and says a Wageningen B-screw with P/D 6 % above the specified one fits the trials;
# screw size, gear ratio and efficiencies are not published (propulsion.md s4).
propeller:
  diameter_m: {value: 0.60, source: assumption, note: "middle of the 0.55-0.65 m working range that the 1996 rpm-speed pairs allow (propulsion.md s4 estimate)"}
  blades: {value: 4, source: assumption, note: "B4 screw: the usual choice for a single-screw AUV of this size"}
  area_ratio: {value: 0.55, source: assumption, note: "B4-55, the mid-range B4 blade area"}
  pitch_ratio: {value: 1.06, source: paper, note: "specified P/D taken as 1.00 (assumption), increased by 6 % as the paper's best fit to the 1994 propulsion trials (s2.0 Propulsion)"}
  position_m: {value: [-5.60, 0.0, 0.0], source: assumption, note: "0.11 m aft of the 0.3 m hub at the tail end (geometry.yaml)"}
  rotation: {value: right, source: assumption, note: "not published; right-handed rolls the hull to port, which the paper's roll offset does not contradict"}
hull_interaction:
  wake_fraction: {value: 0.20, source: assumption, note: "propulsion.md s2 starting value 0.20 +- 0.10 for a stern screw on a slender body (Brockett 1998 fits to Barr 1974, as the paper, are not public)"}
  thrust_deduction: {value: 0.12, source: assumption, note: "propulsion.md s2 starting value 0.12 +- 0.05"}
  crossflow_thrust_coeff: {value: 0.5, source: assumption, note: "thrust x (1 + k sin^2 beta): the paper's wind-tunnel crossflow effect (Watt 1993) is not public; k = 0.5 gives +1.5 % at 10 deg incidence"}
gearbox:
  ratio: {value: 5.5, source: assumption, note: "a tail gearbox is published (Butler); 5.5:1 lets the 1500 rpm motor reach the 2.3 m/s of the 1995 trials (~265 propeller rpm), the bound is about 5.7 (propulsion.md s4)"}
  efficiency: {value: 0.96, source: assumption, note: "one planetary stage, propulsion.md s3 table (0.95-0.97)"}
  shaft_inertia_kgm2: {value: 1.0, source: assumption, note: "propeller ~0.5 kg m^2 + 30 % entrained water + motor rotor 0.01 kg m^2 x 5.5^2, at the propeller shaft"}
motor:
  torque_max_Nm: {value: 30, source: paper, note: "maximum torque 30 N m between 0 and 1500 rpm (s2.0 Propulsion)"}
  base_speed_rpm: {value: 1500, source: paper, note: "end of the constant-torque range (s2.0 Propulsion)"}
  power_max_W: {value: 5000, source: paper, note: "5 kW electric propulsion motor (Figure 1 caption)"}
  speed_max_rpm: {value: 2000, source: assumption, note: "top of the constant-power range; not published"}
  efficiency: {value: 0.90, source: assumption, note: "brushless DC motor near rated load, propulsion.md s3 table (0.85-0.94)"}
  rpm_natural_frequency_radps: {value: 2.0, source: assumption, note: "second-order rpm response (paper s2.0); period ~3 s for a 5 kW drive on a 1 kg m^2 shaft"}
  rpm_damping_ratio: {value: 0.9, source: assumption, note: "well damped speed loop"}
