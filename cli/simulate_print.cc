// Printing a simulate run's summary and a progress bar.
#include "cli/simulate_print.h"
#include "core/units.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace simauv::cli {

namespace {

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// "surfaced 2 times: at 212.0 s for 388.0 s (to the end), ...; min depth -0.41 m", or "".
std::string SurfacingText(const RunExtremes& e) {
  if (e.surfacings.empty()) return "";
  std::string s =
      fmt::format("surfaced {} time{}:", e.surfacings.size(), e.surfacings.size() == 1 ? "" : "s");
  constexpr std::size_t kListed = 3;
  for (std::size_t i = 0; i < e.surfacings.size() && i < kListed; ++i) {
    const SurfacingEvent& ev = e.surfacings[i];
    s += fmt::format("{} at {:.1f} s for {:.1f} s{}", i ? "," : "", ev.start_s, ev.duration_s,
        ev.ended ? "" : " (to the end)");
  }
  if (e.surfacings.size() > kListed) s += ", ...";
  return s + fmt::format("; min depth {:.2f} m", e.min_depth_m);
}

// "faults: 60.0 s plane_jam (...); 95.5 s emergency (...)", or "".
std::string FaultText(const RunSummary& s) {
  std::string t;
  for (const FaultEvent& f : s.fault_events)
    t += fmt::format("{}{:.1f} s {} ({})", t.empty() ? "faults: " : "; ", f.t_s, f.what, f.detail);
  return t;
}

// "at limits: plane tail_port_upper at its stop 12.0 s in 3 episodes, ...", or "".
std::string LimitText(const RunSummary& s) {
  std::string t;
  for (const SaturationCount& c : s.saturations)
    if (c.episodes > 0)
      t += fmt::format("{}{} {:.1f} s in {} episode{}", t.empty() ? "at limits: " : ", ", c.what,
          c.time_s, c.episodes, c.episodes == 1 ? "" : "s");
  return t;
}

}  // namespace

ProgressBar::ProgressBar() : start_s_(NowS()) {}

void ProgressBar::Draw(double fraction) {
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kWidth));
  fmt::print(stderr, "\r[{}{}] {:5.1f} %  {:.1f} s", std::string(filled, '#'),
      std::string(kWidth - filled, '.'), 100 * fraction, NowS() - start_s_);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::Clear() {
  if (drawn_) fmt::print(stderr, "\r{}\r", std::string(80, ' '));
}

void PrintLoopCheck(const LoopCheck& c) {
  if (!c.run) return;
  for (const std::string& w : c.warnings)
    fmt::print(stderr, "simauv: warning: the control loops at the start ({:.2f} m/s, {:.0f} m): {}\n",
        c.stw_mps, c.depth_m, w);
  if (!c.failure.empty())
    fmt::print(
        stderr, "simauv: warning: the control loops could not be checked at the start: {}\n", c.failure);
}

void PrintMissionRun(const MissionRun& run, const std::filesystem::path& out) {
  const RunSummary& s = run.summary;
  const RunExtremes& e = s.extremes;
  const double duration = s.duration_s, wall = s.wall_time_s;
  fmt::print("{} ({}, {} mode): {}, stopped at {} after {:.1f} s ({:.2f} h)\n", run.mission.spec.name,
      run.vehicle.name, NavigationModeName(run.mission.spec.mode), s.ok ? "done" : "FAILED",
      s.stop_reason, duration, duration / 3600);
  if (!s.message.empty()) fmt::print("  {}\n", s.message);
  if (const LoopCheck& c = run.loop_check; c.run)
    fmt::print("  loops at the start ({:.2f} m/s, {:.0f} m, linearised in {:.2f} s): {}\n", c.stw_mps,
        c.depth_m, c.wall_time_s,
        !c.failure.empty() ? "not checked: " + c.failure
        : c.warnings.empty()
            ? std::string("no warnings")
            : fmt::format("{} WARNING(S): {}", c.warnings.size(), fmt::join(c.warnings, "; ")));
  if (s.has_samples) {
    fmt::print(
        "  distance {:.0f} m over ground, {:.0f} m through water; energy {:.1f} Wh; final SOC {:.4f}\n",
        s.distance_over_ground_m, s.distance_through_water_m, s.final_state.energy_J / kJPerWh,
        s.final_state.soc);
    fmt::print(
        "  max depth {:.2f} m, max |pitch| {:.2f} deg, max |cross-track| {:.2f} m, max plane rate "
        "{:.2f} deg/s, angle {:.1f} deg\n",
        e.max_depth_m, e.max_abs_pitch_rad * kDegPerRad, e.max_abs_cross_track_m,
        e.max_plane_rate_radps.value * kDegPerRad, e.max_plane_angle_rad.value * kDegPerRad);
    if (!e.surfacings.empty()) fmt::print("  {}\n", SurfacingText(e));
    if (!s.fault_events.empty()) fmt::print("  {}\n", FaultText(s));
    if (const std::string l = LimitText(s); !l.empty()) fmt::print("  {}\n", l);
    if (s.navigation) {
      const NavigationOutcome& n = *s.navigation;
      if (n.source == NavigationSource::kEstimated)
        fmt::print(
            "  navigation (estimated): final error {:.1f} m ({:.3f} % of distance), max {:.1f} m, "
            "{} fixes\n",
            n.final_error_m, 100 * n.final_error_fraction, n.max_error_m, n.fixes);
      if (n.has_first_fix)
        fmt::print(
            "  first fix at {:.0f} s: error {:.1f} m before it (dead reckoning), {:.1f} m after\n",
            n.first_fix_t_s, n.first_fix_error_before_m, n.first_fix_error_after_m);
      if (n.has_recovery)
        fmt::print("  recovery: {:.1f} m from the recovery point, {} (capture radius {:.1f} m)\n",
            n.recovery_miss_m, n.captured ? "captured" : "NOT captured", n.capture_radius_m);
    }
  }
  if (s.dive_climb) {
    const DiveClimbMetrics& d = s.dive_climb->metrics;
    if (d.valid)
      fmt::print(
          "  dive-climb (6-12 m means): dive rate {:.3f} m/s, climb rate {:.3f} m/s, trajectory {:.2f} "
          "/ {:.2f} deg, "
          "max pitch {:.2f} / {:.2f} deg\n",
          d.dive_rate_mps, d.climb_rate_mps, d.dive_trajectory_rad * kDegPerRad,
          d.climb_trajectory_rad * kDegPerRad, d.max_dive_pitch_rad * kDegPerRad,
          d.max_climb_pitch_rad * kDegPerRad);
    else fmt::print("  dive-climb analysis: {}\n", d.message);
  }
  if (s.steady && s.steady->samples > 0)
    fmt::print("  steady from {} s: SOG {:.3f} m/s, STW {:.3f} m/s, {:.1f} rpm, pitch {:.2f} deg\n",
        s.steady->from_s, s.steady->sog_mps, s.steady->stw_mps, s.steady->rpm,
        s.steady->pitch_rad * kDegPerRad);
  fmt::print(
      "  {:.2f} s wall ({:.0f}x real time), {:.2f} s CPU; {} CVODE steps, {} RHS evaluations, {} "
      "controller ticks\n",
      wall, s.RealTimeFactor(), run.cpu_time_s, s.integrator.steps, s.integrator.rhs_evals,
      s.controller_ticks);
  fmt::print("  wrote {} and {}\n", (out / "timeseries.csv").string(), (out / "summary.json").string());
}

void PrintPilotFlight(const PilotFlight& flight, const std::filesystem::path& out) {
  const RunSummary& s = flight.result.summary;
  const RunExtremes& e = s.extremes;
  fmt::print("{}: {:.0f} s simulated in {:.2f} s wall ({:.0f}x real time), {} CVODE steps\n",
      flight.vehicle.name, s.duration_s, s.wall_time_s, s.RealTimeFactor(), s.integrator.steps);
  fmt::print(
      "distance {:.0f} m over ground, {:.0f} m through water; energy {:.1f} Wh; final SOC {:.4f}\n",
      s.distance_over_ground_m, s.distance_through_water_m, s.final_state.energy_J / kJPerWh,
      s.final_state.soc);
  fmt::print("depth max {:.2f} m; pitch {:.2f} to {:.2f} deg\n", e.max_depth_m,
      e.min_pitch_rad * kDegPerRad, e.max_pitch_rad * kDegPerRad);
  if (!e.surfacings.empty()) fmt::print("{}\n", SurfacingText(e));
  fmt::print("wrote {} and {}\n", (out / "timeseries.csv").string(), (out / "summary.json").string());
}

}  // namespace simauv::cli
