// The risk part of the endurance page (issue 16): what an `uncertainty:` study wrote beside
// cases.csv (risk.json, risk_samples.csv), drawn for a mission planner.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "missions/study_risk_io.h"
#include "report/sections.h"

namespace simauv::report {

/// risk.json and risk_samples.csv of a run folder, as read back (empty without them).
struct RiskRun {
  StoredRisk risk;
  std::vector<StoredRiskSample> samples;
  bool present() const { return !risk.plans.empty(); }
};
RiskRun ReadRisk(const std::filesystem::path& run_dir);

/// The plan the page's headline figures speak of: the plan of the longest series at the design
/// speed, else the one most likely to keep the reserve (-1 without an evaluated plan).
int FocusPlan(const RiskRun& run, std::optional<double> design_stw_mps);

/// Rows for the page's summary table: P(reserve kept) over speed, the range quantiles of the
/// focus plan, its largest driver, the full-mission check.
std::vector<std::pair<std::string, std::string>> RiskFacts(
    const RiskRun& run, double route_km, std::optional<double> design_stw_mps);

/// Figures and tables: range quantile band against speed, range histograms per speed with the
/// route length, P(reserve kept) against speed with its sampling errors (quick and full
/// models), and the sensitivity bars (Sobol S1, ST, Spearman) of the focus plan.
void RiskSection(const SectionContext& ctx, const RiskRun& run, double route_km,
    std::optional<double> design_stw_mps, const std::string& vehicle);

}  // namespace simauv::report
