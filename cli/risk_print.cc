// The endurance command's readable summary of a risk analysis.
#include "cli/risk_print.h"

#include <fmt/core.h>

#include <cmath>

namespace simauv::cli {

namespace {

using namespace simauv::endurance;

std::string Km(const Estimate& e) {
  if (!std::isfinite(e.value)) return "-";
  return std::isfinite(e.error) ? fmt::format("{:.1f}±{:.1f}", e.value / 1e3, e.error / 1e3)
                                : fmt::format("{:.1f}", e.value / 1e3);
}

std::string Pct(const Estimate& e) {
  if (!std::isfinite(e.value)) return "-";
  return fmt::format("{:.1f}±{:.1f}", 100 * e.value, 100 * e.error);
}

}  // namespace

void PrintRisk(const RiskResult& risk) {
  fmt::print(
      "\nrisk: {} evaluations ({} full missions); range km (P5 / P50 / P95, ± one sampling error), %:\n",
      risk.evaluations, risk.full_flights);
  fmt::print("{:>4}  {:<28} {:>6} {:>14} {:>14} {:>14} {:>13} {:>11} {:>16}\n", "case", "label", "m/s",
      "P5", "P50", "P95", "P(reserve) %", "P(stop) %", "full P(reserve)");
  for (const RiskPlan& p : risk.plans) {
    const std::string label = p.label.size() > 28 ? p.label.substr(0, 28) : p.label;
    if (!p.evaluated) {
      fmt::print("{:>4}  {:<28} {:>6.3f}  (plan infeasible: no samples)\n", p.plan, label, p.stw_mps);
      continue;
    }
    fmt::print("{:>4}  {:<28} {:>6.3f} {:>14} {:>14} {:>14} {:>13} {:>11} {:>16}\n", p.plan, label,
        p.stw_mps, Km(p.range_m.p5), Km(p.range_m.p50), Km(p.range_m.p95), Pct(p.p_reserve_kept),
        Pct(p.p_stop),
        p.full_samples > 0 ? fmt::format("{} (n={})", Pct(p.full_p_reserve_kept), p.full_samples) : "-");
  }
  int shown = 0;
  for (const RiskPlan& p : risk.plans) {
    if (!p.evaluated || risk.inputs.factors.empty()) continue;
    if (shown++ > 0 && risk.plans.size() > 3) break;
    fmt::print("\nwhat drives the range's spread, case {} ({}):\n", p.plan, p.label);
    for (int f : p.ranking) {
      int scalar = 0;
      for (int g = 0; g < f; ++g) scalar += risk.inputs.factors[g].dims;
      double rho = 0;
      for (int q = 0; q < risk.inputs.factors[f].dims; ++q)
        if (std::abs(p.spearman[scalar + q]) > std::abs(rho)) rho = p.spearman[scalar + q];
      if (!p.sobol_first.empty())
        fmt::print("  {:<26} Sobol S1 {:6.3f}±{:.3f}  ST {:6.3f}±{:.3f}  Spearman {:+.3f}\n",
            risk.inputs.factors[f].name, p.sobol_first[f].value, p.sobol_first[f].error,
            p.sobol_total[f].value, p.sobol_total[f].error, rho);
      else fmt::print("  {:<26} Spearman {:+.3f}\n", risk.inputs.factors[f].name, rho);
    }
  }
}

void PrintChance(const ChanceConstraint& c, const ChancePlanResult& r) {
  fmt::print(
      "\nchance constraint: P(reserve kept) >= {:.1f} % over {} samples (capacity sd {:.1f} %, hotel cv "
      "{:.1f} %, current sd {:.3f} m/s)\n",
      100 * c.probability, c.samples, 100 * c.capacity_sd, 100 * c.hotel_cv, c.current_sd_mps);
  fmt::print("{:>4} {:>12} {:>9} {:>16} {:>18}\n", "step", "backoff kWh", "reserve", "P(reserve) %",
      "margin q kWh");
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const BackoffStep& s = r.steps[i];
    fmt::print("{:>4} {:>12.2f} {:>9.4f} {:>16} {:>18}\n", i, s.backoff_J / 3.6e6, s.reserve_fraction,
        s.answered ? Pct(s.p_kept) : "-",
        s.answered ? fmt::format("{:.2f}", s.margin_quantile_J / 3.6e6) : "-");
  }
  fmt::print(
      "answer: {} ({}); P(reserve kept) {} % on the design samples, {} % on {} independent samples\n",
      r.ok ? "holds" : "does not hold", r.converged ? "converged" : r.message, Pct(r.p_kept_design),
      Pct(r.p_kept_check), c.samples);
  if (std::isfinite(r.full_energy_error))
    fmt::print(
        "with the closed-loop flight's energy ({:+.2f} % of the schedule's): P(reserve kept) {} %\n",
        100 * r.full_energy_error, Pct(r.p_kept_flown));
  if (r.full_samples > 0)
    fmt::print(
        "full-model Monte Carlo: {} worlds flown closed loop ({} failed): P(reserve kept) {} % ({:.0f} "
        "s wall)\n",
        r.full_samples, r.full_failed, Pct(r.p_kept_full), r.full_wall_s);
}

void PrintNavigationRisk(const NavigationRisk& nav) {
  if (!nav.flight_ok) return;
  fmt::print(
      "\nnavigation: {} worlds replayed over {} ({:.1f} km, {:.1f} h, {} ticks, its true end {:.1f} m "
      "from the recovery point; flight {:.1f} s CPU, replays {:.1f} s CPU)\n",
      nav.spec.samples, nav.mission_name, nav.track_length_m / 1e3, nav.track_duration_s / 3600,
      nav.track_ticks, nav.flight_end_to_recovery_m, nav.flight_cpu_s, nav.replay_cpu_s);
  for (const NavigationScenario& s : nav.scenarios) {
    fmt::print(
        "  {:<15} return error m: mean {:.1f}, P5 {:.1f}, P50 {:.1f}±{:.1f}, P95 {:.1f}±{:.1f}, max "
        "{:.1f}\n",
        s.name, s.mean_error_m, s.error_m.p5.value, s.error_m.p50.value, s.error_m.p50.error,
        s.error_m.p95.value, s.error_m.p95.error, s.max_error_m);
    for (const WithinRadius& w : s.within)
      fmt::print("  {:<15} P(return error <= {} m) = {:.1f} % ({} of {}; 95 % Wilson {:.1f}-{:.1f} %)\n",
          "", w.radius_m, 100 * w.p, w.hits, w.worlds, 100 * w.interval.lo, 100 * w.interval.hi);
    if (!s.captured.empty())
      fmt::print("  {:<15} steering on the estimate, the end to the recovery point: P50 {:.1f} m\n", "",
          s.end_to_recovery_p50_m.value);
    for (const WithinRadius& w : s.captured)
      fmt::print("  {:<15} P(captured within {} m) = {:.1f} % ({} of {}; 95 % Wilson {:.1f}-{:.1f} %)\n",
          "", w.radius_m, 100 * w.p, w.hits, w.worlds, 100 * w.interval.lo, 100 * w.interval.hi);
  }
}

}  // namespace simauv::cli
