// The endurance command's readable summary of a risk analysis.
#pragma once

#include "endurance/risk.h"

namespace simauv::cli {

/// Per plan: range P5/P50/P95 and mean with their sampling errors, P(reserve kept), P(stop),
/// the full-model check, and the sensitivity ranking of the first plan (or of every plan
/// when there are at most three).
void PrintRisk(const endurance::RiskResult& risk);

}  // namespace simauv::cli
