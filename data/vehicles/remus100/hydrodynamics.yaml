# REMUS 100 hull derivatives in the simauv convention, from Prestero (2001, MIT/WHOI MS
# thesis) as tabulated in shared/reference/hydrodynamics.md s3 (agreed values; disputed ones
# resolved as recommended there).  Conversion of each published dimensional SI value c:
#  1. subtract the ideal-fluid (Kirchhoff) part implied by Prestero's own added mass below
#     (the dynamics add C_A(nu) nu from M_A: Munk moment, Xwq = Zwdot, Zuq = -Xudot, ...);
#  2. subtract the fin pairs' linear part implied by the per-plane model of planes.yaml
#     (4 fins at x = -0.638 m, rho S C_La = 9.64 kg/m per pair);
#  3. for the crossflow terms subtract what the stations below integrate to;
#  4. prime = residual / (1/2 rho L^lpow), rho = 1030, L = 1.3327 m (Feldman scaling).
# Each note gives the published value and what was subtracted.  A term listed with value 0
# is carried entirely by M_A, the planes or the stations.  The dimensional forces equal
# Prestero's only when the simulation's water density is 1030 kg/m^3.
# Known differences from Prestero's model: N_rr = -94.0 cannot be represented (no N_rabsr),
# Prestero's M_rp/N_pq used K_pdot = -0.0141 (here -0.0704), the planes stall (tanh), add
# drag and linear roll damping, and the crossflow integral couples v and w through |U_c|.
reference_length_m: {value: 1.3327, source: public, note: "Prestero (2001) overall length, the L of the conversion"}
reference_density_kgpm3: {value: 1030, source: public, note: "Prestero (2001) sea-water density"}
derivatives:
  Xudot: {value: -0.00076292, source: public, note: "Prestero (2001) via hydrodynamics.md s3: X_udot = -0.930 kg (Blevins spheroid); prime = -0.93 / (1/2 rho L^3)"}
  Yvdot: {value: -0.029122, source: public, note: "Prestero (2001) via hydrodynamics.md s3: Y_vdot = -35.5 kg (strip theory with fins); prime = -35.5 / (1/2 rho L^3)"}
  Yrdot: {value: 0.001188, source: public, note: "Prestero (2001) via hydrodynamics.md s3: Y_rdot = +1.93 kg m (= N_vdot: M_A symmetric); prime = 1.93 / (1/2 rho L^4)"}
  Zwdot: {value: -0.029122, source: public, note: "Prestero (2001) via hydrodynamics.md s3: Z_wdot = -35.5 kg; prime = -35.5 / (1/2 rho L^3)"}
  Zqdot: {value: -0.001188, source: public, note: "Prestero (2001) via hydrodynamics.md s3: Z_qdot = -1.93 kg m (= M_wdot); prime = -1.93 / (1/2 rho L^4)"}
  Kpdot: {value: -3.2516e-05, source: public, note: "Prestero (2001) via hydrodynamics.md s3: K_pdot = -0.0704 kg m^2 as recommended (SCRIMMAGE -0.0141 not used; Prestero's M_rp = 4.86 implies -0.0141); prime = -0.0704 / (1/2 rho L^5)"}
  Mwdot: {value: -0.001188, source: public, note: "Prestero (2001) via hydrodynamics.md s3: M_wdot = -1.93 kg m; prime = -1.93 / (1/2 rho L^4)"}
  Mqdot: {value: -0.002254, source: public, note: "Prestero (2001) via hydrodynamics.md s3: M_qdot = -4.88 kg m^2; prime = -4.88 / (1/2 rho L^5)"}
  Nvdot: {value: 0.001188, source: public, note: "Prestero (2001) via hydrodynamics.md s3: N_vdot = +1.93 kg m; prime = 1.93 / (1/2 rho L^4)"}
  Nrdot: {value: -0.002254, source: public, note: "Prestero (2001) via hydrodynamics.md s3: N_rdot = -4.88 kg m^2; prime = -4.88 / (1/2 rho L^5)"}
  Xuu: {value: -0.0017711, source: public, note: "Prestero (2001) via hydrodynamics.md s3: X_uu = -1.62 kg/m, Prestero's own Hoerner hull estimate (Cd 0.11 on A_f 0.0285 m^2); it balances his 3.86 N thrust at the 1.54 m/s design speed. The C_d = 0.2 figure (-2.94) and -2.972 are not used. Hull only: the planes add their own drag; prime = -1.62 / (1/2 rho L^2)"}
  Yv: {value: -0.020728, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Y_uv = -28.6 kg/m; minus the fin pair's -9.64 (per-plane model, rho S C_La) = -18.96 hull body lift; no Kirchhoff part; prime = -18.96 / (1/2 rho L^2)"}
  Zw: {value: -0.020728, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Z_uw = -28.6 kg/m; minus the fin pair's -9.64 = -18.96 hull body lift; prime = -18.96 / (1/2 rho L^2)"}
  Mw: {value: -0.0036257, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: M_uw = +24.0 kg; minus the Munk moment -(Z_wdot - X_udot) = +34.57 (dynamics, from M_A) and the fins' -6.15 = -4.42 hull body lift (centre 0.23 m aft of the origin); prime = -4.42 / (1/2 rho L^3)"}
  Nv: {value: 0.0036257, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: N_uv = -24.0 kg; minus the Munk moment Y_vdot - X_udot = -34.57 and the fins' +6.15 = +4.42 (= -Mw); prime = 4.42 / (1/2 rho L^3)"}
  Yr: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Y_ur = +5.22 kg = Kirchhoff X_udot (-0.93) + fins -rho S C_La x_fin (+6.15); no hull part in Prestero's method (arithmetic residual 0.00)"}
  Zq: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Z_uq = -5.22 kg = Kirchhoff -X_udot (+0.93) + fins rho S C_La x_fin (-6.15); no hull part (residual 0.00)"}
  Mq: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: M_uq = -2.00 kg m = Kirchhoff -Z_qdot (+1.93) + fins -rho S C_La x_fin^2 (-3.92); no hull part in Prestero's method, the -0.006 residual is rounding"}
  Nr: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: N_ur = -2.00 kg m = Kirchhoff Y_rdot (+1.93) + fins (-3.92); no hull part, the -0.006 residual is rounding"}
  Xwq: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: X_wq = -35.5 = Z_wdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Xqq: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: X_qq = -1.93 = Z_qdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Xvr: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: X_vr = +35.5 = -Y_vdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Xrr: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: X_rr = -1.93 = -Y_rdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Ywp: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Y_wp = +35.5 = -Z_wdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Ypq: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Y_pq = +1.93 = -Z_qdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Zvp: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Z_vp = -35.5 = Y_vdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Zrp: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Z_rp = +1.93 = Y_rdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Mvp: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: M_vp = -1.93 = -N_vdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Nwp: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: N_wp = -1.93 = M_wdot; wholly ideal-fluid, added by the dynamics from M_A"}
  Npq: {value: 0, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: N_pq = -4.86 = M_qdot - K_pdot with Prestero's K_pdot -0.0141; wholly ideal-fluid: the dynamics give -4.81 with K_pdot -0.0704 (M_rp likewise, a name simauv does not have)"}
  Yvabsv: {value: -0.0029605, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Y_vv = -131 kg/m (resolved: -1310 in three copies is a factor-10 typo); the geometry.yaml Myring stations (Cd 1.1, trapezoid as the dynamics) give -128.3; the residual stands for Prestero's fin crossflow term, which the per-plane model lacks (his formula: 2 x 1/2 rho S_fin 0.56 = -3.84; his hull integral differs slightly from this profile's); prime = -2.708 / (1/2 rho L^2)"}
  Zwabsw: {value: -0.0029605, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Z_ww = -131 kg/m (= Y_vv by axisymmetry); the geometry.yaml Myring stations (Cd 1.1, trapezoid as the dynamics) give -128.3; residual as Yvabsv; prime = -2.708 / (1/2 rho L^2)"}
  Mwabsw: {value: 0.0043538, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: M_ww = +3.18 kg; the geometry.yaml Myring stations (Cd 1.1, trapezoid as the dynamics) give -2.13; the residual (hull-shape difference plus Prestero's fin crossflow term) makes the pure-heave total the published value; prime = 5.307 / (1/2 rho L^3)"}
  Nvabsv: {value: -0.0043538, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: N_vv = -3.18 kg (= -M_ww); stations give 2.13; residual as Mwabsw; prime = -5.307 / (1/2 rho L^3)"}
  Yrabsr: {value: -0.00058968, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Y_rr = +0.632 kg m; the geometry.yaml Myring stations (Cd 1.1, trapezoid as the dynamics) give 1.59; the residual makes the pure-yaw total the published value; prime = -0.958 / (1/2 rho L^4)"}
  Zqabsq: {value: 0.00058968, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: Z_qq = -0.632 kg m (= -Y_rr); stations give -1.59; residual as Yrabsr; prime = 0.958 / (1/2 rho L^4)"}
  Mqabsq: {value: -0.083392, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: M_qq = -188 kg m^2 as published, FLAGGED: the geometry.yaml Myring stations (Cd 1.1, trapezoid as the dynamics) give -7.45, and N_rr = -94.0 is published for the same axisymmetric hull; N_rr = -94.0 is in Nrabsr below; run the sensitivity case with both equal; prime = -180.5 / (1/2 rho L^5)"}
  Nrabsr: {value: -0.039976, source: derived, note: "Prestero (2001) via hydrodynamics.md s3: N_rr = -94.0 kg m^2 as published, FLAGGED (half of M_qq on an axisymmetric hull); the stations give -7.45, so the residual -86.55 is written here; prime = -86.55 / (1/2 rho L^5)"}
  Kpabsp: {value: -6.0045e-05, source: public, note: "Prestero (2001) via hydrodynamics.md s3: K_pp = -0.130 kg m^2 (resolved: -0.00130 SCRIMMAGE and -1.30 Sarhadi not used); Prestero's fin crossflow drag in roll, which the per-plane model lacks. The planes add linear roll damping of their own (about -0.14 u p N m) that Prestero does not have; prime = -0.13 / (1/2 rho L^5)"}
crossflow:
  source: public
  note: "Prestero (2001) crossflow drag: Cd 1.1 (Hoerner cylinder) over the Myring REMUS profile of geometry.yaml (1 cm stations); it integrates to Y_vv = -128.3 kg/m against the published -131 (hydrodynamics.md: about -132 with the fin term)"
  x_m:        [-0.72270, -0.72000, -0.71000, -0.70000, -0.69000, -0.68000, -0.67000, -0.66000, -0.65000, -0.64000,
               -0.63000, -0.62000, -0.61000, -0.60000, -0.59000, -0.58000, -0.57000, -0.56000, -0.55000, -0.54000,
               -0.53000, -0.52000, -0.51000, -0.50000, -0.49000, -0.48000, -0.47000, -0.46000, -0.45000, -0.44000,
               -0.43000, -0.42000, -0.41000, -0.40000, -0.39000, -0.38000, -0.37000, -0.36000, -0.35000, -0.34000,
               -0.33000, -0.32000, -0.31000, -0.30000, -0.29000, -0.28000, -0.27000, -0.26000, -0.25000, -0.24000,
               -0.23000, -0.22000, -0.21000, -0.20000, -0.19000, -0.18000, -0.17000, -0.16000, -0.15000, -0.14000,
               -0.13000, -0.12000, -0.11000, -0.10000, -0.09000, -0.08000, -0.07000, -0.06000, -0.05000, -0.04000,
               -0.03000, -0.02000, -0.01000, 0.00000, 0.01000, 0.02000, 0.03000, 0.04000, 0.05000, 0.06000,
               0.07000, 0.08000, 0.09000, 0.10000, 0.11000, 0.12000, 0.13000, 0.14000, 0.15000, 0.16000,
               0.17000, 0.18000, 0.19000, 0.20000, 0.21000, 0.22000, 0.23000, 0.24000, 0.25000, 0.26000,
               0.27000, 0.28000, 0.29000, 0.30000, 0.31000, 0.32000, 0.33000, 0.34000, 0.35000, 0.36000,
               0.37000, 0.38000, 0.39000, 0.40000, 0.41000, 0.42000, 0.43000, 0.44000, 0.45000, 0.46000,
               0.47000, 0.48000, 0.49000, 0.50000, 0.51000, 0.52000, 0.53000, 0.54000, 0.55000, 0.56000,
               0.57000, 0.58000, 0.59000, 0.60000, 0.61000]
  diameter_m: [0.03232, 0.03453, 0.04257, 0.05034, 0.05784, 0.06507, 0.07204, 0.07875, 0.08522, 0.09143,
               0.09741, 0.10314, 0.10865, 0.11392, 0.11897, 0.12381, 0.12843, 0.13284, 0.13704, 0.14104,
               0.14485, 0.14847, 0.15190, 0.15515, 0.15822, 0.16111, 0.16384, 0.16641, 0.16882, 0.17107,
               0.17317, 0.17513, 0.17695, 0.17864, 0.18019, 0.18161, 0.18292, 0.18410, 0.18518, 0.18614,
               0.18700, 0.18777, 0.18844, 0.18902, 0.18951, 0.18993, 0.19027, 0.19054, 0.19074, 0.19088,
               0.19097, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100,
               0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100,
               0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100,
               0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100,
               0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100,
               0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100,
               0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19100, 0.19095, 0.19045, 0.18942,
               0.18786, 0.18574, 0.18306, 0.17978, 0.17587, 0.17129, 0.16598, 0.15988, 0.15287, 0.14485,
               0.13561, 0.12490, 0.11230, 0.09706, 0.07766]
  cd:         [1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1,
               1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1,
               1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1,
               1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1,
               1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1,
               1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1,
               1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1, 1.1]
