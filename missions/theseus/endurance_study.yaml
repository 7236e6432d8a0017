# Theseus range and endurance against transit speed for several batteries: the README's
# main job (simauv endurance missions/theseus/endurance_study.yaml --out out/endurance).
# Theseus was designed for 450 km at 2 m/s (paper s1.0); its battery energy and hotel load
# are not published (power.yaml: 250 kWh and 2 kW, both assumptions).  The sweep brackets
# the battery: 150-300 kWh new, and the 250 kWh pack at 80 % state of health in -1.5 C
# Arctic water (capacity factor 0.85, an assumption typical of Li-ion near 0 C).
name: Theseus range and endurance against speed
description: "range, endurance and margin on the 450 km design route, 1.0-2.6 m/s, four battery sizes and an aged cold pack"
vehicle: theseus
route_length_km: 450
design_point: {stw_mps: 2.0, range_km: 450}
quick_model: steady
stw_limits_mps: {min: 0.5, max: 3.0}
confirmation: {settle_s: 300, length_km: 10}
base:
  hotel_W: 2000
  current_mps: 0.0
  depth_m: 50
sweep:
  battery:
    - {label: "150 kWh", capacity_kWh: 150}
    - {label: "200 kWh", capacity_kWh: 200}
    - {label: "250 kWh", capacity_kWh: 250}
    - {label: "300 kWh", capacity_kWh: 300}
    - {label: "250 kWh aged 80 %, cold (x0.85)", capacity_kWh: 250, capacity_fraction: 0.8, temperature_factor: 0.85}
  stw_mps: {from: 1.0, to: 2.6, step: 0.1, extra: [optimal]}
cases:
  - {label: "design point 250 kWh, 2.0 m/s: full simulation", capacity_kWh: 250, stw_mps: 2.0, confirm: true}
  - {label: "250 kWh at the optimal speed: full simulation", capacity_kWh: 250, stw_mps: optimal, confirm: true}
  - {label: "250 kWh, optimiser schedule (Ipopt)", capacity_kWh: 250, stw_mps: schedule}
  - {label: "250 kWh, head current 0.3 m/s, optimal speed", capacity_kWh: 250, current_mps: -0.3, stw_mps: optimal}
  - {label: "250 kWh, head current 0.3 m/s at 2.0 m/s", capacity_kWh: 250, current_mps: -0.3, stw_mps: 2.0}
  - {label: "250 kWh, following current 0.3 m/s, optimal speed", capacity_kWh: 250, current_mps: 0.3, stw_mps: optimal}
  - {label: "250 kWh, hotel 1 kW, optimal speed", capacity_kWh: 250, hotel_W: 1000, stw_mps: optimal}
  - {label: "250 kWh, hotel 3 kW, optimal speed", capacity_kWh: 250, hotel_W: 3000, stw_mps: optimal}
  - {label: "aged cold pack, head current 0.3 m/s at 2.0 m/s: full simulation", capacity_kWh: 250, capacity_fraction: 0.8, temperature_factor: 0.85, current_mps: -0.3, stw_mps: 2.0, confirm: true}
