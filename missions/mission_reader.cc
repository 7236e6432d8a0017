// Reads a mission file: plain numbers with their units in the key names, every key checked.
#include "missions/mission_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/controller.h"
#include "core/units.h"
#include "missions/control_reader.h"
#include "missions/fault_reader.h"
#include "missions/input_error.h"
#include "missions/quantity_reader.h"
#include "missions/sensor_reader.h"
#include "missions/vehicle_locator.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
// Generous bounds that catch unit slips (feet for metres, knots for m/s, hours for seconds).
constexpr double kMaxDepthM = 11000;
constexpr double kMaxSpeedMps = 10;
constexpr double kMaxRpm = 10000;
constexpr double kMaxCurrentMps = 5;
constexpr double kMaxTideRateMpsPerH = 2.5;  // m/s per hour: see ReadEnvironment
constexpr double kMaxAttitudeDeg = 45;
constexpr std::size_t kMaxListLength = 1000000;

const Interval kDepthRange = Interval::Closed(0, kMaxDepthM);
const Interval kHeading = Interval::Closed(-360, 360);
const Interval kAttitude = Interval::Closed(-kMaxAttitudeDeg, kMaxAttitudeDeg);

// Exactly one of two alternatives, by the first key of each: 1 or 2; 0 if neither and
// neither is required.
int OneOf(MapReader& m, const char* a, const char* b, const std::string& a_words,
    const std::string& b_words, bool required) {
  const bool has_a = m.Has(a), has_b = m.Has(b);
  if (has_a && has_b) m.Fail(b, fmt::format("either {} or {}, not both", a_words, b_words));
  if (!has_a && !has_b) {
    if (required) m.Fail(a, fmt::format("{} or {}", a_words, b_words));
    return 0;
  }
  return has_a ? 1 : 2;
}

GeoPoint ReadLatLon(MapReader& m) {
  GeoPoint p;
  p.latitude_deg = m.PlainNumber("latitude_deg", Interval::Closed(-90, 90));
  p.longitude_deg = m.PlainNumber("longitude_deg", Interval::Closed(-180, 180));
  return p;
}

// A north/east or latitude/longitude position (both keys of one pair).
void ReadPosition(
    MapReader& m, const std::optional<LocalGeoFrame>& frame, double* north_m, double* east_m) {
  const int which =
      OneOf(m, "latitude_deg", "north_m", "latitude_deg and longitude_deg", "north_m and east_m", true);
  if (which == 1) {
    if (!frame)
      m.Fail("latitude_deg",
          "north_m and east_m: the mission is not geographic (give the start as latitude_deg and "
          "longitude_deg, or an origin)");
    frame->ToLocal(ReadLatLon(m), north_m, east_m);
  } else {
    *north_m = m.PlainNumber("north_m");
    *east_m = m.PlainNumber("east_m");
  }
}

void ReadEnvironment(MapReader& e, Environment* env) {
  env->rho_kgpm3 = e.OptionalPlainNumber(
                        "water_density_kgpm3", Interval::Closed(980, 1100), "fresh to dense sea water")
                       .value_or(env->rho_kgpm3);
  // Fresh water at 40 C (0.66e-6) to sea water at -2 C (about 1.9e-6); ITTC (2011) tables.
  env->kinematic_viscosity_m2ps =
      e.OptionalPlainNumber("kinematic_viscosity_m2ps", Interval::Closed(0.6e-6, 2.0e-6),
           "water between -2 and 40 C in m^2/s (sea water at 15 C: 1.19e-6, the default)")
          .value_or(env->kinematic_viscosity_m2ps);
  if (std::optional<MapReader> c = e.OptionalSub("current")) {
    const Interval range = Interval::Closed(-kMaxCurrentMps, kMaxCurrentMps);
    if (OneOf(*c, "north_mps", "speed_mps", "north_mps and east_mps", "speed_mps and towards_deg",
            true) == 1) {
      env->current_N_mps =
          Vec3(c->PlainNumber("north_mps", range), c->PlainNumber("east_mps", range), 0);
    } else {
      const double speed = c->PlainNumber("speed_mps", Interval::Closed(0, kMaxCurrentMps));
      const double towards =
          c->PlainNumber("towards_deg", kHeading, "the direction the water flows to") * kRadPerDeg;
      env->current_N_mps = Vec3(speed * std::cos(towards), speed * std::sin(towards), 0);
    }
    // A tide: the current changes linearly in time about reference_time_s (mission time).
    // Range: a 5 m/s M2 tidal stream (the current limit above) changes at most
    // 2 pi 5 m/s / 12.42 h = 2.5 m/s per hour (source: the M2 period, a harmonic tide).
    const Interval rate = Interval::Closed(-kMaxTideRateMpsPerH, kMaxTideRateMpsPerH);
    const double rn =
        c->OptionalPlainNumber("rate_north_mps_per_h", rate, "a tide's rate").value_or(0.0);
    const double re = c->OptionalPlainNumber("rate_east_mps_per_h", rate, "a tide's rate").value_or(0.0);
    env->current_rate_N_mps2 = Vec3(rn, re, 0) / kSecondsPerHour;
    env->current_reference_time_s =
        c->OptionalPlainNumber("reference_time_s", Interval::Closed(-1e7, 1e7)).value_or(0.0);
    c->Finish();
  }
  e.Finish();
}

// A value given on the first entry of a list and inherited by later entries that omit it.
double Inherited(
    MapReader& m, std::size_t index, const char* key, double previous, const Interval& range) {
  if (index == 0) return m.PlainNumber(key, range);
  return m.OptionalPlainNumber(key, range).value_or(previous);
}

// Strictly increasing times, the first at `first` when given.
double ReadTime(MapReader& m, std::size_t index, double previous, bool first_at_zero) {
  const double t = m.PlainNumber("t_s", Interval::NonNegative());
  if (index == 0 && first_at_zero && t != 0)
    m.Fail("t_s", "0: the first entry holds from the start, t_s = 0");
  if (index > 0 && !(t > previous))
    m.Fail("t_s", fmt::format("a time after the previous entry's {} s", previous));
  return t;
}

void ReadSchedule(MapReader& nav, MissionSpec* s) {
  std::vector<MapReader> items = nav.List("schedule", 1, kMaxListLength);
  SetPoints sp;
  double t_prev = 0;
  double depth = 0, heading_deg = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    MapReader& e = items[i];
    TimedSetPoints ts;
    ts.t_s = t_prev = ReadTime(e, i, t_prev, true);
    depth = Inherited(e, i, "depth_m", depth, kDepthRange);
    heading_deg = Inherited(e, i, "heading_deg", heading_deg, kHeading);
    sp.depth_m = depth;
    sp.heading_rad = WrapAngle(heading_deg * kRadPerDeg);
    if (auto p = e.OptionalPlainNumber("pitch_deg", kAttitude)) sp.pitch_rad = *p * kRadPerDeg;
    if (auto r = e.OptionalPlainNumber("roll_deg", kAttitude)) sp.roll_rad = *r * kRadPerDeg;
    e.RefuseRenamed("speed_mps", "sog_mps", "the speed-over-ground set point");
    const int which = OneOf(e, "sog_mps", "rpm", "sog_mps (a speed-over-ground set point)",
        "rpm (a direct propeller command)", i == 0);
    if (which == 1) {
      sp.speed_control = true;
      sp.sog_mps = e.PlainNumber("sog_mps", Interval::Closed(0, kMaxSpeedMps));
    } else if (which == 2) {
      sp.speed_control = false;
      sp.rpm =
          e.PlainNumber("rpm", Interval::Closed(0, kMaxRpm), "propeller rpm; astern is not modelled");
    }
    e.Finish();
    ts.set_points = sp;
    s->schedule.push_back(ts);
  }
}

void ReadWaypoints(MapReader& nav, const std::optional<LocalGeoFrame>& frame, MissionSpec* s) {
  std::vector<MapReader> items = nav.List("waypoints", 1, kMaxListLength);
  double depth = 0, speed = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    MapReader& e = items[i];
    Waypoint w;
    ReadPosition(e, frame, &w.north_m, &w.east_m);
    w.depth_m = depth = Inherited(e, i, "depth_m", depth, kDepthRange);
    e.RefuseRenamed("speed_mps", "sog_mps", "the leg's speed-over-ground set point");
    w.sog_mps = speed = Inherited(e, i, "sog_mps", speed, Interval::OpenClosed(0, kMaxSpeedMps));
    e.Finish();
    s->waypoints.push_back(w);
  }
}

void ReadNavigation(MapReader& nav, const std::optional<LocalGeoFrame>& frame, MissionSpec* s) {
  const std::string mode = nav.String("mode");
  const char* guidance_keys[] = {"acceptance_radius_m", "lookahead_m", "integral_gain"};
  if (mode == "waypoint") {
    s->mode = NavigationMode::kWaypoint;
    if (nav.Has("schedule"))
      nav.Fail(
          "schedule", "no schedule in waypoint mode: each waypoint gives its leg's depth_m and sog_mps");
    ReadWaypoints(nav, frame, s);
    GuidanceOptions& g = s->guidance;
    g.acceptance_radius_m = nav.OptionalPlainNumber("acceptance_radius_m", Interval::Positive())
                                .value_or(g.acceptance_radius_m);
    g.lookahead_m = nav.OptionalPlainNumber("lookahead_m", Interval::Positive()).value_or(g.lookahead_m);
    g.integral_gain =
        nav.OptionalPlainNumber("integral_gain", Interval::NonNegative(), "ILOS sigma; 0 for plain LOS")
            .value_or(g.integral_gain);
  } else if (mode == "pilot" || mode == "heading") {
    s->mode = mode == "pilot" ? NavigationMode::kPilot : NavigationMode::kHeading;
    if (nav.Has("waypoints"))
      nav.Fail("waypoints",
          fmt::format("no waypoints in {} mode (they belong to navigation mode: waypoint)", mode));
    for (const char* k : guidance_keys)
      if (nav.Has(k)) nav.Fail(k, fmt::format("no {} in {} mode (waypoint mode only)", k, mode));
    ReadSchedule(nav, s);
  } else {
    nav.Fail("mode", "one of pilot, heading, waypoint");
  }
  nav.Finish();
}

void ReadBallast(MapReader& r, const Vehicle& v, MissionSpec* s) {
  std::vector<MapReader> items = r.List("ballast", 1, kMaxListLength);
  double t_prev = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    MapReader& e = items[i];
    BallastCommand b;
    b.t_s = t_prev = ReadTime(e, i, t_prev, false);
    if (!e.Has("fore_kg") && !e.Has("aft_kg"))
      e.Fail("fore_kg", "fore_kg and/or aft_kg: the tank fill from this time on");
    const auto capacity = [](const TankT& t) {
      return std::pair{Interval::Closed(0, t.capacity_kg),
          fmt::format("the {} tank holds {} kg", t.name, t.capacity_kg)};
    };
    const auto [fore_range, fore_why] = capacity(v.mass.fore);
    const auto [aft_range, aft_why] = capacity(v.mass.aft);
    b.fore_kg = e.OptionalPlainNumber("fore_kg", fore_range, fore_why).value_or(-1);
    b.aft_kg = e.OptionalPlainNumber("aft_kg", aft_range, aft_why).value_or(-1);
    e.Finish();
    s->ballast.push_back(b);
  }
}

void ReadPayload(MapReader& p, const Vehicle& v, MissionSpec* s) {
  PayloadPayout& pay = s->payload;
  pay.initial_kg =
      p.PlainNumber("initial_kg", Interval::NonNegative(), "net in-water mass aboard at the start");
  // Paid out at `rate_kg_per_km` until `until_km` or until gone; with only `until_km`,
  // evenly over that distance.
  const std::optional<double> rate_kg_per_km =
      p.OptionalPlainNumber("rate_kg_per_km", Interval::NonNegative());
  const std::optional<double> until_km = p.OptionalPlainNumber("until_km", Interval::NonNegative());
  if (rate_kg_per_km) {
    pay.rate_kg_per_m = *rate_kg_per_km / 1000.0;
    pay.until_m = until_km ? *until_km * 1000.0
                           : (pay.rate_kg_per_m > 0 ? pay.initial_kg / pay.rate_kg_per_m : 0.0);
  } else if (until_km) {
    if (!(*until_km > 0))
      p.Fail("until_km", "a distance > 0 to pay the payload out over (or give rate_kg_per_km)");
    pay.until_m = *until_km * 1000.0;
    pay.rate_kg_per_m = pay.initial_kg / pay.until_m;
  } else {
    pay.rate_kg_per_m = 0;
    pay.until_m = 0;
  }
  pay.compensate = p.OptionalPlainBool("compensate").value_or(true);
  p.Finish();

  if (!pay.compensate) return;
  // The tanks must be able to take up the water that replaces the payload paid out, split
  // as the core splits it (core/mission.cc: the cg does not move), from the start fills.
  double fore = v.mass.fore.initial_fill_kg, aft = v.mass.aft.initial_fill_kg;
  if (!s->ballast.empty() && s->ballast.front().t_s <= 0) {
    if (s->ballast.front().fore_kg >= 0) fore = s->ballast.front().fore_kg;
    if (s->ballast.front().aft_kg >= 0) aft = s->ballast.front().aft_kg;
  }
  const double xf = v.mass.fore.position_m.x(), xa = v.mass.aft.position_m.x(),
               xp = v.mass.payload_position_m.x();
  const double fore_share = std::abs(xf - xa) > 1e-9 ? (xp - xa) / (xf - xa) : 0.5;
  const double paid = std::min(pay.initial_kg, pay.rate_kg_per_m * pay.until_m);
  const double fore_end = fore + fore_share * paid, aft_end = aft + (1 - fore_share) * paid;
  const double slack_kg = 1e-6;
  if (fore_end > v.mass.fore.capacity_kg + slack_kg || aft_end > v.mass.aft.capacity_kg + slack_kg)
    p.Fail("initial_kg",
        fmt::format("a payout the tanks can compensate: paying out {:.1f} kg fills the fore tank from "
                    "{:.1f} to {:.1f} kg "
                    "(capacity {:.1f}) and the aft tank from {:.1f} to {:.1f} kg (capacity {:.1f}); "
                    "empty the tanks "
                    "at t_s = 0 in `ballast` or set compensate: false",
            paid, fore, fore_end, v.mass.fore.capacity_kg, aft, aft_end, v.mass.aft.capacity_kg));
}

void ReadStop(MapReader& st, MissionSpec* s) {
  StopConditions& stop = s->stop;
  if (OneOf(st, "max_time_s", "max_time_h", "max_time_s", "max_time_h", true) == 1)
    stop.max_time_s = st.PlainNumber("max_time_s", Interval::Positive());
  else stop.max_time_s = st.PlainNumber("max_time_h", Interval::Positive()) * 3600.0;
  stop.at_last_waypoint = st.OptionalPlainBool("at_last_waypoint").value_or(stop.at_last_waypoint);
  stop.soc_reserve =
      st.OptionalPlainNumber("battery_reserve_soc", Interval::ClosedOpen(0, 1), "state of charge")
          .value_or(stop.soc_reserve);
  stop.max_depth_m =
      st.OptionalPlainNumber("max_depth_m", Interval::Positive()).value_or(stop.max_depth_m);
  st.Finish();
}

// A stop condition the mission contradicts from its start or by its own orders: the run would
// end at once, fail by design, or never reach an order (issue 14: "a mission whose start
// violates its own stop condition is refused").  Called after navigation, ballast and stop.
void CheckStopAgainstStart(const MapReader& st, const Vehicle& v, const MissionSpec& s) {
  const double max_depth = s.stop.max_depth_m;
  if (st.Has("max_depth_m")) {
    if (!(s.start_depth_m < max_depth))
      st.Fail("max_depth_m",
          fmt::format("a depth below the start's depth_m = {} m (the run would fail at its first step)",
              s.start_depth_m));
    for (std::size_t k = 0; k < s.schedule.size(); ++k)
      if (s.schedule[k].set_points.depth_m >= max_depth)
        st.Fail("max_depth_m",
            fmt::format("a depth below every depth set point (navigation.schedule[{}].depth_m = {} m "
                        "orders the vehicle past it)",
                k, s.schedule[k].set_points.depth_m));
    for (std::size_t k = 0; k < s.waypoints.size(); ++k)
      if (s.waypoints[k].depth_m >= max_depth)
        st.Fail("max_depth_m",
            fmt::format("a depth below every waypoint (navigation.waypoints[{}].depth_m = {} m orders "
                        "the vehicle past it)",
                k, s.waypoints[k].depth_m));
  }
  if (st.Has("battery_reserve_soc") && !(s.stop.soc_reserve < v.power.initial_soc))
    st.Fail("battery_reserve_soc",
        fmt::format("a reserve below the vehicle's initial state of charge {} (power.yaml "
                    "initial_soc): the run would stop at its first step",
            v.power.initial_soc));
  const char* time_key = st.Has("max_time_s") ? "max_time_s" : "max_time_h";
  for (std::size_t k = 0; k < s.schedule.size(); ++k)
    if (s.schedule[k].t_s >= s.stop.max_time_s)
      st.Fail(
          time_key, fmt::format("a time after every schedule entry (navigation.schedule[{}].t_s = {} s "
                                "would never be flown; max_time is {} s)",
                        k, s.schedule[k].t_s, s.stop.max_time_s));
  for (std::size_t k = 0; k < s.ballast.size(); ++k)
    if (s.ballast[k].t_s >= s.stop.max_time_s)
      st.Fail(
          time_key, fmt::format("a time after every ballast order (ballast[{}].t_s = {} s would never "
                                "be carried out; max_time is {} s)",
                        k, s.ballast[k].t_s, s.stop.max_time_s));
}

// The times the depth set point was ordered down, then back up.
bool ScheduleDiveClimb(const MissionSpec& s, double* dive_s, double* climb_s) {
  std::size_t k = 1;
  for (; k < s.schedule.size(); ++k)
    if (s.schedule[k].set_points.depth_m > s.schedule[k - 1].set_points.depth_m) break;
  if (k >= s.schedule.size()) return false;
  *dive_s = s.schedule[k].t_s;
  for (++k; k < s.schedule.size(); ++k) {
    if (s.schedule[k].set_points.depth_m < s.schedule[k - 1].set_points.depth_m) {
      *climb_s = s.schedule[k].t_s;
      return true;
    }
  }
  return false;
}

void ReadAnalysis(MapReader& a, MissionFile* mf) {
  if (std::optional<MapReader> dc = a.OptionalSub("dive_climb")) {
    DiveClimbRequest req;
    double dive = 0, climb = 0;
    const bool waypoint = mf->spec.mode == NavigationMode::kWaypoint;
    const bool from_schedule = !waypoint && ScheduleDiveClimb(mf->spec, &dive, &climb);
    req.dive_order_s = dc->OptionalPlainNumber("dive_order_s", Interval::NonNegative());
    req.climb_order_s = dc->OptionalPlainNumber("climb_order_s", Interval::NonNegative());
    if (!waypoint && (!req.dive_order_s || !req.climb_order_s)) {
      if (!from_schedule)
        dc->Fail(req.dive_order_s ? "climb_order_s" : "dive_order_s",
            "dive_order_s and climb_order_s, or a schedule whose depth set point goes down and then up");
      if (!req.dive_order_s) req.dive_order_s = dive;
      if (!req.climb_order_s) req.climb_order_s = climb;
    }
    if (req.dive_order_s && req.climb_order_s && !(*req.climb_order_s > *req.dive_order_s))
      dc->Fail("climb_order_s", fmt::format("a time after the dive order at {} s", *req.dive_order_s));
    req.upper_m = dc->OptionalPlainNumber("upper_m", kDepthRange).value_or(req.upper_m);
    req.lower_m = dc->OptionalPlainNumber("lower_m", kDepthRange).value_or(req.lower_m);
    if (!(req.lower_m > req.upper_m))
      dc->Fail("lower_m", fmt::format("a depth below upper_m = {} m", req.upper_m));
    dc->Finish();
    mf->dive_climb = req;
  }
  if (std::optional<MapReader> st = a.OptionalSub("steady")) {
    SteadyRequest req;
    req.from_s = st->PlainNumber("from_s", Interval::NonNegative());
    req.to_s = st->OptionalPlainNumber("to_s", Interval::Positive()).value_or(req.to_s);
    if (!(req.to_s > req.from_s))
      st->Fail("to_s", fmt::format("a time after from_s = {} s", req.from_s));
    st->Finish();
    mf->steady = req;
  }
  a.Finish();
}

// The integrator's tolerances and step limit (IntegratorOptions), each optional over the
// defaults.  The ranges keep CVODE meaningful: a relative tolerance near the double
// precision or above 1 %, or an absolute one of zero, is refused.
void ReadIntegrator(MapReader& r, IntegratorOptions* o) {
  const Interval rel = Interval::Closed(1e-12, 1e-2), abs = Interval::OpenClosed(0.0, 1e6);
  auto take = [&](const char* key, const Interval& range, double* v) {
    if (std::optional<double> x = r.OptionalPlainNumber(key, range)) *v = *x;
  };
  take("relative_tolerance", rel, &o->relative_tolerance);
  take("abs_tol_velocity", abs, &o->abs_tol_velocity);
  take("abs_tol_position", abs, &o->abs_tol_position);
  take("abs_tol_quaternion", abs, &o->abs_tol_quaternion);
  take("abs_tol_actuator", abs, &o->abs_tol_actuator);
  take("abs_tol_tank", abs, &o->abs_tol_tank);
  take("abs_tol_energy", abs, &o->abs_tol_energy);
  take("max_step_s", Interval::OpenClosed(0.0, 3600.0), &o->max_step_s);
  if (std::optional<std::string> j = r.OptionalString("jacobian")) {
    if (*j == "exact") o->jacobian = JacobianMethod::kExact;
    else if (*j == "differences") o->jacobian = JacobianMethod::kDifferences;
    else
      r.Fail("jacobian",
          "exact (the right-hand side on dual numbers) or differences (CVODE's difference "
          "quotients)");
  }
  r.Finish();
}

// What the control computer sees: `navigation_solution` (truth or estimated), its seed and
// aids (sea floor, beacon, GPS), and the recovery point (core/navigation.h).
void ReadNavigationSolution(MapReader& r, const std::optional<LocalGeoFrame>& frame,
    const fs::path& vehicle_folder, MissionSpec* s) {
  NavigationSolutionSpec& n = s->navigation_solution;
  if (r.Has("navigation_solution")) {
    const std::string source = r.String("navigation_solution");
    if (source == "estimated") n.source = NavigationSource::kEstimated;
    else if (source != "truth")
      r.Fail("navigation_solution",
          "truth (the control computer sees the true state) or estimated (the instruments of "
          "sensors.yaml and the navigation filter)");
  } else {
    r.OptionalString("navigation_solution");  // asked for, so that a misspelling is named
  }
  const bool estimated = n.source == NavigationSource::kEstimated;
  for (const char* k : {"navigation_seed", "navigation_aids"})
    if (!estimated && r.Has(k)) r.Fail(k, fmt::format("no {} unless navigation_solution: estimated", k));
  if (estimated) {
    if (!HasSensorsFile(vehicle_folder))
      r.Fail(
          "navigation_solution", fmt::format("truth, or a vehicle with a sensors.yaml (there is no {})",
                                     (vehicle_folder / "sensors.yaml").string()));
    n.sensors = ReadSensors(vehicle_folder);
    if (std::optional<double> seed =
            r.OptionalPlainNumber("navigation_seed", Interval::Closed(0, 4294967295.0),
                "a whole number: the seed of the instruments' noise and biases")) {
      if (*seed != std::floor(*seed)) r.Fail("navigation_seed", "a whole number");
      n.seed = static_cast<std::uint64_t>(*seed);
    }
  }
  if (std::optional<MapReader> a = r.OptionalSub("navigation_aids")) {
    n.bottom_depth_m = a->OptionalPlainNumber("bottom_depth_m", Interval::OpenClosed(0, kMaxDepthM),
                            "the sea floor's depth, for the DVL's bottom lock (absent: out of range)")
                           .value_or(n.bottom_depth_m);
    n.start_position_sigma_m =
        a->OptionalPlainNumber("start_position_sigma_m", Interval::OpenClosed(0, 1e5),
             "how well the start position is known, 1-sigma per axis")
            .value_or(n.start_position_sigma_m);
    if (std::optional<MapReader> b = a->OptionalSub("beacon")) {
      n.fixes.beacon = true;
      ReadPosition(*b, frame, &n.fixes.beacon_ned_m(0), &n.fixes.beacon_ned_m(1));
      n.fixes.beacon_ned_m(2) = b->PlainNumber("depth_m", kDepthRange);
      n.fixes.beacon_range_m =
          b->PlainNumber("range_m", Interval::OpenClosed(0, 1e5), "the slant range of fixes");
      b->Finish();
      if (!(n.sensors.beacon_fix_noise_m > 0))
        a->Fail("beacon",
            "no beacon unless the vehicle's sensors.yaml has a beacon section with fix_noise_m > 0");
    }
    if (a->Has("gps")) {
      n.fixes.gps = a->PlainBool("gps");
      if (n.fixes.gps && !(n.sensors.gps_noise_m > 0))
        a->Fail("gps", "false: the vehicle's sensors.yaml has no gps section with noise_m > 0");
    }
    a->Finish();
  }
  if (std::optional<MapReader> rc = r.OptionalSub("recovery")) {
    RecoveryPoint p;
    ReadPosition(*rc, frame, &p.north_m, &p.east_m);
    p.capture_radius_m = rc->PlainNumber("capture_radius_m", Interval::OpenClosed(0, 1e5),
        "how close to the recovery point counts as back");
    rc->Finish();
    n.recovery = p;
  }
}

}  // namespace

void ControllerOverrides::ApplyTo(ControllerGains* gains) const {
  if (rate_hz) gains->rate_hz = *rate_hz;
  if (mode) gains->mode = *mode;
}

MissionFile ReadMission(const fs::path& path) {
  MapReader r = OpenYamlMap(path);
  MissionFile mf;
  mf.file = path;
  MissionSpec& s = mf.spec;
  s.name = r.String("name");
  if (s.name.empty()) r.Fail("name", "a non-empty mission name");
  r.OptionalString("description");

  mf.vehicle = r.String("vehicle");
  const std::optional<fs::path> folder = FindVehicleFolder(mf.vehicle, path.parent_path());
  if (!folder) r.Fail("vehicle", VehicleExpectation() + " (a folder is relative to the mission file)");
  mf.vehicle_folder = *folder;
  const Vehicle v = ReadVehicle(*folder);

  if (std::optional<MapReader> c = r.OptionalSub("controller")) {
    mf.controller.rate_hz =
        c->OptionalPlainNumber("rate_hz", Interval::OpenClosed(0, 1000), "control computer rate");
    if (std::optional<std::string> mode = c->OptionalString("mode")) {
      const auto it = std::find(v.mode_names.begin(), v.mode_names.end(), *mode);
      if (it == v.mode_names.end()) {
        std::string names;
        for (const std::string& n : v.mode_names) names += (names.empty() ? "" : ", ") + n;
        c->Fail("mode", fmt::format("one of the modes of {}: {}", v.name, names));
      }
      mf.controller.mode = static_cast<int>(it - v.mode_names.begin());
    }
    c->Finish();
  }

  // The local plane: about `origin`, or about a geographic start.
  std::optional<LocalGeoFrame> frame;
  if (std::optional<MapReader> o = r.OptionalSub("origin")) {
    mf.origin = ReadLatLon(*o);
    o->Finish();
    frame.emplace(*mf.origin);
  }
  MapReader st = r.Sub("start");
  if (OneOf(st, "latitude_deg", "north_m", "latitude_deg and longitude_deg", "north_m and east_m",
          false) == 1) {
    const GeoPoint p = ReadLatLon(st);
    if (!mf.origin) {
      mf.origin = p;
      frame.emplace(p);
    }
    frame->ToLocal(p, &s.start_north_m, &s.start_east_m);
  } else {
    // A local start, (0, 0) if not given; absent keys are asked for all the same, so that
    // a misspelling of one is named.
    st.OptionalPlainNumber("latitude_deg");
    if (st.Has("north_m") || st.Has("east_m")) {
      s.start_north_m = st.PlainNumber("north_m");
      s.start_east_m = st.PlainNumber("east_m");
    } else {
      st.OptionalPlainNumber("north_m");
      st.OptionalPlainNumber("east_m");
    }
  }
  s.start_depth_m = st.PlainNumber("depth_m", kDepthRange);
  s.start_heading_rad = WrapAngle(st.PlainNumber("heading_deg", kHeading) * kRadPerDeg);
  st.RefuseRenamed("speed_mps", "stw_mps", "the start speed through the water");
  s.start_stw_mps = st.PlainNumber("stw_mps", Interval{0.05, kMaxSpeedMps, true, false},
      "through the water; the vehicle starts trimmed at it");
  st.Finish();

  if (std::optional<MapReader> e = r.OptionalSub("environment")) ReadEnvironment(*e, &s.environment);

  MapReader nav = r.Sub("navigation");
  ReadNavigation(nav, frame, &s);

  if (r.Has("ballast")) {
    ReadBallast(r, v, &s);
  } else {
    r.OptionalSub("ballast");  // asked for, so that a misspelling is named
  }
  if (std::optional<MapReader> p = r.OptionalSub("payload")) {
    ReadPayload(*p, v, &s);
  } else {
    s.payload.initial_kg = v.mass.payload_kg;  // the vehicle file's payload, kept aboard
  }

  if (std::optional<MapReader> o = r.OptionalSub("output")) {
    s.output_interval_s = o->PlainNumber("interval_s", Interval::Positive());
    o->Finish();
  }
  MapReader stop = r.Sub("stop");
  ReadStop(stop, &s);
  CheckStopAgainstStart(stop, v, s);
  if (r.Has("faults")) {
    const int mode = mf.controller.mode ? *mf.controller.mode : ReadControllerGains(*folder, v).mode;
    ReadFaults(r, v, mode, &s);  // after the stop: a fault's time is within the mission
  } else {
    r.OptionalSub("faults");  // asked for, so that a misspelling is named
  }
  if (std::optional<MapReader> a = r.OptionalSub("analysis")) ReadAnalysis(*a, &mf);
  if (std::optional<MapReader> in = r.OptionalSub("integrator")) ReadIntegrator(*in, &mf.integrator);
  ReadNavigationSolution(r, frame, *folder, &s);
  r.Finish();

  std::string why;
  if (!s.IsValid(&why))
    throw InputError(r.file(), 0, "", "", "a mission that passes MissionSpec::IsValid (" + why + ")");
  return mf;
}

}  // namespace simauv
