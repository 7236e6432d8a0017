// A case's speed from the optimiser: its max-range schedule for the same conditions.
#pragma once

#include <string>

#include "core/vehicle.h"

namespace simauv::endurance {

/// The optimiser's answer for one case (optimize/speed_optimizer.h, Ipopt).
struct ScheduleAnswer {
  bool ok = false;     ///< the optimiser gave an answer (optimal or acceptable)
  std::string status;  ///< optimize::PlanStatusName
  std::string message;
  std::string solver;  ///< "ipopt"
  int iterations = 0;
  int nodes = 0;                            ///< schedule rows
  double mean_stw_mps = 0;                  ///< distance-weighted mean speed through the water
  double min_stw_mps = 0, max_stw_mps = 0;  ///< over the rows
  double range_m = 0;                       ///< the schedule's range until the budget is spent
  double energy_J = 0;
  double duration_s = 0;
};

/// Solves the max-range problem of one open-ended leg in the along-track current
/// `current_mps` with the case vehicle's hotel load, capacity (`vehicle.power`, already
/// derated) and initial SOC, `reserve_fraction` kept back, speeds in [speed_min, speed_max]
/// and water density `rho`.  Calls are serialised by a process-wide mutex: Ipopt 3.11 with
/// MUMPS is not thread-safe (optimisation.md §4).  Solver failures are in the answer.
ScheduleAnswer ScheduleSpeed(const Vehicle& vehicle, double current_mps, double reserve_fraction,
    double stw_min_mps, double stw_max_mps, double min_sog_mps, double water_density_kgpm3);

}  // namespace simauv::endurance
