// Confusable causes, part two: which run of a short list would tell them apart.  Each
// manoeuvre is flown with the current (corrected) model, its Fisher information on the
// parameters is computed from the Jacobian of the same log fit, added to that of the runs in
// hand, and inverted: the predicted sigma of the confused parameter.  identify/README.md.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/controller.h"
#include "identify/effects.h"
#include "identify/log_fit.h"
#include "identify/synthetic_logs.h"

namespace simauv::identify {

/// One manoeuvre of the short list: set points (t_s, depth_m, heading_deg, sog_mps).
struct Manoeuvre {
  std::string name;  ///< "speed steps", "zig-zag", "dive-climb", "turn"
  std::vector<std::array<double, 4>> schedule;
  double duration_s = 0;
};

/// The short list about a base speed, depth and heading: speed steps (+0.5, -0.4, +0.5 m/s),
/// a +-20 deg zig-zag every 30 s, a dive-climb (+15 m, then 10 m above the start), a turn
/// through 270 deg in 90 deg steps; 240 s each.
std::vector<Manoeuvre> ManoeuvreList(double sog_mps, double depth_m, double heading_deg);

/// Makes `o` fly `m` as one synthetic run: its first set point's speed, heading and depth, its
/// schedule and its duration (the other options are left as they are).
void SetManoeuvreRun(const Manoeuvre& m, SyntheticLogOptions* o);

/// Fills each confusion's manoeuvre, parameter, sigma_now, sigma_with and
/// sigma_by_manoeuvre: the run of the list after which the parameter (the rival's first shared
/// parameter, or the accepted effect's) has the smallest predicted sigma, fitted jointly with
/// everything in the final model.  Sigmas carry the final fit's N_eff inflation.  A manoeuvre
/// the model cannot fly is skipped (its failure is not an error of the identification).
void SuggestSeparatingRuns(
    const LogProblem& problem, const ControllerGains& gains, LogEffectSearch* search);

}  // namespace simauv::identify
