// The speed schedule that holds: the optimiser's answer under a chance constraint on keeping
// the reserve, by the energy backoff a quick-model Monte Carlo of the schedule says is needed
// (endurance/README.md §10).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/vehicle.h"
#include "endurance/chance.h"
#include "endurance/risk.h"
#include "optimize/plan.h"
#include "optimize/speed_problem.h"

namespace simauv::endurance {

/// One backoff iteration.
struct BackoffStep {
  double backoff_J = 0;          ///< energy held back from the optimiser's budget
  double reserve_fraction = 0;   ///< the reserve the optimiser was given
  bool answered = false;         ///< the optimiser gave a schedule
  Estimate p_kept;               ///< of that schedule, on the design samples
  double margin_quantile_J = 0;  ///< the (1 - probability) quantile of usable - route energy
};

struct ChancePlanResult {
  optimize::PlanResult plan;  ///< the last schedule (the answer when `ok`)
  bool ok = false;            ///< a schedule meets the constraint on the design samples
  bool converged = false;     ///< the backoff settled within the tolerance
  std::string message;
  std::vector<BackoffStep> steps;
  double backoff_J = 0;
  double nominal_budget_J = 0;  ///< the problem's own budget (effective energy above the reserve)
  Estimate p_kept_design;       ///< on the samples the backoff was tuned on
  Estimate p_kept_check;        ///< an independent Monte Carlo (the next seed's samples)
  /// With a flight check (--fly): the closed-loop flight's effective energy over the schedule's
  /// - 1, and the check's samples with every route energy scaled by it (NaN without a flight).
  double full_energy_error = std::numeric_limits<double>::quiet_NaN();
  Estimate p_kept_flown{
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  /// The full-model Monte Carlo (chance.full_samples worlds of the check's stream, each flown
  /// closed loop): P(reserve kept) and how many flights failed (counted as not kept).
  int full_samples = 0, full_failed = 0;
  Estimate p_kept_full{
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double full_wall_s = 0;  ///< not written to files
};

/// The route energy of `schedule` in a world where the hotel load is `hotel_factor` times
/// each row's and `current` adds (along, cross) per leg: the schedule's rows re-evaluated
/// (propulsion power at the row's speed through the water kept, ground speed recomputed with
/// the crab angle) and integrated by the trapezoidal rule, scaled by the schedule's own
/// energy over the same rule's nominal integral (so the nominal world gives the schedule's
/// energy exactly).  +inf if a row cannot make good over ground.
double ScheduleEnergyIn(const optimize::Schedule& schedule, const Vehicle& vehicle, double hotel_factor,
    const std::vector<double>& along_mps, const std::vector<double>& cross_mps);

/// Solves the problem, draws `chance.samples` worlds, and raises the energy held back by the
/// (1 - p) quantile of the margin until that quantile is within the tolerance of zero (or
/// the backoff is zero and the margin holds); then checks the answer on independent samples.
/// With a flight check in `options` every schedule is flown once in the nominal world and the
/// sampled route energies are scaled by the flight's energy over the schedule's.
/// @throws std::invalid_argument for an invalid problem, options or constraint
ChancePlanResult PlanWithChanceConstraint(const Vehicle& vehicle, const optimize::SpeedProblem& problem,
    const optimize::PlanOptions& options, const ChanceConstraint& chance);

}  // namespace simauv::endurance
