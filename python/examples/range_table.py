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
series = []
for s in c["series"]:
    if s not in series:
        series.append(s)
# The sweep's cases: one per (speed, series); the explicit cases (optimal, schedule) are
# listed after the table.
table = {}
for k, status in enumerate(c["status"]):
    u = c[speed_key][k]
    if status != "ok" or not math.isfinite(u) or c["label"][k].startswith(("design point", "250 kWh at", "250 kWh, opt")):
        continue
    table.setdefault(round(u, 3), {})[c["series"][k]] = (c["range_km"][k], c["endurance_h"][k])

print("range km (endurance h) against speed through the water:")
print(f"{'m/s':>6}" + "".join(f"{s[:20]:>22}" for s in series))
for u in sorted(table):
    cells = "".join(f"{'%.0f (%.1f)' % table[u][s] if s in table[u] else '-':>22}" for s in series)
    print(f"{u:6.2f}{cells}")
dp = r.summary.get("design_point")
if dp:
    print(f"design point: {dp}")
print(f"{len(c['status'])} cases; quick model against the full simulation: "
      f"{r.summary.get('confirmed', 0)} confirmed, largest range difference "
      f"{100 * r.summary.get('max_abs_range_difference', float('nan')):.2f} %")
