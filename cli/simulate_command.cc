// simauv simulate: a mission file flown closed loop, or an open-loop (pilot) time history
// from commanded rpm and planes.
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <optional>

#include "cli/command.h"
#include "core/battery.h"
#include "core/manoeuvre_metrics.h"
#include "core/mission.h"
#include "core/simulator.h"
#include "core/trim.h"
#include "missions/control_reader.h"
#include "missions/csv_table.h"
#include "missions/input_error.h"
#include "missions/mission_reader.h"
#include "missions/time_series_log.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

constexpr double kDeg = 180.0 / M_PI;
namespace fs = std::filesystem;

struct SimulateArgs {
  std::string mission;
  std::string vehicle = "theseus";
  std::string pilot;
  double duration_s = 300;
  double dt_s = 1.0;
  double start_speed_mps = 2.0;
  double depth_m = 50;
  double heading_deg = 0;
  int mode = 1;
  double current_north = 0, current_east = 0;
  std::string out;  // default: out/<mission file stem>, or out/simulate in open loop
  bool json = false;
};

// The pilot file: t_s and rpm, then virtual commands (rudder_deg, sternplane_deg,
// bowplane_deg, roll_deg, mixed by the control mode) and/or per-plane `<name>_deg`
// columns, which are added; optional fore_fill_kg, aft_fill_kg.
PilotSchedule ReadPilot(const std::string& path, const Vehicle& v, int mode) {
  const CsvTable t = ReadCsvTable(path);
  const int it = t.Require("t_s"), irpm = t.Require("rpm");
  const char* virt_names[kNumVirtualCommands] = {"rudder_deg", "sternplane_deg", "bowplane_deg", "roll_deg"};
  int ivirt[kNumVirtualCommands];
  for (int k = 0; k < kNumVirtualCommands; ++k) ivirt[k] = t.Find(virt_names[k]);
  std::vector<int> iplane;
  for (const auto& p : v.planes) iplane.push_back(t.Find(p.name + "_deg"));
  const int ifore = t.Find("fore_fill_kg"), iaft = t.Find("aft_fill_kg");
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& name = t.columns[c];
    bool known = name == "t_s" || name == "rpm" || name == "fore_fill_kg" || name == "aft_fill_kg";
    for (auto* vn : virt_names) known = known || name == vn;
    for (const auto& p : v.planes) known = known || name == p.name + "_deg";
    if (!known) {
      std::string planes;
      for (const auto& p : v.planes) planes += ", " + p.name + "_deg";
      throw InputError(path, 1, "", "unknown column '" + name + "'",
                       "t_s, rpm, rudder_deg, sternplane_deg, bowplane_deg, roll_deg, fore_fill_kg, aft_fill_kg" + planes);
    }
  }
  PilotSchedule s;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    if (!s.t_s.empty() && row[it] <= s.t_s.back())
      throw InputError(path, t.row_line[r], "t_s", fmt::format("{}", row[it]),
                       fmt::format("a time after the previous row's {} s", s.t_s.back()));
    if (row[irpm] < 0)
      throw InputError(path, t.row_line[r], "rpm", fmt::format("{}", row[irpm]), "rpm >= 0 (astern is not modelled)");
    ActuatorCommand c;
    c.rpm = row[irpm];
    Eigen::Vector4d virt = Eigen::Vector4d::Zero();
    for (int k = 0; k < kNumVirtualCommands; ++k)
      if (ivirt[k] >= 0) virt(k) = row[ivirt[k]] / kDeg;
    for (std::size_t i = 0; i < v.planes.size(); ++i) {
      c.plane_rad[i] = v.mixing[mode].row(i).dot(virt);
      if (iplane[i] >= 0) c.plane_rad[i] += row[iplane[i]] / kDeg;
    }
    c.fore_fill_kg = ifore >= 0 ? row[ifore] : -1;
    c.aft_fill_kg = iaft >= 0 ? row[iaft] : -1;
    s.t_s.push_back(row[it]);
    s.command.push_back(c);
  }
  if (s.t_s.front() > 0)
    throw InputError(path, t.row_line[0], "t_s", fmt::format("{}", s.t_s.front()), "the first row at t_s = 0");
  return s;
}

nlohmann::json IntegratorJson(const IntegratorStats& s, const IntegratorOptions& o) {
  return {{"method", "CVODE BDF, dense direct"}, {"steps", s.steps}, {"rhs_evals", s.rhs_evals},
          {"jacobian_evals", s.jacobian_evals}, {"nonlinear_iters", s.nonlinear_iters},
          {"error_test_fails", s.error_test_fails}, {"convergence_fails", s.convergence_fails}, {"linear_setups", s.linear_setups},
          {"last_step_s", Num(s.last_step_s, 6)}, {"relative_tolerance", o.relative_tolerance},
          {"max_step_s", o.max_step_s}};
}

int RunOpenLoop(const SimulateArgs& a) {
  const Vehicle v = ReadVehicle(ResolveVehicle(a.vehicle));
  Environment env;
  env.current_N_mps = Vec3(a.current_north, a.current_east, 0);
  TrimOptions to;
  to.speed_mps = a.start_speed_mps;
  to.depth_m = a.depth_m;
  to.control_mode = a.mode - 1;
  const TrimResult trim = SolveTrim(v, env, to);
  if (!trim.converged)
    throw NumericalFailure(fmt::format("initial trim at {} m/s failed: {}", a.start_speed_mps, trim.message));
  StateVector<double> x0 = trim.state;
  // Turn the trimmed state to the requested heading.
  const Eigen::Vector3d e = EulerFromQuaternion<double>(x0(9), x0(10), x0(11), x0(12));
  x0.segment<4>(StateIndex::kQw) = QuaternionFromEuler(e(0), e(1), a.heading_deg / kDeg);
  PilotSchedule sched;
  if (a.pilot.empty()) {
    sched.t_s = {0.0};
    sched.command = {trim.command};
  } else {
    sched = ReadPilot(a.pilot, v, a.mode - 1);
  }
  const SimulationResult res = SimulatePilot(v, env, x0, sched, a.duration_s, a.dt_s);
  const fs::path out(a.out.empty() ? "out/simulate" : a.out);
  WriteFileAtomically(out / "timeseries.csv", TimeSeriesCsv(v, env, res));

  using I = StateIndex;
  double dist_ground = 0, dist_water = 0, max_depth = 0, min_pitch = 1e9, max_pitch = -1e9;
  for (std::size_t k = 0; k < res.samples.size(); ++k) {
    const auto& x = res.samples[k].x;
    max_depth = std::max(max_depth, x(I::kDown));
    const Eigen::Vector3d eu = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
    min_pitch = std::min(min_pitch, eu(1));
    max_pitch = std::max(max_pitch, eu(1));
    if (k > 0) {
      const auto& xp = res.samples[k - 1].x;
      const double dt = res.samples[k].t_s - res.samples[k - 1].t_s;
      dist_ground += (x.segment<2>(I::kNorth) - xp.segment<2>(I::kNorth)).norm();
      dist_water += 0.5 * dt * (x.segment<3>(I::kU).norm() + xp.segment<3>(I::kU).norm());
    }
  }
  const auto& xf = res.samples.back().x;
  nlohmann::json j;
  j["status"] = res.ok ? "done" : "integrator_failure";
  if (!res.ok) j["message"] = res.message;
  j["vehicle"] = v.name;
  j["mode"] = "pilot";
  j["duration_s"] = Num(res.samples.back().t_s, 3);
  j["distance_over_ground_m"] = Num(dist_ground, 2);
  j["distance_through_water_m"] = Num(dist_water, 2);
  j["energy_Wh"] = Num(xf(I::kEnergy) / 3600.0, 3);
  j["final_soc"] = Num(StateOfCharge(v.power, xf(I::kEnergy)), 6);
  j["max_depth_m"] = Num(max_depth, 3);
  j["min_pitch_deg"] = Num(min_pitch * kDeg, 3);
  j["max_pitch_deg"] = Num(max_pitch * kDeg, 3);
  j["initial_trim"] = {{"speed_mps", Num(trim.speed_mps, 4)}, {"rpm", Num(trim.rpm, 3)}, {"pitch_deg", Num(trim.pitch_rad * kDeg, 4)}};
  j["integrator"] = IntegratorJson(res.stats, IntegratorOptions{});
  j["wall_time_s"] = Num(res.wall_time_s, 4);
  j["real_time_factor"] = Num(res.wall_time_s > 0 ? res.samples.back().t_s / res.wall_time_s : 0, 1);
  j["config"] = {{"vehicle", a.vehicle}, {"pilot", a.pilot}, {"duration_s", a.duration_s}, {"dt_s", a.dt_s},
                 {"start_speed_mps", a.start_speed_mps}, {"depth_m", a.depth_m}, {"heading_deg", a.heading_deg},
                 {"mode", a.mode}, {"current_north_mps", a.current_north}, {"current_east_mps", a.current_east}};
  WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");
  if (a.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{}: {:.0f} s simulated in {:.2f} s wall ({:.0f}x real time), {} CVODE steps\n", v.name,
               res.samples.back().t_s, res.wall_time_s, j["real_time_factor"].get<double>(), res.stats.steps);
    fmt::print("distance {:.0f} m over ground, {:.0f} m through water; energy {:.1f} Wh; final SOC {:.4f}\n",
               dist_ground, dist_water, xf(I::kEnergy) / 3600.0, StateOfCharge(v.power, xf(I::kEnergy)));
    fmt::print("depth max {:.2f} m; pitch {:.2f} to {:.2f} deg\nwrote {} and {}\n", max_depth, min_pitch * kDeg,
               max_pitch * kDeg, (out / "timeseries.csv").string(), (out / "summary.json").string());
  }
  if (!res.ok) throw NumericalFailure(res.message);
  return kDone;
}

// --- Mission mode ----------------------------------------------------------------------

const char* ModeName(NavigationMode m) {
  switch (m) {
    case NavigationMode::kPilot: return "pilot";
    case NavigationMode::kHeading: return "heading";
    case NavigationMode::kWaypoint: return "waypoint";
  }
  return "?";
}

nlohmann::json GainsJson(const ControllerGains& g, const Vehicle& v) {
  auto matrix = [](const GainMatrix& m) {
    nlohmann::json j;
    for (int r = 0; r < kNumVirtualCommands; ++r) {
      std::vector<double> row;
      for (int c = 0; c < kNumChannels; ++c) row.push_back(m(r, c));
      j[kGainRowNames[r]] = row;
    }
    return j;
  };
  return {{"rate_hz", g.rate_hz}, {"mode", v.mode_names[g.mode]}, {"mode_index", g.mode},
          {"channels", {"yaw", "pitch", "roll", "yaw_rate", "pitch_rate", "roll_rate", "depth", "depth_rate"}},
          {"feedback", matrix(g.feedback)}, {"integral", matrix(g.integral)}, {"feedforward", matrix(g.feedforward)},
          {"pitch_correction_deg", g.pitch_correction_rad * kDeg}, {"virtual_limit_deg", g.virtual_limit_rad * kDeg},
          {"integrator_limit", g.integrator_limit},
          {"speed", {{"kp_rpm_per_mps", g.speed_kp_rpm_per_mps}, {"ki_rpm_per_m", g.speed_ki_rpm_per_m},
                     {"kd_rpm_s_per_mps", g.speed_kd_rpm_s_per_mps}, {"integrator_limit_m", g.speed_integrator_limit_m}}},
          {"set_point_limits", {{"depth_rate_mps", g.depth_rate_limit_mps},
                                {"heading_rate_degps", g.heading_rate_limit_radps * kDeg},
                                {"speed_rate_mps2", g.speed_rate_limit_mps2}}}};
}

nlohmann::json SpecJson(const MissionFile& mf, const LocalGeoFrame* frame) {
  const MissionSpec& s = mf.spec;
  nlohmann::json j;
  j["name"] = s.name;
  j["navigation_mode"] = ModeName(s.mode);
  j["start"] = {{"north_m", s.start_north_m}, {"east_m", s.start_east_m}, {"depth_m", s.start_depth_m},
                {"heading_deg", s.start_heading_rad * kDeg}, {"speed_mps", s.start_speed_mps}};
  if (frame) {
    j["origin"] = {{"latitude_deg", frame->origin().latitude_deg}, {"longitude_deg", frame->origin().longitude_deg},
                   {"frame", "GeographicLib::LocalCartesian, WGS84, height 0; north = ENU y, east = ENU x"}};
    const GeoPoint p = frame->ToGeographic(s.start_north_m, s.start_east_m);
    j["start"]["latitude_deg"] = p.latitude_deg;
    j["start"]["longitude_deg"] = p.longitude_deg;
  }
  j["environment"] = {{"water_density_kgpm3", s.environment.rho_kgpm3}, {"gravity_mps2", s.environment.gravity_mps2},
                      {"current_north_mps", s.environment.current_N_mps.x()},
                      {"current_east_mps", s.environment.current_N_mps.y()}};
  for (const TimedSetPoints& t : s.schedule) {
    nlohmann::json e = {{"t_s", t.t_s}, {"depth_m", t.set_points.depth_m}, {"heading_deg", t.set_points.heading_rad * kDeg},
                        {"pitch_deg", t.set_points.pitch_rad * kDeg}, {"roll_deg", t.set_points.roll_rad * kDeg}};
    if (t.set_points.speed_control) e["speed_mps"] = t.set_points.speed_mps; else e["rpm"] = t.set_points.rpm;
    j["schedule"].push_back(e);
  }
  for (const Waypoint& w : s.waypoints) {
    nlohmann::json e = {{"north_m", w.north_m}, {"east_m", w.east_m}, {"depth_m", w.depth_m}, {"speed_mps", w.speed_mps}};
    if (frame) {
      const GeoPoint p = frame->ToGeographic(w.north_m, w.east_m);
      e["latitude_deg"] = p.latitude_deg;
      e["longitude_deg"] = p.longitude_deg;
    }
    j["waypoints"].push_back(e);
  }
  if (s.mode == NavigationMode::kWaypoint)
    j["guidance"] = {{"acceptance_radius_m", s.guidance.acceptance_radius_m}, {"lookahead_m", s.guidance.lookahead_m},
                     {"integral_gain", s.guidance.integral_gain}};
  j["ballast"] = nlohmann::json::array();
  for (const BallastCommand& b : s.ballast) {
    nlohmann::json e = {{"t_s", b.t_s}};
    if (b.fore_kg >= 0) e["fore_kg"] = b.fore_kg;
    if (b.aft_kg >= 0) e["aft_kg"] = b.aft_kg;
    j["ballast"].push_back(e);
  }
  j["payload"] = {{"initial_kg", s.payload.initial_kg}, {"rate_kg_per_km", s.payload.rate_kg_per_m * 1000},
                  {"until_km", Num(s.payload.until_m / 1000)}, {"compensate", s.payload.compensate}};
  j["output_interval_s"] = s.output_interval_s;
  j["stop"] = {{"max_time_s", s.stop.max_time_s}, {"at_last_waypoint", s.stop.at_last_waypoint},
               {"battery_reserve_soc", s.stop.soc_reserve}, {"max_depth_m", Num(s.stop.max_depth_m)}};
  return j;
}

// The first times the (shaped) depth set point starts down and, after that, up: the dive
// and climb orders of a waypoint mission, whose leg changes are known only from the run.
void OrdersFromRun(const MissionResult& res, double* dive_s, double* climb_s) {
  constexpr double kStepM = 1e-6;
  const auto& s = res.samples;
  std::size_t k = 1;
  for (; k < s.size(); ++k)
    if (s[k].set_points.depth_m > s[k - 1].set_points.depth_m + kStepM) break;
  if (k >= s.size()) return;
  *dive_s = s[k - 1].t_s;
  for (++k; k < s.size(); ++k) {
    if (s[k].set_points.depth_m < s[k - 1].set_points.depth_m - kStepM) {
      *climb_s = s[k - 1].t_s;
      return;
    }
  }
}

// A progress bar on stderr, redrawn in place.
class ProgressBar {
 public:
  void Draw(double fraction) {
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kWidth));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    fmt::print(stderr, "\r[{}{}] {:5.1f} %  {:.1f} s", std::string(filled, '#'), std::string(kWidth - filled, '.'),
               100 * fraction, wall);
    std::fflush(stderr);
    drawn_ = true;
  }
  void Clear() {
    if (drawn_) fmt::print(stderr, "\r{}\r", std::string(80, ' '));
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool drawn_ = false;
};

int RunMissionFile(const SimulateArgs& a) {
  using I = StateIndex;
  const auto wall0 = std::chrono::steady_clock::now();
  const MissionFile mf = ReadMission(a.mission);
  const Vehicle v = ReadVehicle(mf.vehicle_folder);
  ControllerGains gains = ReadControllerGains(mf.vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  std::optional<LocalGeoFrame> frame;
  if (mf.origin) frame.emplace(*mf.origin);
  const IntegratorOptions options;

  const bool tty = isatty(fileno(stderr)) != 0;
  ProgressBar bar;
  std::function<void(double)> progress;
  if (tty) progress = [&bar](double f) { bar.Draw(f); };
  const std::clock_t cpu0 = std::clock();
  const MissionResult res = RunMission(v, gains, mf.spec, options, progress);
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  if (tty) bar.Clear();

  const fs::path out(a.out.empty() ? fs::path("out") / fs::path(a.mission).stem() : fs::path(a.out));
  const MissionSpec& spec = mf.spec;
  WriteFileAtomically(out / "timeseries.csv", TimeSeriesCsv(v, spec.environment, res, frame ? &*frame : nullptr));

  // Extremes: depth, pitch and cross-track over the output samples; the planes' rates and
  // angles over every controller tick (RunMission tracks them).
  double max_depth = 0, max_pitch = 0, max_xte = 0, max_rate = 0, max_angle = 0;
  std::string rate_plane, angle_plane;
  for (const MissionSample& s : res.samples) {
    const Eigen::Vector3d e = EulerFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz));
    max_depth = std::max(max_depth, s.x(I::kDown));
    max_pitch = std::max(max_pitch, std::abs(e(1)));
    max_xte = std::max(max_xte, std::abs(s.cross_track_m));
  }
  for (std::size_t i = 0; i < v.planes.size() && i < res.max_plane_rate_radps.size(); ++i) {
    if (res.max_plane_rate_radps[i] > max_rate) max_rate = res.max_plane_rate_radps[i], rate_plane = v.planes[i].name;
    if (res.max_plane_angle_rad[i] > max_angle) max_angle = res.max_plane_angle_rad[i], angle_plane = v.planes[i].name;
  }
  const bool have = !res.samples.empty();
  const MissionSample* last = have ? &res.samples.back() : nullptr;
  const double duration = have ? last->t_s : 0.0;
  const double sim_wall = res.wall_time_s;

  nlohmann::json j;
  j["status"] = res.ok ? "done" : "failed";
  j["stop_reason"] = res.stop_reason;
  if (!res.message.empty()) j["message"] = res.message;
  j["mission"] = spec.name;
  j["vehicle"] = v.name;
  j["navigation_mode"] = ModeName(spec.mode);
  j["duration_s"] = Num(duration, 3);
  j["duration_h"] = Num(duration / 3600, 4);
  if (have) {
    j["distance_over_ground_m"] = Num(last->distance_ground_m, 2);
    j["distance_through_water_m"] = Num(last->distance_water_m, 2);
    j["energy_Wh"] = Num(last->x(I::kEnergy) / 3600.0, 3);
    j["final_soc"] = Num(StateOfCharge(v.power, last->x(I::kEnergy)), 6);
    j["final_position"] = {{"north_m", Num(last->x(I::kNorth), 2)}, {"east_m", Num(last->x(I::kEast), 2)},
                           {"depth_m", Num(last->x(I::kDown), 3)}};
    if (frame) {
      const GeoPoint p = frame->ToGeographic(last->x(I::kNorth), last->x(I::kEast));
      j["final_position"]["latitude_deg"] = Num(p.latitude_deg, 7);
      j["final_position"]["longitude_deg"] = Num(p.longitude_deg, 7);
    }
    if (spec.mode == NavigationMode::kWaypoint)
      j["waypoints_reached"] = res.stop_reason == "last waypoint" ? static_cast<int>(spec.waypoints.size()) : last->leg;
    j["final_payload_kg"] = Num(last->payload_kg, 3);
    j["final_tanks_kg"] = {{"fore", Num(last->x(I::kFore), 3)}, {"aft", Num(last->x(I::kAft), 3)}};
  }
  j["max_depth_m"] = Num(max_depth, 3);
  j["max_abs_pitch_deg"] = Num(max_pitch * kDeg, 3);
  j["max_abs_cross_track_m"] = Num(max_xte, 3);
  j["max_plane_rate_degps"] = {{"value", Num(max_rate * kDeg, 3)}, {"plane", rate_plane}};
  j["max_plane_angle_deg"] = {{"value", Num(max_angle * kDeg, 3)}, {"plane", angle_plane}};

  std::optional<DiveClimbMetrics> dc;
  if (mf.dive_climb && have) {
    VerticalTrack tr;
    for (const MissionSample& s : res.samples) {
      tr.t_s.push_back(s.t_s);
      tr.depth_m.push_back(s.x(I::kDown));
      tr.pitch_rad.push_back(EulerFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz))(1));
      tr.north_m.push_back(s.x(I::kNorth));
      tr.east_m.push_back(s.x(I::kEast));
    }
    const DiveClimbRequest& q = *mf.dive_climb;
    double dive_s = q.dive_order_s.value_or(-1), climb_s = q.climb_order_s.value_or(-1);
    const bool from_run = !q.dive_order_s || !q.climb_order_s;
    if (from_run) OrdersFromRun(res, &dive_s, &climb_s);
    if (dive_s >= 0 && climb_s > dive_s) {
      dc = AnalyseDiveClimb(tr, dive_s, climb_s, q.upper_m, q.lower_m);
    } else {
      dc = DiveClimbMetrics{};
      dc->message = "the depth set point never went down and then up";
    }
    nlohmann::json d = {{"valid", dc->valid}, {"dive_order_s", Num(dive_s)}, {"climb_order_s", Num(climb_s)},
                        {"orders", from_run ? "from the run's depth set point" : "from the mission"},
                        {"upper_m", q.upper_m}, {"lower_m", q.lower_m}};
    if (!dc->valid) d["message"] = dc->message;
    if (dc->valid) {
      d["dive_rate_mps"] = Num(dc->dive_rate_mps, 4);
      d["climb_rate_mps"] = Num(dc->climb_rate_mps, 4);
      d["dive_trajectory_deg"] = Num(dc->dive_trajectory_rad * kDeg, 3);
      d["climb_trajectory_deg"] = Num(dc->climb_trajectory_rad * kDeg, 3);
      d["max_dive_pitch_deg"] = Num(dc->max_dive_pitch_rad * kDeg, 3);
      d["max_climb_pitch_deg"] = Num(dc->max_climb_pitch_rad * kDeg, 3);
      d["peak_descent_rate_mps"] = Num(dc->peak_descent_rate_mps, 4);
      d["peak_ascent_rate_mps"] = Num(dc->peak_ascent_rate_mps, 4);
    }
    j["dive_climb"] = d;
  }
  if (mf.steady && have) {
    // Means over the window, weighted by the sample spacing.
    double w = 0, sog = 0, stw = 0, rpm = 0, pitch = 0, power = 0;
    for (const MissionSample& s : res.samples) {
      if (s.t_s < mf.steady->from_s || s.t_s > mf.steady->to_s) continue;
      const Eigen::Matrix3d R = RotationFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz));
      const Eigen::Vector3d vg = R * s.x.segment<3>(I::kU) + spec.environment.current_N_mps;
      w += 1;
      sog += vg.head<2>().norm();
      stw += s.x.segment<3>(I::kU).norm();
      rpm += s.x(I::kPropN) * 60;
      pitch += EulerFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz))(1);
      power += s.out.electrical_power_W;
    }
    nlohmann::json d = {{"from_s", mf.steady->from_s}, {"to_s", Num(mf.steady->to_s)}, {"samples", w}};
    if (w > 0)
      d.update({{"sog_mps", Num(sog / w, 4)}, {"stw_mps", Num(stw / w, 4)}, {"rpm", Num(rpm / w, 3)},
                {"pitch_deg", Num(pitch / w * kDeg, 3)}, {"electrical_power_W", Num(power / w, 2)}});
    j["steady"] = d;
  }
  j["integrator"] = IntegratorJson(res.stats, options);
  j["controller_ticks"] = res.controller_ticks;
  j["wall_time_s"] = Num(sim_wall, 4);
  j["real_time_factor"] = Num(sim_wall > 0 ? duration / sim_wall : 0, 1);
  j["cpu_time_s"] = Num(cpu_s, 4);  // of the run; below the wall time on a loaded machine
  j["config"] = {{"mission_file", fs::absolute(a.mission).lexically_normal().string()},
                 {"vehicle", mf.vehicle},
                 {"vehicle_folder", fs::absolute(mf.vehicle_folder).lexically_normal().string()},
                 {"controller", GainsJson(gains, v)},
                 {"mission", SpecJson(mf, frame ? &*frame : nullptr)},
                 {"integrator_options", {{"relative_tolerance", options.relative_tolerance},
                                         {"abs_tol_velocity", options.abs_tol_velocity},
                                         {"abs_tol_position", options.abs_tol_position},
                                         {"abs_tol_quaternion", options.abs_tol_quaternion},
                                         {"abs_tol_actuator", options.abs_tol_actuator},
                                         {"abs_tol_tank", options.abs_tol_tank},
                                         {"abs_tol_energy", options.abs_tol_energy},
                                         {"max_step_s", options.max_step_s},
                                         {"max_steps_per_call", options.max_steps_per_call}}}};
  j["total_wall_time_s"] =
      Num(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(), 4);
  WriteFileAtomically(out / "summary.json", j.dump(2) + "\n");

  if (a.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{} ({}, {} mode): {}, stopped at {} after {:.1f} s ({:.2f} h)\n", spec.name, v.name, ModeName(spec.mode),
               res.ok ? "done" : "FAILED", res.stop_reason, duration, duration / 3600);
    if (!res.message.empty()) fmt::print("  {}\n", res.message);
    if (have) {
      fmt::print("  distance {:.0f} m over ground, {:.0f} m through water; energy {:.1f} Wh; final SOC {:.4f}\n",
                 last->distance_ground_m, last->distance_water_m, last->x(I::kEnergy) / 3600.0,
                 StateOfCharge(v.power, last->x(I::kEnergy)));
      fmt::print("  max depth {:.2f} m, max |pitch| {:.2f} deg, max |cross-track| {:.2f} m, max plane rate {:.2f} deg/s, angle {:.1f} deg\n",
                 max_depth, max_pitch * kDeg, max_xte, max_rate * kDeg, max_angle * kDeg);
    }
    if (dc) {
      if (dc->valid)
        fmt::print("  dive-climb (6-12 m means): dive rate {:.3f} m/s, climb rate {:.3f} m/s, trajectory {:.2f} / {:.2f} deg, "
                   "max pitch {:.2f} / {:.2f} deg\n",
                   dc->dive_rate_mps, dc->climb_rate_mps, dc->dive_trajectory_rad * kDeg, dc->climb_trajectory_rad * kDeg,
                   dc->max_dive_pitch_rad * kDeg, dc->max_climb_pitch_rad * kDeg);
      else
        fmt::print("  dive-climb analysis: {}\n", dc->message);
    }
    if (j.contains("steady") && j["steady"].contains("sog_mps"))
      fmt::print("  steady from {} s: SOG {:.3f} m/s, STW {:.3f} m/s, {:.1f} rpm, pitch {:.2f} deg\n", mf.steady->from_s,
                 j["steady"]["sog_mps"].get<double>(), j["steady"]["stw_mps"].get<double>(),
                 j["steady"]["rpm"].get<double>(), j["steady"]["pitch_deg"].get<double>());
    fmt::print("  {:.2f} s wall ({:.0f}x real time), {:.2f} s CPU; {} CVODE steps, {} RHS evaluations, {} controller ticks\n",
               sim_wall, sim_wall > 0 ? duration / sim_wall : 0.0, cpu_s, res.stats.steps, res.stats.rhs_evals,
               res.controller_ticks);
    fmt::print("  wrote {} and {}\n", (out / "timeseries.csv").string(), (out / "summary.json").string());
  }
  if (!res.ok) throw NumericalFailure(res.stop_reason + (res.message.empty() ? "" : ": " + res.message));
  return kDone;
}

}  // namespace

void RegisterSimulate(CLI::App& app, Action* action) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand(
      "simulate",
      "Fly a mission file closed loop (simauv simulate MISSION.yaml), or, without one, a time history of the vehicle "
      "under commanded rpm and planes (open-loop pilot mode)");
  CLI::Option* mission = sub->add_option("mission", a->mission, "mission YAML file (missions/README.md)")->check(CLI::ExistingFile);
  std::vector<CLI::Option*> open_loop = {
      sub->add_option("--vehicle", a->vehicle, "open loop: vehicle folder or built-in name")->capture_default_str(),
      sub->add_option("--pilot", a->pilot, "open loop: pilot CSV: t_s, rpm, [rudder_deg, sternplane_deg, bowplane_deg, roll_deg], [<plane>_deg]; default: hold the initial trim"),
      sub->add_option("--duration", a->duration_s, "open loop: simulated time, s")->capture_default_str()->check(CLI::Range(1e-3, 1e7)),
      sub->add_option("--dt", a->dt_s, "open loop: output interval, s")->capture_default_str()->check(CLI::Range(1e-3, 3600.0)),
      sub->add_option("--start-speed", a->start_speed_mps, "open loop: initial trimmed speed through the water, m/s")->capture_default_str()->check(CLI::Range(0.1, 10.0)),
      sub->add_option("--depth", a->depth_m, "open loop: initial depth, m")->capture_default_str()->check(CLI::Range(0.0, 11000.0)),
      sub->add_option("--heading", a->heading_deg, "open loop: initial heading, deg")->capture_default_str(),
      sub->add_option("--mode", a->mode, "open loop: control mode 1, 2 or 3 (mixing of virtual commands)")->capture_default_str()->check(CLI::Range(1, 3)),
      sub->add_option("--current-north", a->current_north, "open loop: current towards north, m/s")->capture_default_str(),
      sub->add_option("--current-east", a->current_east, "open loop: current towards east, m/s")->capture_default_str()};
  for (CLI::Option* o : open_loop) mission->excludes(o);
  sub->add_option("--out", a->out, "output folder (default: out/<mission file name>, or out/simulate in open loop)");
  sub->add_flag("--json", a->json, "print the summary JSON");
  sub->callback([a, action] { *action = [a] { return a->mission.empty() ? RunOpenLoop(*a) : RunMissionFile(*a); }; });
}

}  // namespace simauv::cli
