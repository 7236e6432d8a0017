// A chance constraint on a speed schedule (issue 16): what may vary and how sure the plan
// must be of keeping its reserve.  Plain data, read by missions/problem_reader.
#pragma once

#include <string>

namespace simauv::endurance {

/// P(route energy <= usable energy above the reserve) >= probability, over: the capacity
/// (a factor ~ N(1, capacity_sd) on the effective capacity, truncated to [0.5, 1.5]), the
/// hotel load (a lognormal factor of mean 1 and cv hotel_cv on every leg's) and the current
/// (independent N(0, current_sd_mps) errors along and across the track on each leg).
struct ChanceConstraint {
  double probability = 0.95;
  int samples = 2000;           ///< Monte Carlo samples per iteration (and for the check)
  unsigned long long seed = 1;  ///< the check uses the stream after it: independent samples
  double capacity_sd = 0.0;     ///< relative
  double hotel_cv = 0.0;
  double current_sd_mps = 0.0;
  /// Independent check by the full closed-loop model: this many sampled worlds each flown by
  /// optimize/flight_check.h FlyScheduleWithController (needs the vehicle's controller).
  int full_samples = 0;
  int threads = 0;  ///< for the full check; 0: all cores
  int max_iterations = 10;
  double tolerance = 0.002;  ///< of the usable energy: the backoff's convergence

  bool IsValid(std::string* why) const;
};

}  // namespace simauv::endurance
