# Test fixture: a small torpedo-shaped AUV, 2 m long, 0.2 m diameter, cruciform tail.
# Not a real vehicle: plausible numbers for reader tests (tests/missions/vehicle_reader_test.cc).
name: minimal
description: "2 m test torpedo with four cruciform tail planes"
body_origin: "centre of buoyancy, on the hull axis at mid-length"
