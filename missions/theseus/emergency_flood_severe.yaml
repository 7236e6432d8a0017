# Emergency 4: the payload bay floods at 200 m twice as fast and twice as much as in
# emergency_flood.yaml (1 kg/s, until 300 kg of water is aboard) at 2 m/s.  The leak
# detector (control.yaml: 20 kg) starts the reaction: the pumps empty both trim tanks
# (250 kg, 1.0 kg/s together: no faster than the flood), the 100 kg drop weight goes, the
# depth set point goes to 0 and the screw stops.  Net: 350 kg of buoyancy regained against
# 300 kg flooded, 50 kg to float with.
name: emergency_flood_severe
description: "severe flooding at 200 m (1 kg/s to 300 kg), blow and drop weight, surface"
vehicle: theseus
start: {north_m: 0, east_m: 0, depth_m: 200, heading_deg: 0, stw_mps: 2.0}
navigation:
  mode: pilot
  schedule:
    - {t_s: 0, depth_m: 200, heading_deg: 0, sog_mps: 2.0}
faults:
  - {at_s: 60, kind: flood, rate_kg_per_s: 1.0, until_kg: 300, position_m: [0.5, 0, 0]}
# Flown to the end: 1800 s, by when the vehicle floats at rest (README.md, "Emergencies").
output: {interval_s: 1}
stop: {max_time_s: 1800, max_depth_m: 1200}
