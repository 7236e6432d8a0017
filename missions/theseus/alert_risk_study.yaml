# Issue 17: will Theseus come back to its hole in the ice?  The Alert 1996 route (351 km out
# and home, alert_1996_navigation.yaml) at 2 m/s with a 10 % reserve: the energy worlds of the
# quick model (the spreads of risk_study.yaml, stated there as assumptions) and the navigation
# worlds: 1000 draws of the instruments' constant errors and noise from
# data/vehicles/theseus/sensors.yaml, the navigation filter replayed over the mission flown
# once on the truth (endurance/README.md §11), by dead reckoning alone and with the homing
# beacon under the hole.  `simauv endurance missions/theseus/alert_risk_study.yaml`
name: Theseus Alert 1996, back to the hole
description: "Energy and navigation worlds of the Alert round trip: P(reserve kept), P(back within the capture radius and within the hole)"
vehicle: theseus
route_length_km: 351
reserve_fraction: 0.1
base: {stw_mps: 2.0}
uncertainty:
  seed: 1
  samples: 2000
  capacity_kWh: {law: normal, cv: 0.02}                    # assumption, as risk_study.yaml
  capacity_fraction: {law: uniform, min: 0.85, max: 1.0}   # assumption
  hotel_W: {law: lognormal, cv: 0.10}                      # assumption
  navigation:
    mission: alert_1996_navigation.yaml   # its sensors.yaml, sea floor, beacon and recovery point
    samples: 1000                         # world j: navigation seed 1 + j (j = 0: the mission's own seed 1)
    seed: 1
    radii_m: [10, 1]   # 10 m: the recovery capture radius; 1 m: inside the 2 m x 13 m hole whatever its orientation
