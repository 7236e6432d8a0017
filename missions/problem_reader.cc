// Reads a speed-schedule problem file key by key, with plain numbers.
#include "missions/problem_reader.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "missions/quantity_reader.h"

namespace simauv {

namespace {

using optimize::BatteryModel;
using optimize::Leg;
using optimize::Objective;
using optimize::SpeedProblem;

constexpr double kKm = 1000.0;

// A required key that is absent: points at a look-alike key the mapping has instead.
[[noreturn]] void Missing(const MapReader& r, std::string_view key, const std::string& expected) {
  for (const std::string& k : r.Keys())
    if (k != key && !NearestName(k, {std::string(key)}).empty())
      r.Fail(k, "the key '" + std::string(key) + "' (is '" + k + "' a misspelling?), " + expected);
  r.Fail(key, expected);
}

// A plain number (not a {value, source} quantity) in `range`.
double Plain(MapReader& r, std::string_view key, const Interval& range, std::string_view why = {}) {
  std::string expected = range.Describe("a number");
  if (!why.empty()) expected += " (" + std::string(why) + ")";
  if (!r.Has(key)) Missing(r, key, expected);
  std::string text;
  try {
    text = r.String(key);
  } catch (const InputError&) {
    r.Fail(key, expected + ", a plain number (problem files take no {value, source} quantities)");
  }
  std::string_view s = text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double x = 0;
  const auto [end, err] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || err != std::errc() || end != s.data() + s.size())
    r.Fail(key, expected + ", not text");
  if (!std::isfinite(x)) r.Fail(key, "a finite number");
  if (!range.Contains(x)) r.Fail(key, expected);
  return x;
}

std::optional<double> OptionalPlain(
    MapReader& r, std::string_view key, const Interval& range, std::string_view why = {}) {
  if (!r.Has(key)) {
    r.OptionalString(key);  // records the key as known, for misspelling hints
    return std::nullopt;
  }
  return Plain(r, key, range, why);
}

int Choice(MapReader& r, std::string_view key, const std::vector<std::string>& options) {
  std::string list;
  for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
  if (!r.Has(key)) Missing(r, key, "one of " + list);
  std::string text;
  try {
    text = r.String(key);
  } catch (const InputError&) {
    r.Fail(key, "one of " + list);
  }
  for (std::size_t i = 0; i < options.size(); ++i)
    if (options[i] == text) return static_cast<int>(i);
  r.Fail(key, "one of " + list);
}

// Two equal-length lists of a mapping (the first strictly increasing if `increasing`).
void Lists(MapReader& m, std::string_view x_key, std::string_view y_key, const Interval& x_range,
    const Interval& y_range, bool increasing, std::vector<double>* x, std::vector<double>* y) {
  *x = m.Column(x_key, x_range, {}, increasing ? Order::kStrictlyMonotonic : Order::kAny);
  if (increasing && x->size() >= 2 && (*x)[1] < (*x)[0]) m.Fail(x_key, "strictly increasing numbers");
  *y = m.Column(y_key, y_range);
  if (y->size() != x->size())
    m.Fail(y_key, fmt::format("a list as long as '{}' ({} numbers)", x_key, x->size()));
}

void ReadSpeedBounds(MapReader& parent, std::string_view key, double* lo, double* hi) {
  parent.RefuseRenamed("speed_mps", key, "the bounds on the speed through the water");
  std::optional<MapReader> b = parent.OptionalSub(key);
  if (!b) return;
  const std::optional<double> mn = OptionalPlain(*b, "min", Interval::Positive());
  const std::optional<double> mx = OptionalPlain(*b, "max", Interval::Positive());
  b->Finish();
  if (mn) *lo = *mn;
  if (mx) *hi = *mx;
  if (*lo > 0 && *hi > 0 && !(*hi > *lo))
    b->Fail("max", fmt::format("a speed above min ({:g} m/s)", *lo));
}

void ReadBattery(MapReader& b, optimize::BatterySpec* out) {
  if (auto c = OptionalPlain(b, "capacity_kWh", Interval::Positive())) out->capacity_J = *c * kJPerKWh;
  if (auto soc = OptionalPlain(b, "initial_soc", Interval::OpenClosed(0, 1))) out->initial_soc = *soc;
  if (auto r = OptionalPlain(b, "reserve_fraction", Interval::ClosedOpen(0, 1)))
    out->reserve_fraction = *r;
  const int model = Choice(b, "model", {"ideal", "peukert", "ocv_resistance"});
  out->model = static_cast<BatteryModel>(model);
  const bool peukert = out->model == BatteryModel::kPeukert;
  const bool ocv = out->model == BatteryModel::kOcvResistance;
  auto only = [&](std::string_view key, bool allowed, const char* model_name) {
    if (b.Has(key) && !allowed)
      b.Fail(key, std::string("no such key for this model (only for model ") + model_name + ")");
  };
  only("peukert_exponent", peukert, "peukert");
  only("reference_power_W", peukert, "peukert");
  only("open_circuit_V", ocv, "ocv_resistance");
  only("resistance_ohm", ocv, "ocv_resistance");
  only("power_ceiling_fraction", ocv, "ocv_resistance");
  if (peukert) {
    out->peukert_exponent =
        Plain(b, "peukert_exponent", Interval::Closed(1, 2), "Peukert exponents lie in 1 to 2");
    out->reference_power_W =
        Plain(b, "reference_power_W", Interval::Positive(), "the rated discharge power");
  } else {
    OptionalPlain(b, "peukert_exponent", Interval::Any());
    OptionalPlain(b, "reference_power_W", Interval::Any());
  }
  if (ocv) {
    out->open_circuit_V = Plain(b, "open_circuit_V", Interval::Positive());
    out->resistance_ohm = Plain(b, "resistance_ohm", Interval::Positive());
    if (auto f = OptionalPlain(b, "power_ceiling_fraction", {0, 1, true, true}))
      out->power_ceiling_fraction = *f;
  } else {
    OptionalPlain(b, "open_circuit_V", Interval::Any());
    OptionalPlain(b, "resistance_ohm", Interval::Any());
    OptionalPlain(b, "power_ceiling_fraction", Interval::Any());
  }
  if (auto p = OptionalPlain(b, "max_power_W", Interval::Positive())) out->max_power_W = *p;
  if (std::optional<MapReader> d = b.OptionalSub("temperature_derating")) {
    out->derating.enabled = true;
    out->derating.water_temperature_C = Plain(*d, "water_temperature_C", Interval::Closed(-5, 40));
    Lists(*d, "temperature_C", "capacity_factor", Interval::Closed(-60, 80), {0, 2, true, false}, true,
        &out->derating.temperature_C, &out->derating.capacity_factor);
    d->Finish();
  }
  b.Finish();
}

Leg ReadLeg(
    MapReader& l, const Eigen::Vector2d& from, Eigen::Vector2d* to, bool may_be_open, bool* open) {
  Leg leg;
  if (auto name = l.OptionalString("name")) leg.name = *name;
  const bool has_length = l.Has("length_km"), has_to = l.Has("to_km");
  if (has_length && has_to) l.Fail("to_km", "either length_km or to_km, not both");
  *open = false;
  *to = from;
  if (has_length) {
    leg.length_m = Plain(l, "length_km", Interval::Positive()) * kKm;
    l.OptionalString("to_km");
  } else if (has_to) {
    const std::vector<double> p = l.NumberList("to_km", 2);
    *to = Eigen::Vector2d(p[0], p[1]);
    const Eigen::Vector2d d = (*to - from) * kKm;
    leg.length_m = d.norm();
    if (!(leg.length_m > 0)) l.Fail("to_km", "a waypoint different from the leg's start");
    leg.heading_rad = std::atan2(d.y(), d.x());
    OptionalPlain(l, "length_km", Interval::Any());
  } else if (may_be_open) {
    *open = true;
    leg.open = true;
    OptionalPlain(l, "length_km", Interval::Any());
    l.OptionalString("to_km");
  } else {
    l.Fail("length_km",
        "a leg length (length_km or to_km; only the last leg of a max_range problem may have "
        "neither)");
  }
  if (auto d = OptionalPlain(l, "depth_m", Interval::Closed(0, 11000))) leg.depth_m = *d;
  const bool constants = l.Has("current_along_mps") || l.Has("current_cross_mps");
  const bool ne = l.Has("current_north_east_mps");
  const bool profile = l.Has("current_profile");
  if (int(constants) + int(ne) + int(profile) > 1)
    l.Fail(profile ? "current_profile" : "current_north_east_mps",
        "one way to give the current: current_along_mps/current_cross_mps, current_north_east_mps or "
        "current_profile");
  const Interval current = Interval::Closed(-5, 5);
  if (auto a = OptionalPlain(l, "current_along_mps", current)) leg.current_along_mps = *a;
  if (auto c = OptionalPlain(l, "current_cross_mps", current)) leg.current_cross_mps = *c;
  if (ne) {
    if (!has_to)
      l.Fail("current_north_east_mps",
          "a leg given by to_km (the heading is needed to resolve the current)");
    const std::vector<double> c = l.NumberList("current_north_east_mps", 2, current);
    const double h = leg.heading_rad;
    leg.current_along_mps = c[0] * std::cos(h) + c[1] * std::sin(h);
    leg.current_cross_mps = -c[0] * std::sin(h) + c[1] * std::cos(h);
  } else {
    l.OptionalString("current_north_east_mps");
  }
  if (std::optional<MapReader> p = l.OptionalSub("current_profile")) {
    if (*open)
      l.Fail("current_profile", "a leg with a length (an open-ended leg has a constant current)");
    std::vector<double> x;
    Lists(*p, "distance_km", "along_mps", Interval::NonNegative(), current, true, &x,
        &leg.profile.along_mps);
    for (double& v : x) v *= kKm;
    leg.profile.distance_m = x;
    if (x.back() > leg.length_m * (1 + 1e-9))
      p->Fail("distance_km",
          fmt::format("distances within the leg (its length is {:g} km)", leg.length_m / kKm));
    if (p->Has("cross_mps")) {
      leg.profile.cross_mps = p->Column("cross_mps", current);
      if (leg.profile.cross_mps.size() != x.size())
        p->Fail("cross_mps", "a list as long as 'distance_km'");
    } else {
      p->OptionalString("cross_mps");
    }
    p->Finish();
  }
  if (auto h = OptionalPlain(l, "hotel_W", Interval::NonNegative())) leg.hotel_W = *h;
  if (auto m = OptionalPlain(l, "payload_kg", Interval::NonNegative())) leg.payload_kg = *m;
  ReadSpeedBounds(l, "stw_mps", &leg.stw_min_mps, &leg.stw_max_mps);
  if (auto a = OptionalPlain(l, "arrive_after_h", Interval::Any()))
    leg.arrive_after_s = *a * kSecondsPerHour;
  if (auto b = OptionalPlain(l, "arrive_by_h", Interval::Any())) leg.arrive_by_s = *b * kSecondsPerHour;
  if (leg.arrive_after_s > leg.arrive_by_s) l.Fail("arrive_by_h", "a time at or after arrive_after_h");
  if (*open && (std::isfinite(leg.arrive_by_s) || std::isfinite(leg.arrive_after_s)))
    l.Fail(l.Has("arrive_by_h") ? "arrive_by_h" : "arrive_after_h",
        "no window on an open-ended leg (it has no end)");
  l.Finish();
  return leg;
}

}  // namespace

SpeedProblemFile ReadSpeedProblem(const std::filesystem::path& file) {
  SpeedProblemFile out;
  out.file = file;
  MapReader root = OpenYamlMap(file);
  SpeedProblem& p = out.problem;
  if (auto name = root.OptionalString("name")) p.name = *name;
  out.vehicle = root.String("vehicle");
  p.objective = static_cast<Objective>(
      Choice(root, "objective", {"max_range", "min_energy", "min_time", "round_trip"}));
  if (auto rho = OptionalPlain(root, "water_density_kgpm3", Interval::Closed(900, 1100)))
    p.water_density_kgpm3 = *rho;
  ReadSpeedBounds(root, "stw_mps", &p.stw_min_mps, &p.stw_max_mps);
  root.RefuseRenamed("min_ground_speed_mps", "min_sog_mps", "the least speed over ground");
  if (auto w = OptionalPlain(root, "min_sog_mps", Interval::Positive())) p.min_sog_mps = *w;
  if (auto t = OptionalPlain(root, "time_limit_h", Interval::Positive()))
    p.time_limit_s = *t * kSecondsPerHour;
  {
    MapReader b = root.Sub("battery");
    ReadBattery(b, &p.battery);
  }
  {
    MapReader route = root.Sub("route");
    Eigen::Vector2d at(0, 0);
    if (route.Has("origin_km")) {
      const std::vector<double> o = route.NumberList("origin_km", 2);
      at = Eigen::Vector2d(o[0], o[1]);
    } else {
      route.OptionalString("origin_km");
    }
    std::vector<MapReader> legs = route.List("legs", 1, 1000);
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const bool may_be_open = i + 1 == legs.size() && p.objective == Objective::kMaxRange;
      Eigen::Vector2d to;
      bool open = false;
      p.legs.push_back(ReadLeg(legs[i], at, &to, may_be_open, &open));
      at = to;
    }
    route.Finish();
  }
  if (std::optional<MapReader> rt = root.OptionalSub("round_trip")) {
    if (p.objective != Objective::kRoundTrip)
      root.Fail("round_trip", "no round_trip section unless objective is round_trip");
    if (auto m = OptionalPlain(*rt, "return_payload_kg", Interval::NonNegative()))
      p.return_payload_kg = *m;
    rt->Finish();
  }
  if (std::optional<MapReader> st = root.OptionalSub("start")) {
    if (auto d = OptionalPlain(*st, "distance_km", Interval::NonNegative()))
      p.start.distance_m = *d * kKm;
    if (auto soc = OptionalPlain(*st, "soc", Interval::OpenClosed(0, 1))) p.start.soc = *soc;
    if (auto t = OptionalPlain(*st, "time_h", Interval::Any())) p.start.time_s = *t * kSecondsPerHour;
    const bool open = p.legs.back().open;
    if (!open && p.start.distance_m >= p.RouteLength())
      st->Fail("distance_km",
          fmt::format("a distance before the end of the route ({:g} km{})", p.RouteLength() / kKm,
              p.objective == Objective::kRoundTrip ? " out and back" : ""));
    st->Finish();
  }
  if (std::optional<MapReader> ch = root.OptionalSub("chance")) {
    // Issue 16: the schedule that keeps the reserve with this probability (endurance/README.md §10).
    endurance::ChanceConstraint c;
    if (auto x = OptionalPlain(*ch, "probability", Interval{0.0, 1.0, true, true})) c.probability = *x;
    if (auto x = OptionalPlain(*ch, "samples", Interval::Closed(10, 1e7))) {
      if (*x != std::floor(*x)) ch->Fail("samples", "a whole number of samples in [10, 1e7]");
      c.samples = static_cast<int>(*x);
    }
    if (auto x = OptionalPlain(*ch, "seed", Interval::Closed(0, 9007199254740992.0))) {
      if (*x != std::floor(*x)) ch->Fail("seed", "a whole number >= 0");
      c.seed = static_cast<unsigned long long>(*x);
    }
    if (auto x = OptionalPlain(*ch, "full_samples", Interval::Closed(0, 1e6))) {
      if (*x != std::floor(*x))
        ch->Fail("full_samples", "a whole number of full-model flights in [0, 1e6]");
      c.full_samples = static_cast<int>(*x);
    }
    if (auto x = OptionalPlain(*ch, "capacity_sd", Interval::ClosedOpen(0, 0.5))) c.capacity_sd = *x;
    if (auto x = OptionalPlain(*ch, "hotel_cv", Interval::ClosedOpen(0, 2))) c.hotel_cv = *x;
    if (auto x = OptionalPlain(*ch, "current_sd_mps", Interval::ClosedOpen(0, 5))) c.current_sd_mps = *x;
    if (auto x = OptionalPlain(*ch, "reserve_fraction", Interval::ClosedOpen(0, 1)))
      p.battery.reserve_fraction = *x;  // the reserve to keep (as battery.reserve_fraction)
    ch->Finish();
    out.chance = c;
  }
  root.Finish();
  return out;
}

}  // namespace simauv
