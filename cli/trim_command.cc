// simauv trim: steady, straight, level flight over a list of speeds.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/trim.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

struct TrimArgs {
  std::string vehicle = "theseus";
  std::string speed = "2.0";
  double depth_m = 50.0;
  int mode = 1;
  double rho = 1025.0;
  bool json = false;
};

constexpr double kDeg = 180.0 / M_PI;

nlohmann::json TrimJson(const TrimResult& r, const Vehicle& v) {
  nlohmann::json j;
  j["speed_mps"] = Num(r.speed_mps, 4);
  j["converged"] = r.converged;
  j["rpm"] = Num(r.rpm, 3);
  j["motor_rpm"] = Num(r.motor_rpm, 2);
  j["pitch_deg"] = Num(r.pitch_rad * kDeg, 4);
  j["roll_deg"] = Num(r.roll_rad * kDeg, 4);
  j["sway_mps"] = Num(r.sway_mps, 5);
  j["sternplane_deg"] = Num(r.sternplane_rad * kDeg, 4);
  j["rudder_deg"] = Num(r.rudder_rad * kDeg, 4);
  j["bowplane_deg"] = Num(r.bowplane_rad * kDeg, 4);
  nlohmann::json planes = nlohmann::json::object();
  for (std::size_t i = 0; i < v.planes.size(); ++i) planes[v.planes[i].name + "_deg"] = Num(r.plane_rad[i] * kDeg, 4);
  j["planes"] = planes;
  j["thrust_N"] = Num(r.thrust_N, 3);
  j["drag_N"] = Num(r.drag_N, 3);
  j["advance_ratio"] = Num(r.advance_ratio, 5);
  j["KT"] = Num(r.KT, 5);
  j["KQ"] = Num(r.KQ, 6);
  j["propeller_efficiency"] = Num(r.propeller_efficiency, 4);
  j["hull_efficiency"] = Num(r.hull_efficiency, 4);
  j["propeller_torque_Nm"] = Num(r.propeller_torque_Nm, 3);
  j["motor_torque_Nm"] = Num(r.motor_torque_Nm, 3);
  j["motor_limited"] = r.motor_limited;
  j["shaft_power_W"] = Num(r.shaft_power_W, 2);
  j["electrical_power_W"] = Num(r.electrical_power_W, 2);
  if (v.power.battery_capacity_J > 0 && r.electrical_power_W > 0) {
    const double hours = v.power.battery_capacity_J * v.power.initial_soc / r.electrical_power_W / 3600.0;
    j["endurance_h"] = Num(hours, 3);
    j["range_km"] = Num(hours * 3600.0 * r.speed_mps / 1000.0, 2);
  }
  j["residual"] = Num(r.residual_norm);
  return j;
}

int RunTrim(const TrimArgs& a) {
  const Vehicle v = ReadVehicle(ResolveVehicle(a.vehicle));
  const std::vector<double> speeds = ParseValueList(a.speed, "--speed");
  Environment env;
  env.rho_kgpm3 = a.rho;
  std::vector<TrimResult> results;
  for (double s : speeds) {
    TrimOptions o;
    o.speed_mps = s;
    o.depth_m = a.depth_m;
    o.control_mode = a.mode - 1;
    results.push_back(SolveTrim(v, env, o));
  }
  bool all_ok = true;
  for (const auto& r : results) all_ok = all_ok && r.converged;
  if (a.json) {
    if (results.size() == 1) {
      fmt::print("{}\n", TrimJson(results[0], v).dump(2));
    } else {
      nlohmann::json arr = nlohmann::json::array();
      for (const auto& r : results) arr.push_back(TrimJson(r, v));
      fmt::print("{}\n", arr.dump(2));
    }
  } else {
    fmt::print("{} steady level flight at {:.0f} m, water {:.0f} kg/m3, control mode {} ({})\n",
               v.name, a.depth_m, a.rho, a.mode, v.mode_names[a.mode - 1]);
    fmt::print("{:>6} {:>5} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>6} {:>6} {:>7} {:>5} {:>6} {:>6} {:>7} {:>8} {:>7} {:>7}\n",
               "speed", "speed", "rpm", "pitch", "roll", "stern", "thrust", "drag", "J", "KT", "10KQ",
               "eta0", "motor", "shaft", "elec", "endur", "range", "");
    fmt::print("{:>6} {:>5} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>6} {:>6} {:>7} {:>5} {:>6} {:>6} {:>7} {:>8} {:>7}\n",
               "m/s", "kn", "", "deg", "deg", "deg", "N", "N", "", "", "", "", "N m", "W", "W", "h", "km");
    for (const auto& r : results) {
      double hours = 0;
      if (v.power.battery_capacity_J > 0 && r.electrical_power_W > 0)
        hours = v.power.battery_capacity_J * v.power.initial_soc / r.electrical_power_W / 3600.0;
      fmt::print("{:6.3f} {:5.2f} {:7.2f} {:6.2f} {:6.2f} {:6.2f} {:7.1f} {:7.1f} {:6.3f} {:6.4f} {:7.4f} {:5.3f} {:6.2f} {:6.0f} {:7.0f} {:8.1f} {:7.1f} {}\n",
                 r.speed_mps, r.speed_mps / 0.514444, r.rpm, r.pitch_rad * kDeg, r.roll_rad * kDeg,
                 r.sternplane_rad * kDeg, r.thrust_N, r.drag_N, r.advance_ratio, r.KT, 10 * r.KQ,
                 r.propeller_efficiency, r.motor_torque_Nm, r.shaft_power_W, r.electrical_power_W,
                 hours, hours * 3.6 * r.speed_mps,
                 !r.converged ? "NOT CONVERGED: " + r.message : (r.motor_limited ? "beyond motor limit" : ""));
    }
    fmt::print("hotel load {:.0f} W; battery {:.1f} kWh at {:.0f} % charge; stern = virtual sternplane; motor = motor torque (limit {:.0f} N m)\n",
               v.power.hotel_W, v.power.battery_capacity_J / 3.6e6, 100 * v.power.initial_soc,
               v.propulsion.motor_torque_max_Nm);
  }
  if (!all_ok) {
    for (const auto& r : results)
      if (!r.converged)
        throw NumericalFailure(fmt::format("trim at {:.3f} m/s did not converge: {} (residual {:.3g}, {} evaluations)",
                                           r.speed_mps, r.message, r.residual_norm, r.evaluations));
  }
  return kDone;
}

}  // namespace

void RegisterTrim(CLI::App& app, Action* action) {
  auto args = std::make_shared<TrimArgs>();
  CLI::App* sub = app.add_subcommand("trim", "Steady, straight, level flight: rpm, attitude, planes, thrust, power");
  sub->add_option("--vehicle", args->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option("--speed", args->speed, "through-water speed, m/s: 2.0 | 1.5,2.0 | 1.0:2.5:0.25 | 1.534,1.0:2.6:0.4")->capture_default_str();
  sub->add_option("--depth", args->depth_m, "depth, m")->capture_default_str()->check(CLI::Range(0.0, 11000.0));
  sub->add_option("--mode", args->mode, "control mode 1, 2 or 3")->capture_default_str()->check(CLI::Range(1, 3));
  sub->add_option("--rho", args->rho, "water density, kg/m3")->capture_default_str()->check(CLI::Range(900.0, 1100.0));
  sub->add_flag("--json", args->json, "print JSON instead of a table");
  sub->callback([args, action] { *action = [args] { return RunTrim(*args); }; });
}

}  // namespace simauv::cli
