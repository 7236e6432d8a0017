// Reads the faults a mission schedules: plain numbers with their units in the key names.
#include "missions/fault_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/faults.h"
#include "core/units.h"
#include "missions/input_error.h"

namespace simauv {
namespace {

constexpr std::size_t kMaxFaults = 1000;

const std::vector<std::string>& KindNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (FaultKind k :
        {FaultKind::kPlaneJam, FaultKind::kPropellerLoss, FaultKind::kMotorFailure,
            FaultKind::kDropWeight, FaultKind::kFlood, FaultKind::kPumpFailure, FaultKind::kSensorStuck})
      n.push_back(FaultKindName(k));
    return n;
  }();
  return names;
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// A text value that must be one of `options`; its index.
int OneOfText(MapReader& m, const char* key, const std::vector<std::string>& options) {
  const std::string v = m.String(key);
  const auto it = std::find(options.begin(), options.end(), v);
  if (it == options.end()) m.Fail(key, "one of " + Join(options));
  return static_cast<int>(it - options.begin());
}

Vec3 ReadBodyPoint(MapReader& m, const Vehicle& v) {
  const std::vector<double> p =
      m.NumberList("position_m", 3, Interval::Closed(-v.hull.length_m, v.hull.length_m));
  return Vec3(p[0], p[1], p[2]);
}

void ReadPlaneJam(MapReader& e, const Vehicle& v, int mode, Fault* f) {
  const bool one = e.Has("plane"), group = e.Has("group");
  if (one == group)
    e.Fail(one ? "group" : "plane",
        "either plane (one plane by name) or group (rudder, sternplane or bowplane: the planes that "
        "command drives), not both");
  if (one) {
    std::vector<std::string> names;
    for (const PlaneT<double>& p : v.planes) names.push_back(p.name);
    const int i = OneOfText(e, "plane", names);
    const double stop_deg = v.planes[i].max_deflection_rad * kDegPerRad;
    const double a = e.PlainNumber("angle_deg", Interval::Closed(-stop_deg, stop_deg),
        fmt::format("within the {} plane's stops", names[i]));
    f->planes = {i};
    f->plane_angle_rad = {a * kRadPerDeg};
    f->label = names[i] + fmt::format(" at {:g} deg", a);
  } else {
    const std::vector<std::string> groups = {"rudder", "sternplane", "bowplane"};
    const int c = OneOfText(e, "group", groups);
    const auto& mix = v.mixing[mode];
    double stop_deg = 90;
    for (std::size_t i = 0; i < v.planes.size(); ++i)
      if (mix(static_cast<int>(i), c) != 0)
        stop_deg = std::min(stop_deg,
            v.planes[i].max_deflection_rad * kDegPerRad / std::abs(mix(static_cast<int>(i), c)));
    const double a = e.PlainNumber("angle_deg", Interval::Closed(-stop_deg, stop_deg),
        fmt::format(
            "a virtual {} angle that keeps every plane of the group within its stops", groups[c]));
    for (std::size_t i = 0; i < v.planes.size(); ++i) {
      const double share = mix(static_cast<int>(i), c);
      if (share == 0) continue;
      f->planes.push_back(static_cast<int>(i));
      f->plane_angle_rad.push_back(share * a * kRadPerDeg);
    }
    if (f->planes.empty())
      e.Fail("group", fmt::format("a group with planes in {}'s mode {}", v.name, v.mode_names[mode]));
    f->label = fmt::format("{} planes at {:g} deg", groups[c], a);
  }
}

}  // namespace

void ReadFaults(MapReader& r, const Vehicle& v, int mode, MissionSpec* spec) {
  std::vector<MapReader> items = r.List("faults", 1, kMaxFaults);
  for (MapReader& e : items) {
    Fault f;
    f.at_s = e.PlainNumber("at_s", Interval::Closed(0, spec->stop.max_time_s),
        fmt::format("a time within the mission (stop.max_time_s = {} s)", spec->stop.max_time_s));
    f.kind = static_cast<FaultKind>(OneOfText(e, "kind", KindNames()));
    switch (f.kind) {
      case FaultKind::kPlaneJam:
        ReadPlaneJam(e, v, mode, &f);
        break;
      case FaultKind::kPropellerLoss:
        f.fraction = e.PlainNumber(
            "fraction", Interval::ClosedOpen(0, 1), "the fraction of thrust and torque left");
        f.label = fmt::format("{:g} of thrust and torque left", f.fraction);
        break;
      case FaultKind::kMotorFailure:
        f.label = "no motor torque";
        break;
      case FaultKind::kDropWeight:
        f.mass_kg = e.PlainNumber("mass_kg", Interval{0, v.mass.mass_kg, true, true},
            fmt::format("a mass the vehicle carries (less than its {} kg)", v.mass.mass_kg));
        f.position_m = ReadBodyPoint(e, v);
        f.label = fmt::format("{:g} kg released", f.mass_kg);
        break;
      case FaultKind::kFlood:
        f.rate_kgps =
            e.PlainNumber("rate_kg_per_s", Interval::OpenClosed(0, 1000), "water entering, kg/s");
        f.until_kg = e.PlainNumber("until_kg", Interval{0, v.mass.mass_kg, true, true},
            fmt::format("the water that enters in all (less than the vehicle's {} kg)", v.mass.mass_kg));
        f.position_m = ReadBodyPoint(e, v);
        f.label = fmt::format("{:g} kg/s until {:g} kg", f.rate_kgps, f.until_kg);
        break;
      case FaultKind::kPumpFailure:
        f.tank = OneOfText(e, "tank", {v.mass.fore.name, v.mass.aft.name});
        f.label = (f.tank == 0 ? v.mass.fore.name : v.mass.aft.name) + " tank pump";
        break;
      case FaultKind::kSensorStuck:
        f.sensor =
            static_cast<StuckSensor>(OneOfText(e, "sensor", {"depth", "pitch", "heading", "speed"}));
        f.label = std::string(StuckSensorName(f.sensor)) + " frozen";
        break;
    }
    e.Finish();
    spec->faults.push_back(f);
  }
}

}  // namespace simauv
