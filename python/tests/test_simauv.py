"""The Python module against independent figures: the paper's Table 1, a search over trim,
the integral of the logged speed, the vehicle files' own text, and the command's output."""
import json
import math
import os
import re
import subprocess
import tempfile
import unittest

import numpy as np

import simauv

SRC = os.environ.get("SIMAUV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
MISSIONS = os.path.join(SRC, "missions", "theseus")
DATA = os.path.join(SRC, "data")


def row_speed(row):
    return row.get("stw_mps", row.get("speed_mps"))


class VehicleTest(unittest.TestCase):
    def test_quantities_read_as_the_file_writes_them(self):
        v = simauv.Vehicle("theseus")
        self.assertEqual(v.name, "Theseus")
        text = open(os.path.join(DATA, "vehicles", "theseus", "propulsion.yaml")).read()
        pd = float(re.search(r"pitch_ratio:\s*\{value:\s*([0-9.eE+-]+)", text).group(1))
        self.assertAlmostEqual(v.get("pitch_ratio"), pd, places=12)
        self.assertIn("cg_x", v.quantities())
        self.assertIn("control.pitch_correction_deg", v.quantities())
        v.set("cg_x", 0.004)
        self.assertAlmostEqual(v.get("cg_x"), 0.004, places=15)

    def test_bad_input_raises_with_file_line_and_key(self):
        v = simauv.Vehicle("theseus")
        with self.assertRaises(simauv.InputError) as e:
            v.set("pitch_ratio", 9.0)
        self.assertEqual(e.exception.file, "propulsion.yaml")
        self.assertEqual(e.exception.key, "propeller.pitch_ratio")
        self.assertIn("9", e.exception.value)
        with self.assertRaises(simauv.InputError):
            v.get("no_such_quantity")
        with self.assertRaises(simauv.InputError) as e:
            simauv.Vehicle("no_such_vehicle")
        self.assertIn("no_such_vehicle", str(e.exception))
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "m.yaml")
            text = open(os.path.join(MISSIONS, "level_1p5.yaml")).read()
            with open(bad, "w") as f:
                f.write(text.replace("vehicle: theseus", "vehicle: " + os.path.join(DATA, "vehicles", "theseus"))
                        .replace("max_time_s: 1500", "max_time_s: banana"))
            with self.assertRaises(simauv.InputError) as e:
                simauv.simulate(bad)
            self.assertEqual(e.exception.file, bad)
            self.assertGreater(e.exception.line, 0)
            self.assertEqual(e.exception.key, "stop.max_time_s")


class TrimTest(unittest.TestCase):
    def test_table1_rpm_inside_its_one_sigma_band(self):
        # The paper's Table 1: 173.9 and 230.2 rpm (sigma 2.1) at 1.534 and 2.064 m/s.
        t = simauv.trim(simauv.Vehicle("theseus"), [1.534, 2.064])
        self.assertEqual(len(t.rows), 2)
        self.assertLess(abs(t.rows[0].rpm - 173.9), 2.1)
        self.assertLess(abs(t.rows[1].rpm - 230.2), 2.1)

    def test_a_set_quantity_is_what_trim_flies(self):
        # A 10 mm cg shift moves the trim; setting it back gives the file's trim to the digit.
        v = simauv.Vehicle("theseus")
        base = simauv.trim(v, 1.5).rows[0]
        x = v.get("cg_x")
        v.set("cg_x", x + 0.01)
        moved = simauv.trim(v, 1.5).rows[0]
        self.assertGreater(abs(moved.pitch_deg - base.pitch_deg) + abs(moved.sternplane_deg - base.sternplane_deg), 0.05)
        v.set("cg_x", x)
        self.assertEqual(simauv.trim(v, 1.5).rows[0], base)


class SimulateTest(unittest.TestCase):
    def test_columns_are_arrays_and_distance_is_the_integral_of_speed(self):
        r = simauv.simulate(os.path.join(MISSIONS, "level_1p5.yaml"))
        c = r.columns
        t = c["t_s"]
        self.assertIsInstance(t, np.ndarray)
        self.assertGreater(len(t), 10)
        for name, a in c.items():
            self.assertEqual(len(a), len(t), name)
            self.assertTrue(np.all(np.isfinite(a)), name)
        # Trapezoid of the speed through the water against the mission's own distance.
        integral = float(np.sum(0.5 * (c["stw_mps"][1:] + c["stw_mps"][:-1]) * np.diff(t)))
        self.assertAlmostEqual(integral / c["distance_water_m"][-1], 1.0, delta=0.01)
        self.assertEqual(r.summary.status, "done")

    def test_a_changed_vehicle_flies_differently(self):
        mission = os.path.join(MISSIONS, "level_1p5.yaml")
        v = simauv.Vehicle("theseus")
        base = simauv.simulate(mission, vehicle=v).columns["pitch_deg"][-1]
        v.set("cg_x", v.get("cg_x") + 0.02)
        moved = simauv.simulate(mission, vehicle=v).columns["pitch_deg"][-1]
        self.assertLess(moved, base - 0.1)


class OptimizeTest(unittest.TestCase):
    def test_still_water_optimum_against_a_search_over_trim(self):
        res = simauv.optimize(os.path.join(MISSIONS, "problem_still_water.yaml"))
        self.assertTrue(res.has_answer, res.message)
        u_opt = res.segments[0].stw_mps
        # Most range per joule: the largest u / P_electrical over trims at the route's depth.
        v = simauv.Vehicle("theseus")
        speeds = np.arange(1.80, 2.15, 0.005)
        rows = simauv.trim(v, list(speeds), depth_m=100.0).rows
        best = max(rows, key=lambda r: row_speed(r) / r.electrical_power_W)
        self.assertLess(abs(u_opt - row_speed(best)), 0.01)
        usable_J = 0.9 * 250 * 3.6e6  # the problem's 250 kWh with its 10 % reserve
        range_trim = usable_J / best.electrical_power_W * row_speed(best)
        self.assertAlmostEqual(res.range_m / range_trim, 1.0, delta=2e-3)


class IdentifyTest(unittest.TestCase):
    def test_same_answer_as_the_command(self):
        steady = os.path.join(DATA, "trials", "theseus_table1.csv")
        py = simauv.identify(simauv.Vehicle("theseus"), steady=steady, fit=["cg_x"], effects=False)
        exe = os.environ.get("SIMAUV_EXE")
        fitted = {p.name: p for p in py.fitted}
        self.assertIn("cg_x", fitted)
        self.assertGreater(fitted["cg_x"].sigma, 0)
        if exe:
            with tempfile.TemporaryDirectory() as d:
                out = subprocess.run([exe, "identify", "--steady", steady, "--fit", "cg_x", "--no-effects",
                                      "--json", "--out", d], capture_output=True, text=True, check=True)
            cli = {p["name"]: p for p in json.loads(out.stdout)["fitted"]}
            self.assertAlmostEqual(fitted["cg_x"].value, cli["cg_x"]["value"], places=12)


class EnduranceTest(unittest.TestCase):
    def test_quick_range_is_the_trim_power_over_the_usable_energy(self):
        with tempfile.TemporaryDirectory() as d:
            study = os.path.join(d, "s.yaml")
            with open(study, "w") as f:
                f.write("name: two speeds\nvehicle: theseus\nroute_length_km: 100\n"
                        "sweep:\n  capacity_kWh: [200]\n  stw_mps: [1.5, 2.0]\n")
            r = simauv.endurance(study)
        c = r.cases
        self.assertEqual(len(c["range_km"]), 2)
        rows = simauv.trim(simauv.Vehicle("theseus"), list(c["stw_mps"]), depth_m=float(c["depth_m"][0])).rows
        for k, row in enumerate(rows):
            expected_km = c["usable_kWh"][k] * 3.6e6 / row.electrical_power_W * row_speed(row) / 1000
            self.assertAlmostEqual(c["range_km"][k] / expected_km, 1.0, delta=0.01)


if __name__ == "__main__":
    unittest.main()
