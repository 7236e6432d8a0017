// The endurance command's outputs: cases.csv and summary.json (kind "endurance"), written
// from a typed record and read back into the same record.
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/vehicle.h"
#include "endurance/study_report.h"
#include "missions/study_reader.h"

namespace simauv {

/// One case as stored: CaseResult's figures (SI inside) with its enumerations by name.
struct StudyCaseRecord {
  int index = 0;
  std::string label, series;
  std::string status;  ///< CaseStatusName
  std::string message;
  std::string speed_choice;  ///< SpeedChoiceName
  bool confirm = false;
  double stw_mps = 0;
  endurance::CaseConditions conditions;
  endurance::CruiseFigures quick;
  endurance::OptimalSpeed optimal;
  /// Quick figures at the optimal speed: only feasible, range_m and endurance_s are stored.
  endurance::CruiseFigures at_optimal;
  std::optional<endurance::ScheduleAnswer> schedule;
  std::optional<endurance::FullSimulationFigures> full;  ///< wall time and most stats not stored
  double range_difference = 0;                           ///< full / quick range - 1 when full->ok
};

/// One row of cases.csv as written: the file's units (in each name), NaN for an empty cell.
struct StudyCaseRow {
  int index = 0;
  std::string label, series, speed_choice, status, message;
  double capacity_kWh = NAN, capacity_fraction = NAN, temperature_factor = NAN, usable_kWh = NAN,
         hotel_W = NAN;
  double stw_mps = NAN, current_mps = NAN, payload_kg = NAN, depth_m = NAN, rpm = NAN, power_W = NAN;
  double sog_mps = NAN, range_km = NAN, endurance_h = NAN, energy_Wh_per_km = NAN;
  double optimal_stw_mps = NAN, optimal_range_km = NAN, route_km = NAN, route_energy_kWh = NAN;
  double margin_kWh = NAN, margin_pct = NAN, reaches_route = NAN, optimiser_range_km = NAN;
  bool confirmed = false;
  double full_range_km = NAN, full_endurance_h = NAN, full_energy_Wh_per_km = NAN, full_power_W = NAN;
  double range_difference_pct = NAN;
};

/// Everything a study run stores.
struct StudyRecord {
  std::string study, description, vehicle;
  std::string status;  ///< "done" or "failed"
  int cases = 0, ok = 0, infeasible = 0, failed = 0, confirmed = 0;
  std::string quick_model;  ///< QuickModelName
  double route_length_m = 0;
  std::optional<endurance::DesignPointSummary> design_point;
  std::optional<endurance::LongestRange> longest_range;
  double max_abs_range_difference = 0;
  double requirement = endurance::kQuickVsFullRequirement;
  std::vector<StudyCaseRecord> case_records;
  /// cases.csv as read (empty when written: the writer makes it from case_records).
  std::vector<StudyCaseRow> case_rows;
  /// The effective configuration as run (study file, vehicle defaults, options, cases).
  nlohmann::json configuration = nlohmann::json::object();
};

/// The record of a study run from `file` on `vehicle`.
StudyRecord MakeStudyRecord(
    const StudyFile& file, const Vehicle& vehicle, const endurance::StudyReport& report);

/// summary.json's text (what `endurance --json` prints).
std::string StudySummaryJson(const StudyRecord& record);

/// Writes dir/cases.csv and dir/summary.json atomically.  @throws InputError if it cannot
void WriteStudyRun(const std::filesystem::path& dir, const StudyRecord& record);

/// The configuration as run, as JSON text, its list of cases shortened to their count.
std::string ConfigurationShown(const StudyRecord& record);

/// Reads dir/summary.json (kind "endurance"; case_records from its "cases") and dir/cases.csv
/// (case_rows).  @throws InputError naming the file and key (or line and column) for a
/// missing, truncated or wrong-kind file
StudyRecord ReadStudyRun(const std::filesystem::path& dir);

}  // namespace simauv
