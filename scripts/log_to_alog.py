#!/usr/bin/env python3
"""Converts a simauv time-series log (CSV) into a MOOS-IvP alog, the way a research AUV's
log would carry it, so that the mapped-log reader (missions/mapped_log.h) is exercised on
the real format: one line per published variable (TIME VARIABLE SOURCE VALUE), each source
at its own rate and on its own clock, angles in radians where MOOS apps publish them so,
speed through the water in knots, position as latitude/longitude, fin angles in the
opposite sign convention, a few NaN samples, and the runs as stretches separated by a gap.

The mapping file that reads it back is written beside it (--map).  Standard library only.

  python3 scripts/log_to_alog.py data/trials/theseus_synthetic.csv out.alog --map out.map.yaml
"""
import argparse
import csv
import math
import os
import sys

# WGS84, for the tangent-plane offsets of the position fixes.
A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)


def radii(lat_deg):
    """Meridian and prime-vertical radii of curvature at a latitude (m)."""
    s = math.sin(math.radians(lat_deg))
    w = math.sqrt(1 - E2 * s * s)
    return A * (1 - E2) / w**3, A / w


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("log", help="simauv log CSV (identify --make-synthetic or simulate's timeseries.csv)")
    p.add_argument("alog", help="alog to write")
    p.add_argument("--map", required=True, help="mapping YAML to write")
    p.add_argument("--origin", default="44.0,-68.0", help="latitude,longitude of north=east=0 (deg)")
    p.add_argument("--gap-s", type=float, default=60.0, help="time between runs in the alog")
    p.add_argument("--encoder-lag-s", type=float, default=0.4,
                   help="the encoder's clock runs this far behind (its stamps are late)")
    args = p.parse_args()
    lat0, lon0 = (float(x) for x in args.origin.split(","))
    m_rad, n_rad = radii(lat0)

    rows, header = [], None
    with open(args.log, newline="") as f:
        for rec in csv.reader(line for line in f if not line.startswith("#")):
            if header is None:
                header = [h.strip() for h in rec]
                continue
            rows.append({h: float(v) for h, v in zip(header, rec)})
    if not rows:
        sys.exit(f"{args.log}: no rows")
    planes = [h[:-4] for h in header if h.endswith("_deg") and h[:-4] not in
              ("roll", "pitch", "heading", "rudder", "sternplane", "bowplane", "roll_cmd")]
    if "run" not in header:
        for r in rows:
            r["run"] = 1

    # Each run starts args.gap_s after the previous one ended, on the same sample phase.
    lines = []
    offset, last_end, last_run = 0.0, None, None
    dt = rows[1]["t_s"] - rows[0]["t_s"] if len(rows) > 1 else 1.0
    k = 0
    for r in rows:
        if r["run"] != last_run:
            if last_end is not None:
                offset = math.ceil((last_end + args.gap_s) / dt) * dt - r["t_s"]
            last_run = r["run"]
        t = r["t_s"] + offset
        last_end = t
        k += 1

        def pub(var, src, value, stamp=t):
            lines.append((stamp, var, src, value))

        north, east = r["north_m"], r["east_m"]
        pub("NAV_LAT", "pNav", f"{lat0 + math.degrees(north / m_rad):.10f}")
        pub("NAV_LONG", "pNav", f"{lon0 + math.degrees(east / (n_rad * math.cos(math.radians(lat0)))):.10f}")
        # A depth sensor dropout now and then: MOOS apps publish nan.
        pub("NAV_DEPTH", "iPressure", "nan" if k % 97 == 0 else f"{r['depth_m']:.4f}")
        pub("NAV_ROLL", "iAHRS", f"{math.radians(r['roll_deg']):.7f}")
        pub("NAV_PITCH", "iAHRS", f"{math.radians(r['pitch_deg']):.7f}")
        pub("NAV_HEADING", "iAHRS", f"{r['heading_deg']:.4f}")
        for c, var in (("p_dps", "AHRS_P"), ("q_dps", "AHRS_Q"), ("r_dps", "AHRS_R")):
            pub(var, "iAHRS", f"{math.radians(r[c]):.7f}")
        # The DVL pings at half the navigation rate.
        if k % 2 == 1:
            for c, var in (("u_mps", "DVL_U"), ("v_mps", "DVL_V"), ("w_mps", "DVL_W")):
                pub(var, "iDVL", f"{r[c]:.4f}")
            pub("DVL_STW_KN", "iDVL", f"{r['stw_mps'] * 3600 / 1852:.5f}")
        pub("NAV_SPEED_OG", "pNav", f"{r['sog_mps']:.4f}")
        pub("PROP_RPM", "iEncoder", f"{r['rpm']:.3f}", stamp=t + args.encoder_lag_s)
        for pl in planes:
            pub(f"FIN_{pl.upper()}", "iFins", f"{-r[pl + '_deg']:.4f}")
        for c in ("fore_kg", "aft_kg"):
            if c in r:
                pub("TANK_" + c[:-3].upper(), "iBallast", f"{r[c]:.3f}")
        if k % 50 == 1:
            pub("IVPHELM_STATE", "pHelmIvP", "DRIVE")
    lines.sort(key=lambda x: x[0])

    with open(args.alog, "w") as f:
        f.write("%" * 60 + "\n")
        f.write(f"%% LOG FILE:       {os.path.basename(args.alog)}\n")
        f.write(f"%% MADE FROM       {os.path.basename(args.log)} by scripts/log_to_alog.py\n")
        f.write("%% LOGSTART        0.0\n")
        f.write("%" * 60 + "\n")
        for t, var, src, val in lines:
            f.write(f"{t:.3f} {var:<15} {src:<10} {val}\n")

    fins = "".join(
        f"  {pl}_deg: {{name: FIN_{pl.upper()}, unit: deg, sign: -1}}\n" for pl in planes)
    tanks = "".join(
        f"  {c}: {{name: TANK_{c[:-3].upper()}, unit: kg}}\n" for c in ("fore_kg", "aft_kg") if c in header)
    with open(args.map, "w") as f:
        f.write(f"""# How simauv reads {os.path.basename(args.alog)} (missions/mapped_log.h; made by scripts/log_to_alog.py).
format: alog
grid_s: {dt:g}            # the fit's grid: the navigation rate
max_gap_s: {max(3 * dt, 1.0):g}          # a longer silence in any channel ends a run
clock_offset_s:
  iEncoder: {-args.encoder_lag_s:g}      # the encoder's stamps are {args.encoder_lag_s:g} s late
origin: {{latitude_deg: {lat0:g}, longitude_deg: {lon0:g}}}
channels:
  latitude_deg: {{name: NAV_LAT, unit: deg}}
  longitude_deg: {{name: NAV_LONG, unit: deg}}
  depth_m: {{name: NAV_DEPTH, unit: m}}
  roll_deg: {{name: NAV_ROLL, unit: rad}}
  pitch_deg: {{name: NAV_PITCH, unit: rad}}
  heading_deg: {{name: NAV_HEADING, unit: deg}}
  p_dps: {{name: AHRS_P, unit: rad/s}}
  q_dps: {{name: AHRS_Q, unit: rad/s}}
  r_dps: {{name: AHRS_R, unit: rad/s}}
  u_mps: {{name: DVL_U, unit: m/s}}
  v_mps: {{name: DVL_V, unit: m/s}}
  w_mps: {{name: DVL_W, unit: m/s}}
  stw_mps: {{name: DVL_STW_KN, unit: knots}}
  sog_mps: {{name: NAV_SPEED_OG, unit: m/s}}
  rpm: {{name: PROP_RPM, unit: rpm}}
{fins}{tanks}""")
    print(f"wrote {args.alog} ({len(lines)} lines) and {args.map}")


if __name__ == "__main__":
    main()
