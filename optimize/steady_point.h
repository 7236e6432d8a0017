// Steady flight at one speed for the optimiser: the core's trimmed steady model
// (core/steady_performance.h), tabulated once per plan, and its top-speed search.
#pragma once

#include <memory>

#include "core/steady_performance.h"
#include "core/vehicle.h"

namespace simauv::optimize {

/// The steady state at speed V through the water: core/steady_performance.h's point.
using SteadyPoint = SteadyPerformancePoint;

/// The trim options of the optimiser's steady model: `simauv trim`'s defaults (open loop in
/// the vehicle's first control mode, 50 m, the vehicle's payload and fills), the table
/// spanning [min(0.3, lowest bound), max(4.5, highest bound + 0.1)] m/s.
SteadyPerformanceOptions OptimiserSteadyOptions(double stw_min_mps, double stw_max_mps);

/// Evaluates steady points of one vehicle from a shared table of trims.
class SteadyModel {
 public:
  /// Tabulates the trims (about 0.1 s) over OptimiserSteadyOptions(0.3, 4.0).
  SteadyModel(const Vehicle& vehicle, const Environment& env);
  /// Shares a table already built (PlanningProblem::performance).
  explicit SteadyModel(std::shared_ptr<const SteadyPerformance> table);

  /// The table's point at V: propeller speed, propulsion power and dP/dV, motor torque.
  SteadyPoint At(double stw_mps) const { return table_->At(stw_mps); }
  /// core/steady_performance.h TopSpeed on this table, to 1e-10 m/s.
  double TopSpeed(double v_lo, double v_hi, double hotel_W, double power_ceiling_W) const;

  const Vehicle& vehicle() const { return table_->vehicle(); }
  const SteadyPerformance& table() const { return *table_; }
  const std::shared_ptr<const SteadyPerformance>& shared_table() const { return table_; }

 private:
  std::shared_ptr<const SteadyPerformance> table_;
};

}  // namespace simauv::optimize
