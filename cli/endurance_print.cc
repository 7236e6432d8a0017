// The endurance command's readable table of a study.
#include "cli/endurance_print.h"
#include "core/units.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace simauv::cli {

namespace {

using namespace simauv::endurance;

constexpr std::size_t kMaxLabel = 48;       // label column width, at most
constexpr std::size_t kMaxTableSeries = 8;  // columns of the range table, at most

std::string Fixed(double x, int width, int decimals, bool applies = true) {
  if (!applies || !std::isfinite(x)) return fmt::format("{:>{}}", "-", width);
  return fmt::format("{:{}.{}f}", x, width, decimals);
}

void PrintCases(const StudyResult& res, std::size_t w) {
  fmt::print(
      "{:>4}  {:<{}} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>8} {:>7} {:>8} {:>6}\n",
      "case", "label", w, "usable", "hotel", "speed", "curr", "power", "range", "endur", "e", "v*",
      "margin", "margin", "full", "diff");
  fmt::print(
      "{:>4}  {:<{}} {:>7} {:>6} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>8} {:>7} {:>8} {:>6}\n",
      "", "", w, "kWh", "W", "m/s", "m/s", "W", "km", "h", "Wh/km", "m/s", "kWh", "%", "km", "%");
  for (const CaseResult& r : res.cases) {
    const CruiseFigures& q = r.quick;
    const bool f = q.feasible, full = r.full && r.full->ok;
    std::string label = r.spec.label.size() > w ? r.spec.label.substr(0, w - 3) + "..." : r.spec.label;
    fmt::print("{:>4}  {:<{}} {} {} {} {} {} {} {} {} {} {} {} {} {}{}\n", r.index, label, w,
        Fixed(r.conditions.usable_J / kJPerKWh, 7, 1), Fixed(r.conditions.hotel_W, 6, 0),
        Fixed(r.stw_mps, 6, 3, r.stw_mps > 0), Fixed(r.conditions.current_mps, 6, 2),
        Fixed(q.power_W, 7, 0, f), Fixed(q.range_m / 1e3, 7, 1, f), Fixed(q.endurance_s / 3600, 7, 1, f),
        Fixed(q.energy_per_m_J * 1e3 / kJPerWh, 7, 1, f), Fixed(r.optimal.stw_mps, 6, 3, r.optimal.ok),
        Fixed(q.margin_J / kJPerKWh, 8, 1, f), Fixed(100 * q.margin_fraction, 7, 1, f),
        Fixed(full ? r.full->range_m / 1e3 : NAN, 8, 1, full),
        Fixed(100 * r.range_difference, 6, 2, full),
        r.status == CaseStatus::kOk ? "" : fmt::format("  {}: {}", CaseStatusName(r.status), r.message));
  }
}

void PrintRangeTable(const StudyOptions& o, const StudyReport& report) {
  const RangeTable& t = report.range_table;
  if (t.speeds_mps.size() < 2 || t.series.empty() || t.series.size() > kMaxTableSeries) return;
  fmt::print("\nrange km (endurance h) against speed through the water:\n{:>6}", "m/s");
  for (const std::string& s : t.series) fmt::print("  {:>18}", s.size() > 18 ? s.substr(0, 18) : s);
  fmt::print("\n");
  for (std::size_t i = 0; i < t.speeds_mps.size(); ++i) {
    fmt::print("{:6.2f}", t.speeds_mps[i]);
    for (int k : t.cell[i]) {
      if (k < 0) {
        fmt::print("  {:>18}", "-");
      } else {
        const CruiseFigures& q = report.result.cases[k].quick;
        fmt::print("  {:>18}", fmt::format("{:.0f} ({:.1f})", q.range_m / 1e3, q.endurance_s / 3600));
      }
    }
    fmt::print("{}\n", t.at_design_speed[i] ? "  <- design speed" : "");
  }
  if (o.design_point)
    fmt::print(
        "design point: {:.2f} m/s, {:.0f} km\n", o.design_point->stw_mps, o.design_point->range_m / 1e3);
}

}  // namespace

void PrintStudy(const StudyOptions& o, const std::string& vehicle, const StudyReport& report) {
  const StudyResult& res = report.result;
  fmt::print("{} ({}): {} cases, quick model {}, route {:.0f} km\n", o.name, vehicle, res.cases.size(),
      QuickModelName(o.quick_model), o.route_length_m / 1e3);
  std::size_t w = 5;
  for (const CaseResult& r : res.cases) w = std::max(w, r.spec.label.size());
  PrintCases(res, std::min(w, kMaxLabel));
  PrintRangeTable(o, report);
  if (res.confirmed > 0)
    fmt::print(
        "\nquick model against the full simulation: {} case(s) confirmed, largest range difference "
        "{:.2f} %\n",
        res.confirmed, 100 * res.max_abs_range_difference);
}

}  // namespace simauv::cli
