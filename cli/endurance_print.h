// The endurance command's readable table of a study.
#pragma once

#include "core/vehicle.h"
#include "endurance/study.h"
#include "endurance/study_report.h"

namespace simauv::cli {

/// Prints the cases, the range table against speed and the quick-vs-full agreement.
void PrintStudy(const endurance::StudyOptions& options, const std::string& vehicle,
    const endurance::StudyReport& report);

}  // namespace simauv::cli
