# The 1996 Alert cable lay as a round trip: out about 175 km under the ice from the camp
# near CFS Alert, laying fibre-optic cable, and home again (propulsion.md: about 180 km laid,
# return about 60 h later).  The route and the current are assumptions: a 0.15 m/s current
# setting against the outbound track over the middle 60 km (and so with the vehicle on the
# way home).  Cable payload: the net in-water mass of the cable aboard, taken as 1 kg/km
# (mass.yaml: about 220 kg for the full 220 km load), averaged over each leg as it pays out;
# none on the way home.  Battery and hotel load as data/vehicles/theseus/power.yaml says.
name: Alert cable lay, out and home
vehicle: theseus
objective: round_trip
stw_mps: {min: 0.8, max: 2.6}
time_limit_h: 100
battery:
  reserve_fraction: 0.1
  model: ideal
route:
  legs:
    - name: camp to the current
      length_km: 60
      depth_m: 150
      payload_kg: 145
    - name: across the current
      length_km: 60
      current_along_mps: -0.15
      depth_m: 250
      payload_kg: 85
    - name: to the lay end
      length_km: 55
      depth_m: 400
      payload_kg: 27
round_trip:
  return_payload_kg: 0
