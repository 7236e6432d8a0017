// simauv simulate: open-loop (pilot mode) time history from commanded rpm and planes.
#include <fmt/core.h>

#include <cmath>

#include "cli/command.h"
#include "core/simulator.h"
#include "core/trim.h"
#include "missions/csv_table.h"
#include "missions/input_error.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

constexpr double kDeg = 180.0 / M_PI;

struct SimulateArgs {
  std::string vehicle = "theseus";
  std::string pilot;
  double duration_s = 300;
  double dt_s = 1.0;
  double start_speed_mps = 2.0;
  double depth_m = 50;
  double heading_deg = 0;
  int mode = 1;
  double current_north = 0, current_east = 0;
  std::string out = "out/simulate";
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

std::string TimeSeriesCsv(const Vehicle& v, const Environment& env, const SimulationResult& res) {
  using I = StateIndex;
  std::string s = "t_s,north_m,east_m,depth_m,roll_deg,pitch_deg,heading_deg,u_mps,v_mps,w_mps,"
                  "p_dps,q_dps,r_dps,sog_mps,stw_mps,rpm,rpm_cmd,thrust_N,shaft_power_W,"
                  "electrical_power_W,energy_Wh,soc,fore_kg,aft_kg";
  for (const auto& p : v.planes) s += "," + p.name + "_deg," + p.name + "_cmd_deg";
  s += "\n";
  for (const Sample& smp : res.samples) {
    const auto& x = smp.x;
    const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
    const Eigen::Matrix3d R = RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
    const Eigen::Vector3d vg = R * x.segment<3>(I::kU) + env.current_N_mps;
    double heading = e(2) * kDeg;
    if (heading < 0) heading += 360;
    s += fmt::format("{:.3f},{:.3f},{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},",
                     smp.t_s, x(I::kNorth), x(I::kEast), x(I::kDown), e(0) * kDeg, e(1) * kDeg, heading,
                     x(I::kU), x(I::kV), x(I::kW), x(I::kP) * kDeg, x(I::kQ) * kDeg, x(I::kR) * kDeg);
    s += fmt::format("{:.5f},{:.5f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.5f},{:.6f},{:.3f},{:.3f}",
                     vg.head<2>().norm(), x.segment<3>(I::kU).norm(), x(I::kPropN) * 60, smp.command.rpm,
                     smp.out.thrust_N, smp.out.shaft_power_W, smp.out.electrical_power_W,
                     x(I::kEnergy) / 3600.0, StateOfCharge(v.power, x(I::kEnergy)), x(I::kFore), x(I::kAft));
    for (std::size_t i = 0; i < v.planes.size(); ++i)
      s += fmt::format(",{:.4f},{:.4f}", x(I::kDelta + i) * kDeg, smp.command.plane_rad[i] * kDeg);
    s += "\n";
  }
  return s;
}

int RunSimulate(const SimulateArgs& a) {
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
  namespace fs = std::filesystem;
  const fs::path out(a.out);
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
  j["integrator"] = {{"method", "CVODE BDF, dense direct"}, {"steps", res.stats.steps}, {"rhs_evals", res.stats.rhs_evals},
                     {"jacobian_evals", res.stats.jacobian_evals}, {"error_test_fails", res.stats.error_test_fails},
                     {"relative_tolerance", IntegratorOptions{}.relative_tolerance}};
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

}  // namespace

void RegisterSimulate(CLI::App& app, Action* action) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Time history of the vehicle under commanded rpm and planes (pilot mode)");
  sub->add_option("--vehicle", a->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option("--pilot", a->pilot, "pilot CSV: t_s, rpm, [rudder_deg, sternplane_deg, bowplane_deg, roll_deg], [<plane>_deg]; default: hold the initial trim");
  sub->add_option("--duration", a->duration_s, "simulated time, s")->capture_default_str()->check(CLI::Range(1e-3, 1e7));
  sub->add_option("--dt", a->dt_s, "output interval, s")->capture_default_str()->check(CLI::Range(1e-3, 3600.0));
  sub->add_option("--start-speed", a->start_speed_mps, "initial trimmed speed through the water, m/s")->capture_default_str()->check(CLI::Range(0.1, 10.0));
  sub->add_option("--depth", a->depth_m, "initial depth, m")->capture_default_str()->check(CLI::Range(0.0, 11000.0));
  sub->add_option("--heading", a->heading_deg, "initial heading, deg")->capture_default_str();
  sub->add_option("--mode", a->mode, "control mode 1, 2 or 3 (mixing of virtual commands)")->capture_default_str()->check(CLI::Range(1, 3));
  sub->add_option("--current-north", a->current_north, "current towards north, m/s")->capture_default_str();
  sub->add_option("--current-east", a->current_east, "current towards east, m/s")->capture_default_str();
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_flag("--json", a->json, "print the summary JSON");
  sub->callback([a, action] { *action = [a] { return RunSimulate(*a); }; });
}

}  // namespace simauv::cli
