#!/usr/bin/env python3
"""The bad-input suite: every reader and every kind of CLI flag given bad input, through `simauv`.

Usage: bad_input_test.py SIMAUV SOURCE_DIR [--list]
Environment: BAD_INPUT_JOBS (parallel cases), BAD_INPUT_EVERY=K (run every K-th case only: the
sanitizer build sets 3, tests/CMakeLists.txt, for CI's hour; the optimised build runs them all).

Each case writes its files into a fresh folder, runs one command and asserts
  - the exit code (2 for bad input, cli/command.h),
  - that the message names what is wrong: the file and line and key (`FILE:LINE: key 'K'`), or
    the flag, and the value as given,
  - that no output folder (the case's --out) was left behind.
A case is one *kind* of bad input: one defect (a NaN, text for a number, a duplicate key, a
missing file, ...) in one reader's key or one flag.  The count printed at the end is the
README's "kinds of bad input tried".

Cases in KNOWN_GAPS are inputs that still get through today; they are run and reported as
`GAP` (not failures), and as `GAP CLOSED` once refused, so that a check added elsewhere (the
numeric flag checks of cli/) shows up here: move the case out of KNOWN_GAPS then.
"""
import concurrent.futures
import time
import os
import re
import shutil
import subprocess
import sys
import tempfile

SIMAUV = os.path.abspath(sys.argv[1])
SRC = os.path.abspath(sys.argv[2])
LIST_ONLY = "--list" in sys.argv[3:]
THESEUS = os.path.join(SRC, "data", "vehicles", "theseus")

# Names of cases (see below) that simauv does not refuse yet (issue 14, "Inputs still getting
# through"); the numeric flag checks of cli/ close them.
# Every gap the suite knew of is closed (session 6: the numeric flags are range-checked by
# cli/flag_checks.h, and a failed report removes the folder it made); a new one goes here.
KNOWN_GAPS = set()

CASES = []


def case(name, argv, files=None, code=2, expect=(), out=True, copy_vehicle=None):
    """A case: argv may use {D} for its folder; files maps a name in {D} to its text (bytes ok);
    expect are substrings of the output ({D} expanded); out: the command was given --out {D}/out
    and must not have made it; copy_vehicle: a vehicle folder copied to {D}/veh first, with its
    files then edited by `files` (name -> function(text) -> text)."""
    CASES.append(dict(name=name, argv=argv, files=files or {}, code=code, expect=list(expect), out=out,
                      copy_vehicle=copy_vehicle))


# --- Locating a key of block-style YAML, to assert FILE:LINE: key 'K' ----------------------

def key_lines(text):
    """{dotted key path: 1-based line} of a block-style YAML text (lists as key[i])."""
    found, stack, counters = {}, [], {}
    for n, raw in enumerate(text.split("\n"), 1):
        line = re.sub(r"\s+#.*$", "", raw).rstrip()
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        indent = len(line) - len(line.lstrip())
        body = line.strip()
        if body.startswith("- "):
            while stack and stack[-1][0] >= indent:
                stack.pop()
            parent = stack[-1][1] if stack else ""
            i = counters.get(parent, 0)
            counters[parent] = i + 1
            item = f"{parent}[{i}]"
            found[item] = n
            stack.append((indent, item))
            indent += 2
            body = body[2:]
        m = re.match(r"([A-Za-z_][A-Za-z0-9_]*):(.*)$", body)
        if not m:
            continue
        while stack and stack[-1][0] >= indent:
            stack.pop()
        path = (stack[-1][1] + "." if stack else "") + m.group(1)
        found[path] = n
        stack.append((indent, path))
    return found


def set_key(text, path, value):
    """`text` with the value of `path` (a `key: value` line) replaced by `value`."""
    n = key_lines(text)[path]
    lines = text.split("\n")
    lines[n - 1] = re.sub(r"^(\s*(- )?[A-Za-z_][A-Za-z0-9_]*:).*$", lambda m: m.group(1) + " " + value,
                          lines[n - 1])
    return "\n".join(lines)


def drop_key(text, path):
    n = key_lines(text)[path]
    lines = text.split("\n")
    del lines[n - 1]
    return "\n".join(lines)


def rename_key(text, path, new):
    n = key_lines(text)[path]
    lines = text.split("\n")
    old = path.split(".")[-1]
    lines[n - 1] = lines[n - 1].replace(old + ":", new + ":", 1)
    return "\n".join(lines)


def insert_after(text, path, new_line):
    n = key_lines(text)[path]
    lines = text.split("\n")
    indent = len(lines[n - 1]) - len(lines[n - 1].lstrip())
    lines.insert(n, " " * indent + new_line)
    return "\n".join(lines)


# Values that are no number, each a kind: as written in YAML, and as the message shows it.
NOT_A_NUMBER = [
    ("nan", "nan"), (".nan", ".nan"), (".inf", ".inf"), ("-.inf", "-.inf"), ("1e400", "1e400"),
    ("abc", "abc"), ("'5'", ""), ("{value: 5, source: assumption}", ""), ("[1, 2]", ""), ("~", ""),
    ("0x1p3", "0x1p3"), ("5 m", "5 m"),
]

# --- The mission reader (simauv simulate MISSION) -------------------------------------------

MISSION = """name: bad_input
vehicle: theseus
start:
  north_m: 0
  east_m: 0
  depth_m: 5
  heading_deg: 0
  stw_mps: 2.0
environment:
  water_density_kgpm3: 1025
  kinematic_viscosity_m2ps: 1.19e-6
  current:
    north_mps: 0.05
    east_mps: 0
navigation:
  mode: pilot
  schedule:
    - t_s: 0
      depth_m: 5
      heading_deg: 0
      sog_mps: 2.0
    - t_s: 60
      depth_m: 15
ballast:
  - t_s: 0
    fore_kg: 125
    aft_kg: 125
output:
  interval_s: 0.5
stop:
  max_time_s: 120
  max_depth_m: 40
"""

SIM = [SIMAUV, "simulate", "{D}/m.yaml", "--out", "{D}/out"]


def mission_case(name, text, expect, code=2):
    case("mission " + name, SIM, {"m.yaml": text}, code, expect)


def at(text, path, file="m.yaml"):
    return f"{{D}}/{file}:{key_lines(text)[path]}: key '{path}'"


MISSION_NUMBERS = {  # key: (too low, too high)
    "start.north_m": None, "start.depth_m": ("-1", "11001"), "start.heading_deg": ("-361", "361"),
    "start.stw_mps": ("0.01", "11"), "environment.water_density_kgpm3": ("979", "1101"),
    "environment.kinematic_viscosity_m2ps": ("1e-7", "1e-5"),
    "environment.current.north_mps": ("-5.1", "5.1"), "navigation.schedule[0].t_s": None,
    "navigation.schedule[0].depth_m": ("-1", "11001"), "navigation.schedule[0].heading_deg": ("-361", "361"),
    "navigation.schedule[0].sog_mps": ("-0.1", "10.1"), "navigation.schedule[1].depth_m": ("-1", "11001"),
    "ballast[0].fore_kg": ("-1", "1000"), "output.interval_s": ("0", None),
    "stop.max_time_s": ("0", None), "stop.max_depth_m": ("-1", None),
}
for key, bounds in MISSION_NUMBERS.items():
    # Every kind of non-number on two keys (a block and a top-level mapping); the usual three elsewhere.
    values = NOT_A_NUMBER if key in ("start.depth_m", "stop.max_time_s") else [NOT_A_NUMBER[i] for i in (0, 4, 5)]
    for written, shown in values:
        exp = [at(MISSION, key) + (f" = {shown}" if shown else "")]
        if written == "~":
            exp = [at(MISSION, key)]
        mission_case(f"{key} = {written}", set_key(MISSION, key, written), exp)
    for b in bounds or ():
        if b is not None:
            mission_case(f"{key} = {b} (out of range)", set_key(MISSION, key, b), [at(MISSION, key) + f" = {b}"])

mission_case("unknown top-level key", MISSION + "colour: red\n", ["key 'colour' = red: expected one of the known keys"])
mission_case("misspelt key", rename_key(MISSION, "output", "ouput"), ["key 'ouput'", "did you mean 'output'?"])
mission_case("misspelt nested key", rename_key(MISSION, "start.heading_deg", "heading"), ["key 'start.heading_deg' is missing", "is 'heading' on line 7 a misspelling?"])
mission_case("missing required key", drop_key(MISSION, "start.stw_mps"), ["key 'start.stw_mps' is missing"])
mission_case("missing block", MISSION.replace("stop:\n  max_time_s: 120\n  max_depth_m: 40\n", ""),
             ["key 'stop' is missing"])
mission_case("duplicate key", insert_after(MISSION, "start.depth_m", "depth_m: 6"), ["{D}/m.yaml:", "depth_m"])
mission_case("YAML syntax error", MISSION.replace("output:\n  interval_s: 0.5", "output: {interval_s: 0.5"),
             ["{D}/m.yaml:", "expected valid YAML"])
mission_case("tab indentation", MISSION.replace("  depth_m: 5\n  heading", "\tdepth_m: 5\n  heading"),
             ["{D}/m.yaml:"])
mission_case("empty file", "", ["{D}/m.yaml"])
mission_case("only a comment", "# nothing\n", ["{D}/m.yaml"])
mission_case("a list at the root", "- 1\n- 2\n", ["{D}/m.yaml"])
mission_case("a scalar at the root", "42\n", ["{D}/m.yaml"])
mission_case("binary garbage", b"\x00\x01\xff\xfe\x80garbage\x00", ["{D}/m.yaml"])
mission_case("invalid UTF-8 in a value", MISSION.encode().replace(b"name: bad_input", b"name: bad\xc3\x28input"),
             [at(MISSION, "name") + " = bad?(input: expected UTF-8 text"])
mission_case("anchor bomb", "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, "
    f"*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}]\n" for i in range(8)) + MISSION,
    ["{D}/m.yaml"])
mission_case("deep nesting", "name: " + "[" * 20000 + "]" * 20000 + "\n", ["{D}/m.yaml"])
mission_case("old key speed_mps", rename_key(MISSION, "start.stw_mps", "speed_mps"), ["renamed to 'stw_mps'"])
mission_case("old schedule key speed_mps", rename_key(MISSION, "navigation.schedule[0].sog_mps", "speed_mps"),
             ["renamed to 'sog_mps'"])
mission_case("both sog_mps and rpm", insert_after(MISSION, "navigation.schedule[0].sog_mps", "rpm: 200"),
             ["navigation.schedule[0]"])
mission_case("neither sog_mps nor rpm", drop_key(MISSION, "navigation.schedule[0].sog_mps"),
             ["navigation.schedule[0]"])
mission_case("times not increasing", set_key(MISSION, "navigation.schedule[1].t_s", "0"),
             [at(MISSION, "navigation.schedule[1].t_s") + " = 0"])
mission_case("schedule not starting at 0", set_key(MISSION, "navigation.schedule[0].t_s", "5"),
             [at(MISSION, "navigation.schedule[0].t_s") + " = 5"])
mission_case("unknown navigation mode", set_key(MISSION, "navigation.mode", "autopilot"),
             [at(MISSION, "navigation.mode") + " = autopilot"])
mission_case("unknown vehicle", set_key(MISSION, "vehicle", "nautilus"), ["nautilus", "theseus"])
mission_case("unknown controller mode", MISSION.replace("vehicle: theseus\n", "vehicle: theseus\ncontroller:\n  mode: sideways\n"),
             ["key 'controller.mode' = sideways"])
mission_case("tank above capacity", set_key(MISSION, "ballast[0].fore_kg", "400"), [at(MISSION, "ballast[0].fore_kg") + " = 400"])
mission_case("waypoints in pilot mode", MISSION.replace("ballast:", "  waypoints:\n    - {north_m: 1, east_m: 1, depth_m: 5, sog_mps: 2}\nballast:"),
             ["waypoints"])
mission_case("latitude in a local mission", MISSION.replace("    - t_s: 60\n", "    - t_s: 60\n      latitude_deg: 45\n"),
             ["latitude_deg"])
mission_case("start below the stop's max depth", set_key(MISSION, "start.depth_m", "50"),
             [at(MISSION, "stop.max_depth_m") + " = 40: expected a depth below the start's depth_m = 50 m"])
mission_case("start at the stop's max depth", set_key(MISSION, "stop.max_depth_m", "5"),
             [at(MISSION, "stop.max_depth_m") + " = 5: expected a depth below the start's"])
mission_case("schedule past the stop's max depth", set_key(MISSION, "navigation.schedule[1].depth_m", "45"),
             [at(MISSION, "stop.max_depth_m") + " = 40: expected a depth below every depth set point"])
mission_case("schedule entry after the stop time", set_key(MISSION, "stop.max_time_s", "60"),
             [at(MISSION, "stop.max_time_s") + " = 60: expected a time after every schedule entry"])
mission_case("reserve above the start charge", insert_after(MISSION, "stop.max_time_s", "battery_reserve_soc: 1.5"),
             ["key 'stop.battery_reserve_soc' = 1.5"])
mission_case("mission is a folder", "FOLDER", ["{D}/m.yaml", "is actually a directory"])
mission_case("mission does not exist", None, ["{D}/m.yaml"])
# The navigation solution (core/navigation.h): truth or estimated, its seed, aids and recovery.
ESTIMATED = MISSION + "navigation_solution: estimated\n"
mission_case("unknown navigation solution", MISSION + "navigation_solution: guessed\n",
             ["key 'navigation_solution' = guessed: expected truth"])
mission_case("navigation seed on the truth", MISSION + "navigation_seed: 3\n",
             ["key 'navigation_seed' = 3: expected no navigation_seed unless navigation_solution: estimated"])
mission_case("navigation seed not whole", ESTIMATED + "navigation_seed: 1.5\n",
             ["key 'navigation_seed' = 1.5: expected a whole number"])
mission_case("beacon range negative", ESTIMATED + "navigation_aids:\n  beacon: {north_m: 0, east_m: 0, depth_m: 5, range_m: -5}\n",
             ["key 'navigation_aids.beacon.range_m' = -5"])
mission_case("GPS without a GPS in sensors.yaml", ESTIMATED + "navigation_aids:\n  gps: true\n",
             ["key 'navigation_aids.gps' = true: expected false"])
mission_case("recovery capture radius zero", MISSION + "recovery: {north_m: 0, east_m: 0, capture_radius_m: 0}\n",
             ["key 'recovery.capture_radius_m' = 0"])
mission_case("CRLF line ends and a BOM are accepted", "\ufeff" + MISSION.replace("\n", "\r\n"), [], code=0)

# --- The vehicle folder (simauv trim --vehicle FOLDER) ---------------------------------------

TRIM = [SIMAUV, "trim", "--vehicle", "{D}/veh", "--speed", "2"]


def vehicle_case(name, file, edit, expect):
    if file == "control.yaml":  # trim does not read the control computer's file; a mission does
        case("vehicle " + name, [SIMAUV, "simulate", "{D}/m.yaml", "--out", "{D}/out"],
             {file: edit, "../m.yaml": MISSION.replace("vehicle: theseus", "vehicle: veh")}, 2, expect,
             copy_vehicle=THESEUS)
        return
    if file == "sensors.yaml":  # read by a mission flown on the estimated navigation solution
        case("vehicle " + name, [SIMAUV, "simulate", "{D}/m.yaml", "--out", "{D}/out"],
             {file: edit, "../m.yaml": MISSION.replace("vehicle: theseus", "vehicle: veh") +
              "navigation_solution: estimated\n"}, 2, expect, copy_vehicle=THESEUS)
        return
    case("vehicle " + name, TRIM, {file: edit}, 2, expect, out=False, copy_vehicle=THESEUS)


def quantity_value(key, value):
    """An edit of a flow-style quantity line `key: {value: V, ...}`: V replaced."""
    last = key.split(".")[-1]

    def edit(text):
        n = key_lines(text)[key]
        lines = text.split("\n")
        lines[n - 1] = re.sub(r"(value: )(\[[^\]]*\]|[^,}]+)", lambda m: m.group(1) + value, lines[n - 1], count=1)
        assert last in lines[n - 1]
        return "\n".join(lines)
    return edit


def quantity_source(key, source):
    def edit(text):
        n = key_lines(text)[key]
        lines = text.split("\n")
        lines[n - 1] = re.sub(r"source: [a-z]+", source, lines[n - 1], count=1)
        return "\n".join(lines)
    return edit


VEHICLE_KEYS = {  # file: quantity keys (flow style, one line each)
    "propulsion.yaml": ["propeller.diameter_m", "propeller.pitch_ratio", "gearbox.ratio", "motor.torque_max_Nm"],
    "mass.yaml": ["mass_kg", "volume_m3", "cg_m"],
    "power.yaml": [],
    "control.yaml": ["rate_hz", "feedback.rudder"],
    "sensors.yaml": ["depth.noise_m", "dvl.scale_error_pct"],
}
with open(os.path.join(THESEUS, "power.yaml")) as f:
    VEHICLE_KEYS["power.yaml"] = [k for k, n in key_lines(f.read()).items() if "." not in k][:2]
for file, keys in VEHICLE_KEYS.items():
    with open(os.path.join(THESEUS, file)) as f:
        text = f.read()
    for key in keys:
        line = key_lines(text)[key]
        where = f"{{D}}/veh/{file}:{line}: key '{key}"
        for written in (["nan", "abc"] if key != "cg_m" else ["[1, 2]", "nan"]):
            vehicle_case(f"{file} {key} = {written}", file, quantity_value(key, written), [where])
        if key == keys[0]:
            vehicle_case(f"{file} {key} = 1e400", file, quantity_value(key, "1e400"), [where])
            vehicle_case(f"{file} {key} = -1 (out of range)", file, quantity_value(key, "-1"), [where])
            vehicle_case(f"{file} {key}: unknown source", file, quantity_source(key, "source: hearsay"),
                         [where, "hearsay"])
            vehicle_case(f"{file} {key}: no source", file, quantity_source(key, "sauce: paper"), [where])
    vehicle_case(f"{file}: unknown key", file, lambda t: t + "\nwobble: {value: 1, source: assumption}\n",
                 [f"{{D}}/veh/{file}:", "key 'wobble'"])
    vehicle_case(f"{file}: missing", file, None, [f"{{D}}/veh/{file}"])
    vehicle_case(f"{file}: a folder", file, "FOLDER", [f"{{D}}/veh/{file}", "not a folder"])
    vehicle_case(f"{file}: YAML syntax", file, lambda t: t + "\nbroken: {value: [1, 2\n", [f"{{D}}/veh/{file}:"])
    vehicle_case(f"{file}: duplicate key", file,
                 lambda t: t + "\n" + [l for l in t.split("\n") if re.match(r"^[a-z_]+:", l)][0] + "\n",
                 [f"{{D}}/veh/{file}:"])
case("vehicle folder does not exist", TRIM[:3] + ["{D}/nowhere", "--speed", "2"], {}, 2, ["{D}/nowhere"], out=False)
case("vehicle folder is a file", TRIM[:3] + ["{D}/veh.yaml", "--speed", "2"], {"veh.yaml": "x: 1\n"}, 2,
     ["{D}/veh.yaml"], out=False)

# --- The pilot CSV (simauv simulate --pilot FILE) -----------------------------------------

PILOT = [SIMAUV, "simulate", "--vehicle", "theseus", "--pilot", "{D}/p.csv", "--duration", "20", "--out", "{D}/out"]
GOOD_PILOT = "t_s,rpm,sternplane_deg\n0,224,0\n10,224,2\n"
for name, text, expect in [
    ("no t_s column", "time,rpm\n0,224\n", ["{D}/p.csv", "t_s"]),
    ("no rpm column", "t_s,sternplane_deg\n0,1\n", ["{D}/p.csv", "rpm"]),
    ("unknown column", "t_s,rpm,flaps_deg\n0,224,1\n", ["{D}/p.csv", "flaps_deg"]),
    ("text cell", "t_s,rpm\n0,fast\n", ["{D}/p.csv:2", "fast"]),
    ("nan cell", "t_s,rpm\n0,nan\n", ["{D}/p.csv:2", "nan"]),
    ("inf cell", "t_s,rpm\n0,inf\n", ["{D}/p.csv:2", "inf"]),
    ("overflowing cell", "t_s,rpm\n0,1e400\n", ["{D}/p.csv:2", "1e400"]),
    ("empty cell", "t_s,rpm\n0,\n", ["{D}/p.csv:2"]),
    ("short row", "t_s,rpm,sternplane_deg\n0,224\n", ["{D}/p.csv:2"]),
    ("long row", "t_s,rpm\n0,224,3\n", ["{D}/p.csv:2"]),
    ("times decreasing", "t_s,rpm\n0,224\n10,224\n5,224\n", ["{D}/p.csv:4"]),
    ("times not starting at 0", "t_s,rpm\n3,224\n", ["{D}/p.csv:2"]),
    ("negative rpm", "t_s,rpm\n0,-5\n", ["{D}/p.csv:2", "-5"]),
    ("empty file", "", ["{D}/p.csv"]),
    ("header only", "t_s,rpm\n", ["{D}/p.csv"]),
    ("duplicate column", "t_s,rpm,rpm\n0,1,2\n", ["{D}/p.csv:1", "rpm"]),
    ("empty column name", "t_s,,rpm\n0,1,2\n", ["{D}/p.csv:1"]),
    ("binary garbage", b"\x00\xff\xfe\x01,\x02\n", ["{D}/p.csv"]),
    ("semicolon separated", "t_s;rpm\n0;224\n", ["{D}/p.csv"]),
    ("a folder", "FOLDER", ["{D}/p.csv", "not a folder"]),
]:
    case("pilot " + name, PILOT, {"p.csv": text}, 2, expect)
case("pilot does not exist", PILOT, {}, 2, ["p.csv"])
case("pilot BOM and CRLF accepted", PILOT, {"p.csv": "\ufeff" + GOOD_PILOT.replace("\n", "\r\n")}, 0, [], out=False)

# --- Problem files (simauv optimize PROBLEM) ------------------------------------------------

with open(os.path.join(SRC, "missions", "theseus", "problem_still_water.yaml")) as f:
    PROBLEM = f.read().replace("vehicle: theseus", "vehicle: theseus")
OPT = [SIMAUV, "optimize", "{D}/p.yaml", "--nodes", "10", "--out", "{D}/out"]
PROBLEM = re.sub(r"stw_mps: \{min: 0.8, max: 2.6\}", "stw_mps:\n  min: 0.8\n  max: 2.6", PROBLEM)
for key in ["stw_mps.min", "stw_mps.max", "battery.reserve_fraction", "route.legs[0].depth_m"]:
    for written, shown in [NOT_A_NUMBER[i] for i in (0, 4, 5)]:
        case(f"problem {key} = {written}", OPT, {"p.yaml": set_key(PROBLEM, key, written)}, 2,
             [at(PROBLEM, key, "p.yaml") + f" = {shown}"])
    case(f"problem {key} = -5 (out of range)", OPT, {"p.yaml": set_key(PROBLEM, key, "-5")}, 2,
         [at(PROBLEM, key, "p.yaml") + " = -5"])
case("problem min above max", OPT, {"p.yaml": set_key(PROBLEM, "stw_mps.min", "3")}, 2, ["{D}/p.yaml:", "stw_mps"])
case("problem unknown objective", OPT, {"p.yaml": set_key(PROBLEM, "objective", "max_fun")}, 2,
     [at(PROBLEM, "objective", "p.yaml") + " = max_fun"])
case("problem unknown battery model", OPT, {"p.yaml": set_key(PROBLEM, "battery.model", "magic")}, 2,
     [at(PROBLEM, "battery.model", "p.yaml") + " = magic"])
case("problem unknown key", OPT, {"p.yaml": PROBLEM + "extra: 1\n"}, 2, ["{D}/p.yaml:", "key 'extra'"])
case("problem missing route", OPT, {"p.yaml": PROBLEM.split("route:")[0]}, 2, ["{D}/p.yaml", "route"])
case("problem empty", OPT, {"p.yaml": ""}, 2, ["{D}/p.yaml"])
case("problem old key min_ground_speed_mps", OPT, {"p.yaml": PROBLEM + "min_ground_speed_mps: 0.5\n"}, 2,
     ["min_ground_speed_mps", "min_sog_mps"])
case("problem a folder", OPT, {"p.yaml": "FOLDER"}, 2, ["{D}/p.yaml"])

# --- Study files (simauv endurance STUDY) ---------------------------------------------------

with open(os.path.join(SRC, "missions", "theseus", "endurance_study.yaml")) as f:
    STUDY = f.read()
END = [SIMAUV, "endurance", "{D}/s.yaml", "--out", "{D}/out"]
STUDY = STUDY.replace("base:\n  hotel_W: 2000", "base:\n  hotel_W: 2000")
for key in ["route_length_km", "base.hotel_W", "base.current_mps", "base.depth_m"]:
    for written, shown in [NOT_A_NUMBER[i] for i in (0, 4, 5)]:
        case(f"study {key} = {written}", END, {"s.yaml": set_key(STUDY, key, written)}, 2,
             [at(STUDY, key, "s.yaml") + f" = {shown}"])
    case(f"study {key} = -1e9 (out of range)", END, {"s.yaml": set_key(STUDY, key, "-1e9")}, 2,
         [at(STUDY, key, "s.yaml") + " = -1e9"])
case("study unknown quick model", END, {"s.yaml": set_key(STUDY, "quick_model", "guess")}, 2,
     [at(STUDY, "quick_model", "s.yaml") + " = guess"])
case("study unknown key", END, {"s.yaml": STUDY + "extra: 1\n"}, 2, ["{D}/s.yaml:", "key 'extra'"])
case("study old key speed_limits_mps", END,
     {"s.yaml": STUDY.replace("stw_limits_mps:", "speed_limits_mps:")}, 2, ["speed_limits_mps", "stw_limits_mps"])
case("study empty", END, {"s.yaml": ""}, 2, ["{D}/s.yaml"])
case("study a folder", END, {"s.yaml": "FOLDER"}, 2, ["{D}/s.yaml", "is actually a directory"])
case("study YAML syntax", END, {"s.yaml": STUDY + "x: [1, 2\n"}, 2, ["{D}/s.yaml:"])

# --- Trials suite (simauv trials --suite FILE) ----------------------------------------------

with open(os.path.join(SRC, "missions", "theseus", "trials.yaml")) as f:
    SUITE = f.read().replace("../../data/reference/", os.path.join(SRC, "data", "reference") + "/")
SUITE = re.sub(r"mission: ([a-z0-9_]+\.yaml)", lambda m: "mission: " + os.path.join(SRC, "missions", "theseus",
                                                                                     m.group(1)), SUITE)
TRIALS = [SIMAUV, "trials", "--suite", "{D}/t.yaml", "--out", "{D}/out"]
case("trials unknown key", TRIALS, {"t.yaml": SUITE + "extra: 1\n"}, 2, ["{D}/t.yaml:", "key 'extra'"])
case("trials missing table", TRIALS, {"t.yaml": SUITE.replace("theseus_table1.csv", "nothing.csv")}, 2, ["nothing.csv"])
case("trials missing mission", TRIALS, {"t.yaml": SUITE.replace("level_1p5.yaml", "nothing.yaml")}, 2, ["nothing.yaml"])
case("trials max_iterations text", TRIALS, {"t.yaml": set_key(SUITE, "manoeuvre_fit.max_iterations", "many")}, 2,
     [at(SUITE, "manoeuvre_fit.max_iterations", "t.yaml") + " = many"])
case("trials calibration not a bool", TRIALS, {"t.yaml": set_key(SUITE, "level_flight.calibration", "maybe")}, 2,
     [at(SUITE, "level_flight.calibration", "t.yaml") + " = maybe"])
case("trials old key speed_setpoint_mps", TRIALS, {"t.yaml": SUITE.replace("sog_setpoint_mps: 1.5", "speed_setpoint_mps: 1.5")},
     2, ["speed_setpoint_mps", "sog_setpoint_mps"])
case("trials empty", TRIALS, {"t.yaml": ""}, 2, ["{D}/t.yaml"])
case("trials a folder", TRIALS, {"t.yaml": "FOLDER"}, 2, ["{D}/t.yaml"])

# --- Steady-run tables and logs (simauv identify --steady / --log [--log-map]) --------------

ID_STEADY = [SIMAUV, "identify", "--vehicle", "theseus", "--steady", "{D}/s.csv", "--out", "{D}/out"]
with open(os.path.join(SRC, "data", "trials", "theseus_table1.csv")) as f:
    TABLE1 = f.read()
for name, edit, expect in [
    ("missing column", lambda t: t.replace(",rpm,", ",rpms,"), ["{D}/s.csv", "rpm"]),
    ("text cell", lambda t: re.sub(r"\n([0-9.]+),", "\nfast,", t, count=1), ["{D}/s.csv:", "fast"]),
    ("nan cell", lambda t: re.sub(r"\n([0-9.]+),", "\nnan,", t, count=1), ["{D}/s.csv:", "nan"]),
    ("short row", lambda t: t.rstrip("\n").rsplit(",", 1)[0] + "\n", ["{D}/s.csv:"]),
    ("old column speed_mps", lambda t: t.replace(",stw_mps,", ",speed_mps,"), ["speed_mps", "stw_mps"]),
    ("header only", lambda t: "\n".join(l for l in t.split("\n") if l.startswith("#") or l.startswith("sog")) + "\n",
     ["{D}/s.csv"]),
    ("a folder", "FOLDER", ["{D}/s.csv", "not a folder"]),
]:
    case("steady table " + name, ID_STEADY, {"s.csv": edit(TABLE1) if callable(edit) else edit}, 2, expect)
case("steady table BOM accepted", ID_STEADY[:-2] + ["--no-effects", "--out", "{D}/ok"], {"s.csv": "\ufeff" + TABLE1}, 0, [],
     out=False)

ID_LOG = [SIMAUV, "identify", "--vehicle", "theseus", "--log", "{D}/l.csv", "--no-effects", "--out", "{D}/out"]
with open(os.path.join(SRC, "data", "trials", "theseus_clean.csv")) as f:
    LOG = "".join(f.readlines()[:200])
header_line = [l for l in LOG.split("\n") if l and not l.startswith("#")][0]
for name, edit, expect in [
    ("unknown column", lambda t: t.replace(header_line, header_line + ",wobble").replace("\n", ",0\n").replace(
        "#" * 0, ""), ["{D}/l.csv"]),
    ("text cell", lambda t: t.replace("\n" + t.split("\n")[t.split("\n").index(header_line) + 1].split(",")[0] + ",",
                                      "\nnoon,", 1), ["{D}/l.csv:", "noon"]),
    ("no rpm column", lambda t: t.replace(",rpm,", ",rpx,"), ["{D}/l.csv"]),
    ("empty", lambda t: "", ["{D}/l.csv"]),
    ("a folder", "FOLDER", ["{D}/l.csv", "not a folder"]),
]:
    case("trials log " + name, ID_LOG, {"l.csv": edit(LOG) if callable(edit) else edit}, 2, expect)
case("trials log does not exist", ID_LOG, {}, 2, ["l.csv"])

with open(os.path.join(SRC, "data", "trials", "theseus_synthetic.map.yaml")) as f:
    MAP = f.read()
with open(os.path.join(SRC, "data", "trials", "theseus_synthetic.alog")) as f:
    ALOG = "".join(f.readlines()[:3000])
ID_MAP = [SIMAUV, "identify", "--vehicle", "theseus", "--log", "{D}/l.alog", "--log-map", "{D}/m.yaml", "--no-effects",
          "--out", "{D}/out"]
for name, edit, expect in [
    ("unknown unit", lambda t: t.replace("{name: NAV_DEPTH, unit: m}", "{name: NAV_DEPTH, unit: fathoms}"),
     ["{D}/m.yaml:", "fathoms"]),
    ("unit of the wrong kind", lambda t: t.replace("{name: NAV_DEPTH, unit: m}", "{name: NAV_DEPTH, unit: deg}"),
     ["{D}/m.yaml:", "deg"]),
    ("unknown channel", lambda t: t.replace("  depth_m: {name: NAV_DEPTH", "  deep_m: {name: NAV_DEPTH"),
     ["{D}/m.yaml:", "deep_m"]),
    ("unknown format", lambda t: t.replace("format: alog", "format: xlsx"), ["{D}/m.yaml:", "xlsx"]),
    ("grid not a number", lambda t: re.sub(r"grid_s: [0-9.]+", "grid_s: nan", t), ["{D}/m.yaml:", "grid_s"]),
    ("variable never logged", lambda t: t.replace("NAV_DEPTH", "NAV_DEPTH_X"), ["NAV_DEPTH_X"]),
    ("a folder", "FOLDER", ["{D}/m.yaml", "not a folder"]),
]:
    case("mapped log mapping " + name, ID_MAP, {"m.yaml": edit(MAP) if callable(edit) else edit, "l.alog": ALOG}, 2, expect)
alog_lines = ALOG.split("\n")
data_at = [i for i, l in enumerate(alog_lines) if l and not l.startswith("%")][5]
for name, edit, expect in [
    ("value not a number", lambda ls: ls[:data_at] + [re.sub(r"\S+$", "abc", ls[data_at])] + ls[data_at + 1:],
     ["{D}/l.alog:" + str(data_at + 1)]),
    ("line without value", lambda ls: ls[:data_at] + [" ".join(ls[data_at].split()[:2])] + ls[data_at + 1:],
     ["{D}/l.alog:" + str(data_at + 1)]),
    ("time going backwards", lambda ls: ls[:data_at] + [re.sub(r"^\S+", str(float(ls[data_at].split()[0]) - 50),
                                                                  ls[data_at])] + ls[data_at + 1:],
     ["{D}/l.alog:" + str(data_at + 1)]),
    ("empty", lambda ls: [], ["{D}/l.alog"]),
]:
    case("mapped log alog " + name, ID_MAP, {"m.yaml": MAP, "l.alog": "\n".join(edit(alog_lines))}, 2, expect)

# --- Run folders read back (simauv report RUN_DIR) ------------------------------------------

REPORT = [SIMAUV, "report", "{D}/run", "--out", "{D}/out"]
for name, text, expect in [
    ("summary not JSON", "{not json", ["{D}/run/summary.json"]),
    ("summary empty", "", ["{D}/run/summary.json"]),
    ("summary an array", "[1, 2]", ["{D}/run/summary.json"]),
    ("summary unknown kind", '{"kind": "poem"}', ["{D}/run/summary.json", "poem"]),
    ("simulation summary missing keys", '{"kind": "simulation"}', ["{D}/run/summary.json"]),
    ("schedule summary missing keys", '{"kind": "schedule"}', ["{D}/run/summary.json"]),
    ("endurance summary missing keys", '{"kind": "endurance"}', ["{D}/run/summary.json"]),
    ("summary cut short", '{"kind": "simulation", "vehicle": "thes', ["{D}/run/summary.json"]),
]:
    case("report " + name, REPORT, {"run/summary.json": text, "run/timeseries.csv": "t_s,depth_m\n0,1\n"}, 2, expect)
case("report folder without summary", REPORT, {"run/other.txt": "x"}, 2, ["{D}/run"])
case("report folder does not exist", REPORT, {}, 2, ["{D}/run"])

# --- Flags (every kind: numbers, choices, files, combinations) ------------------------------

NUMERIC_FLAGS = [  # (subcommand argv prefix, flag, a value out of its range)
    (["simulate", "--vehicle", "theseus", "--hold-trim"], "--duration", "0"),
    (["simulate", "--vehicle", "theseus", "--hold-trim"], "--interval", "0"),
    (["simulate", "--vehicle", "theseus", "--hold-trim"], "--start-speed", "20"),
    (["simulate", "--vehicle", "theseus", "--hold-trim"], "--depth", "-1"),
    (["simulate", "--vehicle", "theseus", "--hold-trim"], "--mode", "4"),
    (["trim", "--vehicle", "theseus"], "--depth", "20000"),
    (["trim", "--vehicle", "theseus"], "--mode", "0"),
    (["trim", "--vehicle", "theseus"], "--rho", "5"),
    (["derive", "--vehicle", "theseus"], "--speed", "0"),
    (["derive", "--vehicle", "theseus"], "--rho", "2000"),
    (["identify", "--vehicle", "theseus", "--steady", os.path.join(SRC, "data", "trials", "theseus_table1.csv")],
     "--segment-s", "0.5"),
    (["identify", "--vehicle", "theseus", "--steady", os.path.join(SRC, "data", "trials", "theseus_table1.csv")],
     "--rk4-step-s", "100"),
    (["identify", "--vehicle", "theseus", "--make-synthetic", "{D}/syn.csv"], "--duration", "1"),
    (["identify", "--vehicle", "theseus", "--make-synthetic", "{D}/syn.csv"], "--interval", "100"),
    (["optimize", os.path.join(SRC, "missions", "theseus", "problem_still_water.yaml")], "--nodes", "2"),
    (["optimize", os.path.join(SRC, "missions", "theseus", "problem_still_water.yaml")], "--pieces", "0"),
    (["optimize", os.path.join(SRC, "missions", "theseus", "problem_still_water.yaml")], "--max-step-s", "0"),
    (["endurance", os.path.join(SRC, "missions", "theseus", "endurance_study.yaml")], "--threads", "-1"),
    (["report", "{D}"], "--width", "10"),
    (["report", "{D}"], "--height", "99999"),
]
for prefix, flag, out_of_range in NUMERIC_FLAGS:
    sub = prefix[0]
    outs = [] if sub == "trim" else ["--out", "{D}/out"]
    for value in ["nan", "abc", out_of_range]:
        shown = value if value else "(empty)"
        argv = [SIMAUV] + prefix + [flag, value] + outs
        case(f"flag {sub} {flag} {shown}", argv, {}, 2, [flag] + ([value] if value and value != "1e400" else []),
             out=bool(outs))
    case(f"flag {sub} {flag} without its value", [SIMAUV] + prefix + outs + [flag], {}, 2, [flag], out=bool(outs))
for flag in ["--heading", "--current-north", "--current-east"]:
    for value in ["nan", "inf", "1e300"]:
        case(f"flag simulate {flag} {value}", [SIMAUV, "simulate", "--vehicle", "theseus", "--hold-trim", "--duration",
                                                "2", flag, value, "--out", "{D}/out"], {}, 2, [flag, value])
for sub, flag, value in [("optimize", "--solver", "gurobi"), ("optimize", "--scheme", "euler"),
                         ("optimize", "--hessian", "guess")]:
    case(f"flag {sub} {flag} {value} (not a choice)",
         [SIMAUV, sub, os.path.join(SRC, "missions", "theseus", "problem_still_water.yaml"), flag, value, "--out",
          "{D}/out"], {}, 2, [flag, value])
case("flag trim --speed list with text", [SIMAUV, "trim", "--speed", "1.5,fast"], {}, 2, ["--speed", "fast"], out=False)
case("flag trim --speed range with zero step", [SIMAUV, "trim", "--speed", "1:2:0"], {}, 2, ["--speed", "1:2:0"],
     out=False)
case("flag trim --speed nan", [SIMAUV, "trim", "--speed", "nan"], {}, 2, ["--speed", "nan"], out=False)
case("flag trim --speed 0", [SIMAUV, "trim", "--speed", "0"], {}, 2, ["0"], out=False)
case("flag --vehicle unknown name", [SIMAUV, "trim", "--vehicle", "nautilus"], {}, 2, ["--vehicle", "nautilus"], out=False)
case("flag identify --prior malformed", [SIMAUV, "identify", "--vehicle", "theseus", "--steady",
                                         os.path.join(SRC, "data", "trials", "theseus_table1.csv"), "--prior", "Xuu",
                                         "--out", "{D}/out"], {}, 2, ["Xuu"])
case("flag identify --fit unknown name", [SIMAUV, "identify", "--vehicle", "theseus", "--steady",
                                          os.path.join(SRC, "data", "trials", "theseus_table1.csv"), "--fit", "wobble",
                                          "--out", "{D}/out"], {}, 2, ["wobble"])
case("flag identify without data", [SIMAUV, "identify", "--vehicle", "theseus", "--out", "{D}/out"], {}, 2, ["--"])
case("flag simulate --pilot with --hold-trim", [SIMAUV, "simulate", "--vehicle", "theseus", "--hold-trim", "--pilot",
                                                "{D}/p.csv", "--out", "{D}/out"], {"p.csv": GOOD_PILOT}, 2, ["--pilot"])
case("flag simulate mission with --vehicle", [SIMAUV, "simulate", os.path.join(SRC, "missions", "theseus",
                                                                               "level_2p0.yaml"), "--vehicle", "theseus",
                                              "--out", "{D}/out"], {}, 2, ["--vehicle"])
case("flag optimize --fly with --fly-open-loop", [SIMAUV, "optimize", os.path.join(SRC, "missions", "theseus",
                                                                                   "problem_still_water.yaml"), "--fly",
                                                  "--fly-open-loop", "--out", "{D}/out"], {}, 2, ["--fly"])
case("flag unknown flag", [SIMAUV, "trim", "--sped", "2"], {}, 2, ["--sped", "--speed"], out=False)
case("flag unknown top-level flag", [SIMAUV, "--verbose"], {}, 2, ["--verbose"], out=False)
case("unknown subcommand", [SIMAUV, "frobnicate"], {}, 2, ["unknown subcommand 'frobnicate'", "simulate", "trim"],
     out=False)
case("mistyped subcommand", [SIMAUV, "simulat", "x.yaml"], {}, 2, ["unknown subcommand 'simulat'", "simulate"], out=False)
case("no subcommand", [SIMAUV], {}, 2, ["subcommand"], out=False)
case("simulate without a mission", [SIMAUV, "simulate", "--out", "{D}/out"], {}, 2, ["mission"])
case("simulate mission is a folder (flag check)", [SIMAUV, "simulate", "{D}", "--out", "{D}/out"], {}, 2,
     ["directory"])


# --- Running ---------------------------------------------------------------------------------

def run(index, c):
    d = tempfile.mkdtemp(prefix=f"simauv_bad_{index}_")
    start = time.monotonic()
    try:
        problems, output = run_in(d, c)
        c["seconds"] = time.monotonic() - start
        return problems, output
    except Exception as e:  # a broken case is a failure of the suite, reported with the rest
        return [f"the case itself failed: {e!r}"], ""
    finally:
        shutil.rmtree(d, ignore_errors=True)


def run_in(d, c):
    try:
        if c["copy_vehicle"]:
            shutil.copytree(c["copy_vehicle"], os.path.join(d, "veh"))
        for name, content in c["files"].items():
            path = os.path.join(d, "veh" if c["copy_vehicle"] else "", name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            if callable(content):
                with open(path, encoding="utf-8") as f:
                    content = content(f.read())
            if content is None or content == "FOLDER":  # None: no such file; FOLDER: a folder in its place
                if os.path.exists(path):
                    os.remove(path)
                if content == "FOLDER":
                    os.makedirs(path)
                continue
            with open(path, "wb") as f:
                f.write(content if isinstance(content, bytes) else content.encode("utf-8", "surrogateescape"))
        argv = [a.replace("{D}", d) for a in c["argv"]]
        env = dict(os.environ, SIMAUV_DATA_DIR=os.path.join(SRC, "data"))
        # A known gap may run the whole job on its bad value: 10 s is enough to see it is not refused.
        timeout = 10 if c["name"] in KNOWN_GAPS else 300
        p = subprocess.run(argv, capture_output=True, text=True, errors="replace", env=env, timeout=timeout, cwd=d)
        output = p.stdout + p.stderr
        problems = []
        if p.returncode != c["code"]:
            problems.append(f"exit {p.returncode}, expected {c['code']}")
        for e in c["expect"]:
            e = e.replace("{D}", d)
            if e not in output:
                problems.append(f"the message lacks {e!r}")
        if c["out"] and c["code"] != 0 and os.path.exists(os.path.join(d, "out")):
            problems.append("an output folder was left behind: " + " ".join(os.listdir(os.path.join(d, "out"))))
        return problems, output.replace(d, "{D}").strip()
    except subprocess.TimeoutExpired:
        return [f"timed out after {timeout} s"], ""
    finally:
        shutil.rmtree(d, ignore_errors=True)


def main():
    names = [c["name"] for c in CASES]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        print("duplicate case names:", sorted(dup))
        return 1
    if LIST_ONLY:
        print("\n".join(names))
        return 0
    jobs = int(os.environ.get("BAD_INPUT_JOBS", str(max(2, os.cpu_count() or 2))))
    every = os.environ.get("BAD_INPUT_EVERY", "1")
    if not every.isdigit() or int(every) < 1:
        print(f"BAD_INPUT_EVERY={every!r}: expected a whole number >= 1")
        return 2
    every = int(every)
    chosen = [(i, c) for i, c in enumerate(CASES) if i % every == 0]
    failures = gaps = closed = 0
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        results = list(pool.map(lambda ic: run(*ic), chosen))
    for (_, c), (problems, output) in zip(chosen, results):
        gap = c["name"] in KNOWN_GAPS
        if problems and gap:
            gaps += 1
            print(f"GAP: {c['name']}: {'; '.join(problems)}")
        elif problems:
            failures += 1
            print(f"FAIL: {c['name']}: {'; '.join(problems)}\n    output: {output[:600]}")
        elif gap:
            closed += 1
            print(f"GAP CLOSED: {c['name']} (move it out of KNOWN_GAPS)")
        else:
            print(f"PASS: {c['name']}")
    slowest = sorted(CASES, key=lambda c: -c.get("seconds", 0))[:5]
    print("slowest: " + ", ".join(f"{c['name']} {c.get('seconds', 0):.1f} s" for c in slowest))
    refused = len(chosen) - failures - gaps
    subset = f" (one in {every} of {len(CASES)}: BAD_INPUT_EVERY)" if every > 1 else ""
    print(f"bad-input suite: {len(chosen)} kinds of bad input{subset}, {refused} handled as specified, "
          f"{gaps} known gaps, {failures} failures")
    return 1 if failures or closed else 0


if __name__ == "__main__":
    sys.exit(main())
