# REMUS 100 (Hydroid, now Kongsberg), the vehicle of Prestero (2001, MIT/WHOI MS thesis),
# whose hydrodynamic model the public simulators copy.  Hull, derivatives, fins and mass
# are Prestero's (shared/reference/hydrodynamics.md s3); the propeller, motor, battery and
# hotel load are not in the thesis and are sized from public figures (Hydroid brochure:
# about 1 kWh Li-ion, 22 h at 3 kn) as the notes of propulsion.yaml and power.yaml explain.
# The brochure's 37 kg and 1.6 m are the later, longer vehicle; this folder is Prestero's
# 1.33 m, 30.5 kg configuration so that every term belongs to one vehicle.
name: REMUS 100
description: "Hydroid REMUS 100 as modelled by Prestero (2001): 1.33 m x 0.191 m Myring hull, 30.5 kg, 4 cruciform tail fins (rudder pair, stern-plane pair), one propeller, no variable ballast"
body_origin: "centre of buoyancy on the hull axis, 0.610 m aft of the nose tip, as in Prestero's body-fixed coordinates (geometry.yaml)"
