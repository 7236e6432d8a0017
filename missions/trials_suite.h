// The paper's trials as a suite (missions/theseus/trials.yaml): the Table 1 level flights,
// the Table 2 dives and climbs and the Figure 3 manoeuvre flown on a vehicle folder, and the
// scoreboard against the trials and the paper's SIMAUV.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mission_summary.h"
#include "identify/manoeuvre_fit.h"

namespace simauv {

/// A case of the suite: a mission file and the reference column it is compared with.
struct TrialsCase {
  std::filesystem::path mission;  ///< resolved against the suite file's folder
  double sog_setpoint_mps = 0;    ///< the trial's speed set point (over ground)
  std::string column;             ///< Table 2's column suffix ("1p5"); empty for Table 1
};

/// What the manoeuvre-metric identification fits, and the assumed metric sigmas.
struct TrialsFitSpec {
  identify::ManoeuvreSigmas sigmas;
  std::vector<std::string> candidates;  ///< names (identify/manoeuvre_fit.h)
  int max_iterations = 15;
};

/// The suite file as read.
struct TrialsSuite {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path table1, table2;  ///< the paper's tables (data/reference)
  std::vector<TrialsCase> level;         ///< Table 1
  bool level_calibration = true;         ///< the Table 1 rows were used for calibration
  std::vector<TrialsCase> dive_climb;    ///< Table 2
  bool dive_climb_calibration = false;
  std::optional<std::filesystem::path> figure3;
  TrialsFitSpec fit;
};

/// Reads the suite file and checks its mission files and tables exist.
/// @throws InputError naming file, line, key, value and expectation
TrialsSuite ReadTrialsSuite(const std::filesystem::path& file);

/// One row of the scoreboard, in the unit it names (m/s, rpm, deg: a boundary of the tool).
struct ScoreRow {
  std::string table;      ///< "Table 1", "Table 2", "Figure 3"
  std::string quantity;   ///< Table 2's key ("max_dive_rate") or "speed", "rpm", "pitch"
  std::string unit;       ///< "m/s", "rpm", "deg", "count"
  std::string condition;  ///< "1.5 m/s"
  std::optional<double> trials, trials_sigma, paper;
  std::optional<double> simauv;    ///< the vehicle
  std::optional<double> compare;   ///< the comparison vehicle, when given
  std::optional<double> held_out;  ///< cross-validated prediction (Table 2), when run
  bool calibration = false;        ///< the trials value was used to calibrate the model
};

/// A flown case of the suite.
struct TrialsFlight {
  std::string mission;  ///< file name
  RunSummary summary;
};

/// The suite flown on one vehicle folder (and optionally a second, side by side).
struct TrialsScoreboard {
  std::string suite;
  std::string vehicle, compare;  ///< folders as given; compare empty when not given
  std::vector<ScoreRow> rows;
  std::vector<TrialsFlight> flights, compare_flights;
  bool ok = true;  ///< false: some case failed to fly (message names it)
  std::string message;
  /// The manoeuvre-metric cross-validation, when run (on the last vehicle given).
  std::optional<identify::ManoeuvreCrossValidation> cross_validation;
  std::vector<std::string> cross_validation_candidates;
};

/// Flies every case on `vehicle` (and on `compare` when not empty), builds the scoreboard.
/// @throws InputError for bad mission files, tables or vehicle folders
TrialsScoreboard RunTrialsSuite(const TrialsSuite& suite, const std::filesystem::path& vehicle,
    const std::filesystem::path& compare = {});

/// The Table 2 cases as manoeuvre-fit cases: each mission's spec and request, the trials'
/// figures as the measurements (SI).
std::vector<identify::ManoeuvreCase> TrialsManoeuvreCases(const TrialsSuite& suite);

/// Adds the cross-validation's held-out predictions to the Table 2 rows.
void AddCrossValidation(const identify::ManoeuvreCrossValidation& cv,
    const std::vector<std::string>& candidates, TrialsScoreboard* board);

/// summary.json of the scoreboard (`kind: "trials"`), pretty-printed.
std::string TrialsJsonText(const TrialsScoreboard& board);

/// Writes `out`/summary.json and `out`/scoreboard.md.
void WriteTrialsFolder(const std::filesystem::path& out, const TrialsScoreboard& board);

/// The scoreboard as a Markdown table (the README's), and the cross-validation's tables.
std::string TrialsMarkdown(const TrialsScoreboard& board);

}  // namespace simauv
