#!/usr/bin/env python3
"""The README's main job from Python: Theseus range (and endurance) against speed through the
water for the five batteries of missions/theseus/endurance_study.yaml, as `simauv endurance`
prints it.  Run from the build tree:

    PYTHONPATH=build/python python3 python/examples/range_table.py [STUDY.yaml]
"""
import math
import os
import sys

import simauv

here = os.path.dirname(os.path.abspath(__file__))
study = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "missions", "theseus",
                                                           "endurance_study.yaml")
r = simauv.endurance(study)
c = r.cases
speed_key = "stw_mps"
# The sweep's series: those flown at several speeds (the explicit cases are single points).
speeds_of = {}
for k, sr in enumerate(c["series"]):
    speeds_of.setdefault(sr, set()).add(round(c[speed_key][k], 3))
series = [sr for sr in dict.fromkeys(c["series"]) if len(speeds_of[sr]) >= 3]
table = {}
for k, status in enumerate(c["status"]):
    u = c[speed_key][k]
    if status != "ok" or c["series"][k] not in series or not math.isfinite(u):
        continue
    table.setdefault(round(u, 3), {})[c["series"][k]] = (c["range_km"][k], c["endurance_h"][k])

print("range km (endurance h) against speed through the water:")
print(f"{'m/s':>6}" + "".join(f"{s[:20]:>22}" for s in series))
for u in sorted(table):
    cells = "".join(f"{'%.0f (%.1f)' % table[u][s] if s in table[u] else '-':>22}" for s in series)
    print(f"{u:6.2f}{cells}")
dp = r.summary.design_point
print(f"design point: {dp.stw_mps:.2f} m/s, {dp.range_km:.0f} km")
q = r.summary.quick_vs_full
print(f"quick model against the full simulation: {q.get('confirmed', '?')} case(s) confirmed, largest range "
      f"difference {q.get('max_abs_range_difference_pct', float('nan')):.2f} %")
