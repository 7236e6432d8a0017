# Emergency 2: the payload bay floods at 200 m (0.5 kg/s, until 150 kg of water is aboard) at
# 2 m/s.  The leak detector (control.yaml: 20 kg) starts the reaction: the pumps empty both
# trim tanks (250 kg), the 100 kg drop weight goes, the depth set point goes to 0 and the
# screw stops.  Net: 350 kg of buoyancy regained against 150 kg flooded.  (A 1 kg/s flood to
# 300 kg leaves 50 kg of buoyancy: emergency_flood_severe.yaml.)
name: emergency_flood
description: "flooding at 200 m, blow and drop weight, surface"
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 200, heading_deg: 0, stw_mps: 2.0}
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 200, heading_deg: 0, sog_mps: 2.0}
faults:
  - {at_s: 60, kind: flood, rate_kg_per_s: 0.5, until_kg: 150, position_m: [0.5, 0, 0]}
# Flown to the end: 1800 s, by when the vehicle floats at rest (README.md, "Emergencies").
output: {interval_s: 1}
stop: {max_time_s: 1800, max_depth_m: 1200}
