# Neutral with half-full tanks: 52.3 + 2 x 0.5 + 1.0 kg ~ 1025 kg/m3 x 0.0530 m3.
mass_kg: {value: 52.3, source: derived, note: "neutral buoyancy with half-full tanks"}
cg_m: {value: [0.0, 0.0, 0.01], source: assumption, note: "1 cm below the centre of buoyancy"}
volume_m3: {value: 0.0530, source: empirical, note: "profile of geometry.yaml, fullness 0.84"}
cb_m: {value: [0.0, 0.0, 0.0], source: assumption, note: "body origin"}
inertia_kgm2:
  value: [[0.30, 0.0, 0.0],
          [0.0, 15.0, 0.0],
          [0.0, 0.0, 15.0]]
  source: empirical
  note: "solid cylinder m r^2 / 2 and m L^2 / 12, rounded"
tanks:
  fore:
    position_m: {value: [0.6, 0.0, 0.0], source: assumption}
    capacity_kg: {value: 1.0, source: assumption}
    fill_rate_kgps: {value: 0.02, source: assumption}
    initial_fill_kg: {value: 0.5, source: assumption}
  aft:
    position_m: {value: [-0.6, 0.0, 0.0], source: assumption}
    capacity_kg: {value: 1.0, source: assumption}
    fill_rate_kgps: {value: 0.02, source: assumption}
    initial_fill_kg: {value: 0.5, source: assumption}
payload:
  mass_kg: {value: 1.0, source: assumption}
  position_m: {value: [0.2, 0.0, 0.02], source: assumption}
