// Reads an endurance study file (endurance/README.md §6) into an endurance::Study.
#include "missions/study_reader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "missions/identification_io.h"
#include "missions/input_error.h"
#include "missions/input_file.h"
#include "missions/mission_reader.h"
#include "missions/quantity_reader.h"
#include "missions/vehicle_locator.h"
#include "missions/yaml_text.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using endurance::CaseSpec;
using endurance::SpeedChoice;

constexpr std::size_t kMaxCases = 100000;
constexpr std::size_t kMaxAxisValues = 10000;
constexpr double kLabelRounding = 1e10;  // range values rounded to 1e-10 for clean labels

const std::vector<std::string> kCaseKeys = {"capacity_kWh", "capacity_fraction", "temperature_factor",
    "hotel_W", "stw_mps", "current_mps", "payload_kg", "depth_m"};

struct RenamedKey {
  const char* old_key;
  const char* new_key;
  const char* meaning;
};
constexpr RenamedKey kRenamedKeys[] = {{"speed_mps", "stw_mps", "the speed through the water"},
    {"speed_limits_mps", "stw_limits_mps", "the limits on the speed through the water"},
    {"min_ground_speed_mps", "min_sog_mps", "the least speed over ground"}};

// One YAML mapping, key by key: duplicate keys rejected, every key accounted for by Finish.
class Map {
 public:
  Map(const std::string& file, const YAML::Node& node, std::string path, int line)
      : file_(file), path_(std::move(path)), line_(line) {
    if (!node.IsMap())
      throw InputError(file_, YamlLine(node) > 0 ? YamlLine(node) : line_, path_, ValueText(node),
          "a mapping of keys" + KindSuffix(node));
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (entries_.count(key))
        throw InputError(file_, YamlLine(it->first), KeyPath(key), ValueText(it->second),
            "each key once (this key is given twice)");
      entries_[key] = {YamlLine(it->first), it->second};
      order_.push_back(key);
    }
  }

  bool Has(const std::string& key) const { return entries_.count(key) > 0; }
  const std::vector<std::string>& Keys() const { return order_; }
  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  int LineOf(const std::string& key) const {
    auto it = entries_.find(key);
    return it == entries_.end() ? line_ : it->second.line;
  }
  const std::string& file() const { return file_; }
  int line() const { return line_; }

  /// The value of a present key (consumed).
  YAML::Node Get(const std::string& key) {
    used_.insert(key);
    return entries_.at(key).node;
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const {
    auto it = entries_.find(key);
    if (it == entries_.end()) throw InputError(file_, line_, KeyPath(key), "", expected);
    throw InputError(file_, it->second.line, KeyPath(key), ValueText(it->second.node), expected);
  }
  [[noreturn]] void Missing(const std::string& key, const std::string& expected) const {
    throw InputError(file_, line_, KeyPath(key), "", expected);
  }

  double Number(
      const std::string& key, double lo, double hi, bool lo_open, const std::string& expected) {
    const YAML::Node n = Get(key);
    const std::optional<double> x = PlainFiniteNumber(n);
    if (!x) Fail(key, expected + KindSuffix(n));
    if (*x < lo || *x > hi || (lo_open && *x == lo)) Fail(key, expected);
    return *x;
  }
  std::optional<double> OptionalNumber(
      const std::string& key, double lo, double hi, bool lo_open, const std::string& expected) {
    if (!Has(key)) return std::nullopt;
    return Number(key, lo, hi, lo_open, expected);
  }
  std::string String(const std::string& key) {
    const YAML::Node n = Get(key);
    if (!n.IsScalar()) Fail(key, "text" + KindSuffix(n));
    return n.Scalar();
  }
  int Choice(const std::string& key, const std::vector<std::string>& options) {
    const std::string s = String(key);
    for (std::size_t i = 0; i < options.size(); ++i)
      if (s == options[i]) return static_cast<int>(i);
    std::string list;
    for (const std::string& o : options) list += (list.empty() ? "" : " | ") + o;
    Fail(key, "one of " + list);
  }
  bool Bool(const std::string& key) {
    const YAML::Node n = Get(key);
    bool b = false;
    if (!n.IsScalar() || IsQuoted(n) || !YAML::convert<bool>::decode(n, b))
      Fail(key, "true or false" + KindSuffix(n));
    return b;
  }
  Map Sub(const std::string& key) { return Map(file_, Get(key), KeyPath(key), LineOf(key)); }

  /// Throws for the first key that is not in `allowed`, naming the nearest allowed one: before
  /// reading, so a misspelt key is reported rather than the key it should have been.
  void RejectUnknown(const std::vector<std::string>& allowed) const { Check(allowed, false); }

  /// Throws if `key` is present and one of the keys renamed so that speeds name their frame
  /// (kRenamedKeys): old files are refused by name, with the new key.
  void RefuseRenamed(const std::string& key) const {
    if (!entries_.count(key)) return;
    for (const RenamedKey& r : kRenamedKeys)
      if (key == r.old_key)
        throw InputError(file_, entries_.at(key).line, KeyPath(key), ValueText(entries_.at(key).node),
            fmt::format("'{}' instead: key '{}' was renamed to '{}' ({})", r.new_key, r.old_key,
                r.new_key, r.meaning));
  }

  /// Throws for the first key no accessor asked for, naming the nearest allowed one.
  void Finish(const std::vector<std::string>& allowed) const { Check(allowed, true); }

 private:
  void Check(const std::vector<std::string>& allowed, bool unused) const {
    for (const std::string& key : order_) {
      if (unused ? used_.count(key) > 0
                 : std::find(allowed.begin(), allowed.end(), key) != allowed.end())
        continue;
      for (const RenamedKey& r : kRenamedKeys)
        if (key == r.old_key && std::find(allowed.begin(), allowed.end(), r.new_key) != allowed.end())
          RefuseRenamed(key);
      const std::string nearest = NearestName(key, allowed);
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(file_, entries_.at(key).line, KeyPath(key), ValueText(entries_.at(key).node),
          nearest.empty() ? "no such key here (known: " + list + ")"
                          : "no such key (did you mean '" + nearest + "'?)");
    }
  }

  struct Entry {
    int line = 0;
    YAML::Node node;
  };
  std::string file_;
  std::string path_;
  int line_;
  std::map<std::string, Entry> entries_;
  std::vector<std::string> order_;
  std::set<std::string> used_;
};

// One case key's value as read.
struct KeyValue {
  std::string key;
  double number = 0;
  SpeedChoice speed = SpeedChoice::kFixed;
};

std::string Shortest(double x) {
  x = std::round(x * kLabelRounding) / kLabelRounding;
  return fmt::format("{}", x == 0 ? 0.0 : x);
}

std::string LabelOf(const KeyValue& kv) {
  const std::string n = Shortest(kv.number);
  if (kv.key == "capacity_kWh") return n + " kWh";
  if (kv.key == "capacity_fraction") return "health " + n;
  if (kv.key == "temperature_factor") return "cold factor " + n;
  if (kv.key == "hotel_W") return "hotel " + n + " W";
  if (kv.key == "stw_mps") {
    if (kv.speed == SpeedChoice::kOptimal) return "optimal speed";
    if (kv.speed == SpeedChoice::kSchedule) return "optimiser schedule";
    return (n.find_first_of(".e") == std::string::npos ? n + ".0" : n) + " m/s";
  }
  if (kv.key == "current_mps") return "current " + (kv.number > 0 ? "+" + n : n) + " m/s";
  if (kv.key == "payload_kg") return "payload " + n + " kg";
  if (kv.key == "depth_m") return "depth " + n + " m";
  return kv.key + "=" + n;
}

void Apply(const KeyValue& kv, CaseSpec* c) {
  if (kv.key == "capacity_kWh") c->capacity_kWh = kv.number;
  if (kv.key == "capacity_fraction") c->capacity_fraction = kv.number;
  if (kv.key == "temperature_factor") c->temperature_factor = kv.number;
  if (kv.key == "hotel_W") c->hotel_W = kv.number;
  if (kv.key == "stw_mps") {
    c->speed = kv.speed;
    if (kv.speed == SpeedChoice::kFixed) c->stw_mps = kv.number;
  }
  if (kv.key == "current_mps") c->current_mps = kv.number;
  if (kv.key == "payload_kg") c->payload_kg = kv.number;
  if (kv.key == "depth_m") c->depth_m = kv.number;
}

struct Range {
  double lo, hi;
  bool lo_open;
  const char* expected;
};

Range RangeOf(const std::string& key) {
  if (key == "capacity_kWh") return {0, 1e6, true, "a capacity in kWh > 0"};
  if (key == "capacity_fraction") return {0, 1, true, "a state-of-health fraction in (0, 1]"};
  if (key == "temperature_factor") return {0, 1.2, true, "a capacity derating factor in (0, 1.2]"};
  if (key == "hotel_W") return {0, 1e6, false, "a hotel load in W >= 0"};
  if (key == "stw_mps")
    return {0.05, 10, true, "a speed through the water in (0.05, 10] m/s, optimal or schedule"};
  if (key == "current_mps")
    return {-5, 5, false, "an along-track current in [-5, 5] m/s (> 0 following)"};
  if (key == "payload_kg") return {0, 1e5, false, "a payload in-water mass in kg >= 0"};
  return {0, 11000, false, "a depth in [0, 11000] m"};
}

// A case key's value from a node (a scalar), located at `line` under `path` when the node has
// no mark of its own.
KeyValue ReadKeyValue(const std::string& file, const std::string& key, const YAML::Node& node,
    const std::string& path, int line) {
  KeyValue kv;
  kv.key = key;
  const Range r = RangeOf(key);
  const int at = YamlLine(node) > 0 ? YamlLine(node) : line;
  if (key == "stw_mps" && node.IsScalar() && !IsQuoted(node)) {
    if (node.Scalar() == "optimal") {
      kv.speed = SpeedChoice::kOptimal;
      return kv;
    }
    if (node.Scalar() == "schedule") {
      kv.speed = SpeedChoice::kSchedule;
      return kv;
    }
  }
  const std::optional<double> x = PlainFiniteNumber(node);
  if (!x) throw InputError(file, at, path, ValueText(node), r.expected + KindSuffix(node));
  if (*x < r.lo || *x > r.hi || (r.lo_open && *x == r.lo))
    throw InputError(file, at, path, ValueText(node), r.expected);
  kv.number = *x;
  return kv;
}

// The case keys (and label, confirm) of a mapping such as `base`, a grouped item or a case.
struct CaseKeys {
  std::vector<KeyValue> values;
  std::optional<std::string> label;
  std::optional<bool> confirm;
};

CaseKeys ReadCaseKeys(Map& m, bool allow_label) {
  CaseKeys out;
  std::vector<std::string> allowed = kCaseKeys;
  if (allow_label) allowed.insert(allowed.end(), {"label", "confirm"});
  m.RejectUnknown(allowed);
  for (const std::string& key : m.Keys()) {
    if (std::find(kCaseKeys.begin(), kCaseKeys.end(), key) == kCaseKeys.end()) continue;
    out.values.push_back(ReadKeyValue(m.file(), key, m.Get(key), m.KeyPath(key), m.LineOf(key)));
  }
  if (allow_label) {
    if (m.Has("label")) out.label = m.String("label");
    if (m.Has("confirm")) out.confirm = m.Bool("confirm");
  }
  m.Finish(allowed);
  return out;
}

// One value of a sweep axis.
struct AxisValue {
  CaseKeys keys;
  std::string label;
};

struct Axis {
  std::string name;
  bool speed = false;  // the speed axis: left out of the series
  std::vector<AxisValue> values;
};

Axis ReadAxis(Map& sweep, const std::string& name) {
  Axis axis;
  axis.name = name;
  axis.speed = name == "stw_mps";
  const bool scalar_axis = std::find(kCaseKeys.begin(), kCaseKeys.end(), name) != kCaseKeys.end();
  const YAML::Node node = sweep.Get(name);
  const std::string path = sweep.KeyPath(name);
  const std::string& file = sweep.file();
  auto add_scalar = [&](const YAML::Node& v, const std::string& vpath, int line) {
    AxisValue av;
    av.keys.values.push_back(ReadKeyValue(file, name, v, vpath, line));
    av.label = LabelOf(av.keys.values.back());
    axis.values.push_back(av);
  };
  if (node.IsSequence()) {
    if (node.size() == 0) sweep.Fail(name, "a non-empty list of values");
    if (node.size() > kMaxAxisValues) sweep.Fail(name, fmt::format("at most {} values", kMaxAxisValues));
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string vpath = fmt::format("{}[{}]", path, i);
      if (scalar_axis) {
        add_scalar(node[i], vpath, sweep.LineOf(name));
        continue;
      }
      Map item(file, node[i], vpath, YamlLine(node[i]) > 0 ? YamlLine(node[i]) : sweep.LineOf(name));
      AxisValue av;
      av.keys = ReadCaseKeys(item, true);
      if (av.keys.values.empty() && !av.keys.confirm)
        throw InputError(file, item.line(), vpath, ValueText(node[i]),
            "a mapping that sets at least one of " + fmt::format("{}", fmt::join(kCaseKeys, ", ")));
      if (av.keys.label) {
        av.label = *av.keys.label;
      } else {
        std::vector<std::string> parts;
        for (const KeyValue& kv : av.keys.values) parts.push_back(LabelOf(kv));
        av.label = fmt::format("{}", fmt::join(parts, ", "));
      }
      axis.values.push_back(av);
    }
    return axis;
  }
  if (!scalar_axis)
    sweep.Fail(name, "a list of mappings of case keys (a grouped axis); the case keys are " +
                         fmt::format("{}", fmt::join(kCaseKeys, ", ")));
  if (!node.IsMap())
    sweep.Fail(name, "a list of values or a range {from, to, step[, extra]}" + KindSuffix(node));
  Map range(file, node, path, sweep.LineOf(name));
  range.RejectUnknown({"from", "to", "step", "extra"});
  const Range r = RangeOf(name);
  auto bound = [&](const std::string& key) {
    if (!range.Has(key)) range.Missing(key, std::string(r.expected) + " (the range's " + key + ")");
    return ReadKeyValue(file, name, range.Get(key), range.KeyPath(key), range.LineOf(key));
  };
  const KeyValue from = bound("from"), to = bound("to");
  if (from.speed != SpeedChoice::kFixed) range.Fail("from", "a number");
  if (to.speed != SpeedChoice::kFixed) range.Fail("to", "a number");
  if (!range.Has("step")) range.Missing("step", "a step > 0");
  const double step = range.Number("step", 0, 1e9, true, "a step > 0");
  if (to.number < from.number)
    range.Fail("to", fmt::format("a number >= from ({})", Shortest(from.number)));
  const double count = std::floor((to.number - from.number) / step + 1e-9) + 1;
  if (count > kMaxAxisValues)
    range.Fail("step", fmt::format("a step giving at most {} values", kMaxAxisValues));
  for (long i = 0; i < static_cast<long>(count); ++i) {
    AxisValue av;
    KeyValue kv;
    kv.key = name;
    kv.number = std::round((from.number + i * step) * kLabelRounding) / kLabelRounding;
    av.keys.values.push_back(kv);
    av.label = LabelOf(kv);
    axis.values.push_back(av);
  }
  if (range.Has("extra")) {
    const YAML::Node extra = range.Get("extra");
    if (!extra.IsSequence()) range.Fail("extra", "a list of values" + KindSuffix(extra));
    for (std::size_t i = 0; i < extra.size(); ++i)
      add_scalar(extra[i], fmt::format("{}[{}]", range.KeyPath("extra"), i), range.LineOf("extra"));
  }
  range.Finish({"from", "to", "step", "extra"});
  return axis;
}

// One uncertain input: {law: normal | uniform | lognormal, mean, sd | cv, min, max}.
endurance::Distribution ReadLaw(Map& parent, const std::string& key) {
  Map m = parent.Sub(key);
  const std::vector<std::string> keys = {"law", "mean", "sd", "cv", "min", "max"};
  m.RejectUnknown(keys);
  endurance::Distribution d;
  if (!m.Has("law")) m.Missing("law", "the law: normal, uniform or lognormal");
  d.law = static_cast<endurance::Law>(m.Choice("law", {"normal", "uniform", "lognormal"}));
  const double big = 1e12;
  if (auto x = m.OptionalNumber("mean", -big, big, false, "a finite mean (default: the case's value)"))
    d.mean = *x;
  if (auto x = m.OptionalNumber("min", -big, big, false, "a finite lower bound")) d.min = *x;
  if (auto x = m.OptionalNumber("max", -big, big, false, "a finite upper bound")) d.max = *x;
  if (d.law == endurance::Law::kUniform) {
    if (m.Has("sd") || m.Has("cv"))
      m.Fail(m.Has("sd") ? "sd" : "cv", "no sd or cv for a uniform law (min and max)");
    if (!m.Has("min") || !m.Has("max"))
      m.Missing(m.Has("min") ? "max" : "min", "min and max of a uniform law");
  } else {
    if (m.Has("sd") == m.Has("cv"))
      m.Fail(m.Has("sd") ? "cv" : "law", "one of sd (absolute) or cv (relative to the mean)");
    if (m.Has("sd")) d.sd = m.Number("sd", 0, big, false, "a standard deviation >= 0");
    if (m.Has("cv")) d.cv = m.Number("cv", 0, 10, false, "a coefficient of variation in [0, 10]");
  }
  if (m.Has("min") && m.Has("max") && !(d.max > d.min))
    m.Fail("max", fmt::format("max above min ({})", Shortest(d.min)));
  std::string why;
  if (!d.IsValid(&why)) m.Fail("law", "a valid law: " + why);
  m.Finish(keys);
  return d;
}

// uncertainty.navigation: the mission whose navigation is replayed (endurance/README.md §11).
endurance::NavigationUncertainty ReadNavigation(
    Map& m, const fs::path& study_path, unsigned long long seed) {
  Map n = m.Sub("navigation");
  const std::vector<std::string> keys = {"mission", "samples", "seed", "radii_m"};
  n.RejectUnknown(keys);
  endurance::NavigationUncertainty u;
  u.seed = seed;
  if (!n.Has("mission"))
    n.Missing(
        "mission", "a mission file flown with navigation_solution: estimated (its sensors and aids)");
  const fs::path mission = study_path.parent_path() / n.String("mission");
  u.mission = mission.lexically_normal().string();
  if (!fs::is_regular_file(mission))
    n.Fail(
        "mission", "a mission file (relative to the study file; " + mission.string() + " is not one)");
  const MissionFile mf = ReadMission(mission);  // its own errors name the mission file
  if (mf.spec.navigation_solution.source != NavigationSource::kEstimated)
    n.Fail("mission",
        "a mission with navigation_solution: estimated (its sensors, aids and recovery point are "
        "what the worlds replay)");
  if (n.Has("samples")) {
    const double x = n.Number("samples", 1, 1e7, false, "a whole number in [1, 1e7]");
    if (x != std::floor(x)) n.Fail("samples", "a whole number in [1, 1e7]");
    u.samples = static_cast<int>(x);
  }
  if (auto x = n.OptionalNumber("seed", 0, 4294967295.0, false, "a whole number in [0, 4294967295]")) {
    if (*x != std::floor(*x)) n.Fail("seed", "a whole number in [0, 4294967295]");
    u.seed = static_cast<unsigned long long>(*x);
  }
  if (n.Has("radii_m")) {
    const YAML::Node list = n.Get("radii_m");
    if (!list.IsSequence() || list.size() == 0)
      n.Fail("radii_m", "a non-empty list of capture radii in m" + KindSuffix(list));
    for (const YAML::Node& e : list) {
      const std::optional<double> r = PlainFiniteNumber(e);
      if (!r || !(*r > 0 && *r <= 1e6)) n.Fail("radii_m", "radii in (0, 1e6] m");
      u.radii_m.push_back(*r);
    }
  } else if (!mf.spec.navigation_solution.recovery) {
    n.Missing("radii_m", "capture radii in m (the mission has no recovery point)");
  }
  n.Finish(keys);
  return u;
}

endurance::Uncertainty ReadUncertainty(Map& r, const fs::path& study_path, double route_m) {
  Map m = r.Sub("uncertainty");
  const std::vector<std::string> keys = {"seed", "samples", "full_samples", "sobol", "capacity_kWh",
      "capacity_fraction", "temperature_factor", "hotel_W", "water_density_kgpm3", "legs", "identified",
      "navigation"};
  m.RejectUnknown(keys);
  endurance::Uncertainty u;
  if (auto x = m.OptionalNumber("seed", 0, 9007199254740992.0, false, "a whole number >= 0")) {
    if (*x != std::floor(*x)) m.Fail("seed", "a whole number >= 0");
    u.seed = static_cast<unsigned long long>(*x);
  }
  auto whole = [&m](const std::string& key, double lo, double hi) {
    const std::string what = fmt::format("a whole number in [{}, {}]", Shortest(lo), Shortest(hi));
    const double x = m.Number(key, lo, hi, false, what);
    if (x != std::floor(x)) m.Fail(key, what);
    return static_cast<int>(x);
  };
  if (m.Has("samples")) u.samples = whole("samples", 2, 1e7);
  if (m.Has("full_samples")) u.full_samples = whole("full_samples", 0, u.samples);
  if (m.Has("sobol")) u.sobol = m.Bool("sobol");
  if (m.Has("capacity_kWh")) u.capacity_kWh = ReadLaw(m, "capacity_kWh");
  if (m.Has("capacity_fraction")) u.capacity_fraction = ReadLaw(m, "capacity_fraction");
  if (m.Has("temperature_factor")) u.temperature_factor = ReadLaw(m, "temperature_factor");
  if (m.Has("hotel_W")) u.hotel_W = ReadLaw(m, "hotel_W");
  if (m.Has("water_density_kgpm3")) u.water_density_kgpm3 = ReadLaw(m, "water_density_kgpm3");
  if (m.Has("legs")) {
    const YAML::Node list = m.Get("legs");
    if (!list.IsSequence() || list.size() == 0)
      m.Fail("legs", "a non-empty list of legs {length_km, current_mps, ...}" + KindSuffix(list));
    double total = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
      Map leg(m.file(), list[i], m.KeyPath(fmt::format("legs[{}]", i)),
          YamlLine(list[i]) > 0 ? YamlLine(list[i]) : m.LineOf("legs"));
      const std::vector<std::string> lk = {
          "length_km", "current_mps", "current_sd_mps", "direction_deg", "direction_sd_deg"};
      leg.RejectUnknown(lk);
      endurance::RouteLeg l;
      if (!leg.Has("length_km")) leg.Missing("length_km", "the leg's length in km");
      l.length_m = 1e3 * leg.Number("length_km", 0, 1e5, true, "a length in km > 0");
      if (auto x = leg.OptionalNumber("current_mps", 0, 10, false, "a current speed in [0, 10] m/s"))
        l.current_mps = *x;
      if (auto x = leg.OptionalNumber("current_sd_mps", 0, 10, false, "a spread in [0, 10] m/s"))
        l.current_sd_mps = *x;
      if (auto x = leg.OptionalNumber("direction_deg", -360, 360, false,
              "a direction relative to the track in [-360, 360] deg (0: following, 180: head)"))
        l.direction_rad = *x / kDegPerRad;
      if (auto x = leg.OptionalNumber("direction_sd_deg", 0, 360, false, "a spread in [0, 360] deg"))
        l.direction_sd_rad = *x / kDegPerRad;
      leg.Finish(lk);
      total += l.length_m;
      u.legs.push_back(l);
    }
    if (std::abs(total - route_m) > 1e-6 * route_m)
      m.Fail("legs", fmt::format("legs adding up to route_length_km = {} (they add up to {} km)",
                         Shortest(route_m / 1e3), Shortest(total / 1e3)));
  }
  if (m.Has("identified")) {
    Map id = m.Sub("identified");
    id.RejectUnknown({"from", "parameters"});
    if (!id.Has("from")) id.Missing("from", "the folder simauv identify wrote (its report.json)");
    const fs::path folder = study_path.parent_path() / id.String("from");
    StoredIdentification stored;
    try {
      stored = ReadIdentification(folder);
    } catch (const InputError& e) {
      id.Fail("from", std::string("an identification folder with a readable report.json: ") + e.what());
    }
    std::vector<std::string> wanted;
    if (id.Has("parameters")) {
      const YAML::Node list = id.Get("parameters");
      if (!list.IsSequence() || list.size() == 0)
        id.Fail("parameters", "a non-empty list of fitted parameter names" + KindSuffix(list));
      for (const YAML::Node& n : list) wanted.push_back(n.Scalar());
    } else {
      for (const StoredParameter& p : stored.fitted) wanted.push_back(p.name);
    }
    endurance::IdentifiedParameters ip;
    ip.source = folder.string();
    for (const std::string& name : wanted) {
      auto it = std::find_if(stored.fitted.begin(), stored.fitted.end(),
          [&](const StoredParameter& p) { return p.name == name; });
      if (it == stored.fitted.end()) {
        std::string list;
        for (const StoredParameter& p : stored.fitted) list += (list.empty() ? "" : ", ") + p.name;
        id.Fail(id.Has("parameters") ? "parameters" : "from",
            fmt::format("a parameter the identification fitted ({}); '{}' is not one",
                list.empty() ? "none" : list, name));
      }
      if (!std::isfinite(it->sigma) || !(it->sigma >= 0))
        id.Fail(
            "parameters", fmt::format("a parameter with a finite sigma ('{}' has {})", name, it->sigma));
      ip.names.push_back(name);
      ip.value.push_back(it->value);
      ip.sigma.push_back(it->sigma);
    }
    const std::size_t n = ip.names.size();
    ip.correlation.assign(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
      ip.correlation[i][i] = 1.0;
      for (std::size_t k = 0; k < n; ++k) {
        auto pos = [&](const std::string& s) {
          auto f =
              std::find(stored.correlation_parameters.begin(), stored.correlation_parameters.end(), s);
          return f == stored.correlation_parameters.end()
                     ? -1
                     : static_cast<int>(f - stored.correlation_parameters.begin());
        };
        const int a = pos(ip.names[i]), b = pos(ip.names[k]);
        if (i != k && a >= 0 && b >= 0) ip.correlation[i][k] = stored.correlation[a][b];
      }
    }
    id.Finish({"from", "parameters"});
    u.identified = ip;
  }
  if (m.Has("navigation")) u.navigation = ReadNavigation(m, study_path, u.seed);
  m.Finish(keys);
  return u;
}

}  // namespace

StudyFile ReadStudy(const fs::path& path) {
  StudyFile sf;
  sf.file = path;
  const std::string file = path.string();
  std::ifstream in = OpenInputFile(path, "a readable study file (YAML)");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", e.msg, "valid YAML");
  }
  Map r(file, root, "", 1);
  const std::vector<std::string> kTopKeys = {"name", "description", "vehicle", "route_length_km",
      "design_point", "quick_model", "water_density_kgpm3", "initial_soc", "reserve_fraction",
      "stw_limits_mps", "min_sog_mps", "payload_ballast", "confirm", "confirmation", "base", "sweep",
      "cases", "uncertainty"};
  r.RejectUnknown(kTopKeys);
  endurance::Study& study = sf.study;
  endurance::StudyOptions& o = study.options;

  if (!r.Has("name")) r.Missing("name", "the study's name");
  o.name = r.String("name");
  if (o.name.empty()) r.Fail("name", "a non-empty name");
  if (r.Has("description")) o.description = r.String("description");
  if (!r.Has("vehicle")) r.Missing("vehicle", VehicleExpectation());
  sf.vehicle = r.String("vehicle");
  const std::optional<fs::path> folder = FindVehicleFolder(sf.vehicle, path.parent_path());
  if (!folder) r.Fail("vehicle", VehicleExpectation() + " (a folder is relative to the study file)");
  sf.vehicle_folder = *folder;
  if (!r.Has("route_length_km"))
    r.Missing("route_length_km", "the route length in km whose end margin is reported");
  o.route_length_m = 1e3 * r.Number("route_length_km", 0, 1e5, true, "a route length in km > 0");
  if (r.Has("design_point")) {
    Map d = r.Sub("design_point");
    d.RejectUnknown({"stw_mps", "range_km"});
    endurance::DesignPoint dp;
    if (!d.Has("stw_mps")) d.Missing("stw_mps", "the design speed in m/s");
    if (!d.Has("range_km")) d.Missing("range_km", "the design range in km");
    dp.stw_mps = d.Number("stw_mps", 0, 10, true, "a speed in (0, 10] m/s");
    dp.range_m = 1e3 * d.Number("range_km", 0, 1e5, true, "a range in km > 0");
    d.Finish({"stw_mps", "range_km"});
    o.design_point = dp;
  }
  if (r.Has("quick_model"))
    o.quick_model = static_cast<endurance::QuickModel>(r.Choice("quick_model", {"steady", "trim"}));
  if (auto x =
          r.OptionalNumber("water_density_kgpm3", 900, 1100, false, "a density in [900, 1100] kg/m3"))
    o.water_density_kgpm3 = *x;
  if (auto x = r.OptionalNumber("initial_soc", 0, 1, true, "a state of charge in (0, 1]"))
    o.initial_soc = *x;
  if (auto x =
          r.OptionalNumber("reserve_fraction", 0, 0.999999, false, "a fraction of capacity in [0, 1)"))
    o.reserve_fraction = *x;
  if (o.initial_soc >= 0 && o.reserve_fraction >= o.initial_soc)
    r.Fail("reserve_fraction",
        fmt::format("a reserve below the initial state of charge {}", o.initial_soc));
  if (r.Has("stw_limits_mps")) {
    Map s = r.Sub("stw_limits_mps");
    if (auto x = s.OptionalNumber("min", 0.05, 10, true, "a speed in (0.05, 10] m/s"))
      o.stw_min_mps = *x;
    if (auto x = s.OptionalNumber("max", 0.05, 10, true, "a speed in (0.05, 10] m/s"))
      o.stw_max_mps = *x;
    if (!(o.stw_max_mps > o.stw_min_mps))
      s.Fail(
          s.Has("max") ? "max" : "min", fmt::format("max above min ({} m/s)", Shortest(o.stw_min_mps)));
    s.Finish({"min", "max"});
  }
  if (auto x = r.OptionalNumber("min_sog_mps", 0, 10, true, "a speed > 0 m/s")) o.min_sog_mps = *x;
  if (r.Has("payload_ballast"))
    o.payload_ballast = static_cast<endurance::PayloadBallast>(
        r.Choice("payload_ballast", {"uncompensated", "compensated"}));
  const bool confirm_all = r.Has("confirm") && r.Bool("confirm");
  if (r.Has("confirmation")) {
    Map c = r.Sub("confirmation");
    if (auto x = c.OptionalNumber("settle_s", 0, 1e6, false, "a time in [0, 1e6] s"))
      o.confirmation.settle_s = *x;
    if (auto x = c.OptionalNumber("length_km", 0.01, 1e4, false, "a length in [0.01, 10000] km"))
      o.confirmation.length_m = 1e3 * *x;
    if (auto x = c.OptionalNumber("output_interval_s", 0, 600, true, "an interval in (0, 600] s"))
      o.confirmation.output_interval_s = *x;
    c.Finish({"settle_s", "length_km", "output_interval_s"});
  }

  CaseSpec base;
  if (r.Has("base")) {
    Map b = r.Sub("base");
    for (const KeyValue& kv : ReadCaseKeys(b, false).values) Apply(kv, &base);
  }
  base.confirm = confirm_all;
  study.base = base;

  std::vector<Axis> axes;
  if (r.Has("sweep")) {
    Map s = r.Sub("sweep");
    if (s.Keys().empty()) r.Fail("sweep", "at least one axis");
    std::size_t product = 1;
    for (const std::string& name : s.Keys()) {
      s.RefuseRenamed(name);
      axes.push_back(ReadAxis(s, name));
      product *= axes.back().values.size();
      if (product > kMaxCases)
        s.Fail(name, fmt::format("a sweep of at most {} cases in all", kMaxCases));
    }
    s.Finish(s.Keys());
  }
  for (const Axis& a : axes) {
    endurance::SweepAxis sa;
    sa.name = a.name;
    for (const AxisValue& v : a.values) sa.values.push_back(v.label);
    study.axes.push_back(sa);
  }
  if (!axes.empty()) {
    // The Cartesian product, last axis fastest.
    std::vector<std::size_t> at(axes.size(), 0);
    bool done = false;
    while (!done) {
      CaseSpec c = base;
      std::vector<std::string> parts, series;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const AxisValue& v = axes[a].values[at[a]];
        for (const KeyValue& kv : v.keys.values) Apply(kv, &c);
        if (v.keys.confirm) c.confirm = c.confirm || *v.keys.confirm;
        parts.push_back(v.label);
        if (!axes[a].speed) series.push_back(v.label);
      }
      c.label = fmt::format("{}", fmt::join(parts, ", "));
      c.series = series.empty() ? o.name : fmt::format("{}", fmt::join(series, ", "));
      study.cases.push_back(c);
      // The next index, last axis fastest; done after the outermost axis wraps.
      std::size_t a = axes.size();
      while (true) {
        if (a == 0) {
          done = true;
          break;
        }
        --a;
        if (++at[a] < axes[a].values.size()) break;
        at[a] = 0;
      }
    }
  }
  if (r.Has("cases")) {
    const YAML::Node list = r.Get("cases");
    if (!list.IsSequence() || list.size() == 0)
      r.Fail("cases", "a non-empty list of cases" + KindSuffix(list));
    if (study.cases.size() + list.size() > kMaxCases)
      r.Fail("cases", fmt::format("at most {} cases in all", kMaxCases));
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string cpath = fmt::format("cases[{}]", i);
      Map m(file, list[i], cpath, YamlLine(list[i]) > 0 ? YamlLine(list[i]) : r.LineOf("cases"));
      const CaseKeys keys = ReadCaseKeys(m, true);
      CaseSpec c = base;
      std::vector<std::string> parts;
      for (const KeyValue& kv : keys.values) {
        Apply(kv, &c);
        parts.push_back(LabelOf(kv));
      }
      if (keys.confirm) c.confirm = *keys.confirm || confirm_all;
      c.label = keys.label ? *keys.label
                           : fmt::format("case {}{}{}", i + 1, parts.empty() ? "" : ": ",
                                 fmt::join(parts, ", "));
      c.series = c.label;
      study.cases.push_back(c);
    }
  }
  if (study.cases.empty()) {
    CaseSpec c = base;
    c.label = "base";
    c.series = o.name;
    study.cases.push_back(c);
  }
  if (r.Has("uncertainty")) study.uncertainty = ReadUncertainty(r, path, o.route_length_m);
  r.Finish(kTopKeys);
  return sf;
}

}  // namespace simauv
