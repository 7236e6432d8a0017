# Bare-hull hydrodynamics of the test torpedo (prime values, L = 2 m).
reference_length_m: {value: 2.0, source: assumption, note: "overall length of the fixture"}
reference_density_kgpm3: {value: 1025, source: assumption, note: "sea water at 15 C"}
derivatives:
  Xudot: {value: -0.00049, source: empirical, note: "ellipsoid added mass, k1 = 0.04"}
  Yvdot: {value: -0.0141, source: empirical, note: "strip theory, rho pi r^2 L"}
  Yrdot: {value: 0.0003, source: assumption, note: "small fore-aft asymmetry"}
  Zwdot: {value: -0.0141, source: empirical, note: "strip theory, rho pi r^2 L"}
  Zqdot: {value: -0.0003, source: assumption, note: "small fore-aft asymmetry"}
  Kpdot: {value: -0.00001, source: assumption, note: "tail planes only"}
  Mwdot: {value: -0.0003, source: assumption, note: "equals Zqdot"}
  Mqdot: {value: -0.0013, source: empirical, note: "strip theory, rho pi r^2 L^3 / 12"}
  Nvdot: {value: 0.0003, source: assumption, note: "equals Yrdot"}
  Nrdot: {value: -0.0013, source: empirical, note: "strip theory, rho pi r^2 L^3 / 12"}
  Xuu: {value: -0.0021, source: empirical, note: "Hoerner, CD 0.27 on frontal area"}
  Yv: {value: -0.020, source: empirical, note: "Hoerner body lift"}
  Yr: {value: 0.004, source: assumption}
  Zw: {value: -0.020, source: empirical, note: "Hoerner body lift"}
  Zq: {value: -0.004, source: assumption}
  Kp: {value: -0.0001, source: assumption, note: "skin friction in roll"}
  Mw: {value: 0.002, source: assumption, note: "viscous part only"}
  Mq: {value: -0.0015, source: assumption}
  Nv: {value: -0.002, source: assumption, note: "viscous part only"}
  Nr: {value: -0.0015, source: assumption}
crossflow:
  source: empirical
  note: "Hoerner circular-cylinder crossflow drag, 1.1"
  x_m:        [1.0, 0.9, 0.7, 0.0, -0.5, -0.8, -1.0]
  diameter_m: [0.0, 0.14, 0.2, 0.2, 0.2, 0.12, 0.02]
  cd:         [1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1]
