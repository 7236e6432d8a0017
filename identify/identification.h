// The identification as one typed result: the log fit and the steady-table fit with their
// effect searches, merged into one set of values (each quantity applied once), and the
// corrected vehicle.  identify/README.md, "The identification".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "identify/effects.h"
#include "identify/residual_analysis.h"
#include "identify/steady_fit.h"
#include "identify/term_search.h"
#include "identify/trials_data.h"

namespace simauv::identify {

/// What to identify, and how: the effective configuration, saved beside the report.
struct IdentifyOptions {
  std::string vehicle;  ///< as given (name or folder), for the record
  std::string vehicle_folder;
  std::vector<std::string> logs;    ///< log files, for the record
  std::string steady;               ///< steady-run table file, for the record
  std::string fit;                  ///< the requested names, comma-separated, for the record
  std::vector<std::string> priors;  ///< as given, for the record
  std::vector<ParameterDef> defs;   ///< resolved `fit`, priors set
  LogFitOptions log;
  SteadyFitOptions steady_fit;
  EffectSearchOptions effects;
  /// Residual to physics (identify/term_search.h): after the fixed-list search, when the
  /// effect search is on (effects.max_effects > 0).
  TermSearchOptions terms;
  int mode = 1;  ///< control mode 1-3 of the logs' virtual plane commands
};

/// The time-series part.
struct LogIdentification {
  std::string sources;  ///< the files' names, comma-separated
  std::size_t runs = 0;
  LogEffectSearch search;
  ResidualAnalysis residuals_before, residuals_after;
  /// Residual to physics after the fixed-list search (ran = false: not run, or `skipped`).
  TermSearch terms;
};

/// The steady-table part.
struct SteadyIdentification {
  std::string source;  ///< the file's name
  SteadyEffectSearch search;
};

/// One identified value, applied once to the corrected vehicle.
struct IdentifiedValue {
  ParameterDef def;
  double s = 0;                 ///< solver variable: def.FileValue(s) is the value
  double value = 0, sigma = 0;  ///< file units; sigma with N_eff inflation for logs
  std::string data;             ///< "logs", "steady" or "logs + steady" (joint estimate)
};

/// A vehicle-file quantity the corrected folder rewrites: table row name and its note.
struct QuantityNote {
  std::string quantity;  ///< core/quantity_table.h row name ("cg_x", "Xuu", "control.rate_hz")
  std::string note;
};

struct Identification {
  IdentifyOptions options;
  std::string vehicle_name;
  std::string sources;  ///< every data file's name, comma-separated
  std::optional<LogIdentification> logs;
  std::optional<SteadyIdentification> steady;
  std::vector<IdentifiedValue> values;  ///< the merged result
  Vehicle corrected;                    ///< the vehicle with `values` written in
  ControllerGains corrected_gains;      ///< the gains with the control.yaml `values` written in
  std::vector<QuantityNote> calibrated;
  std::vector<std::string> warnings;
  /// What the model still does not explain (ResidualAnalysis::unexplained of the final log
  /// fit): said at the top of report.md and in report.json.
  std::vector<std::string> unexplained;
  /// false: a kept fit stopped at its iteration limit or left a parameter at its start value
  /// (the warnings say which); `simauv identify` then exits with 6 (cli/command.h).
  bool converged = true;
  bool ok = true;
  std::string failure;  ///< the failing fit's message
  double wall_s = 0;
};

/// Fits `options.defs` to the logged runs and the steady runs (either may be empty), searches
/// for missing effects in each, and merges: a parameter found by both fits is applied ONCE,
/// at the joint estimate of the two (inverse-variance weighted mean of the two values, the
/// maximum-likelihood value of the joint fit to first order, since the two data sets are
/// independent; sigma 1 / sqrt(1/sigma_logs^2 + 1/sigma_steady^2)).  Fit failures are in
/// `ok` and `failure`, not thrown.
/// @throws std::invalid_argument if both data sets are empty or the options are invalid
Identification Identify(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<LoggedRun>& runs, const std::vector<SteadyRun>& steady,
    const IdentifyOptions& options);

/// The merge rule of Identify on its own: one value per parameter label, first-seen order.
std::vector<IdentifiedValue> MergeValues(
    const std::vector<IdentifiedValue>& logs, const std::vector<IdentifiedValue>& steady);

}  // namespace simauv::identify
