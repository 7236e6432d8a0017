# REMUS 100 transit in still water: how far on one charge, and at what speed?
# Battery and hotel load from data/vehicles/remus100/power.yaml (1 kWh brochure figure,
# 30 W hotel sized to the brochure's 22 h at 1.5 m/s).
name: REMUS 100 transit, still water
vehicle: remus100
objective: max_range
stw_mps: {min: 0.5, max: 2.5}
battery:
  reserve_fraction: 0.1
  model: ideal
route:
  legs:
    - name: transit
      depth_m: 20
