# Theseus AUV (ISE Research / DREA, 1992-96), reconstructed from Watt et al. (2000) and the
# public facts in shared/reference/propulsion.md s4.  Every number in this folder says where
# it came from; the README's "Theseus" section lists the assumptions together.
name: Theseus
description: "ISE/DREA Arctic cable-laying AUV: 10.5 m x 1.3 m, 119 kN, 5 kW motor, 2 bow planes + 4 X-tail planes, fore and aft variable ballast"
body_origin: "centre of buoyancy of the hull envelope, on the axis, 5.0121 m aft of the nose tip (geometry.yaml)"
