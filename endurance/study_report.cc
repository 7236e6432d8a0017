// A study run with what is reported about it.
#include "endurance/study_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace simauv::endurance {

namespace {

std::optional<DesignPointSummary> SummarizeDesignPoint(const Study& study, const StudyResult& res) {
  const StudyOptions& o = study.options;
  if (!o.design_point) return std::nullopt;
  DesignPointSummary d;
  d.stw_mps = o.design_point->stw_mps;
  d.range_m = o.design_point->range_m;
  for (const CaseResult& r : res.cases) {
    if (r.spec.speed != SpeedChoice::kFixed || std::abs(r.stw_mps - d.stw_mps) > kSameSpeed_mps)
      continue;
    DesignPointCase c;
    c.series = r.spec.series;
    c.case_index = r.index;
    c.feasible = r.quick.feasible;
    if (c.feasible) {
      c.range_m = r.quick.range_m;
      c.meets_design_range = r.quick.range_m >= d.range_m;
      c.range_over_design = r.quick.range_m / d.range_m - 1;
    }
    d.at_design_speed.push_back(c);
  }
  return d;
}

RangeTable SummarizeRangeTable(const Study& study, const StudyResult& res) {
  std::vector<std::string> series;
  std::vector<double> speeds;
  std::map<std::pair<std::string, double>, int> cell;
  for (std::size_t i = 0; i < res.cases.size(); ++i) {
    const CaseResult& r = res.cases[i];
    if (r.spec.speed != SpeedChoice::kFixed || !r.quick.feasible) continue;
    if (std::find(series.begin(), series.end(), r.spec.series) == series.end())
      series.push_back(r.spec.series);
    if (std::find(speeds.begin(), speeds.end(), r.stw_mps) == speeds.end()) speeds.push_back(r.stw_mps);
    cell[{r.spec.series, r.stw_mps}] = static_cast<int>(i);
  }
  std::sort(speeds.begin(), speeds.end());
  // Only series swept over speed make columns, and only speeds one of them has make rows.
  RangeTable t;
  for (const std::string& s : series) {
    int n = 0;
    for (double sp : speeds) n += cell.count({s, sp}) ? 1 : 0;
    if (n >= 2) t.series.push_back(s);
  }
  for (double sp : speeds)
    for (const std::string& s : t.series)
      if (cell.count({s, sp}) && (t.speeds_mps.empty() || t.speeds_mps.back() != sp))
        t.speeds_mps.push_back(sp);
  const auto& design = study.options.design_point;
  for (double sp : t.speeds_mps) {
    std::vector<int> row;
    for (const std::string& s : t.series) {
      auto it = cell.find({s, sp});
      row.push_back(it == cell.end() ? -1 : it->second);
    }
    t.cell.push_back(row);
    t.at_design_speed.push_back(design && std::abs(sp - design->stw_mps) < kSameSpeed_mps);
  }
  return t;
}

}  // namespace

StudyReport SummarizeStudy(const Study& study, StudyResult result) {
  StudyReport r;
  r.result = std::move(result);
  const StudyResult& res = r.result;
  r.design_point = SummarizeDesignPoint(study, res);
  const CaseResult* best = nullptr;
  for (const CaseResult& c : res.cases)
    if (c.quick.feasible && (!best || c.quick.range_m > best->quick.range_m)) best = &c;
  if (best)
    r.longest_range = LongestRange{best->index, best->spec.label, best->quick.range_m, best->stw_mps};
  r.range_table = SummarizeRangeTable(study, res);
  r.failed = res.failed > 0;
  return r;
}

StudyReport RunStudyReport(const Vehicle& vehicle, const ControllerGains& gains, const Study& study,
    const RunOptions& options) {
  return SummarizeStudy(study, RunStudy(vehicle, gains, study, options));
}

}  // namespace simauv::endurance
