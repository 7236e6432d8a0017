# Theseus bare-hull derivatives (prime, Feldman 1979 scaling with L = 10.5 m), from simauv
# EstimateDerivatives (core/derivative_estimate.cc) on geometry.yaml and the planes of
# planes.yaml with its default options (as `simauv derive theseus` runs it): rho = 1025 kg/m^3,
# Reynolds-dependent terms (Kp) at 2.0 m/s, nu = 1.19e-6 m^2/s; the axial drag is the friction model at each speed.  Profile: volume 11.82 m^3, wetted area 39.14 m^2,
# Lamb k1 0.02883, k2 0.9455, k' 0.8415 for l/d = 8.077.
# Excluded by design (docs/equations.md): the Kirchhoff coupling (Munk moment, Xwq = Zwdot,
# Zuq = -Xudot, ...), which the dynamics derive from these added-mass terms, and the planes,
# modelled one by one from local inflow.  Zero and not listed: the couplings Ypdot, Kvdot,
# Krdot, Npdot (vanish for planes symmetric about the axis), the asymmetry terms (Zstar, Mstar,
# ...) and every quadratic cross term.  The added mass includes the planes' own (fin-span
# correction), as Prestero's strip theory does, so Zwdot > Yvdot in magnitude because of the
# horizontal bow planes.
reference_length_m: {value: 10.5, source: paper, note: "overall length, Figure 1 caption"}
reference_density_kgpm3: {value: 1025, source: assumption, note: "sea water; the primes were made with this density"}
derivatives:
  Xudot: {value: -0.00058867, source: empirical, note: "Lamb k1 = 0.02883 (spheroid l/d = 8.077) x profile displaced mass 1.212e+04 kg; simauv EstimateDerivatives"}
  Yvdot: {value: -0.024412, source: empirical, note: "strip theory on the profile, 2-D circle pi rho R^2 with the fin-span correction over the plane chords (sway); simauv EstimateDerivatives"}
  Yrdot: {value: 0.0017507, source: empirical, note: "strip theory, -int x m_s dx; simauv EstimateDerivatives"}
  Zwdot: {value: -0.026005, source: empirical, note: "strip theory on the profile, 2-D circle pi rho R^2 with the fin-span correction over the plane chords (heave; differs from Yvdot only by planes that are not a cruciform); simauv EstimateDerivatives"}
  Zqdot: {value: -0.0012695, source: empirical, note: "strip theory, +int x m_h dx; simauv EstimateDerivatives"}
  Kpdot: {value: -2.0076e-05, source: empirical, note: "planes: -int k rho a^4 dx over the chords, a = tip radius, k = pi/16 per panel of a pair, 1/(2 pi) per panel of a cruciform (Blevins), hull neglected; simauv EstimateDerivatives"}
  Mwdot: {value: -0.0012695, source: empirical, note: "strip theory, +int x m_h dx (= Zqdot); simauv EstimateDerivatives"}
  Mqdot: {value: -0.0021979, source: empirical, note: "strip theory, -int x^2 m_h dx; simauv EstimateDerivatives"}
  Nvdot: {value: 0.0017507, source: empirical, note: "strip theory, -int x m_s dx (= Yrdot); simauv EstimateDerivatives"}
  Nrdot: {value: -0.0020514, source: empirical, note: "strip theory, -int x^2 m_s dx; simauv EstimateDerivatives"}
  Xuu: {value: 0, source: empirical, note: "zero: the ITTC-57 friction model (friction_area_m2 below) carries the hull's axial drag at each speed; simauv EstimateDerivatives"}
  Yv: {value: -0.021281, source: empirical, note: "Hoerner body lift c_ydbeta = 0.003 l/d per deg = 1.388/rad on d^2 (= Zw, axisymmetric); simauv EstimateDerivatives"}
  Yr: {value: 0.0036744, source: empirical, note: "quasi-steady body lift at the local crossflow v + x_cp r of its centre of pressure x_cp = -1.813 m (as Prestero 2001 derives the fins' rate terms): Y_ur = x_cp Y_uv; excludes the Kirchhoff part (the dynamics, from M_A) and the planes (per-plane model); simauv EstimateDerivatives"}
  Yvabsv: {value: 0, source: empirical, note: "zero: the crossflow-drag stations give this term (integrated by the dynamics); simauv EstimateDerivatives"}
  Yrabsr: {value: 0, source: empirical, note: "zero: the crossflow-drag stations give this term (integrated by the dynamics); simauv EstimateDerivatives"}
  Zw: {value: -0.021281, source: empirical, note: "Hoerner body lift c_ydbeta = 0.003 l/d per deg = 1.388/rad on d^2; simauv EstimateDerivatives"}
  Zq: {value: -0.0036744, source: empirical, note: "quasi-steady body lift at the local crossflow w - x_cp q of its centre of pressure x_cp = -1.813 m (as Prestero 2001 derives the fins' rate terms): Z_uq = -x_cp Z_uw; excludes the Kirchhoff part Z_uq = -Xudot (the dynamics) and the planes; simauv EstimateDerivatives"}
  Zwabsw: {value: 0, source: empirical, note: "zero: the crossflow-drag stations give this term (integrated by the dynamics); simauv EstimateDerivatives"}
  Zqabsq: {value: 0, source: empirical, note: "zero: the crossflow-drag stations give this term (integrated by the dynamics); simauv EstimateDerivatives"}
  Kp: {value: -3.5468e-06, source: empirical, note: "hull skin friction, -pi rho C_F int R^3 dx (C_F = 0.002925); the planes' roll damping is in the per-plane model; simauv EstimateDerivatives; the planes' own linear roll damping (2.44e+03 N m s per m/s) is about 110 times larger"}
  Mw: {value: -0.0036744, source: empirical, note: "Hoerner body lift c_ydbeta = 0.003 l/d per deg = 1.388/rad on d^2, centre of pressure 0.65 l aft of the nose, x = -1.813 m; simauv EstimateDerivatives"}
  Mq: {value: -0.00063441, source: empirical, note: "quasi-steady body lift at the local crossflow of its centre of pressure x_cp = -1.813 m: M_uq = x_cp^2 Z_uw (pitch damping of the hull, -3.95e3 kg m at 1025 kg/m^3; the six planes' own, from their local inflow, is about 9 times larger); excludes the Kirchhoff part M_uq = -Zqdot; simauv EstimateDerivatives"}
  Mwabsw: {value: 0, source: empirical, note: "zero: the crossflow-drag stations give this term (integrated by the dynamics); simauv EstimateDerivatives"}
  Nv: {value: 0.0036744, source: empirical, note: "Hoerner body lift c_ydbeta = 0.003 l/d per deg = 1.388/rad on d^2, centre of pressure x = -1.813 m (= -Mw); simauv EstimateDerivatives"}
  Nr: {value: -0.00063441, source: empirical, note: "quasi-steady body lift at the local crossflow of its centre of pressure x_cp = -1.813 m: N_ur = x_cp^2 Y_uv (= Mq, axisymmetric); excludes the Kirchhoff part and the planes; simauv EstimateDerivatives"}
  Nvabsv: {value: 0, source: empirical, note: "zero: the crossflow-drag stations give this term (integrated by the dynamics); simauv EstimateDerivatives"}
friction_area_m2: {value: 46.156, source: calibration, note: "form factor x wetted area of the ITTC-57 friction drag, least squares on the rpm of the paper's Table 1 (1996 Nanoose level flight: 1.534 m/s at 173.9 +- 2.1 rpm, 2.064 m/s at 230.2 +- 2.1 rpm) by trim with P/D 1.06, w 0.20, t 0.12: gives 173.32 and 230.64 rpm (chi2 0.12; the constant Xuu it replaces gave 172.10 and 231.51, chi2 1.11); 4.0 % above the empirical estimate 44.383 m^2 = Hoerner form factor 1.134 x wetted area 39.14 m^2 (simauv EstimateDerivatives)"}
friction_roughness: {value: 0.0002, source: assumption, note: "roughness allowance added to the ITTC-57 C_F (geometry.yaml roughness_allowance: painted GRP and aluminium, joints, openings)"}
crossflow:
  source: empirical
  note: "profile stations, 2-D crossflow Cd = 1.1 (Hoerner circular cylinder), integrated by the dynamics: the geometry.yaml profile"
  x_m:        [-5.4879, -5.2379, -4.9879, -4.7379, -4.4879, -4.2379, -3.9879, -3.7379, -3.4879, -3.2379,
               -2.9879, -2.7379, -2.4879, -2.0946, -1.7012, -1.3079, -0.9146, -0.5212, -0.1279, 0.2654,
               0.6588, 1.0521, 1.4454, 1.8388, 2.2321, 2.6254, 3.0188, 3.4121, 3.6624, 3.9065,
               4.1385, 4.3526, 4.5435, 4.7065, 4.8377, 4.9338, 4.9924, 5.0121]
  diameter_m: [0.3000, 0.4937, 0.6617, 0.8057, 0.9274, 1.0285, 1.1107, 1.1755, 1.2248, 1.2602,
               1.2835, 1.2961, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000,
               1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.2840, 1.2364,
               1.1583, 1.0517, 0.9192, 0.7641, 0.5902, 0.4017, 0.2034, 0.0000]
  cd:         [1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10,
               1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10, 1.10]
