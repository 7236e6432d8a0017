# Theseus transit that starts with a following current: 120 km with 0.4 m/s behind it,
# then open water with no current, as far as the battery allows.
name: Theseus transit, following current on the first leg
vehicle: theseus
objective: max_range
stw_mps: {min: 0.8, max: 2.6}
battery:
  reserve_fraction: 0.1
  model: ideal
route:
  legs:
    - name: with the current
      length_km: 120
      current_along_mps: 0.4
      depth_m: 100
    - name: open water
      depth_m: 100
