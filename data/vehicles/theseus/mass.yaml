# Theseus weight and ballast.  The paper's 119 kN displacement is read as the enveloped
# (flooded) displacement; the rigid-body mass includes the free-flood water of the GRP nose
# and tail (propulsion.md s4 estimate: 19,500 lb dry + about 3.3 t of free-flood water).
# The declared vehicle has its centre of gravity directly below the centre of buoyancy;
# the static trim offset the paper blames for the trials' pitch offset is deliberately not
# in this file (identify/ finds it from data/trials/).
mass_kg: {value: 11884.62, source: derived, note: "neutral buoyancy with both tanks half full and no payload: rho V - 2 x 125 kg = 1025 x 11.83866 - 250 = 11884.62 kg (= 119 kN / g - 250 kg with the same g = 9.80665 m/s^2 and rho = 1025 kg/m^3 as the volume and the simulation, core/units.h)"}
cg_m: {value: [0.00526, 0.0, 0.0137], source: calibration, note: "x: the half-full tanks' moment (125 kg x (4.3 - 4.8) m) balanced so the total cg is over the cb; z: BG set so the propeller torque alone rolls the vehicle 1.5 deg at 2 m/s, as the paper states (s4.0 Maneuvering)"}
volume_m3: {value: 11.83866, source: paper, note: "119 kN displacement (Figure 1 caption) / (rho g) with rho 1025 kg/m^3 and standard gravity g 9.80665 m/s^2 (core/units.h, the one g of simauv; the earlier 11.8345 used 9.81 while the mass used 9.80665, which made the vehicle 4.1 kg heavy); the profile of geometry.yaml encloses 11.82 m^3"}
cb_m: {value: [0.0, 0.0, 0.0], source: derived, note: "the body origin is the centroid of the envelope (geometry.yaml)"}
inertia_kgm2:
  value: [[2000.0, 0.0, 0.0],
          [0.0, 87000.0, 0.0],
          [0.0, 0.0, 87000.0]]
  source: empirical
  note: "about the cg: Ixx = 0.4 m R^2 (shell with internal equipment), Iyy = Izz = 0.8 m L^2 / 12 (tapered ends); no mass distribution is published"
tanks:
  fore:
    position_m: {value: [4.3, 0.0, 0.0], source: public, note: "a variable ballast tank in the nose (Butler, ISE); 0.7 m aft of the nose tip is an assumption"}
    capacity_kg: {value: 250, source: assumption, note: "sized with the aft tank to take up the net in-water weight of the full 220 km cable load (about 220 kg, payload below)"}
    fill_rate_kgps: {value: 0.5, source: assumption, note: "pump rate 0.5 L/s"}
    initial_fill_kg: {value: 125, source: assumption, note: "half full: trials condition, no cable aboard"}
  aft:
    position_m: {value: [-4.8, 0.0, 0.0], source: public, note: "a variable ballast tank in the tail (Butler, ISE); 0.7 m forward of the tail end is an assumption"}
    capacity_kg: {value: 250, source: assumption, note: "as the fore tank"}
    fill_rate_kgps: {value: 0.5, source: assumption, note: "pump rate 0.5 L/s"}
    initial_fill_kg: {value: 125, source: assumption, note: "half full: trials condition, no cable aboard"}
payload:
  mass_kg: {value: 0.0, source: paper, note: "the 1996 level-flight trials ran with no additional load (s2.0); missions set the cable load (its net in-water mass: the payload bay floods)"}
  position_m: {value: [0.5, 0.0, 0.0], source: assumption, note: "centre of the 2.44 m payload bay (paper s1.0) placed in the mid-body"}
