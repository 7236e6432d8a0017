// What the vehicle believes: a mission's choice of navigation solution (the truth, or the
// instruments and the navigation filter), and the Navigator that turns the true state into
// the measurements and the position estimate the control computer and guidance act on.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "core/controller.h"
#include "core/navigation_filter.h"
#include "core/sensors.h"

namespace simauv {

/// `truth`: the control computer sees the true state (no sensor runs, the default);
/// `estimated`: it sees the instruments (core/sensors.h) and the filter's position.
enum class NavigationSource { kTruth, kEstimated };
const char* NavigationSourceName(NavigationSource s);

/// Where the vehicle is to be recovered (an under-ice hole) and how close counts.
struct RecoveryPoint {
  double north_m = 0, east_m = 0;
  double capture_radius_m = 0;
};

/// A mission's navigation solution.
struct NavigationSolutionSpec {
  NavigationSource source = NavigationSource::kTruth;
  std::uint64_t seed = 1;  ///< the instruments' noise and the draw of their biases
  SensorSpec sensors;      ///< the vehicle's sensors.yaml
  /// The constant errors of this run; nullopt: drawn from `sensors` with `seed`.
  std::optional<SensorErrors> errors;
  /// The sea floor's depth (m) for the DVL's bottom lock; infinite: never in range.
  double bottom_depth_m = std::numeric_limits<double>::infinity();
  FixSources fixes;
  double start_position_sigma_m = 1.0;  ///< how well the filter knows the start
  std::optional<RecoveryPoint> recovery;

  bool IsValid(std::string* why) const;
};

/// The instruments and the filter over a mission (used only with `estimated`).
class Navigator {
 public:
  Navigator(const NavigationSolutionSpec& spec, double start_north_m, double start_east_m);

  /// One controller tick at t (dt_s since the last): reads the instruments on the true
  /// state, dead reckons, blends any fix; returns what the control computer sees.
  Measurements Tick(double t, double dt_s, const StateVector<double>& x, const Environment& env);

  double north_m() const { return filter_.north_m(); }
  double east_m() const { return filter_.east_m(); }
  long fixes() const { return fixes_; }
  /// The first fix: its time (-1 before any) and the horizontal error just before and after
  /// it (what dead reckoning alone came to, and what the fix left).
  double first_fix_t_s() const { return first_fix_t_s_; }
  double first_fix_error_before_m() const { return first_fix_before_m_; }
  double first_fix_error_after_m() const { return first_fix_after_m_; }
  const NavigationFilter& filter() const { return filter_; }
  const SensorSuite& sensors() const { return sensors_; }

 private:
  SensorSuite sensors_;
  NavigationFilter filter_;
  long fixes_ = 0;
  double first_fix_t_s_ = -1, first_fix_before_m_ = 0, first_fix_after_m_ = 0;
};

/// The filter's tuning from the instruments' datasheet figures.
NavigationFilterOptions FilterOptionsFor(const SensorSpec& sensors, double start_position_sigma_m);

}  // namespace simauv
