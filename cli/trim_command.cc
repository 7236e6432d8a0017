// simauv trim: steady, straight, level flight over a list of speeds.
#include <fmt/core.h>

#include <cmath>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "core/trim_table.h"
#include "core/units.h"
#include "missions/trim_io.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

struct TrimArgs {
  std::string vehicle = "theseus";
  std::string speed = "2.0";
  double depth_m = 50.0;
  int mode = 1;
  double rho = kSeaWaterDensityKgpm3;
  bool json = false;
};

void PrintTable(const TrimTable& t) {
  const TrimConditions& c = t.conditions;
  fmt::print("{} steady level flight at {:.0f} m, water {:.0f} kg/m3, control mode {} ({})\n", c.vehicle,
      c.depth_m, c.water_density_kgpm3, c.control_mode + 1, c.control_mode_name);
  fmt::print(
      "{:>6} {:>5} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>6} {:>6} {:>7} {:>5} {:>6} {:>6} {:>7} {:>8} "
      "{:>7} {:>7}\n",
      "speed", "speed", "rpm", "pitch", "roll", "stern", "thrust", "drag", "J", "KT", "10KQ", "eta0",
      "motor", "shaft", "elec", "endur", "range", "");
  fmt::print(
      "{:>6} {:>5} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>6} {:>6} {:>7} {:>5} {:>6} {:>6} {:>7} {:>8} "
      "{:>7}\n",
      "m/s", "kn", "", "deg", "deg", "deg", "N", "N", "", "", "", "", "N m", "W", "W", "h", "km");
  for (const TrimRow& row : t.rows) {
    const TrimResult& r = row.trim;
    const double hours = row.has_endurance ? row.endurance_s / 3600.0 : 0.0;
    fmt::print(
        "{:6.3f} {:5.2f} {:7.2f} {:6.2f} {:6.2f} {:6.2f} {:7.1f} {:7.1f} {:6.3f} {:6.4f} {:7.4f} "
        "{:5.3f} {:6.2f} "
        "{:6.0f} {:7.0f} {:8.1f} {:7.1f} {}\n",
        r.stw_mps, r.stw_mps / kMpsPerKnot, r.rpm, r.pitch_rad * kDegPerRad, r.roll_rad * kDegPerRad,
        r.sternplane_rad * kDegPerRad, r.thrust_N, r.drag_N, r.advance_ratio, r.KT, 10 * r.KQ,
        r.propeller_efficiency, r.motor_torque_Nm, r.shaft_power_W, r.electrical_power_W, hours,
        hours * 3.6 * r.stw_mps,
        !r.converged ? "NOT CONVERGED: " + r.message : (r.motor_limited ? "beyond motor limit" : ""));
  }
  fmt::print(
      "hotel load {:.0f} W; battery {:.1f} kWh at {:.0f} % charge; stern = virtual sternplane; motor = "
      "motor "
      "torque (limit {:.0f} N m)\n",
      c.hotel_W, c.battery_capacity_J / 3.6e6, 100 * c.initial_soc, c.motor_torque_max_Nm);
}

int RunTrim(const TrimArgs& a) {
  const Vehicle v = ReadVehicle(ResolveVehicle(a.vehicle));
  const std::vector<double> speeds = ParseValueList(a.speed, "--speed");
  for (double s : speeds) CheckFlagValue("--speed", s, StwRange());
  const TrimTable t = SolveTrimTable(v, speeds, a.depth_m, a.mode - 1, a.rho);
  if (a.json) fmt::print("{}\n", TrimTableJson(t));
  else PrintTable(t);
  for (const TrimRow& row : t.rows)
    if (!row.trim.converged)
      throw NumericalFailure(
          fmt::format("trim at {:.3f} m/s did not converge: {} (residual {:.3g}, {} evaluations)",
              row.trim.stw_mps, row.trim.message, row.trim.residual_norm, row.trim.evaluations));
  return kDone;
}

}  // namespace

void RegisterTrim(CLI::App& app, Action* action) {
  auto args = std::make_shared<TrimArgs>();
  CLI::App* sub =
      app.add_subcommand("trim", "Steady, straight, level flight: rpm, attitude, planes, thrust, power");
  sub->add_option("--vehicle", args->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option("--speed", args->speed,
         "through-water speed, m/s: 2.0 | 1.5,2.0 | 1.0:2.5:0.25 | 1.534,1.0:2.6:0.4")
      ->capture_default_str();
  sub->add_option("--depth", args->depth_m, "depth, m")
      ->capture_default_str()
      ->check(InRange(DepthRange()));
  sub->add_option("--mode", args->mode, "control mode 1, 2 or 3")
      ->capture_default_str()
      ->check(InRange(ModeRange()));
  sub->add_option("--rho", args->rho, "water density, kg/m3")
      ->capture_default_str()
      ->check(InRange(DensityRange()));
  sub->add_flag(
      "--json", args->json, "print {\"conditions\": {...}, \"rows\": [...]} instead of a table");
  sub->callback([args, action] { *action = [args] { return RunTrim(*args); }; });
}

}  // namespace simauv::cli
