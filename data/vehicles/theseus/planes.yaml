# Theseus hydroplanes: 2 bow planes and 4 aft planes in an X (paper s2.0), each actuated on
# its own.  Geometry is reconstructed (no public source gives plane areas): see each note.
# Lift slopes from simauv EstimateDerivatives (core/derivative_estimate.cc).
#
# Mixing signs.  Plane i has span s_i = [0, cos G, sin G] and normal n_i = x_B x s_i =
# [0, -sin G, cos G]; a positive deflection gives lift along +n_i, and because n_i and
# the span are at right angles every plane's positive lift gives +K (K = r_cp L).  So:
#  * rudder (docs/equations.md: +Y at the tail, N < 0): deflect d_i = -sign(sin G_i) on
#    the X planes: Y = L sum(-d_i sin G_i) = 4 (0.707) L > 0, Z = sum(d_i cos G_i) = 0,
#    K ~ sum(d_i) = 0;
#  * sternplane (-Z at the tail, M < 0): d_i = -sign(cos G_i): Z = -4 (0.707) L, Y = 0, K = 0;
#  * bowplane (-Z at the bow, M > 0): starboard bow plane (n = +z) -1, port (n = -z) +1;
#  * roll (+K): every plane +1 (or +0.5): the forces cancel pairwise, the moments add.
# Every per-plane deflection per unit command has magnitude <= 1.
# Mode 3 adds the bow planes at half weight to the sternplane (+Z at the bow, nose-down
# as the tail) and the X planes at 0.1 to the bowplane (more heave, still nose-up).
# Check (per-plane model, u = 2 m/s, rho = 1025), wrench per rad of each unit virtual command [X Y Z K M N] in N, N m:
#   trials rudder: [0, 8993, 0, 0, 0, -3.991e+04]
#   trials sternplane: [0, 0, -8993, 0, -3.991e+04, 0]
#   trials bowplane: [0, 0, -2036, 0, 6946, 0]
#   trials roll: [0, 0, 0, 1625, 0, 0]
#   depth_bow_pitch_aft rudder: [0, 8993, 0, 0, 0, -3.991e+04]
#   depth_bow_pitch_aft sternplane: [0, 0, -8993, 0, -3.991e+04, 0]
#   depth_bow_pitch_aft bowplane: [0, 0, -2036, 0, 6946, 0]
#   depth_bow_pitch_aft roll: [0, 0, 0, 6003, 0, 0]
#   all_planes rudder: [0, 8993, 0, 0, 0, -3.991e+04]
#   all_planes sternplane: [0, 0, -7976, 0, -4.338e+04, 0]
#   all_planes bowplane: [0, 0, -2935, 0, 2955, 0]
#   all_planes roll: [0, 0, 0, 6003, 0, 0]
planes:
  - name: bow_starboard
    position_m: {value: [3.4121, 0.7985, 0.0000], source: assumption, note: "centre of pressure: 1/4 chord 1.6 m aft of the nose tip (the nose/mid-body shoulder; chord 0.97 m from 1.36 m), 0.45 span out from the 0.65 m hull radius, starboard"}
    dihedral_deg: {value: 0, source: assumption, note: "horizontal, starboard"}
    area_m2: {value: 0.32, source: assumption, note: "a third of the tail's total area (2 x 0.32 = 4 x 0.48 / 3); span 0.33 m so the planes span 1.96 m tip to tip and pass the 2 m wide ice hole of the 1996 deployment (paper, s1.0); chord 0.97 m"}
    lift_slope_per_rad: {value: 1.552, source: empirical, note: "simauv EstimateDerivatives: [1/(2 pi 0.9) + 1/(pi 2 AR)]^-1, AR = 0.34, hull as reflection plane (DATCOM-style, hydrodynamics.md s2)"}
    aspect_ratio: {value: 0.3403, source: assumption, note: "span^2 / area of the exposed panel, 0.33^2 / 0.32; low, set by the ice-hole span limit"}
    cd0: {value: 0.01, source: assumption, note: "section profile drag, thin symmetric section at chord Re ~ 1.5e6"}
    stall_deg: {value: 35, source: assumption, note: "tanh saturation scale; a panel of aspect ratio 0.34 stalls late (low-aspect-ratio wings, Hoerner Fluid-Dynamic Lift)"}
    max_deflection_deg: {value: 25, source: assumption, note: "assumption of the brief: 25 deg stops, 10 deg/s, wn 8 rad/s, zeta 0.8 (paper: second-order plane response, values not given)"}
    max_rate_degps: {value: 10, source: assumption}
    natural_frequency_radps: {value: 8, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: bow_port
    position_m: {value: [3.4121, -0.7985, 0.0000], source: assumption, note: "centre of pressure: 1/4 chord 1.6 m aft of the nose tip (the nose/mid-body shoulder; chord 0.97 m from 1.36 m), 0.45 span out from the 0.65 m hull radius, port"}
    dihedral_deg: {value: 180, source: assumption, note: "horizontal, port"}
    area_m2: {value: 0.32, source: assumption, note: "a third of the tail's total area (2 x 0.32 = 4 x 0.48 / 3); span 0.33 m so the planes span 1.96 m tip to tip and pass the 2 m wide ice hole of the 1996 deployment (paper, s1.0); chord 0.97 m"}
    lift_slope_per_rad: {value: 1.552, source: empirical, note: "simauv EstimateDerivatives: [1/(2 pi 0.9) + 1/(pi 2 AR)]^-1, AR = 0.34, hull as reflection plane (DATCOM-style, hydrodynamics.md s2)"}
    aspect_ratio: {value: 0.3403, source: assumption, note: "span^2 / area of the exposed panel, 0.33^2 / 0.32; low, set by the ice-hole span limit"}
    cd0: {value: 0.01, source: assumption, note: "section profile drag, thin symmetric section at chord Re ~ 1.5e6"}
    stall_deg: {value: 35, source: assumption, note: "tanh saturation scale; a panel of aspect ratio 0.34 stalls late (low-aspect-ratio wings, Hoerner Fluid-Dynamic Lift)"}
    max_deflection_deg: {value: 25, source: assumption, note: "assumption of the brief: 25 deg stops, 10 deg/s, wn 8 rad/s, zeta 0.8 (paper: second-order plane response, values not given)"}
    max_rate_degps: {value: 10, source: assumption}
    natural_frequency_radps: {value: 8, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: tail_starboard_lower
    position_m: {value: [-4.4379, 0.5771, 0.5771], source: assumption, note: "centre of pressure: 1/4 chord 9.45 m aft of the nose tip on the tail cone (chord 0.632 m from 9.29 to 9.92 m, clear of the screw at 10.5 m), 0.45 span out from the 0.475 m local hull radius, starboard lower"}
    dihedral_deg: {value: 45, source: assumption, note: "X tail (paper: four aft planes in an X); starboard lower"}
    area_m2: {value: 0.48, source: assumption, note: "sized for dynamic stability with hull, Munk moment and all planes at 2 m/s: G_h = 1 - N'v (Y'r - m') / (Y'v N'r) = 0.53 (0.35 m^2 gives G_h < 0), in pitch G_v = 0.44 before the metacentric restoring; static neutral points 2.3 m (pitch) and 1.75 m (yaw) ahead of the CB, -0.22 L and -0.17 L, as usual for bodies of revolution (REMUS per Prestero: -0.63 L); span 0.759 m, chord 0.632 m; the X spans 1.74 m across, inside the 2 m ice hole"}
    lift_slope_per_rad: {value: 3.231, source: empirical, note: "simauv EstimateDerivatives: [1/(2 pi 0.9) + 1/(pi 2 AR)]^-1, AR = 1.2, hull as reflection plane (DATCOM-style, hydrodynamics.md s2)"}
    aspect_ratio: {value: 1.2, source: assumption, note: "span^2 / area of the exposed panel; typical of AUV X tails"}
    cd0: {value: 0.01, source: assumption, note: "section profile drag, thin symmetric section at chord Re ~ 1e6"}
    stall_deg: {value: 22, source: assumption, note: "tanh saturation scale for a panel of aspect ratio 1.2 on the hull"}
    max_deflection_deg: {value: 25, source: assumption, note: "assumption of the brief: 25 deg stops, 10 deg/s, wn 8 rad/s, zeta 0.8 (paper: second-order plane response, values not given)"}
    max_rate_degps: {value: 10, source: assumption}
    natural_frequency_radps: {value: 8, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: tail_port_lower
    position_m: {value: [-4.4379, -0.5771, 0.5771], source: assumption, note: "centre of pressure: 1/4 chord 9.45 m aft of the nose tip on the tail cone (chord 0.632 m from 9.29 to 9.92 m, clear of the screw at 10.5 m), 0.45 span out from the 0.475 m local hull radius, port lower"}
    dihedral_deg: {value: 135, source: assumption, note: "X tail (paper: four aft planes in an X); port lower"}
    area_m2: {value: 0.48, source: assumption, note: "sized for dynamic stability with hull, Munk moment and all planes at 2 m/s: G_h = 1 - N'v (Y'r - m') / (Y'v N'r) = 0.53 (0.35 m^2 gives G_h < 0), in pitch G_v = 0.44 before the metacentric restoring; static neutral points 2.3 m (pitch) and 1.75 m (yaw) ahead of the CB, -0.22 L and -0.17 L, as usual for bodies of revolution (REMUS per Prestero: -0.63 L); span 0.759 m, chord 0.632 m; the X spans 1.74 m across, inside the 2 m ice hole"}
    lift_slope_per_rad: {value: 3.231, source: empirical, note: "simauv EstimateDerivatives: [1/(2 pi 0.9) + 1/(pi 2 AR)]^-1, AR = 1.2, hull as reflection plane (DATCOM-style, hydrodynamics.md s2)"}
    aspect_ratio: {value: 1.2, source: assumption, note: "span^2 / area of the exposed panel; typical of AUV X tails"}
    cd0: {value: 0.01, source: assumption, note: "section profile drag, thin symmetric section at chord Re ~ 1e6"}
    stall_deg: {value: 22, source: assumption, note: "tanh saturation scale for a panel of aspect ratio 1.2 on the hull"}
    max_deflection_deg: {value: 25, source: assumption, note: "assumption of the brief: 25 deg stops, 10 deg/s, wn 8 rad/s, zeta 0.8 (paper: second-order plane response, values not given)"}
    max_rate_degps: {value: 10, source: assumption}
    natural_frequency_radps: {value: 8, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: tail_port_upper
    position_m: {value: [-4.4379, -0.5771, -0.5771], source: assumption, note: "centre of pressure: 1/4 chord 9.45 m aft of the nose tip on the tail cone (chord 0.632 m from 9.29 to 9.92 m, clear of the screw at 10.5 m), 0.45 span out from the 0.475 m local hull radius, port upper"}
    dihedral_deg: {value: 225, source: assumption, note: "X tail (paper: four aft planes in an X); port upper"}
    area_m2: {value: 0.48, source: assumption, note: "sized for dynamic stability with hull, Munk moment and all planes at 2 m/s: G_h = 1 - N'v (Y'r - m') / (Y'v N'r) = 0.53 (0.35 m^2 gives G_h < 0), in pitch G_v = 0.44 before the metacentric restoring; static neutral points 2.3 m (pitch) and 1.75 m (yaw) ahead of the CB, -0.22 L and -0.17 L, as usual for bodies of revolution (REMUS per Prestero: -0.63 L); span 0.759 m, chord 0.632 m; the X spans 1.74 m across, inside the 2 m ice hole"}
    lift_slope_per_rad: {value: 3.231, source: empirical, note: "simauv EstimateDerivatives: [1/(2 pi 0.9) + 1/(pi 2 AR)]^-1, AR = 1.2, hull as reflection plane (DATCOM-style, hydrodynamics.md s2)"}
    aspect_ratio: {value: 1.2, source: assumption, note: "span^2 / area of the exposed panel; typical of AUV X tails"}
    cd0: {value: 0.01, source: assumption, note: "section profile drag, thin symmetric section at chord Re ~ 1e6"}
    stall_deg: {value: 22, source: assumption, note: "tanh saturation scale for a panel of aspect ratio 1.2 on the hull"}
    max_deflection_deg: {value: 25, source: assumption, note: "assumption of the brief: 25 deg stops, 10 deg/s, wn 8 rad/s, zeta 0.8 (paper: second-order plane response, values not given)"}
    max_rate_degps: {value: 10, source: assumption}
    natural_frequency_radps: {value: 8, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: tail_starboard_upper
    position_m: {value: [-4.4379, 0.5771, -0.5771], source: assumption, note: "centre of pressure: 1/4 chord 9.45 m aft of the nose tip on the tail cone (chord 0.632 m from 9.29 to 9.92 m, clear of the screw at 10.5 m), 0.45 span out from the 0.475 m local hull radius, starboard upper"}
    dihedral_deg: {value: 315, source: assumption, note: "X tail (paper: four aft planes in an X); starboard upper"}
    area_m2: {value: 0.48, source: assumption, note: "sized for dynamic stability with hull, Munk moment and all planes at 2 m/s: G_h = 1 - N'v (Y'r - m') / (Y'v N'r) = 0.53 (0.35 m^2 gives G_h < 0), in pitch G_v = 0.44 before the metacentric restoring; static neutral points 2.3 m (pitch) and 1.75 m (yaw) ahead of the CB, -0.22 L and -0.17 L, as usual for bodies of revolution (REMUS per Prestero: -0.63 L); span 0.759 m, chord 0.632 m; the X spans 1.74 m across, inside the 2 m ice hole"}
    lift_slope_per_rad: {value: 3.231, source: empirical, note: "simauv EstimateDerivatives: [1/(2 pi 0.9) + 1/(pi 2 AR)]^-1, AR = 1.2, hull as reflection plane (DATCOM-style, hydrodynamics.md s2)"}
    aspect_ratio: {value: 1.2, source: assumption, note: "span^2 / area of the exposed panel; typical of AUV X tails"}
    cd0: {value: 0.01, source: assumption, note: "section profile drag, thin symmetric section at chord Re ~ 1e6"}
    stall_deg: {value: 22, source: assumption, note: "tanh saturation scale for a panel of aspect ratio 1.2 on the hull"}
    max_deflection_deg: {value: 25, source: assumption, note: "assumption of the brief: 25 deg stops, 10 deg/s, wn 8 rad/s, zeta 0.8 (paper: second-order plane response, values not given)"}
    max_rate_degps: {value: 10, source: assumption}
    natural_frequency_radps: {value: 8, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
modes:
  - name: trials
    note: "bow planes for depth (bowplane) and roll; aft X planes for pitch (sternplane) and yaw (rudder): the mode of the paper's trials"
    mixing:   # [rudder, sternplane, bowplane, roll]
      bow_starboard: [0, 0, -1, 1]
      bow_port: [0, 0, 1, 1]
      tail_starboard_lower: [-1, -1, 0, 0]
      tail_port_lower: [-1, 1, 0, 0]
      tail_port_upper: [1, 1, 0, 0]
      tail_starboard_upper: [1, -1, 0, 0]
  - name: depth_bow_pitch_aft
    note: "depth by the bow planes, pitch and yaw by the aft planes, roll shared by all six planes (half weight each)"
    mixing:   # [rudder, sternplane, bowplane, roll]
      bow_starboard: [0, 0, -1, 0.5]
      bow_port: [0, 0, 1, 0.5]
      tail_starboard_lower: [-1, -1, 0, 0.5]
      tail_port_lower: [-1, 1, 0, 0.5]
      tail_port_upper: [1, 1, 0, 0.5]
      tail_starboard_upper: [1, -1, 0, 0.5]
  - name: all_planes
    note: "depth, pitch and roll mixed over all six planes (yaw needs the X planes: the bow planes are horizontal); secondary weights keep each command's sign sense"
    mixing:   # [rudder, sternplane, bowplane, roll]
      bow_starboard: [0, 0.5, -1, 0.5]
      bow_port: [0, -0.5, 1, 0.5]
      tail_starboard_lower: [-1, -1, -0.1, 0.5]
      tail_port_lower: [-1, 1, 0.1, 0.5]
      tail_port_upper: [1, 1, 0.1, 0.5]
      tail_starboard_upper: [1, -1, -0.1, 0.5]
