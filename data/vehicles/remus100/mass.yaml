# REMUS 100 weight and inertia, Prestero (2001) as tabulated in shared/reference/
# hydrodynamics.md s3 (m = 30.51 kg, I = 0.177/3.45/3.45 kg m^2 about the origin,
# z_G = +0.0196 m below the centre of buoyancy).  REMUS has no variable ballast: the reader
# needs a fore and an aft tank, so both are token tanks of 1 g that start and stay empty.
mass_kg: {value: 30.51, source: public, note: "Prestero (2001) m = 30.51 kg (W = 299 N); the 37 kg of the current brochure is a longer vehicle with more sensors, not this hull"}
cg_m: {value: [0.0, 0.0, 0.0196], source: public, note: "Prestero (2001): x_G = y_G = 0, z_G = +0.0196 m below the centre of buoyancy (the origin)"}
volume_m3: {value: 0.029621, source: assumption, note: "neutral at rho 1030 kg/m^3: m / rho = 30.51 / 1030 (g = 9.80665 cancels). Prestero's copies list B = 306 N (also 302.3, 308, 310) against W = 299 N, about 7 N (2.3 %) positive, the recovery margin of a field trim; not used: 7 N cannot be held in level flight below about 1 m/s (body lift 28.6 U^2 N/rad plus 9.64 U^2 per rad of stern plane), and the optimiser and endurance studies span 0.5 to 2.5 m/s. The Myring profile of geometry.yaml encloses 0.03165 m^3 (trapezoid over its 1 cm stations), 6.9 % more than this and 4.5 % more than Prestero's B = 306 N implies; the public sources do not explain the gap, so the volume follows the trim, not the profile"}
cb_m: {value: [0.0, 0.0, 0.0], source: public, note: "the body origin is Prestero's centre of buoyancy"}
inertia_kgm2:
  value: [[0.1653, 0.0, 0.0],
          [0.0, 3.4383, 0.0],
          [0.0, 0.0, 3.45]]
  source: derived
  note: "Prestero (2001) I_xx = 0.177, I_yy = I_zz = 3.45 kg m^2 about the origin (his equations of motion use the inertia at the origin), moved to the cg as simauv expects: I_xx and I_yy less m z_G^2 = 30.51 x 0.0196^2 = 0.0117 kg m^2; I_zz unchanged (z_G lies on the z axis)"
tanks:
  fore:
    position_m: {value: [0.3, 0.0, 0.0], source: assumption, note: "REMUS 100 has no variable ballast; a token tank (the reader needs one), placed in the forward hull section"}
    capacity_kg: {value: 0.001, source: assumption, note: "1 g: no ballast system; trim weights are set on deck, not in the water"}
    fill_rate_kgps: {value: 0.0001, source: assumption, note: "token rate: the tank never changes the vehicle in practice"}
    initial_fill_kg: {value: 0, source: assumption, note: "empty"}
  aft:
    position_m: {value: [-0.3, 0.0, 0.0], source: assumption, note: "token tank as the fore one, in the aft hull section"}
    capacity_kg: {value: 0.001, source: assumption, note: "1 g: no ballast system"}
    fill_rate_kgps: {value: 0.0001, source: assumption, note: "token rate"}
    initial_fill_kg: {value: 0, source: assumption, note: "empty"}
payload:
  mass_kg: {value: 0.0, source: assumption, note: "Prestero's mass includes the sensors; no extra payload"}
  position_m: {value: [0.0, 0.0, 0.0], source: assumption, note: "at the origin (unused with no payload)"}
