// The endurance command's readable summary of a risk analysis.
#pragma once

#include "endurance/chance_plan.h"
#include "endurance/navigation_risk.h"
#include "endurance/risk.h"

namespace simauv::cli {

/// Per plan: range P5/P50/P95 and mean with their sampling errors, P(reserve kept), P(stop),
/// the full-model check, and the sensitivity ranking of the first plan (or of every plan
/// when there are at most three).
void PrintRisk(const endurance::RiskResult& risk);

/// The navigation worlds: the flight replayed, per scenario the return error's quantiles and
/// P(back within r) with its 95 % Wilson interval.
void PrintNavigationRisk(const endurance::NavigationRisk& nav);

/// The chance constraint's backoff steps and the probability the answer achieves.
void PrintChance(const endurance::ChanceConstraint& chance, const endurance::ChancePlanResult& result);

}  // namespace simauv::cli
