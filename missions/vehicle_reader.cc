// Reads a vehicle folder (docs/vehicle_format.md) into a Vehicle; writes hydrodynamics.yaml.
#include "missions/vehicle_reader.h"

#include "core/quantity_table.h"
#include "core/units.h"
#include "missions/output_files.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <vector>

namespace simauv {
namespace {

namespace fs = std::filesystem;
// Inertia files give a few significant digits; asymmetry beyond rounding is a mistake.
constexpr double kInertiaSymmetryTolerance = 1e-9;

constexpr const char* kVehicleFiles =
    "vehicle.yaml, hydrodynamics.yaml, planes.yaml, propulsion.yaml, mass.yaml, power.yaml";

// Opens `name` in `folder`, lets `read` take its keys, checks nothing is left over and
// keeps the provenance.
template <typename ReadFn>
void ReadFile(
    const fs::path& folder, const std::string& name, FolderProvenance* provenance, ReadFn read) {
  MapReader r = OpenYamlMap(folder / name);
  read(r);
  r.Finish();
  if (provenance != nullptr) (*provenance)[name] = r.provenance();
}

// A quantity of the table (core/quantity_table.h): its leaf key, range and expectation
// come from the row of `file` and `key`.
std::string Leaf(const std::string& key) { return key.substr(key.rfind('.') + 1); }

double TableNumber(MapReader& r, const char* file, const char* key) {
  const QuantityRow& q = QuantityAt(file, key);
  return r.Number(Leaf(q.key), q.range, q.why);
}

std::optional<double> TableOptionalNumber(MapReader& r, const char* file, const char* key) {
  const QuantityRow& q = QuantityAt(file, key);
  return r.OptionalNumber(Leaf(q.key), q.range, q.why);
}

std::vector<std::string> HullTermNames() {
  std::vector<std::string> names;
  for (const HullTerm& term : kHullTerms) names.emplace_back(term.name);
  return names;
}

void ReadVehicleYaml(MapReader& r, Vehicle& v) {
  v.name = r.String("name");
  if (v.name.empty()) r.Fail("name", "a non-empty vehicle name");
  r.OptionalString("description");
  r.String("body_origin");
}

void ReadHydrodynamics(MapReader& r, HullT<double>& hull) {
  hull.length_m = r.Number("reference_length_m", Interval::Positive());
  hull.rho_ref_kgpm3 = r.Number("reference_density_kgpm3", Interval::Positive());

  MapReader derivatives = r.Sub("derivatives");
  hull.prime.fill(0.0);
  for (const std::string& name : derivatives.Keys()) {
    const std::optional<int> index = HullTermIndex(name);
    if (!index) {
      const std::string nearest = NearestName(name, HullTermNames());
      derivatives.Fail(name, "a derivative named in core/hull_coefficients.h" +
                                 (nearest.empty() ? std::string(" (Xudot, Zw, Mq, ...)")
                                                  : " (did you mean '" + nearest + "'?)"));
    }
    hull.prime[*index] =
        derivatives.Number(name, QuantityAt("hydrodynamics.yaml", "derivatives.*").range);
  }
  derivatives.Finish();

  MapReader crossflow = r.Table("crossflow");
  hull.station_x_m = crossflow.Column("x_m", Interval::Any(), {}, Order::kStrictlyMonotonic);
  hull.station_diameter_m = crossflow.Column("diameter_m", Interval::NonNegative());
  hull.station_cd = crossflow.Column("cd", Interval::NonNegative());
  crossflow.Finish();

  hull.crossflow_scale = TableOptionalNumber(r, "hydrodynamics.yaml", "crossflow_scale").value_or(1.0);
  hull.friction_area_m2 = TableOptionalNumber(r, "hydrodynamics.yaml", "friction_area_m2").value_or(0.0);
  hull.friction_roughness =
      r.OptionalNumber("friction_roughness", Interval::Closed(0, 0.01),
           "a roughness allowance added to the ITTC-57 C_F (typically 0 to 0.0004)")
          .value_or(0.0);
}

PlaneT<double> ReadPlane(MapReader& p) {
  PlaneT<double> plane;
  plane.name = p.String("name");
  if (plane.name.empty()) p.Fail("name", "a non-empty plane name");
  plane.position_m = p.Vector3("position_m");
  plane.dihedral_rad = p.Number("dihedral_deg", -360, 360) * kRadPerDeg;
  plane.area_m2 = p.Number("area_m2", Interval::Positive());
  plane.lift_slope_per_rad = TableNumber(p, "planes.yaml", "planes[*].lift_slope_per_rad");
  plane.aspect_ratio = p.Number("aspect_ratio", Interval::Positive());
  plane.cd0 = p.Number("cd0", Interval::NonNegative());
  plane.stall_rad = p.Number("stall_deg", Interval::OpenClosed(0, 90)) * kRadPerDeg;
  plane.max_deflection_rad = p.Number("max_deflection_deg", Interval::OpenClosed(0, 90)) * kRadPerDeg;
  plane.max_rate_radps = p.Number("max_rate_degps", Interval::Positive()) * kRadPerDeg;
  plane.natural_frequency_radps = p.Number("natural_frequency_radps", Interval::Positive());
  plane.damping_ratio = p.Number("damping_ratio", Interval::Positive());
  plane.offset_rad =
      TableOptionalNumber(p, "planes.yaml", "planes[*].offset_deg").value_or(0.0) * kRadPerDeg;
  plane.effectiveness = TableOptionalNumber(p, "planes.yaml", "planes[*].effectiveness").value_or(1.0);
  p.Finish();
  return plane;
}

void ReadPlanes(MapReader& r, Vehicle& v) {
  std::vector<MapReader> planes = r.List("planes", 1, kMaxPlanes);
  for (MapReader& p : planes) {
    PlaneT<double> plane = ReadPlane(p);
    for (std::size_t j = 0; j < v.planes.size(); ++j) {
      if (v.planes[j].name == plane.name) {
        p.Fail(
            "name", fmt::format("a name no other plane has (planes[{}] is also '{}')", j, plane.name));
      }
    }
    v.planes.push_back(std::move(plane));
  }

  std::vector<MapReader> modes = r.List("modes", kNumControlModes, kNumControlModes);
  for (int k = 0; k < kNumControlModes; ++k) {
    MapReader& m = modes[k];
    v.mode_names[k] = m.String("name");
    if (v.mode_names[k].empty()) m.Fail("name", "a non-empty mode name");
    for (int j = 0; j < k; ++j) {
      if (v.mode_names[j] == v.mode_names[k]) {
        m.Fail("name",
            fmt::format("a name no other mode has (modes[{}] is also '{}')", j, v.mode_names[k]));
      }
    }
    m.OptionalString("note");
    MapReader mixing = m.Sub("mixing");
    v.mixing[k].setZero();
    for (std::size_t i = 0; i < v.planes.size(); ++i) {
      const std::vector<double> row = mixing.NumberList(v.planes[i].name, kNumVirtualCommands);
      for (int c = 0; c < kNumVirtualCommands; ++c) v.mixing[k](i, c) = row[c];
    }
    mixing.Finish();
    m.Finish();
  }
}

void ReadPropulsion(MapReader& r, PropulsionT<double>& a) {
  MapReader propeller = r.Sub("propeller");
  a.diameter_m = TableNumber(propeller, "propulsion.yaml", "propeller.diameter_m");
  a.blades = propeller.Integer("blades", 2, 7, "Wageningen B-series range");
  a.area_ratio = propeller.Number("area_ratio", 0.30, 1.05, "Wageningen B-series range");
  a.pitch_ratio = TableNumber(propeller, "propulsion.yaml", "propeller.pitch_ratio");
  a.position_m = propeller.Vector3("position_m");
  a.rotation = propeller.Choice("rotation", {"right", "left"}) == 0 ? 1 : -1;
  propeller.Finish();

  MapReader hull = r.Sub("hull_interaction");
  a.wake_fraction = TableNumber(hull, "propulsion.yaml", "hull_interaction.wake_fraction");
  a.thrust_deduction = TableNumber(hull, "propulsion.yaml", "hull_interaction.thrust_deduction");
  a.crossflow_thrust_coeff = hull.Number(
      "crossflow_thrust_coeff", Interval::AtLeast(-1), "the thrust multiplier 1 + k sin^2 stays >= 0");
  hull.Finish();

  MapReader gearbox = r.Sub("gearbox");
  a.gear_ratio = gearbox.Number("ratio", Interval::Positive());
  a.gear_efficiency = gearbox.Number("efficiency", Interval::OpenClosed(0, 1));
  a.shaft_inertia_kgm2 = gearbox.Number("shaft_inertia_kgm2", Interval::Positive());
  gearbox.Finish();

  MapReader motor = r.Sub("motor");
  a.motor_torque_max_Nm = motor.Number("torque_max_Nm", Interval::Positive());
  a.motor_base_speed_rpm = motor.Number("base_speed_rpm", Interval::Positive());
  a.motor_power_max_W = motor.Number("power_max_W", Interval::Positive());
  a.motor_speed_max_rpm = motor.Number(
      "speed_max_rpm", Interval::AtLeast(a.motor_base_speed_rpm), "no less than motor.base_speed_rpm");
  a.motor_efficiency = motor.Number("efficiency", Interval::OpenClosed(0, 1));
  a.rpm_natural_frequency_radps = motor.Number("rpm_natural_frequency_radps", Interval::Positive());
  a.rpm_damping_ratio = motor.Number("rpm_damping_ratio", Interval::Positive());
  motor.Finish();
  a.thrust_factor = TableOptionalNumber(r, "propulsion.yaml", "thrust_factor").value_or(1.0);
  a.torque_factor = TableOptionalNumber(r, "propulsion.yaml", "torque_factor").value_or(1.0);
}

void CheckInertia(const MapReader& r, const Eigen::Matrix3d& inertia) {
  const std::string expected = "a symmetric positive-definite matrix";
  const double tolerance = kInertiaSymmetryTolerance * inertia.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (std::abs(inertia(i, j) - inertia(j, i)) > tolerance) {
        r.Fail("inertia_kgm2", fmt::format("{} (row {} column {} is {} but row {} column {} is {})",
                                   expected, i + 1, j + 1, inertia(i, j), j + 1, i + 1, inertia(j, i)));
      }
    }
  }
  const double smallest =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (!(smallest > 0)) {
    r.Fail("inertia_kgm2", fmt::format("{} (smallest eigenvalue {})", expected, smallest));
  }
}

TankT ReadTank(MapReader& tanks, const std::string& name) {
  MapReader t = tanks.Sub(name);
  TankT tank;
  tank.name = name;
  tank.position_m = t.Vector3("position_m");
  tank.capacity_kg = t.Number("capacity_kg", Interval::Positive());
  tank.fill_rate_kgps = t.Number("fill_rate_kgps", Interval::Positive());
  tank.initial_fill_kg =
      t.Number("initial_fill_kg", 0.0, tank.capacity_kg, "no more than tanks." + name + ".capacity_kg");
  t.Finish();
  return tank;
}

void ReadMass(MapReader& r, MassT<double>& m) {
  m.mass_kg = TableNumber(r, "mass.yaml", "mass_kg");
  m.cg_m = r.Vector3("cg_m");
  m.volume_m3 = TableNumber(r, "mass.yaml", "volume_m3");
  m.volume_loss_m3_per_m = TableOptionalNumber(r, "mass.yaml", "volume_loss_m3_per_m").value_or(0.0);
  m.cb_m = r.Vector3("cb_m");
  m.inertia_cg_kgm2 = r.Matrix3("inertia_kgm2");
  CheckInertia(r, m.inertia_cg_kgm2);

  MapReader tanks = r.Sub("tanks");
  m.fore = ReadTank(tanks, "fore");
  m.aft = ReadTank(tanks, "aft");
  tanks.Finish();

  MapReader payload = r.Sub("payload");
  m.payload_kg = payload.Number("mass_kg", Interval::NonNegative());
  m.payload_position_m = payload.Vector3("position_m");
  payload.Finish();
}

void ReadPower(MapReader& r, PowerT& p) {
  p.battery_capacity_J = r.Number("battery_capacity_kWh", Interval::Positive()) * kJPerKWh;
  p.initial_soc = r.Number("initial_soc", 0.0, 1.0, "state of charge");
  p.hotel_W = r.Number("hotel_W", Interval::NonNegative());
  p.drive_efficiency = r.Number("drive_efficiency", Interval::OpenClosed(0, 1));
  p.distribution_efficiency = r.Number("distribution_efficiency", Interval::OpenClosed(0, 1));
}

// --- Writing ---------------------------------------------------------------------------

// A YAML double-quoted scalar.
std::string Quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\x{:02x}", static_cast<unsigned>(c));
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string NumberText(double x) { return fmt::format("{}", x); }

std::string ListText(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + NumberText(values[i]);
  return s + "]";
}

std::string QuantityText(double value, Source source, std::string_view note) {
  return fmt::format(
      "{{value: {}, source: {}, note: {}}}", NumberText(value), SourceName(source), Quoted(note));
}

std::string NoteOr(
    const std::map<std::string, std::string>& notes, const std::string& key, std::string_view fallback) {
  const auto it = notes.find(key);
  return it != notes.end() ? it->second : std::string(fallback);
}

void CheckWritable(const HullT<double>& hull, const fs::path& file) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument(
        fmt::format("WriteHydrodynamicsYaml({}): {}; the file would not read back", file.string(), why));
  };
  if (!(std::isfinite(hull.length_m) && hull.length_m > 0)) {
    fail(fmt::format("length_m = {} is not a positive number", hull.length_m));
  }
  if (!(std::isfinite(hull.rho_ref_kgpm3) && hull.rho_ref_kgpm3 > 0)) {
    fail(fmt::format("rho_ref_kgpm3 = {} is not a positive number", hull.rho_ref_kgpm3));
  }
  for (int i = 0; i < kNumHullTerms; ++i) {
    if (!std::isfinite(hull.prime[i])) {
      fail(fmt::format("{} = {} is not finite", kHullTerms[i].name, hull.prime[i]));
    }
  }
  if (!(std::isfinite(hull.crossflow_scale) && hull.crossflow_scale > 0)) {
    fail(fmt::format("crossflow_scale = {} is not a positive number", hull.crossflow_scale));
  }
  if (!(std::isfinite(hull.friction_area_m2) && hull.friction_area_m2 >= 0)) {
    fail(fmt::format("friction_area_m2 = {} is not a number >= 0", hull.friction_area_m2));
  }
  if (!(std::isfinite(hull.friction_roughness) && hull.friction_roughness >= 0 &&
          hull.friction_roughness <= 0.01)) {
    fail(fmt::format("friction_roughness = {} is not in [0, 0.01]", hull.friction_roughness));
  }
  const std::size_t n = hull.station_x_m.size();
  if (n < 2 || hull.station_diameter_m.size() != n || hull.station_cd.size() != n) {
    fail(
        fmt::format("stations need at least 2 and equal counts of x, diameter and cd "
                    "(found {}, {}, {})",
            n, hull.station_diameter_m.size(), hull.station_cd.size()));
  }
  const bool increasing = hull.station_x_m[1] > hull.station_x_m[0];
  for (std::size_t i = 0; i < n; ++i) {
    const double x = hull.station_x_m[i];
    if (!std::isfinite(x) ||
        (i > 0 && (increasing ? x <= hull.station_x_m[i - 1] : x >= hull.station_x_m[i - 1]))) {
      fail(fmt::format("station_x_m[{}] = {} breaks the strictly monotonic order", i, x));
    }
    if (!(std::isfinite(hull.station_diameter_m[i]) && hull.station_diameter_m[i] >= 0)) {
      fail(fmt::format("station_diameter_m[{}] = {} is not >= 0", i, hull.station_diameter_m[i]));
    }
    if (!(std::isfinite(hull.station_cd[i]) && hull.station_cd[i] >= 0)) {
      fail(fmt::format("station_cd[{}] = {} is not >= 0", i, hull.station_cd[i]));
    }
  }
}

std::string HydrodynamicsText(
    const HullT<double>& hull, const std::map<std::string, std::string>& notes) {
  std::string s = "# Bare-hull hydrodynamics written by simauv; format: docs/vehicle_format.md\n";
  s += "reference_length_m: " +
       QuantityText(hull.length_m, Source::kDerived,
           NoteOr(notes, "reference_length_m",
               "reference length of the hull the derivatives were made for")) +
       "\n";
  s += "reference_density_kgpm3: " +
       QuantityText(hull.rho_ref_kgpm3, Source::kAssumption,
           NoteOr(notes, "reference_density_kgpm3", "density the prime derivatives were made with")) +
       "\n";
  s += "derivatives:";
  bool any = false;
  for (int i = 0; i < kNumHullTerms; ++i) {
    const std::string name(kHullTerms[i].name);
    const auto note = notes.find(name);
    if (hull.prime[i] == 0.0 && note == notes.end()) continue;
    s += "\n  " + name + ": " +
         (note != notes.end() ? QuantityText(hull.prime[i], Source::kEmpirical, note->second)
                              : QuantityText(hull.prime[i], Source::kAssumption, "no method recorded"));
    any = true;
  }
  s += any ? "\n" : " {}\n";
  s += "crossflow:\n";
  s += "  source: empirical\n";
  s += "  note: " + Quoted(NoteOr(notes, "crossflow", "crossflow drag stations")) + "\n";
  s += "  x_m: " + ListText(hull.station_x_m) + "\n";
  s += "  diameter_m: " + ListText(hull.station_diameter_m) + "\n";
  s += "  cd: " + ListText(hull.station_cd) + "\n";
  if (hull.friction_area_m2 != 0.0) {
    s += "friction_area_m2: " +
         QuantityText(hull.friction_area_m2, Source::kEmpirical,
             NoteOr(notes, "friction_area_m2", "form factor x wetted area of the friction drag")) +
         "\n";
    s += "friction_roughness: " +
         QuantityText(hull.friction_roughness, Source::kAssumption,
             NoteOr(notes, "friction_roughness", "roughness allowance added to the ITTC-57 C_F")) +
         "\n";
  }
  if (hull.crossflow_scale != 1.0) {
    s += "crossflow_scale: " +
         QuantityText(hull.crossflow_scale, Source::kCalibration,
             NoteOr(notes, "crossflow_scale", "crossflow integral multiplier")) +
         "\n";
  }
  return s;
}

// Writes to a temporary file beside `file`, then renames it over `file`.
void WriteAtomically(const fs::path& file, const std::string& text) {
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::random_device random;
  const fs::path temp = folder / fmt::format(".{}.{:08x}.tmp", file.filename().string(), random());
  const auto fail = [&](const std::string& why) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error(fmt::format("{}: cannot write: {}", file.string(), why));
  };
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) fail(fmt::format("cannot create {} ({})", temp.string(), std::strerror(errno)));
    out << text;
    out.close();
    if (!out) fail(fmt::format("writing {} failed ({})", temp.string(), std::strerror(errno)));
  }
  std::error_code error;
  fs::rename(temp, file, error);
  if (error) fail(fmt::format("renaming {} failed ({})", temp.string(), error.message()));
}

}  // namespace

Vehicle ReadVehicle(const fs::path& folder, FolderProvenance* provenance) {
  if (!fs::is_directory(folder)) {
    throw InputError(
        folder.string(), 0, "", "", std::string("a vehicle folder holding ") + kVehicleFiles);
  }
  Vehicle v;
  v.folder = folder.string();
  ReadFile(folder, "vehicle.yaml", provenance, [&](MapReader& r) { ReadVehicleYaml(r, v); });
  ReadFile(
      folder, "hydrodynamics.yaml", provenance, [&](MapReader& r) { ReadHydrodynamics(r, v.hull); });
  ReadFile(folder, "planes.yaml", provenance, [&](MapReader& r) { ReadPlanes(r, v); });
  ReadFile(
      folder, "propulsion.yaml", provenance, [&](MapReader& r) { ReadPropulsion(r, v.propulsion); });
  ReadFile(folder, "mass.yaml", provenance, [&](MapReader& r) { ReadMass(r, v.mass); });
  ReadFile(folder, "power.yaml", provenance, [&](MapReader& r) { ReadPower(r, v.power); });
  return v;
}

std::optional<HullGeometry> ReadHullGeometry(const fs::path& folder, ProvenanceMap* provenance) {
  const fs::path file = folder / "geometry.yaml";
  if (!fs::exists(file)) return std::nullopt;
  MapReader r = OpenYamlMap(file);
  HullGeometry g;
  g.length_m = r.Number("reference_length_m", Interval::Positive());
  MapReader profile = r.Table("profile");
  g.x_m = profile.Column("x_m", Interval::Any(), {}, Order::kStrictlyMonotonic);
  g.diameter_m = profile.Column("diameter_m", Interval::NonNegative());
  profile.Finish();
  g.crossflow_cd = r.Number("crossflow_cd", Interval::Positive());
  if (auto cd = r.OptionalNumber("axial_cd", Interval::Positive())) g.axial_cd = *cd;
  if (auto allowance = r.OptionalNumber("roughness_allowance", Interval::NonNegative())) {
    g.roughness_allowance = *allowance;
  }
  r.Finish();
  if (provenance != nullptr) *provenance = r.provenance();
  return g;
}

void WriteHydrodynamicsYaml(const HullT<double>& hull,
    const std::map<std::string, std::string>& method_notes, const fs::path& file) {
  CheckWritable(hull, file);
  WriteAtomically(file, HydrodynamicsText(hull, method_notes));
}

std::string DerivativeEstimateJson(const DerivativeEstimate& estimate, const Vehicle& vehicle,
    double rho_kgpm3, const std::vector<TotalDerivative>* totals) {
  nlohmann::json derivatives = nlohmann::json::object(), planes = nlohmann::json::array();
  for (int i = 0; i < kNumHullTerms; ++i) {
    const double c = estimate.hull.prime[i];
    if (c == 0.0) continue;
    const std::string name(kHullTerms[i].name);
    const auto it = estimate.method.find(name);
    derivatives[name] = {
        {"value", JsonNumber(c)}, {"method", it == estimate.method.end() ? "" : it->second}};
  }
  for (std::size_t i = 0; i < vehicle.planes.size() && i < estimate.plane_lift_slope_per_rad.size(); ++i)
    planes.push_back({{"name", vehicle.planes[i].name},
        {"lift_slope_per_rad", JsonNumber(estimate.plane_lift_slope_per_rad[i])},
        {"aspect_ratio", vehicle.planes[i].aspect_ratio}});
  nlohmann::json j = {{"vehicle", vehicle.name}, {"reference_length_m", estimate.hull.length_m},
      {"rho_kgpm3", rho_kgpm3}, {"derivatives", derivatives}, {"planes", planes}};
  if (estimate.hull.friction_area_m2 > 0) {
    const auto it = estimate.method.find("friction_area_m2");
    j["friction"] = {{"area_m2", JsonNumber(estimate.hull.friction_area_m2)},
        {"roughness", JsonNumber(estimate.hull.friction_roughness)},
        {"method", it == estimate.method.end() ? "" : it->second}};
  }
  if (totals) {
    nlohmann::json t = nlohmann::json::array();
    for (const TotalDerivative& d : *totals)
      t.push_back({{"name", d.name}, {"value", JsonNumber(d.value)}, {"method", d.method}});
    j["totals"] = t;
  }
  return j.dump(2) + "\n";
}

}  // namespace simauv
