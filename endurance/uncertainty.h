// What a risk study is unsure of: a distribution per uncertain input, the route in legs with
// their currents, and the identifier's fitted parameters with their correlation.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace simauv::endurance {

/// The law of one uncertain scalar.
enum class Law {
  kNormal,     ///< mean, sd; truncated to [min, max] when given
  kUniform,    ///< on [min, max]
  kLognormal,  ///< the quantity's own mean and sd (log-space parameters derived); truncated too
};
/// `normal`, `uniform`, `lognormal`.
const char* LawName(Law law);

/// One uncertain scalar.  Sampled by its inverse CDF from a uniform number, so a sample is a
/// point of the unit hypercube (what the Sobol estimators mix column by column).
struct Distribution {
  Law law = Law::kNormal;
  /// The mean; NaN: the plan's own value (a study case's), filled in by Centered.
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = 0;  ///< normal, lognormal; NaN with cv set: cv x |mean|
  double cv = std::numeric_limits<double>::quiet_NaN();   ///< coefficient of variation (relative sd)
  double min = -std::numeric_limits<double>::infinity();  ///< truncation (normal, lognormal) or bound
  double max = std::numeric_limits<double>::infinity();

  /// A copy with the mean (when NaN) and the sd (when given as cv) resolved at `plan_value`.
  Distribution Centered(double plan_value) const;
  /// The value at probability u in (0, 1) of the (truncated) law.  Requires a resolved law.
  double Quantile(double u) const;
  /// The law's mean and standard deviation without truncation (what the tests compare with).
  double StdDev() const;
  /// False with the reason: sd < 0, min >= max, a lognormal with mean <= 0, a uniform without
  /// finite bounds, a truncation interval the law gives (numerically) no mass to.
  bool IsValid(std::string* why) const;
};

/// One leg of the route and its current, relative to the track: direction 0 flows along the
/// track (following), 180 deg against it.  The current's speed and direction are normal
/// (speed truncated at 0).
struct RouteLeg {
  double length_m = 0;
  double current_mps = 0;       ///< mean speed of the current
  double current_sd_mps = 0;    ///< its spread
  double direction_rad = 0;     ///< mean direction relative to the track (0: following)
  double direction_sd_rad = 0;  ///< its spread
};

/// The identifier's fitted parameters as a multivariate normal (theta_hat + L z, L the
/// Cholesky factor of diag(sigma) R diag(sigma)), each named by its quantity-table row.
struct IdentifiedParameters {
  std::string source;                            ///< the identification folder, for the record
  std::vector<std::string> names;                ///< quantity-table names (core/quantity_table.h)
  std::vector<double> value;                     ///< file units (what report.json holds)
  std::vector<double> sigma;                     ///< file units
  std::vector<std::vector<double>> correlation;  ///< n x n, identity when the result has none
};

/// The navigation errors of a study (endurance/README.md §11): a mission flown once on the
/// truth and its navigation replayed over the flown track in `samples` worlds, world j's
/// instruments drawn with navigation seed `seed + j` (the seed a closed-loop `estimated` run
/// of the same mission would take), giving the return error at the recovery point.
struct NavigationUncertainty {
  std::string mission;  ///< the mission file (resolved), with navigation_solution and aids
  int samples = 1000;
  unsigned long long seed = 1;
  /// The radii P(return error <= r) is reported for; empty: the mission's capture radius.
  std::vector<double> radii_m;

  bool IsValid(std::string* why) const;
};

/// The uncertainty section of a study (endurance/README.md §9).  Every input left out keeps
/// the plan's value.
struct Uncertainty {
  unsigned long long seed = 1;
  int samples = 1000;    ///< Monte Carlo cases per plan (the study's cases are the plans)
  int full_samples = 0;  ///< of them, the first ones flown by the full mission (confirm plans)
  bool sobol = false;    ///< adds samples x (factors + 1) quick cases per plan
  std::optional<Distribution> capacity_kWh;
  std::optional<Distribution> capacity_fraction;  ///< state of health, truncated to (0, 1]
  std::optional<Distribution> temperature_factor;
  std::optional<Distribution> hotel_W;
  std::optional<Distribution> water_density_kgpm3;
  /// The route in legs (their lengths add up to the route); empty: one leg of the route's
  /// length in the plan's along-track current, without spread.
  std::vector<RouteLeg> legs;
  std::optional<IdentifiedParameters> identified;
  std::optional<NavigationUncertainty> navigation;

  bool IsValid(std::string* why) const;
};

}  // namespace simauv::endurance
