# Issue 16: how sure is Theseus to finish the 450 km design route at each speed with a 10 %
# reserve, when its battery, hotel load, water and currents are only roughly known?
# `simauv endurance missions/theseus/risk_study.yaml` (endurance/README.md §9).
# The spreads are assumptions for the example (stated beside each), not measurements.
name: Theseus risk on the 450 km route
description: "Monte Carlo of the quick model per speed, the design speed also flown by the full mission"
vehicle: theseus
route_length_km: 450
reserve_fraction: 0.1
base: {stw_mps: 2.0}
sweep:
  stw_mps: {from: 1.4, to: 2.6, step: 0.2}
cases:
  - {label: "design speed, full-mission check", stw_mps: 2.0, confirm: true}
uncertainty:
  seed: 2026
  samples: 2000
  full_samples: 20             # of the confirm case: 20 full closed-loop missions
  sobol: true
  capacity_kWh: {law: normal, cv: 0.02}               # assumption: pack-to-pack tolerance of 2 %
  capacity_fraction: {law: uniform, min: 0.85, max: 1.0}   # assumption: health between 85 and 100 %
  hotel_W: {law: lognormal, cv: 0.10}                 # assumption: payload duty cycle, 10 %
  water_density_kgpm3: {law: normal, mean: 1027, sd: 1.5}  # assumption: Arctic surface water spread
  legs:                                               # assumption: a two-leg route with tidal/slope currents
    - {length_km: 225, current_mps: 0.15, current_sd_mps: 0.05, direction_deg: 180, direction_sd_deg: 40}
    - {length_km: 225, current_mps: 0.10, current_sd_mps: 0.05, direction_deg: 0, direction_sd_deg: 60}
