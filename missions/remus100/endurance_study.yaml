# REMUS 100 range and endurance against speed: the brochure's about 22 h at 3 kn on about
# 1 kWh (data/vehicles/remus100/power.yaml), and what the hotel load and a current do to it.
# Route: a 100 km transit (the brochure's range at 3 kn is about 120 km).
name: REMUS 100 range and endurance against speed
description: "range, endurance and margin on a 100 km route, 0.6-2.4 m/s, three hotel loads and two currents"
vehicle: remus100
route_length_km: 100
design_point: {stw_mps: 1.5, range_km: 100}
quick_model: steady
speed_limits_mps: {min: 0.5, max: 2.5}
confirmation: {settle_s: 120, length_km: 2}
base:
  hotel_W: 30
  current_mps: 0.0
  depth_m: 20
sweep:
  battery:
    - {label: "1 kWh", capacity_kWh: 1.0}
    - {label: "1 kWh aged 80 %", capacity_kWh: 1.0, capacity_fraction: 0.8}
  stw_mps: {from: 0.6, to: 2.4, step: 0.2, extra: [optimal]}
cases:
  - {label: "design point 1.5 m/s: full simulation", capacity_kWh: 1.0, stw_mps: 1.5, confirm: true}
  - {label: "optimal speed: full simulation", capacity_kWh: 1.0, stw_mps: optimal, confirm: true}
  - {label: "optimiser schedule (Ipopt)", capacity_kWh: 1.0, stw_mps: schedule}
  - {label: "head current 0.5 m/s, optimal speed", capacity_kWh: 1.0, current_mps: -0.5, stw_mps: optimal}
  - {label: "hotel 15 W, optimal speed", capacity_kWh: 1.0, hotel_W: 15, stw_mps: optimal}
  - {label: "hotel 60 W, optimal speed", capacity_kWh: 1.0, hotel_W: 60, stw_mps: optimal}
