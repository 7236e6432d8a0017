// The identification's files: report.json, report.md, config.json, predictions.csv and the
// corrected vehicle folder, written from the typed result; report.json read back typed.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "identify/identification.h"

namespace simauv {

/// report.json as text (`"kind": "identification"`; the corrected folder is `out`/vehicle),
/// what `simauv identify --json` prints.
std::string IdentificationJson(const identify::Identification& id, const std::filesystem::path& out);

/// report.md as text, what `simauv identify` prints.
std::string IdentificationMarkdown(const identify::Identification& id);

/// predictions.csv as text: per logged run and sample, each logged channel measured and the
/// model before and after the fit (file units; u: m, deg, mps, degps): `run,t_s,<ch>_measured_<u>,<ch>_before_<u>,
/// <ch>_after_<u>,...`.  Only the header if there are no logs.
std::string PredictionsCsv(
    const identify::Identification& id, const std::vector<identify::LoggedRun>& runs);

/// Writes report.json, report.md, config.json, predictions.csv (with `runs`, the logged runs
/// the identification was made from) and the corrected vehicle folder `out`/vehicle (from
/// id.options.vehicle_folder, the calibrated quantities with their notes).
/// @throws InputError / std::runtime_error as WriteFileAtomically and WriteVehicleFolder do
/// `shown_out` (empty: `out`) is the folder report.json names, when `out` is a staging folder
/// that is moved into place afterwards (missions/output_files.h, RunFolder).
void WriteIdentification(const std::filesystem::path& out, const identify::Identification& id,
    const std::vector<identify::LoggedRun>& runs, const std::filesystem::path& shown_out = {});

/// One fitted parameter or added effect as stored.
struct StoredParameter {
  std::string name, unit;
  double value = 0, sigma = 0;
  std::string data;      ///< effects: "logs" or "steady"
  std::string evidence;  ///< effects: the residual pattern it removed
  double initial = NAN;  ///< fitted: the declared value the fit started from (NaN: not stored)
  /// Effects: the BIC change of the refit, leave-one-run-out chi-square before and after, the
  /// significance |value| / sigma of the accepted decision (NaN where not stored).
  double delta_bic = NAN, loo_before = NAN, loo_after = NAN, significance = NAN;
  std::string signature;  ///< effects: the residual pattern the effect is known by
};

/// A confusable pair of report.json's `logs.confusions`: an accepted effect and a candidate the
/// runs cannot tell from it, and the manoeuvre that would separate them best.
struct StoredConfusion {
  std::string effect, other, parameter, unit, manoeuvre, statement;
  double correlation = NAN, sigma_now = NAN, sigma_with = NAN;
};

/// One channel's residual whiteness after the fit (report.json `logs.residual_analysis.after`).
struct StoredWhiteness {
  std::string channel;  ///< "pitch_deg" (the unit's "/" written "p")
  int n = 0, dof = 0;   ///< samples; Ljung-Box degrees of freedom
  double rms = NAN, noise = NAN, rho1 = NAN, ljung_box_q = NAN, q95 = NAN;
  bool white = false, unexplained = false;
};

/// A residual per channel ("pitch_deg" -> value), as stored.
using StoredChannels = std::map<std::string, double>;

/// One steady-table row as stored: measured, model before and after (file units).
struct StoredSteadyRow {
  std::string row;
  double stw_measured_mps = 0;
  double rpm_measured = 0, rpm_before = 0, rpm_after = 0;
  double pitch_measured_deg = 0, pitch_before_deg = 0, pitch_after_deg = 0;
  /// One standard deviation of the row's measurement (the table's, or assumed; NaN: not stored).
  double stw_sigma_mps = NAN, rpm_sigma = NAN, pitch_sigma_deg = NAN;
  bool sigmas_assumed = false;  ///< the table gave none: the fit's assumed sigmas
};

/// report.json read back: what a report renders.
struct StoredIdentification {
  std::string status;   ///< "done" or "solver_failure"
  std::string message;  ///< the failure, if any
  std::string vehicle;
  std::vector<StoredParameter> fitted, effects;
  /// Every final value with its sigma (report.json `values`: fitted quantities and the effects'
  /// parameters).
  std::vector<StoredParameter> values;
  std::vector<StoredConfusion> confusions;  ///< logs
  std::vector<StoredWhiteness> whiteness;   ///< logs, after the fit
  StoredChannels rms_before, rms_after, bias_before, bias_after;
  bool has_logs = false, has_steady = false;
  StoredChannels steady_rms_before, steady_rms_after;
  std::vector<StoredSteadyRow> steady_rows;
  double log_condition_number = 0, steady_condition_number = 0;
  std::vector<std::string> warnings, calibrated_quantities;
  std::string vehicle_folder;
  /// The correlation of the fitted parameters (report.json "correlation"), when written.
  std::vector<std::string> correlation_parameters;
  std::vector<std::vector<double>> correlation;
};

/// predictions.csv read back: per channel ("pitch_deg") the measured, before and after series
/// over all runs' samples, in file order.
struct StoredPredictions {
  std::vector<std::string> run;  ///< run label of each sample
  std::vector<double> t_s;
  std::vector<std::string> channels;
  std::vector<std::vector<double>> measured, before, after;  ///< [channel][sample]; NaN: none
};

/// Reads `folder`/predictions.csv; empty (no channels) if the folder has none.
/// @throws InputError for a malformed file
StoredPredictions ReadPredictions(const std::filesystem::path& folder);

/// Reads `folder`/report.json.
/// @throws InputError for a missing or unreadable file, or one whose kind is not "identification"
StoredIdentification ReadIdentification(const std::filesystem::path& folder);

}  // namespace simauv
