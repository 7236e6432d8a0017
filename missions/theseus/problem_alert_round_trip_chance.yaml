# Issue 16: the Alert cable lay round trip (problem_alert_round_trip.yaml, unrolled out and
# home) flown as fast as it can be while keeping the 10 % reserve with 95 % probability,
# on an aged pack.
# Home: the legs in reverse, the current (the same water) now with the vehicle, no cable.
# The spreads are assumptions for the example: capacity 3 % (pack tolerance and a cold
# pack's derating), hotel load 10 % (payload duty cycle), currents 0.05 m/s on each leg.
name: Alert cable lay, out and home, fastest with the reserve kept at 95 %
vehicle: theseus
objective: min_time
stw_mps: {min: 0.8, max: 2.6}
time_limit_h: 100
battery:
  capacity_kWh: 200    # assumption: the 250 kWh pack aged to 80 % health, so that energy, not
                       # the 2.6 m/s limit, binds (the new pack does the trip at 2.6 m/s with 58 kWh spare)
  reserve_fraction: 0.1
  model: ideal
route:
  legs:
    - {name: camp to the current, length_km: 60, depth_m: 150, payload_kg: 145}
    - {name: across the current, length_km: 60, current_along_mps: -0.15, depth_m: 250, payload_kg: 85}
    - {name: to the lay end, length_km: 55, depth_m: 400, payload_kg: 27}
    - {name: back to the current, length_km: 55, depth_m: 400, payload_kg: 0}
    - {name: home across the current, length_km: 60, current_along_mps: 0.15, depth_m: 250, payload_kg: 0}
    - {name: home to the camp, length_km: 60, depth_m: 150, payload_kg: 0}
chance: {probability: 0.95, samples: 2000, seed: 16, capacity_sd: 0.03, hotel_cv: 0.10, current_sd_mps: 0.05}
# With --fly, add full_samples: N to fly N of the check's worlds closed loop (about 2 s of CPU each).
