// Steady flight at one speed for the optimiser: the core's table of trims.
#include "optimize/steady_point.h"

#include <algorithm>

namespace simauv::optimize {

namespace {
constexpr double kTopSpeedTolerance_mps = 1e-10;
}

SteadyPerformanceOptions OptimiserSteadyOptions(double stw_min_mps, double stw_max_mps) {
  SteadyPerformanceOptions o;
  o.stw_min_mps = std::max(0.06, std::min(o.stw_min_mps, stw_min_mps));
  o.stw_max_mps = std::min(19.0, std::max(o.stw_max_mps, stw_max_mps + 0.1));
  return o;
}

SteadyModel::SteadyModel(const Vehicle& vehicle, const Environment& env)
    : table_(std::make_shared<SteadyPerformance>(vehicle, env, OptimiserSteadyOptions(0.3, 4.0))) {}

SteadyModel::SteadyModel(std::shared_ptr<const SteadyPerformance> table) : table_(std::move(table)) {}

double SteadyModel::TopSpeed(double v_lo, double v_hi, double hotel_W, double power_ceiling_W) const {
  return simauv::TopSpeed(
      vehicle(), [this](double v) { return At(v); }, v_lo, v_hi, hotel_W, power_ceiling_W,
      kTopSpeedTolerance_mps);
}

}  // namespace simauv::optimize
