# Theseus hull profile for simauv's derivative estimate (core/derivative_estimate.h).
# Reconstruction from the paper's facts (Watt et al. 2000, Fig. 1: 10.5 m long, 1.3 m
# diameter, displaces 119 kN); the shape itself is an assumption:
#  * nose: ellipsoidal (semi-ellipse R = 0.65 sqrt(1 - (1 - xi/1.6)^2)), 1.6 m long, the
#    usual 1.2-1.3 D of a free-flooding GRP nose fairing (paper: free-flooding nose);
#  * parallel mid-body 5.9 m: the six-section aluminium pressure hull and the 2.44 m
#    payload bay of 1.12 m diameter fit inside 1.3 m (paper s1.0);
#  * tail: 3.0 m (2.3 D), R(s) = 0.65 - A s^2 + B s^3 from the shoulder (zero slope) to the
#    0.3 m propeller hub at 10.5 m, end half-angle 22.5 deg (A = 0.0286, B = -0.008987);
#    the angle is chosen so the envelope displaces 11.82 m^3 = 118.9 kN at 1025 kg/m^3,
#    the paper's 119 kN read as the enveloped (flooded) displacement (propulsion.md s4);
#    Myring's REMUS tail uses 25 deg.
#  * stations: 11 on the nose at equal angle steps (R = 0.65 sin phi), 15 on the mid-body
#    (0.39 m apart, so the dynamics' trapezoid resolves the rate-weighted crossflow
#    integrals), 12 on the tail (0.25 m); listed in increasing body x (tail first).
# Body origin: the centre of buoyancy = volume centroid of this piecewise-linear profile,
# 5.0121 m aft of the nose tip (the planes' volume, about 1 %, is neglected).
# Generated once (not by a program in the tree); planes.yaml and hydrodynamics.yaml use it.
reference_length_m: {value: 10.5, source: paper, note: "overall length, Figure 1 caption; the primes' L"}
profile:
  source: assumption
  note: "ellipsoidal 1.6 m nose, 5.9 m parallel mid-body of 1.3 m (paper), 3.0 m cubic tail to a 0.3 m hub, 22.5 deg end angle so the envelope displaces 119 kN (paper); origin at the volume centroid, 5.0121 m aft of the nose"
  x_m:        [-5.4879, -5.2379, -4.9879, -4.7379, -4.4879, -4.2379, -3.9879, -3.7379, -3.4879, -3.2379,
               -2.9879, -2.7379, -2.4879, -2.0946, -1.7012, -1.3079, -0.9146, -0.5212, -0.1279, 0.2654,
               0.6588, 1.0521, 1.4454, 1.8388, 2.2321, 2.6254, 3.0188, 3.4121, 3.6624, 3.9065,
               4.1385, 4.3526, 4.5435, 4.7065, 4.8377, 4.9338, 4.9924, 5.0121]
  diameter_m: [0.3000, 0.4937, 0.6617, 0.8057, 0.9274, 1.0285, 1.1107, 1.1755, 1.2248, 1.2602,
               1.2835, 1.2961, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000,
               1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.3000, 1.2840, 1.2364,
               1.1583, 1.0517, 0.9192, 0.7641, 0.5902, 0.4017, 0.2034, 0.0000]
crossflow_cd: {value: 1.1, source: public, note: "Hoerner (1965) circular cylinder at subcritical Re, as Prestero (2001)"}
roughness_allowance: {value: 0.0002, source: assumption, note: "roughness only (painted GRP and aluminium, joints, openings): the planes' drag is in the per-plane model, so no appendage allowance"}
