// A study run with what is reported about it: the design point against each series, the
// longest range, the range table against speed, and the quick-vs-full agreement.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "endurance/study.h"
#include "endurance/study_runner.h"

namespace simauv::endurance {

/// The quick model's largest range difference to the full simulation that is accepted.
constexpr double kQuickVsFullRequirement = 0.02;
/// A case is "at" a speed within this (m/s): speeds are written rounded to 1e-10.
constexpr double kSameSpeed_mps = 1e-6;

/// One series' case at the design speed.
struct DesignPointCase {
  std::string series;
  int case_index = 0;
  bool feasible = false;  ///< the quick figures exist: the three below are set
  double range_m = 0;     ///< quick range
  bool meets_design_range = false;
  double range_over_design = 0;  ///< range / design range - 1
};

/// The design point, and the fixed-speed cases flown at its speed.
struct DesignPointSummary {
  double stw_mps = 0;
  double range_m = 0;
  std::vector<DesignPointCase> at_design_speed;
};

/// The feasible case with the longest quick range.
struct LongestRange {
  int case_index = 0;
  std::string label;
  double range_m = 0;
  double stw_mps = 0;
};

/// Quick range against speed, one column per series swept over two or more fixed speeds.
struct RangeTable {
  std::vector<std::string> series;
  std::vector<double> speeds_mps;  ///< ascending
  /// cell[speed][series]: the position in StudyResult::cases, or -1.
  std::vector<std::vector<int>> cell;
  std::vector<bool> at_design_speed;  ///< per speed
};

/// A study's answer as reported.
struct StudyReport {
  StudyResult result;
  std::optional<DesignPointSummary> design_point;
  std::optional<LongestRange> longest_range;
  RangeTable range_table;
  bool failed = false;  ///< a case failed numerically
};

/// The reported figures of an already run study.
StudyReport SummarizeStudy(const Study& study, StudyResult result);

/// RunStudy, then SummarizeStudy.
/// @throws std::invalid_argument if the study or the options are invalid
StudyReport RunStudyReport(const Vehicle& vehicle, const ControllerGains& gains, const Study& study,
    const RunOptions& options = {});

}  // namespace simauv::endurance
