# Theseus transit in still water: how far on one charge, and at what speed?
# Battery and hotel load from data/vehicles/theseus/power.yaml (250 kWh, 2 kW: assumptions).
name: Theseus transit, still water
vehicle: theseus
objective: max_range
stw_mps: {min: 0.8, max: 2.6}
battery:
  reserve_fraction: 0.1
  model: ideal
route:
  legs:
    - name: transit
      depth_m: 100
