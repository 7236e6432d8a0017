// simauv linearise: the closed-loop vehicle about a steady trim, with the control computer's
// discrete loops (design/closed_loop.h): modes, loop margins, warnings.
#include <fmt/core.h>

#include <cmath>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "core/stop_request.h"
#include "core/units.h"
#include "design/closed_loop.h"
#include "design/gain_design.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

struct LineariseArgs {
  std::string vehicle = "theseus";
  std::string speed = "2.0";
  double depth_m = 50.0;
  double settle_s = 900.0;
  double min_damping = 0.3;
  bool steps = false;
};

std::string Figure(double v, const char* format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("none");
}

void PrintLinearisation(const std::string& name, const design::Linearisation& lin) {
  fmt::print("{} closed loop at {:.2f} m/s through the water, {:.0f} m; control computer at {:.3g} Hz\n",
      name, lin.point.stw_mps, lin.point.depth_m, 1.0 / lin.dt_s);
  fmt::print("equilibrium: pitch {:.2f} deg, {:.1f} rpm; fixed point of the tick map to {:.1e}{}\n",
      lin.pitch_rad * kDegPerRad, lin.rpm, lin.settle_residual, lin.settled ? "" : " (NOT SETTLED)");
  fmt::print("{:<12} {:>9} {:>9} {:>10} {:>8} {:>9} {:>9} {:>6}\n", "mode", "|z|", "arg z deg",
      "wn rad/s", "damping", "period s", "tau s", "share");
  for (const design::Mode& m : lin.modes)
    fmt::print("{:<12} {:9.5f} {:9.3f} {:10.4f} {:8.3f} {:>9} {:>9} {:6.2f}{}\n",
        design::ModeKindName(m.kind), std::abs(m.z), std::arg(m.z) * kDegPerRad,
        m.natural_frequency_radps, m.damping_ratio,
        m.period_s > 0 ? fmt::format("{:.2f}", m.period_s) : "-", Figure(m.time_constant_s, "{:.2f}"),
        m.participation, m.stable ? "" : "  UNSTABLE");
  fmt::print("{:<11} {:>14} {:>10} {:>14} {:>10} {:>16} {:>10} {:>15}\n", "loop", "gain margin dB",
      "at rad/s", "lower GM dB", "at rad/s", "phase margin deg", "at rad/s", "open-loop poles");
  for (const design::LoopMargins& g : lin.margins)
    fmt::print("{:<11} {:>14} {:>10} {:>14} {:>10} {:>16} {:>10} {:>15}\n", g.name,
        Figure(g.gain_margin_db, "{:.1f}"),
        std::isfinite(g.gain_margin_db) ? fmt::format("{:.3f}", g.phase_crossover_radps) : "-",
        Figure(g.lower_gain_margin_db, "{:.1f}"),
        std::isfinite(g.lower_gain_margin_db) ? fmt::format("{:.3f}", g.lower_crossover_radps) : "-",
        Figure(g.phase_margin_deg, "{:.1f}"),
        std::isfinite(g.phase_margin_deg) ? fmt::format("{:.3f}", g.gain_crossover_radps) : "-",
        g.open_loop_unstable_poles == 0 ? "stable"
                                        : fmt::format("{} unstable", g.open_loop_unstable_poles));
  if (lin.warnings.empty())
    fmt::print(
        "no warnings: every loop is stable, damped above {:.2f}, with margins of 6 dB and 30 deg or "
        "more\n",
        lin.point.min_damping);
  for (const std::string& w : lin.warnings) fmt::print("WARNING: {}\n", w);
  for (const std::string& n : lin.notes) fmt::print("note: {}\n", n);
}

int RunLinearise(const LineariseArgs& a) {
  const std::filesystem::path folder = ResolveVehicle(a.vehicle);
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains gains = ReadControllerGains(folder, v);
  bool first = true;
  const std::vector<double> speeds = ParseValueList(a.speed, "--speed");
  for (double s : speeds) CheckFlagValue("--speed", s, StwRange());
  for (double speed : speeds) {
    design::OperatingPoint p;
    p.stw_mps = speed;
    p.depth_m = a.depth_m;
    p.settle_s = a.settle_s;
    p.min_damping = a.min_damping;
    std::string why;
    if (!p.IsValid(&why)) throw std::invalid_argument("--speed/--depth: " + why);
    design::Linearisation lin;
    try {
      lin = design::Linearise(v, gains, p);
    } catch (const Interrupted&) {
      throw;  // a stop signal, not a numerical failure (exit 130/143)
    } catch (const std::runtime_error& e) {
      throw NumericalFailure(e.what());
    }
    if (!first) fmt::print("\n");
    first = false;
    PrintLinearisation(v.name, lin);
    if (a.steps)
      for (const design::StepResponse& r : design::StepResponses(v, gains, lin)) {
        const double f = r.loop == "heading" ? kDegPerRad : 1.0;
        fmt::print(
            "{} step of {:.3g} {} by the mission loop: wn {:.3f} rad/s, zeta {:.2f}, overshoot {:.1f} "
            "%; linear "
            "model: wn {:.3f} rad/s, zeta {:.2f}, overshoot {:.1f} %; largest difference {:.1f} % of "
            "the step\n",
            r.loop, r.step * f, r.loop == "heading" ? "deg" : "m",
            r.fit_nonlinear.natural_frequency_radps, r.fit_nonlinear.damping_ratio,
            100 * r.overshoot_nonlinear, r.fit_linear.natural_frequency_radps,
            r.fit_linear.damping_ratio, 100 * r.overshoot_linear, 100 * r.max_difference);
      }
  }
  return kDone;
}

}  // namespace

void RegisterLinearise(CLI::App& app, Action* action) {
  auto args = std::make_shared<LineariseArgs>();
  CLI::App* sub = app.add_subcommand(
      "linearise", "The closed loop linearised about the trim: modes, damping, loop margins, warnings");
  sub->add_option("--vehicle", args->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option("--speed", args->speed, "through-water speed, m/s: 2.0 | 1.5,2.0 | 1.0:2.5:0.5")
      ->capture_default_str();
  sub->add_option("--depth", args->depth_m, "depth, m")
      ->capture_default_str()
      ->check(InRange(DepthRange()));
  sub->add_option("--settle", args->settle_s, "closed-loop flight from the trim before linearising, s")
      ->capture_default_str()
      ->check(InRange({0.0, 1e5, "a settling time", "s"}));
  sub->add_option("--min-damping", args->min_damping, "warn below this damping ratio")
      ->capture_default_str()
      ->check(InRange({0.0, 0.99, "a damping ratio", ""}));
  sub->add_flag("--steps", args->steps,
      "also fly a small depth and heading step by the mission loop against the linear model's "
      "prediction");
  sub->callback([args, action] { *action = [args] { return RunLinearise(*args); }; });
}

}  // namespace simauv::cli
