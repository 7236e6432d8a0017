"""simauv from Python: the vehicle and its named quantities, trim, missions as NumPy
columns, the speed-schedule optimiser, the identifier and endurance studies.

    import simauv
    v = simauv.Vehicle("theseus")            # a built-in name or a vehicle folder
    v.get("cg_x"); v.set("cg_x", 0.004)      # quantities by name, in their file units
    t = simauv.trim(v, [1.5, 2.0])           # `simauv trim --json` as objects
    r = simauv.simulate("missions/theseus/table2_dive_climb_2_0.yaml", vehicle=v)
    r.columns["depth_m"]                     # NumPy arrays at full precision

Results are the JSON the commands write (`--json`), as `Result` objects: attribute or key
access, nested.  Bad input raises simauv.InputError (a ValueError) with .file, .line, .key,
.value and .expected; a solver that fails raises simauv.NumericalFailure.
"""
import os as _os

from ._simauv import (InputError, IoError, NumericalFailure, Vehicle, builtin_vehicles)
from . import _simauv

__all__ = ["Vehicle", "InputError", "NumericalFailure", "IoError", "Result", "builtin_vehicles",
           "trim", "simulate", "optimize", "identify", "endurance"]


class Result(dict):
    """A result as the I/O layer writes it: a dict whose keys are also attributes."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):
        return list(self.keys()) + list(super().__dir__())


def _wrap(x):
    if isinstance(x, dict) and not isinstance(x, Result):
        return Result({k: _wrap(v) for k, v in x.items()})
    if isinstance(x, list):
        return [_wrap(v) for v in x]
    return x


def trim(vehicle, stw_mps, depth_m=50.0, mode=1, water_density_kgpm3=1025.0):
    """Steady, straight, level flight at each speed through the water (m/s)."""
    if isinstance(stw_mps, (int, float)):
        stw_mps = [float(stw_mps)]
    return _wrap(_simauv.trim(vehicle, [float(s) for s in stw_mps], depth_m, mode, water_density_kgpm3))


def simulate(mission, vehicle=None):
    """Flies a mission file; `vehicle` (a Vehicle) replaces the mission's own.  Returns
    Result(summary=..., columns={name: numpy array})."""
    r = _simauv.simulate(_os.fspath(mission), vehicle)
    return Result(summary=_wrap(r["summary"]), columns=dict(r["columns"]))


def optimize(problem, solver="ipopt", nodes=0, fly=False):
    """The speed schedule of a problem file (`simauv optimize --json`)."""
    return _wrap(_simauv.optimize(_os.fspath(problem), solver, nodes, fly))


def endurance(study, out=None, threads=0):
    """An endurance study (written to `out`, a temporary folder by default): Result(summary,
    cases={column: numpy array or list})."""
    import tempfile
    if out is None:
        with tempfile.TemporaryDirectory(prefix="simauv_endurance_") as d:
            r = _simauv.endurance(_os.fspath(study), d, threads)
    else:
        r = _simauv.endurance(_os.fspath(study), _os.fspath(out), threads)
    return Result(summary=_wrap(r["summary"]), cases=dict(r["cases"]))


def identify(vehicle, logs=(), steady="", fit=(), priors=None, log_map="", effects=True, out="", mode=1):
    """Refits `vehicle` from time-series logs (simauv CSV, or any CSV/alog with `log_map`)
    and/or a steady-run table; `priors` maps a fitted name to (mean, sigma) in file units."""
    return _wrap(_simauv.identify(vehicle, [_os.fspath(f) for f in logs], _os.fspath(log_map),
                                  _os.fspath(steady), list(fit), dict(priors or {}), effects,
                                  _os.fspath(out), mode))
