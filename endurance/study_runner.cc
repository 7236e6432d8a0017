// Runs a study's cases on a pool of threads, each case on its own vehicle copy.
#include "endurance/study_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/battery.h"
#include "core/parallel_for.h"
#include "core/stop_request.h"
#include "core/units.h"
#include "endurance/steady_tables.h"

namespace simauv::endurance {

namespace {

std::string Format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

const char* CaseStatusName(CaseStatus status) {
  switch (status) {
    case CaseStatus::kOk:
      return "ok";
    case CaseStatus::kInfeasible:
      return "infeasible";
    case CaseStatus::kFailed:
      return "failed";
  }
  return "?";
}

bool RunOptions::IsValid(std::string* why) const {
  if (threads < 0 || threads > 1024) {
    if (why) *why = "threads must be in [0, 1024] (0: all cores)";
    return false;
  }
  return integrator.IsValid(why);
}

Vehicle CaseVehicle(
    const Vehicle& base, const StudyOptions& options, const CaseSpec& spec, CaseConditions* conditions) {
  Vehicle v = base;
  CaseConditions c;
  c.capacity_J = spec.capacity_kWh >= 0 ? spec.capacity_kWh * kJPerKWh : base.power.battery_capacity_J;
  c.capacity_fraction = spec.capacity_fraction;
  c.temperature_factor = spec.temperature_factor;
  c.initial_soc = options.initial_soc >= 0 ? options.initial_soc : base.power.initial_soc;
  c.reserve_fraction = options.reserve_fraction;
  // The core's battery (ideal law): C_eff = rated x health x cold derating, budget above the reserve.
  BatteryParameters battery;
  battery.rated_capacity_J = c.capacity_J;
  battery.state_of_health = c.capacity_fraction;
  battery.derating_factor = c.temperature_factor;
  battery.initial_soc = c.initial_soc;
  battery.reserve_fraction = c.reserve_fraction;
  const BatteryDischarge discharge = MakeBatteryDischarge(battery);
  c.effective_capacity_J = discharge.capacity_J;
  c.usable_J = std::max(0.0, discharge.budget_J);
  c.hotel_W = spec.hotel_W >= 0 ? spec.hotel_W : base.power.hotel_W;
  c.current_mps = spec.current_mps;
  c.depth_m = spec.depth_m;
  c.ballast.payload_kg = spec.payload_kg >= 0 ? spec.payload_kg : base.mass.payload_kg;
  c.ballast.fore_fill_kg = base.mass.fore.initial_fill_kg;
  c.ballast.aft_fill_kg = base.mass.aft.initial_fill_kg;
  if (options.payload_ballast == PayloadBallast::kCompensated && c.ballast.payload_kg != 0) {
    // As core/mission.cc: a share a fore and 1 - a aft keeps the cg where it was.
    const MassT<double>& m = base.mass;
    const double xf = m.fore.position_m.x(), xa = m.aft.position_m.x(), xp = m.payload_position_m.x();
    const double fore_share = std::abs(xf - xa) > 1e-9 ? (xp - xa) / (xf - xa) : 0.5;
    c.ballast.fore_fill_kg -= fore_share * c.ballast.payload_kg;
    c.ballast.aft_fill_kg -= (1 - fore_share) * c.ballast.payload_kg;
    const bool fits = c.ballast.fore_fill_kg >= 0 && c.ballast.fore_fill_kg <= m.fore.capacity_kg &&
                      c.ballast.aft_fill_kg >= 0 && c.ballast.aft_fill_kg <= m.aft.capacity_kg;
    if (!fits)
      throw std::invalid_argument(
          Format("the tanks cannot take up a %.1f kg payload: fore %.1f kg, aft %.1f kg needed",
              c.ballast.payload_kg, c.ballast.fore_fill_kg, c.ballast.aft_fill_kg));
  }
  v.power.battery_capacity_J = c.effective_capacity_J;
  v.power.initial_soc = c.initial_soc;
  v.power.hotel_W = c.hotel_W;
  if (conditions) *conditions = c;
  return v;
}

CaseResult RunCase(const Vehicle& base, const ControllerGains& gains, const StudyOptions& options,
    const CaseSpec& spec, int index, const IntegratorOptions& integrator,
    const SteadyPerformance* table) {
  CaseResult r;
  r.index = index;
  r.spec = spec;
  r.range_difference = std::numeric_limits<double>::quiet_NaN();
  Vehicle v;
  try {
    v = CaseVehicle(base, options, spec, &r.conditions);
  } catch (const std::invalid_argument& e) {
    r.status = CaseStatus::kInfeasible;
    r.message = e.what();
    return r;
  }
  const CaseConditions& c = r.conditions;
  Environment env;
  env.rho_kgpm3 = options.water_density_kgpm3;
  const CruiseModel model(v, env, options.quick_model, gains, c.ballast, c.depth_m, table);
  const double route_m = options.route_length_m;
  const double wmin = options.min_sog_mps;

  r.optimal = OptimalCruiseSpeed(model, c.current_mps, options.stw_min_mps, options.stw_max_mps, wmin);
  if (r.optimal.ok)
    r.at_optimal = EvaluateCruise(model.At(r.optimal.stw_mps), c.current_mps, c.usable_J, route_m, wmin);

  switch (spec.speed) {
    case SpeedChoice::kFixed:
      r.stw_mps = spec.stw_mps;
      break;
    case SpeedChoice::kOptimal:
      if (!r.optimal.ok) {
        r.status = CaseStatus::kInfeasible;
        r.message = "no optimal speed: " + r.optimal.message;
        return r;
      }
      r.stw_mps = r.optimal.stw_mps;
      break;
    case SpeedChoice::kSchedule:
      r.schedule = ScheduleSpeed(v, c.current_mps, c.reserve_fraction, options.stw_min_mps,
          options.stw_max_mps, wmin, options.water_density_kgpm3);
      if (!r.schedule->ok) {
        r.status = r.schedule->status == "infeasible" ? CaseStatus::kInfeasible : CaseStatus::kFailed;
        r.message = "optimiser (" + r.schedule->status + "): " + r.schedule->message;
        return r;
      }
      r.stw_mps = r.schedule->mean_stw_mps;
      break;
  }

  const CruisePoint point = model.At(r.stw_mps);
  r.quick = EvaluateCruise(point, c.current_mps, c.usable_J, route_m, wmin);
  if (!r.quick.feasible) {
    r.status = point.ok ? CaseStatus::kInfeasible : CaseStatus::kFailed;
    r.message = r.quick.reason;
    return r;
  }
  if (spec.confirm) {
    r.full = ConfirmByMission(v, gains, env, c.ballast, r.stw_mps, c.current_mps, c.depth_m, c.usable_J,
        options.confirmation, integrator);
    if (!r.full->ok) {
      r.status = CaseStatus::kFailed;
      r.message = "full simulation: " + r.full->message;
      return r;
    }
    r.range_difference = r.full->range_m / r.quick.range_m - 1.0;
  }
  r.status = CaseStatus::kOk;
  if (r.optimal.ok && r.optimal.at_bound)
    r.message = Format("the optimal speed %.3f m/s is at a limit of [%.3f, %.3f] m/s", r.optimal.stw_mps,
        r.optimal.lower_mps, r.optimal.upper_mps);
  return r;
}

StudyResult RunStudy(const Vehicle& vehicle, const ControllerGains& gains, const Study& study,
    const RunOptions& options) {
  std::string why;
  if (!study.IsValid(&why)) throw std::invalid_argument("study: " + why);
  if (!options.IsValid(&why)) throw std::invalid_argument("run options: " + why);
  const auto wall0 = std::chrono::steady_clock::now();
  const int total = static_cast<int>(study.cases.size());
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, total);

  // The steady tables, built here once and only read by the workers.
  const SteadyTables tables(vehicle, study);

  StudyResult result;
  result.threads = threads;
  result.cases.resize(total);
  std::mutex progress_mutex;
  int done = 0;
  // Stops at SIGINT / SIGTERM (then Interrupted here); a case's own failure is its status.
  ParallelFor(total, threads, [&](int i) {
    CaseResult r;
    try {
      r = RunCase(
          vehicle, gains, study.options, study.cases[i], i, options.integrator, tables.ForCase(i));
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      r.index = i;
      r.spec = study.cases[i];
      r.status = CaseStatus::kFailed;
      r.message = e.what();
      r.range_difference = std::numeric_limits<double>::quiet_NaN();
    }
    result.cases[i] = std::move(r);
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (options.progress) options.progress(done, total);
  });
  for (const CaseResult& r : result.cases) {
    if (r.status == CaseStatus::kOk) ++result.ok;
    if (r.status == CaseStatus::kInfeasible) ++result.infeasible;
    if (r.status == CaseStatus::kFailed) ++result.failed;
    if (r.full && r.full->ok) {
      ++result.confirmed;
      if (std::isfinite(r.range_difference))
        result.max_abs_range_difference =
            std::max(result.max_abs_range_difference, std::abs(r.range_difference));
    }
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace simauv::endurance
