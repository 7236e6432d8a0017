// The navigation solution replayed over a flown true track: the instruments read on the
// recorded true states and the filter run on their readings, tick by tick, as core/mission.cc
// would have run them (core/navigation.h Navigator), but without the plant.  A replay costs
// the instruments and the filter alone (about a microsecond a tick), so a navigation Monte
// Carlo over a long mission is affordable where flying each world closed loop is not
// (endurance/README.md §11).  The steering on the estimate is left out: the vehicle flies the
// recorded track, so the replay's return error differs from a closed-loop `estimated` run's
// only through the path's change, which is of the order of the navigation error itself.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/mission.h"
#include "core/navigation.h"

namespace simauv {

/// One controller tick of a true track: what the instruments read.
struct TrackPoint {
  double t_s = 0;
  std::array<double, 13> kinematics{};  ///< StateVector entries kU..kQz (velocities, position, attitude)
  std::array<double, 3> current_N_mps{};
};

/// The true states at every controller tick of a flight (RunMission's TickObserver).
class TrueTrack {
 public:
  void Add(double t_s, const StateVector<double>& x, const Environment& env);
  /// An observer that appends every tick to this track (it must outlive the flight).
  TickObserver Recorder();

  const std::vector<TrackPoint>& points() const { return points_; }
  bool empty() const { return points_.empty(); }
  /// The state of point k (entries the instruments do not read are zero) and its water.
  StateVector<double> State(std::size_t k) const;
  Environment Water(std::size_t k) const;
  /// Horizontal distance over ground along the track (m).
  double LengthM() const;

 private:
  std::vector<TrackPoint> points_;
};

/// A replay's outcome: the navigation error (estimated minus true) at the track's end, the
/// recovery point when the track is a mission's flown to it.
struct NavigationReplay {
  double error_north_m = 0, error_east_m = 0;
  double error_m = 0;                            ///< horizontal, at the end: the return error
  double max_error_m = 0;                        ///< largest horizontal error at any tick
  long fixes = 0;                                ///< position fixes the filter blended
  double dead_reckoning_before_first_fix_m = 0;  ///< the error just before the first fix (0: none)
};

/// Runs the instruments and the filter of `spec` (its seed, and its errors or their draw)
/// over the track, starting at the track's first point; spec.source is not looked at.
/// @throws std::invalid_argument for an empty track or an invalid spec
NavigationReplay ReplayNavigation(const TrueTrack& track, const NavigationSolutionSpec& spec);

}  // namespace simauv
