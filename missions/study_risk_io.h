// The risk analysis's outputs (endurance/README.md §9): DIR/risk.json and DIR/risk_samples.csv,
// written from the typed result and read back (what the report renders).
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "endurance/chance_plan.h"
#include "endurance/navigation_risk.h"
#include "endurance/risk.h"
#include "missions/study_reader.h"

namespace simauv {

/// risk.json's text: the uncertainty as run and each plan's figures (SI converted to the file
/// units named in the keys: km, kWh), no wall times, so the same study writes the same bytes
/// whatever the number of threads or processes.
/// With `navigation` (the study's navigation worlds, endurance/navigation_risk.h) it also holds
/// `navigation`: the mission, the flown track, per scenario the return error's quantiles,
/// P(return error <= r) and, with a recovery point, P(end to it <= r) (`captured`), each with
/// its 95 % Wilson interval per radius.
std::string RiskJson(const StudyFile& file, const endurance::RiskResult& risk,
    const endurance::NavigationRisk* navigation = nullptr);

/// navigation_samples.csv's text: one row per world: `sample, seed`, the drawn constant errors
/// (`heading_bias_deg, heading_drift_degph, dvl_scale_error_pct, dvl_misalignment_deg`), then per
/// scenario its return error (m, north and east) and fixes: `dr_error_m, dr_error_north_m,
/// dr_error_east_m, dr_max_error_m` (`dr_end_to_recovery_m` with a recovery point), and with
/// fixes the same with `fix_` and `fix_count`.
std::string NavigationSamplesCsv(const endurance::NavigationRisk& navigation);

/// risk_samples.csv's text: one row per plan and Monte Carlo sample (Saltelli's extra
/// matrices are not written): `case, sample, feasible, range_km, route_energy_kWh, usable_kWh,
/// reserve_kept, full_flown, full_ok, full_power_W, full_range_km, full_reserve_kept`, then
/// the sampled inputs (RiskInputs::scalars).  Empty cells where a figure does not apply.
std::string RiskSamplesCsv(
    const endurance::RiskResult& risk, const std::vector<endurance::RiskSample>& samples);

/// Writes dir/risk.json and dir/risk_samples.csv atomically (and dir/navigation_samples.csv
/// with `navigation`).
void WriteRiskRun(const std::filesystem::path& dir, const StudyFile& file,
    const endurance::RiskResult& risk, const std::vector<endurance::RiskSample>& samples,
    const endurance::NavigationRisk* navigation = nullptr);

/// One factor of a plan's sensitivity ranking as read back (NaN where the study did not
/// estimate it: the Sobol indices need `sobol: true`).
struct StoredSensitivity {
  std::string factor;
  double sobol_first = NAN, sobol_first_error = NAN;
  double sobol_total = NAN, sobol_total_error = NAN;
  double spearman = NAN;  ///< the factor's scalar of largest |rho| with the range, signed
};

/// One plan of risk.json as read back: what report/ draws (km, kWh as in the file).
struct StoredRiskPlan {
  int plan = 0;
  std::string label, series;
  double stw_mps = 0;
  bool evaluated = false;
  int samples = 0;
  double range_p5_km = 0, range_p50_km = 0, range_p95_km = 0, range_mean_km = 0;
  double range_p5_error_km = 0, range_p50_error_km = 0, range_p95_error_km = 0;
  double range_mean_error_km = 0, range_sd_km = 0;
  double p_reserve_kept = 0, p_reserve_kept_error = 0, p_stop = 0, p_stop_error = 0;
  int full_samples = 0;
  double full_p_reserve_kept = 0, full_p_reserve_kept_error = 0;
  std::vector<std::string> ranking;            ///< factor names, most influential first
  std::vector<double> ranking_score;           ///< first-order Sobol index, or |Spearman|
  std::string score_kind;                      ///< "sobol_first" or "spearman"
  std::vector<StoredSensitivity> sensitivity;  ///< in the ranking's order
};

/// P(return error <= radius) as read back.
struct StoredWithin {
  double radius_m = 0, p = 0, lo = 0, hi = 0;
  long hits = 0, worlds = 0;
};

/// One navigation scenario of risk.json as read back (m).
struct StoredNavigationScenario {
  std::string name;
  double mean_error_m = 0, p5_m = 0, p50_m = 0, p95_m = 0, max_m = 0;
  double p50_error_m = 0, p95_error_m = 0;
  double mean_fixes = 0;
  std::vector<StoredWithin> within;
  double end_to_recovery_p50_m = NAN;  ///< with a recovery point
  std::vector<StoredWithin> captured;  ///< with a recovery point: P(end to it <= r)
};

/// risk.json's `navigation` as read back.
struct StoredNavigation {
  std::string mission, mission_name;
  int samples = 0;
  unsigned long long seed = 0;
  double track_length_km = 0, track_duration_h = 0;
  double flight_end_to_recovery_m = NAN;
  std::vector<StoredNavigationScenario> scenarios;
};

struct StoredRisk {
  int samples = 0;
  unsigned long long seed = 0;
  std::vector<StoredRiskPlan> plans;
  std::optional<StoredNavigation> navigation;
};

/// Reads dir/risk.json; nullopt-like empty (no plans) when the run has none.
/// @throws InputError for a malformed file
StoredRisk ReadRiskRun(const std::filesystem::path& dir);

/// One row of risk_samples.csv as read back (the columns report/ draws; NaN for an empty cell).
struct StoredRiskSample {
  int plan = 0, sample = 0;
  bool feasible = false, reserve_kept = false;
  double range_km = NAN;
};

/// Reads dir/risk_samples.csv; empty when the run has none.
/// @throws InputError naming the file, line and column for a missing column or a bad cell
std::vector<StoredRiskSample> ReadRiskSamples(const std::filesystem::path& dir);

/// chance.json's text: the constraint, each backoff step, the answer's probability on the
/// design samples and on the independent check (kWh in the keys' units).
std::string ChanceJson(
    const endurance::ChanceConstraint& chance, const endurance::ChancePlanResult& result);

/// Writes dir/chance.json atomically.
void WriteChanceRun(const std::filesystem::path& dir, const endurance::ChanceConstraint& chance,
    const endurance::ChancePlanResult& result);

}  // namespace simauv
