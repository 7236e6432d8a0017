// The steady model's tables of a study: one per distinct set of trim inputs, shared by its cases.
#pragma once

#include <memory>
#include <vector>

#include "core/steady_performance.h"
#include "core/vehicle.h"
#include "endurance/study.h"

namespace simauv::endurance {

/// The kSteady tables (core/steady_performance.h) of a study, built once before its cases run
/// and then read-only, so worker threads share them.  A kSteady table trims the vehicle's own
/// payload and fills, open loop at the default depth (endurance/cruise.cc), so of a case it
/// sees only the case vehicle's hydrodynamics, propulsion and mass (the study's, the same for
/// every case), the water density (the study's) and the hotel load: SolveTrim's battery power
/// holds it and the table's propulsion power is that less hotel / eta_dist, which is exact
/// only to rounding.  Battery capacity, health, derating and SOC do not enter a trim.  So the
/// tables are keyed by the case's hotel load: the figures are those of a table per case, to
/// the last bit.
class SteadyTables {
 public:
  /// Empty unless `study.options.quick_model` is kSteady; cases whose vehicle cannot be made
  /// (CaseVehicle throws) are skipped (RunCase reports them).
  SteadyTables(const Vehicle& base, const Study& study);

  /// The table of case `index` of the study, or nullptr when there is none (the case then
  /// builds its own, or has no vehicle).
  const SteadyPerformance* ForCase(int index) const {
    return index >= 0 && index < static_cast<int>(by_case_.size()) ? by_case_[index] : nullptr;
  }
  int size() const { return static_cast<int>(entries_.size()); }  ///< distinct tables built

 private:
  struct Entry {
    double hotel_W = 0;
    std::unique_ptr<const Vehicle> vehicle;  ///< the table holds a reference to it
    std::unique_ptr<const SteadyPerformance> table;
  };
  std::vector<Entry> entries_;
  std::vector<const SteadyPerformance*> by_case_;
};

}  // namespace simauv::endurance
