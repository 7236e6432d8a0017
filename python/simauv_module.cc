// The Python module simauv._simauv (pybind11): the vehicle and its named quantities, trim, a
// mission run as NumPy columns, optimize, identify and endurance.  Results come back as the
// I/O layer writes them (missions/*_io: the same JSON as the commands' --json, parsed into
// Python objects by simauv/__init__.py), the arrays at full precision; errors as exceptions
// carrying file, line and key (python/README.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/quantity_table.h"
#include "core/trim_table.h"
#include "core/units.h"
#include "core/vehicle.h"
#include "endurance/study_report.h"
#include "identify/identification.h"
#include "identify/parameter_registry.h"
#include "missions/control_reader.h"
#include "missions/identification_io.h"
#include "missions/input_error.h"
#include "missions/io_error.h"
#include "missions/log_inputs.h"
#include "missions/mission_result_io.h"
#include "missions/problem_reader.h"
#include "missions/schedule_io.h"
#include "missions/simulation_run.h"
#include "missions/study_io.h"
#include "missions/study_reader.h"
#include "missions/time_series_log.h"
#include "missions/trim_io.h"
#include "missions/vehicle_locator.h"
#include "missions/vehicle_reader.h"
#include "optimize/plan.h"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace simauv {
namespace {

// A numerical failure (a solver or integrator that did not finish), raised as
// simauv.NumericalFailure.
struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A vehicle folder as read, with its control computer (when the folder has control.yaml).
struct PyVehicle {
  fs::path folder;
  Vehicle vehicle;
  std::optional<ControllerGains> gains;

  explicit PyVehicle(const std::string& name_or_folder) {
    std::optional<fs::path> f = FindVehicleFolder(name_or_folder);
    if (!f)
      throw InputError("simauv.Vehicle", 0, "",
          "'" + name_or_folder + "' is neither a folder nor a built-in vehicle", VehicleExpectation());
    folder = *f;
    vehicle = ReadVehicle(folder);
    if (fs::exists(folder / "control.yaml")) gains = ReadControllerGains(folder, vehicle);
  }

  const ControllerGains& Gains() const {
    if (!gains)
      throw InputError(
          (folder / "control.yaml").string(), 0, "", "", "a control.yaml for a closed-loop run");
    return *gains;
  }

  // A quantity-table row by name: the vehicle's quantities, then control.yaml's.
  std::pair<QuantityRow, bool> Row(const std::string& name) const {
    if (std::optional<QuantityRow> r = FindQuantity(name, vehicle)) return {*r, false};
    if (std::optional<QuantityRow> r = FindControlQuantity(name)) return {*r, true};
    throw InputError("simauv.Vehicle", 0, name, "", "a quantity name (simauv.Vehicle.quantities())");
  }

  double Get(const std::string& name) const {
    const auto [row, control] = Row(name);
    return control ? ControlValue(Gains(), row) * row.file_factor : FileValue(vehicle, row);
  }

  void Set(const std::string& name, double value) {
    const auto [row, control] = Row(name);
    if (!std::isfinite(value) || !row.range.Contains(value))
      throw InputError(row.file, 0, row.key, (std::ostringstream() << value).str(),
          row.range.Describe() + (row.unit.empty() ? "" : " " + row.unit) +
              (row.why.empty() ? "" : " (" + row.why + ")"));
    if (control) {
      if (!gains) Gains();
      ControlRef(*gains, row) = value / row.file_factor;
    } else {
      QuantityRef(vehicle, row) = value / row.file_factor;
    }
  }

  std::vector<std::string> Quantities() const {
    std::vector<std::string> names;
    for (const QuantityRow& r : QuantityRows(vehicle)) names.push_back(r.name);
    if (gains)
      for (const QuantityRow& r : ControlQuantityRows()) names.push_back(r.name);
    return names;
  }
};

py::object Json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

py::dict Columns(
    const std::vector<std::string>& names, const std::vector<std::vector<double>>& columns) {
  py::dict d;
  for (std::size_t k = 0; k < names.size(); ++k) {
    py::array_t<double> a(static_cast<py::ssize_t>(columns[k].size()));
    std::copy(columns[k].begin(), columns[k].end(), a.mutable_data());
    d[py::str(names[k])] = a;
  }
  return d;
}

py::dict Trim(const PyVehicle& v, const std::vector<double>& stw_mps, double depth_m, int mode,
    double water_density_kgpm3) {
  if (mode < 1 || mode > 3)
    throw InputError("simauv.trim", 0, "mode", std::to_string(mode), "1, 2 or 3");
  TrimTable t;
  {
    py::gil_scoped_release release;
    t = SolveTrimTable(v.vehicle, stw_mps, depth_m, mode - 1, water_density_kgpm3);
  }
  return Json(TrimTableJson(t));
}

py::dict Simulate(const std::string& mission, const PyVehicle* vehicle) {
  std::optional<MissionRun> run;
  {
    py::gil_scoped_release release;
    run = vehicle ? FlyMissionFile(mission, &vehicle->vehicle, &vehicle->Gains())
                  : FlyMissionFile(mission);
  }
  const TimeSeriesValues ts = TimeSeriesColumnValues(
      run->vehicle, run->mission.spec.environment, run->result, run->frame ? &*run->frame : nullptr);
  py::dict d;
  d["summary"] = Json(SummaryJsonText(*run));
  d["columns"] = Columns(ts.names, ts.columns);
  return d;
}

py::dict Optimize(const std::string& problem, const std::string& solver, int nodes, bool fly) {
  const SpeedProblemFile file = ReadSpeedProblem(problem);
  std::optional<fs::path> folder = FindVehicleFolder(file.vehicle, file.file.parent_path());
  if (!folder) throw InputError(file.file.string(), 0, "vehicle", file.vehicle, VehicleExpectation());
  const Vehicle vehicle = ReadVehicle(*folder);
  optimize::PlanOptions p;
  if (solver != "ipopt" && solver != "nlopt")
    throw InputError("simauv.optimize", 0, "solver", solver, "ipopt or nlopt");
  p.optimize.solver = solver == "nlopt" ? optimize::SolverKind::kNlopt : optimize::SolverKind::kIpopt;
  if (nodes > 0) p.optimize.collocation.nodes = nodes;
  if (fly) {
    p.fly = optimize::FlightCheckChoice::kController;
    p.gains = ReadControllerGains(*folder, vehicle);
  }
  std::optional<optimize::PlanResult> r;
  {
    py::gil_scoped_release release;
    r = optimize::PlanSchedule(vehicle, file.problem, p);
  }
  return Json(ScheduleSummaryJson(MakeScheduleRecord(file, *folder, vehicle.name, p, *r)));
}

py::dict Endurance(const std::string& study, const std::string& out, int threads) {
  const StudyFile sf = ReadStudy(study);
  const Vehicle v = ReadVehicle(sf.vehicle_folder);
  const ControllerGains gains = ReadControllerGains(sf.vehicle_folder, v);
  endurance::RunOptions ro;
  ro.threads = threads;
  std::optional<endurance::StudyReport> report;
  {
    py::gil_scoped_release release;
    report = endurance::RunStudyReport(v, gains, sf.study, ro);
  }
  // Through the one I/O layer: written, and the cases read back as the file has them.
  WriteStudyRun(out, MakeStudyRecord(sf, v, *report));
  const StudyRecord back = ReadStudyRun(out);
  std::vector<std::string> names = {"index", "capacity_kWh", "capacity_fraction", "usable_kWh",
      "hotel_W", "stw_mps", "current_mps", "payload_kg", "depth_m", "rpm", "power_W", "sog_mps",
      "range_km", "endurance_h", "energy_Wh_per_km", "optimal_stw_mps", "optimal_range_km",
      "full_range_km", "range_difference_pct"};
  std::vector<std::vector<double>> cols(names.size());
  py::list label, series, status;
  for (const StudyCaseRow& c : back.case_rows) {
    const double row[] = {static_cast<double>(c.index), c.capacity_kWh, c.capacity_fraction,
        c.usable_kWh, c.hotel_W, c.stw_mps, c.current_mps, c.payload_kg, c.depth_m, c.rpm, c.power_W,
        c.sog_mps, c.range_km, c.endurance_h, c.energy_Wh_per_km, c.optimal_stw_mps, c.optimal_range_km,
        c.full_range_km, c.range_difference_pct};
    for (std::size_t k = 0; k < names.size(); ++k) cols[k].push_back(row[k]);
    label.append(c.label);
    series.append(c.series);
    status.append(c.status);
  }
  py::dict cases = Columns(names, cols);
  cases["label"] = label;
  cases["series"] = series;
  cases["status"] = status;
  py::dict d;
  d["summary"] = Json(StudySummaryJson(back));
  d["cases"] = cases;
  return d;
}

py::dict Identify(const PyVehicle& v, const std::vector<std::string>& logs, const std::string& log_map,
    const std::string& steady, const std::vector<std::string>& fit, const py::dict& priors, bool effects,
    const std::string& out, int mode) {
  if (logs.empty() && steady.empty())
    throw InputError("simauv.identify", 0, "", "no data", "logs=[...] and/or steady=FILE");
  const ControllerGains& gains = v.Gains();
  identify::IdentifyOptions o;
  o.vehicle = v.folder.string();
  o.vehicle_folder = v.folder.string();
  o.logs = logs;
  o.steady = steady;
  for (const std::string& n : fit) {
    try {
      o.defs.push_back(identify::ResolveParameter(n, v.vehicle, gains));
    } catch (const std::invalid_argument& e) {
      throw InputError("simauv.identify", 0, "fit", n, e.what());
    }
    o.fit += (o.fit.empty() ? "" : ",") + n;
  }
  for (const auto& [key, value] : priors) {
    const std::string name = py::str(key);
    const auto ms = value.cast<std::pair<double, double>>();
    bool found = false;
    for (identify::ParameterDef& d : o.defs)
      if (d.name == name) {
        d.prior = identify::Prior{ms.first, ms.second};
        found = true;
      }
    if (!found || !(ms.second > 0))
      throw InputError(
          "simauv.identify", 0, "priors", name, "a name also in fit, with (mean, sigma > 0)");
    o.priors.push_back(name);
  }
  if (!effects) o.effects.max_effects = 0;
  o.mode = mode;
  const std::vector<identify::LoggedRun> runs = ReadLoggedRuns(logs, log_map, v.vehicle, mode);
  const std::vector<identify::SteadyRun> rows = ReadSteadyRows(steady);
  std::optional<identify::Identification> id;
  {
    py::gil_scoped_release release;
    id = identify::Identify(v.vehicle, gains, runs, rows, o);
  }
  if (!out.empty()) WriteIdentification(out, *id, runs);
  if (!id->ok) throw NumericalError(id->failure);
  return Json(IdentificationJson(*id, out));
}

}  // namespace
}  // namespace simauv

PYBIND11_MODULE(_simauv, m) {
  using namespace simauv;
  m.doc() = "simauv: AUV mission and energy toolkit (python/README.md)";
#ifdef SIMAUV_SOURCE_DATA_DIR
  // In the build tree, the built-in vehicles are the source tree's data/ unless the user
  // points SIMAUV_DATA_DIR elsewhere (an installed module sets it in __init__.py).
  setenv("SIMAUV_DATA_DIR", SIMAUV_SOURCE_DATA_DIR, 0);
#endif
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NumericalError> numerical(m, "NumericalFailure", PyExc_RuntimeError);
  static py::exception<IoError> io_error(m, "IoError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("key") = e.key();
      err.attr("value") = e.value();
      err.attr("expected") = e.expected();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const NumericalError& e) {
      numerical(e.what());
    } catch (const IoError& e) {
      io_error(e.what());
    }
  });

  py::class_<PyVehicle>(
      m, "Vehicle", "A vehicle folder (a built-in name or a path) and its control computer")
      .def(py::init<const std::string&>(), py::arg("name_or_folder"))
      .def_property_readonly("name", [](const PyVehicle& v) { return v.vehicle.name; })
      .def_property_readonly("folder", [](const PyVehicle& v) { return v.folder.string(); })
      .def("get", &PyVehicle::Get, py::arg("name"),
          "a quantity's value in its file unit (e.g. cg_x in m)")
      .def("set", &PyVehicle::Set, py::arg("name"), py::arg("value"),
          "sets a quantity in its file unit; refuses a value outside its range")
      .def("quantities", &PyVehicle::Quantities, "every quantity name")
      .def("unit", [](const PyVehicle& v, const std::string& name) { return v.Row(name).first.unit; })
      .def("__repr__", [](const PyVehicle& v) {
        return "<simauv.Vehicle " + v.vehicle.name + " from " + v.folder.string() + ">";
      });

  m.def("builtin_vehicles", &BuiltinVehicleNames);
  m.def("trim", &Trim, py::arg("vehicle"), py::arg("stw_mps"), py::arg("depth_m") = 50.0,
      py::arg("mode") = 1, py::arg("water_density_kgpm3") = kSeaWaterDensityKgpm3,
      "steady level flight at each speed through the water: the `simauv trim --json` result");
  m.def("simulate", &Simulate, py::arg("mission"), py::arg("vehicle") = nullptr,
      "flies a mission file (with `vehicle` in place of its own if given): summary and columns");
  m.def("optimize", &Optimize, py::arg("problem"), py::arg("solver") = "ipopt", py::arg("nodes") = 0,
      py::arg("fly") = false,
      "the speed schedule of a problem file: the `simauv optimize --json` result");
  m.def("endurance", &Endurance, py::arg("study"), py::arg("out"), py::arg("threads") = 0,
      "an endurance study, written to `out` and read back: summary and cases");
  m.def("identify", &Identify, py::arg("vehicle"), py::arg("logs") = std::vector<std::string>{},
      py::arg("log_map") = "", py::arg("steady") = "", py::arg("fit") = std::vector<std::string>{},
      py::arg("priors") = py::dict(), py::arg("effects") = true, py::arg("out") = "",
      py::arg("mode") = 1,
      "refits the vehicle from logs and/or a steady-run table: the `simauv identify --json` result");
}
