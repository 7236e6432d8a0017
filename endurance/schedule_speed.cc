// A case's speed from the optimiser, one call at a time.
#include "endurance/schedule_speed.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "optimize/speed_optimizer.h"

namespace simauv::endurance {

namespace {

// Ipopt 3.11 / MUMPS keep global state: one solve in the process at a time.
std::mutex& OptimiserMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

ScheduleAnswer ScheduleSpeed(const Vehicle& vehicle, double current_mps, double reserve_fraction,
    double stw_min_mps, double stw_max_mps, double min_sog_mps, double water_density_kgpm3) {
  optimize::SpeedProblem p;
  p.name = "endurance case";
  p.objective = optimize::Objective::kMaxRange;
  p.stw_min_mps = stw_min_mps;
  p.stw_max_mps = stw_max_mps;
  p.min_sog_mps = min_sog_mps;
  p.water_density_kgpm3 = water_density_kgpm3;
  p.battery.capacity_J = vehicle.power.battery_capacity_J;
  p.battery.initial_soc = vehicle.power.initial_soc;
  p.battery.reserve_fraction = reserve_fraction;
  optimize::Leg leg;
  leg.name = "transit";
  leg.open = true;
  leg.length_m = 0;
  leg.current_along_mps = current_mps;
  leg.hotel_W = vehicle.power.hotel_W;
  p.legs.push_back(leg);

  ScheduleAnswer a;
  a.solver = "ipopt";
  optimize::Schedule s;
  {
    std::lock_guard<std::mutex> lock(OptimiserMutex());
    try {
      s = optimize::OptimizeSpeedSchedule(vehicle, p, optimize::OptimizeOptions{});
    } catch (const std::invalid_argument& e) {
      a.status = "invalid";
      a.message = e.what();
      return a;
    }
  }
  a.status = optimize::PlanStatusName(s.status);
  a.message = s.message;
  a.iterations = s.solver.iterations;
  a.nodes = static_cast<int>(s.nodes.size());
  a.range_m = s.range_m;
  a.energy_J = s.energy_J;
  a.duration_s = s.duration_s;
  if (!s.HasAnswer() || s.nodes.size() < 2) {
    if (a.message.empty()) a.message = "the optimiser gave no schedule";
    return a;
  }
  double num = 0, den = 0;
  a.min_stw_mps = a.max_stw_mps = s.nodes.front().stw_mps;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    a.min_stw_mps = std::min(a.min_stw_mps, s.nodes[i].stw_mps);
    a.max_stw_mps = std::max(a.max_stw_mps, s.nodes[i].stw_mps);
    if (i + 1 == s.nodes.size()) break;
    const double ds = s.nodes[i + 1].distance_m - s.nodes[i].distance_m;
    if (ds <= 0) continue;
    num += 0.5 * (s.nodes[i].stw_mps + s.nodes[i + 1].stw_mps) * ds;
    den += ds;
  }
  if (!(den > 0)) {
    a.message = "the schedule covers no distance";
    return a;
  }
  a.mean_stw_mps = num / den;
  a.ok = true;
  return a;
}

}  // namespace simauv::endurance
