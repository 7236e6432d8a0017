// The optimize command's outputs: schedule.csv and summary.json (kind "schedule"), written
// from a typed record and read back into the same record.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "missions/problem_reader.h"
#include "optimize/plan.h"

namespace simauv {

/// Everything a schedule run stores, SI units inside (J, s, m, rad); the writer turns
/// energies to Wh and angles to degrees, with the unit in each key.  Enumerations are kept
/// by their names, as written.
struct ScheduleRecord {
  std::string problem_file;
  std::string name;  ///< the problem's name
  std::string vehicle;
  std::string objective;  ///< ObjectiveName
  std::string solver;     ///< SolverName
  std::string status;     ///< PlanStatusName
  std::string message;
  bool has_answer = false;  ///< optimal or acceptable: the figures below are set
  optimize::SolverReport solver_report;
  double range_m = 0, end_distance_m = 0, energy_J = 0, electrical_energy_J = 0, duration_s = 0,
         final_soc = 0;
  double budget_J = 0;
  optimize::DefectReport defect;
  optimize::ConstantSpeedPlan constant;
  /// "range_fraction", "time_fraction" or "energy_fraction" (ConstantSpeedGain), or empty.
  std::string gain_measure;
  double gain_fraction = 0;
  std::optional<optimize::Infeasibility> infeasibility;
  std::optional<optimize::FlightCheck> flight;
  std::vector<std::string> notes;
  std::vector<optimize::SegmentSummary> segments;
  std::vector<optimize::ScheduleNode> nodes;  ///< schedule.csv (segment not stored)
  /// The effective configuration as run (problem, vehicle folder, options), written as is.
  nlohmann::json configuration = nlohmann::json::object();
};

/// The record of a solved problem: `file` as read, the vehicle folder it named, the options.
ScheduleRecord MakeScheduleRecord(const SpeedProblemFile& file,
    const std::filesystem::path& vehicle_folder, const std::string& vehicle_name,
    const optimize::PlanOptions& options, const optimize::PlanResult& result);

/// summary.json's text (what `optimize --json` prints).
std::string ScheduleSummaryJson(const ScheduleRecord& record);

/// Writes dir/schedule.csv and dir/summary.json atomically.  @throws InputError if it cannot
void WriteScheduleRun(const std::filesystem::path& dir, const ScheduleRecord& record);

/// Reads dir/summary.json (kind "schedule") and dir/schedule.csv.  @throws InputError naming
/// the file and key for a missing, truncated or wrong-kind file
ScheduleRecord ReadScheduleRun(const std::filesystem::path& dir);

}  // namespace simauv
