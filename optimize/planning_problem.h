// The question unrolled for the solvers: segments with their currents, loads and bounds.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/steady_performance.h"
#include "core/vehicle.h"
#include "optimize/discharge.h"
#include "optimize/speed_problem.h"

namespace simauv::optimize {

/// What the NLP minimises: E(end), t(end) or -L_free.
enum class Goal { kMinEnergy, kMinTime, kMaxRange };

/// A contiguous piece of the route with one leg's conditions.  Local distance x runs from 0
/// at the segment's start to its length.
struct Segment {
  int leg = 0;           ///< index into SpeedProblem::legs
  bool outbound = true;  ///< false on a round trip's way home
  double length_m = 0;   ///< fixed length; for a free segment the upper bound (may be inf)
  bool free = false;     ///< its length is the plan's one free length variable
  /// Current, piecewise linear in x (one point: constant).  Along-track > 0 following.
  std::vector<double> current_x_m, current_along_mps, current_cross_mps;
  double hotel_W = 0;
  double payload_kg = 0;
  double depth_m = 50;
  double heading_rad = 0;
  double stw_min_mps = 0.3, stw_max_mps = 4.0;  ///< the leg's bounds through the water
  bool ends_leg = true;  ///< the segment's end is its leg's end (windows apply there)
  double arrive_after_s = -kInf, arrive_by_s = kInf;

  /// Along- and cross-track current at local distance x (held beyond the profile's ends).
  void CurrentAt(double x, double* along_mps, double* cross_mps) const;
  bool ConstantCurrent() const { return current_x_m.size() <= 1; }
};

/// Ground speed along the track when crabbing into the cross current:
/// w = c + sqrt(V^2 - c_perp^2) (optimisation.md §1).  Templated for the AD types.
template <typename T>
T GroundSpeed(const T& V, double along_mps, double cross_mps) {
  using std::sqrt;
  return along_mps + sqrt(V * V - cross_mps * cross_mps);
}

/// The problem the back ends solve.  Holds a pointer to the vehicle, which must outlive it.
struct PlanningProblem {
  const Vehicle* vehicle = nullptr;
  Environment env;
  std::vector<Segment> segments;
  DischargeModel battery;
  Goal goal = Goal::kMinEnergy;
  bool energy_capped = false;  ///< E <= battery.budget_J at every node
  double start_time_s = 0;
  double time_limit_s = kInf;  ///< at the end
  double min_sog_mps = 0.05;
  double start_distance_m = 0;  ///< where segment 0 starts along the unrolled route
  /// The trimmed steady model tabulated over the segments' speed bounds (core/
  /// steady_performance.h); null: each back end tabulates its own.
  std::shared_ptr<const SteadyPerformance> performance;

  bool HasFree() const;
  /// Sum of the fixed segment lengths (m).
  double FixedLength() const;
  /// The smallest speed through the water at which the segment can be flown at local
  /// distance x: the bounds, sqrt(V^2 - c_perp^2) > 0 and w >= min_ground_speed.
  double SpeedLowerBound(const Segment& segment, double x) const;
  /// The same over the whole segment (the profile's worst point).
  double SegmentSpeedLowerBound(const Segment& segment) const;
};

/// Unrolls `problem` for `vehicle`: the round trip's way home (legs reversed, currents
/// negated, return payload), defaults from the vehicle (hotel, payload, battery), the cut at
/// the re-planning start, the goal.  A max_range problem's last leg becomes the free
/// segment (upper bound its length, inf when open); the caller moves the free end into an
/// earlier leg when the battery runs out first (speed_optimizer.cc).
/// @throws std::invalid_argument if problem.IsValid fails
PlanningProblem BuildPlanningProblem(const Vehicle& vehicle, const SpeedProblem& problem);

}  // namespace simauv::optimize
