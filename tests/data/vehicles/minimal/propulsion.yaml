# Direct-drive three-blade screw on a small brushless motor.
propeller:
  diameter_m: {value: 0.16, source: assumption}
  blades: {value: 3, source: assumption}
  area_ratio: {value: 0.50, source: assumption}
  pitch_ratio: {value: 0.9, source: assumption}
  position_m: {value: [-1.02, 0.0, 0.0], source: assumption, note: "behind the tail cone"}
  rotation: {value: right, source: assumption}
hull_interaction:
  wake_fraction: {value: 0.15, source: empirical, note: "Taylor, slender body of revolution"}
  thrust_deduction: {value: 0.10, source: empirical, note: "Taylor, slender body of revolution"}
  crossflow_thrust_coeff: {value: 0.3, source: assumption}
gearbox:
  ratio: {value: 1.0, source: assumption, note: "direct drive"}
  efficiency: {value: 0.98, source: assumption, note: "shaft seal losses"}
  shaft_inertia_kgm2: {value: 0.002, source: assumption, note: "incl. entrained water"}
motor:
  torque_max_Nm: {value: 2.0, source: assumption}
  base_speed_rpm: {value: 1200, source: assumption}
  power_max_W: {value: 300, source: assumption}
  speed_max_rpm: {value: 1500, source: assumption}
  efficiency: {value: 0.85, source: assumption}
  rpm_natural_frequency_radps: {value: 5, source: assumption}
  rpm_damping_ratio: {value: 0.9, source: assumption}
