// The steady model's tables of a study, one per distinct hotel load.
#include "endurance/steady_tables.h"

#include <stdexcept>

#include "endurance/cruise.h"
#include "endurance/study_runner.h"

namespace simauv::endurance {

SteadyTables::SteadyTables(const Vehicle& base, const Study& study) {
  if (study.options.quick_model != QuickModel::kSteady) return;
  Environment env;
  env.rho_kgpm3 = study.options.water_density_kgpm3;
  const SteadyPerformanceOptions options = QuickModelOptions(QuickModel::kSteady, {}, {}, 0.0);
  by_case_.assign(study.cases.size(), nullptr);
  for (std::size_t i = 0; i < study.cases.size(); ++i) {
    Vehicle v;
    try {
      v = CaseVehicle(base, study.options, study.cases[i], nullptr);
    } catch (const std::invalid_argument&) {
      continue;  // RunCase reports it
    }
    const Entry* found = nullptr;
    for (const Entry& e : entries_)
      if (e.hotel_W == v.power.hotel_W) found = &e;
    if (!found) {
      Entry e;
      e.hotel_W = v.power.hotel_W;
      e.vehicle = std::make_unique<const Vehicle>(v);
      e.table = std::make_unique<const SteadyPerformance>(*e.vehicle, env, options);
      entries_.push_back(std::move(e));
      found = &entries_.back();
    }
    by_case_[i] = found->table.get();
  }
}

}  // namespace simauv::endurance
