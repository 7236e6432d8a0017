// The optimize command's readable summary of a plan.
#pragma once

#include <string>

#include "optimize/plan.h"

namespace simauv::cli {

/// Prints the plan: status, figures, segments, the constant-speed comparison, the
/// re-integration, notes and the flight check.
void PrintPlan(const optimize::PlanResult& result, const std::string& problem_name,
    const std::string& vehicle, optimize::Objective objective, optimize::SolverKind solver);

}  // namespace simauv::cli
