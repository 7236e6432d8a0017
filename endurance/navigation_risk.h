// The navigation errors of a study's risk analysis (endurance/README.md §11): per world the
// instruments' constant errors and noise drawn from the vehicle's sensors.yaml figures, the
// navigation filter replayed over the mission's flown true track (core/navigation_replay.h),
// and the return error at the recovery point; the probability of coming back within a
// capture radius with its Wilson interval, and the return error's quantiles.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/navigation_replay.h"
#include "core/sensors.h"
#include "endurance/risk.h"
#include "endurance/uncertainty.h"

namespace simauv::endurance {

/// Wilson's score interval for k successes in n trials at z standard errors (1.96: 95 %).
struct WilsonInterval {
  double lo = 0, hi = 1;
};
WilsonInterval Wilson(long k, long n, double z = 1.959963984540054);

/// P(a distance <= radius) over the worlds.
struct WithinRadius {
  double radius_m = 0;
  long hits = 0, worlds = 0;
  double p = 0;
  WilsonInterval interval;  ///< 95 %
};

/// The worlds replayed one way: dead reckoning alone, or with the mission's position fixes.
struct NavigationScenario {
  std::string name;  ///< "dead reckoning", "with fixes"
  bool fixes = false;
  std::vector<NavigationReplay> worlds;  ///< by world
  double mean_error_m = 0;
  Quantiles error_m;       ///< the return error's P5, P50, P95 (type-7, with their sampling errors)
  double max_error_m = 0;  ///< the largest return error of any world
  std::vector<WithinRadius> within;
  double mean_fixes = 0;
  /// With a recovery point: where a vehicle steering on its estimate ends, the flight's true end
  /// less the return error (the closed loop makes its estimate follow the flown track), to the
  /// recovery point, per world; its median and P(<= r) per radius (captured).
  std::vector<double> end_to_recovery_m;
  Estimate end_to_recovery_p50_m;
  std::vector<WithinRadius> captured;
};

struct NavigationRisk {
  NavigationUncertainty spec;  ///< as run (radii resolved)
  std::string mission_name;
  double track_length_m = 0, track_duration_s = 0;
  long track_ticks = 0;
  std::vector<std::uint64_t> seeds;  ///< world j's navigation seed
  std::vector<SensorErrors> errors;  ///< world j's constant errors (both scenarios share them)
  std::vector<NavigationScenario>
      scenarios;  ///< dead reckoning, then with fixes (when the mission has any)
  // The flight the worlds replay (the rest set by missions/study_navigation.h).
  bool flight_ok = true;
  std::string flight_stop_reason, flight_message;
  double flight_end_to_recovery_m = NAN;  ///< the flight's true end to the recovery point (NaN: none)
  double flight_cpu_s = 0, replay_cpu_s = 0;  ///< for the printout; not in risk.json
};

/// The worlds of `u` replayed over `track` (the mission's flight on the truth) with the
/// mission's navigation solution `nav` (its sensors, fixes, recovery point); the radii default
/// to the recovery point's capture radius.  Worlds run on `threads` threads (0: all cores)
/// and are stored by index, so the result does not depend on the thread count.
/// @throws std::invalid_argument for an empty track, an invalid spec, or no radius at all
NavigationRisk RunNavigationRisk(const TrueTrack& track, const NavigationSolutionSpec& nav,
    const NavigationUncertainty& u, int threads = 0);

}  // namespace simauv::endurance
