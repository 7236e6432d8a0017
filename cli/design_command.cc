// simauv design: gains proposed for a target natural frequency and damping per loop
// (design/gain_design.h), written as a vehicle folder with `source: derived`, checked by the
// exact linearisation and by step responses flown by the mission loop.
#include <fmt/core.h>

#include <cmath>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "core/stop_request.h"
#include "core/units.h"
#include "design/gain_design.h"
#include "missions/control_reader.h"
#include "missions/design_io.h"
#include "missions/output_files.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

struct DesignArgs {
  std::string vehicle = "theseus", out;
  double stw_mps = 2.0, depth_m = 50.0, settle_s = 900.0;
  double wn[design::kNumDesignLoops] = {NAN, NAN, NAN}, zeta[design::kNumDesignLoops] = {NAN, NAN, NAN};
  design::DesignTargets targets;
};

std::string Fit(const design::SecondOrder& f) {
  return fmt::format("wn {:.3f} rad/s, zeta {:.2f}", f.natural_frequency_radps, f.damping_ratio);
}

void PrintDesign(const std::string& name, const design::GainDesign& d) {
  fmt::print("{} gains designed at {:.2f} m/s through the water, {:.0f} m: {}\n", name,
      d.before.point.stw_mps, d.before.point.depth_m, d.message);
  for (const design::LoopResult& r : d.loops) {
    if (!r.designed) {
      fmt::print("{:<8} not designed: {}\n", design::DesignLoopName(r.loop), r.note);
      continue;
    }
    fmt::print("{:<8} target wn {:.3f} rad/s, zeta {:.2f}; free response before: {}; after: {}\n",
        design::DesignLoopName(r.loop), r.target_wn_radps, r.target_zeta, Fit(r.before), Fit(r.after));
    for (const design::GainChange& g : r.changes)
      fmt::print("         G({}, {}) {:.4g} -> {:.4g}\n", kVirtualCommandNames[g.command],
          kControlChannelNames[g.channel], g.before, g.after);
  }
  fmt::print(
      "{:<11} {:>18} {:>18} {:>20}\n", "loop", "gain margin dB", "lower GM dB", "phase margin deg");
  for (std::size_t i = 0; i < d.after.margins.size(); ++i) {
    const design::LoopMargins& a = d.after.margins[i];
    const design::LoopMargins* b = i < d.before.margins.size() ? &d.before.margins[i] : nullptr;
    auto pair = [](double before, double after) {
      auto f = [](double x) {
        return std::isfinite(x) ? fmt::format("{:.1f}", x) : std::string("none");
      };
      return f(before) + " -> " + f(after);
    };
    fmt::print("{:<11} {:>18} {:>18} {:>20}\n", a.name,
        pair(b ? b->gain_margin_db : NAN, a.gain_margin_db),
        pair(b ? b->lower_gain_margin_db : NAN, a.lower_gain_margin_db),
        pair(b ? b->phase_margin_deg : NAN, a.phase_margin_deg));
  }
  fmt::print("step responses flown by the mission loop (proposed gains) against the linear model:\n");
  for (const design::StepResponse& s : d.steps) {
    const bool deg = s.loop == "heading";
    fmt::print(
        "  {:<8} {:.3g} {}: nonlinear {}, overshoot {:.1f} %; linear {}, overshoot {:.1f} %; largest "
        "difference {:.2f} % of the step\n",
        s.loop, deg ? s.step * kDegPerRad : s.step, deg ? "deg" : "m", Fit(s.fit_nonlinear),
        100 * s.overshoot_nonlinear, Fit(s.fit_linear), 100 * s.overshoot_linear,
        100 * s.max_difference);
  }
  for (const std::string& b : d.binding) fmt::print("floor reached (a target gave way to it): {}\n", b);
  for (const std::string& w : d.after.warnings) fmt::print("WARNING (proposed gains): {}\n", w);
  for (const std::string& n : d.after.notes) fmt::print("note: {}\n", n);
}

int RunDesign(const DesignArgs& a) {
  const std::filesystem::path folder = ResolveVehicle(a.vehicle);
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains gains = ReadControllerGains(folder, v);
  const std::filesystem::path out =
      a.out.empty() ? std::filesystem::path("out") / ("design_" + folder.filename().string())
                    : std::filesystem::path(a.out);
  RunFolder run_folder(out);
  design::OperatingPoint p;
  p.stw_mps = a.stw_mps;
  p.depth_m = a.depth_m;
  p.settle_s = a.settle_s;
  design::DesignTargets t = a.targets;
  for (int l = 0; l < design::kNumDesignLoops; ++l) t.loops[l] = {a.wn[l], a.zeta[l]};
  design::GainDesign d;
  try {
    d = design::DesignGains(v, gains, p, t);
  } catch (const Interrupted&) {
    throw;  // a stop signal, not a numerical failure (exit 130/143)
  } catch (const std::runtime_error& e) {
    throw NumericalFailure(e.what());
  }
  WriteGainDesign(run_folder.staging(), folder, v, d);
  run_folder.Commit();
  PrintDesign(v.name, d);
  fmt::print("wrote {} (fly it with --vehicle {}), {} and {} in {:.1f} s wall\n",
      (out / "vehicle/control.yaml").string(), (out / "vehicle").string(),
      (out / "design.json").string(), (out / "step_responses.csv").string(), d.wall_time_s);
  return d.converged ? kDone : kDoneNotConverged;
}

}  // namespace

void RegisterDesign(CLI::App& app, Action* action) {
  auto a = std::make_shared<DesignArgs>();
  CLI::App* sub = app.add_subcommand("design",
      "Gains for a target natural frequency and damping per loop, on the linear closed loop; writes a "
      "vehicle folder (source: derived) and flies the step responses");
  sub->add_option("--vehicle", a->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option("--speed", a->stw_mps, "through-water speed, m/s")
      ->capture_default_str()
      ->check(InRange(StwRange()));
  sub->add_option("--depth", a->depth_m, "depth, m")
      ->capture_default_str()
      ->check(InRange(DepthRange()));
  sub->add_option("--settle", a->settle_s, "closed-loop flight from the trim before linearising, s")
      ->capture_default_str()
      ->check(InRange({0.0, 1e5, "a settling time", "s"}));
  const FlagRange wn{0.0, 100.0, "a natural frequency", "rad/s", true},
      zeta{0.1, 2.0, "a damping ratio", ""};
  for (int l = 0; l < design::kNumDesignLoops; ++l) {
    const std::string n = design::DesignLoopName(static_cast<design::DesignLoop>(l));
    sub->add_option("--" + n + "-wn", a->wn[l],
           n + " loop's target natural frequency, rad/s (default: design/README.md §6)")
        ->check(InRange(wn));
    sub->add_option("--" + n + "-damping", a->zeta[l], n + " loop's target damping ratio")
        ->check(InRange(zeta));
  }
  sub->add_option(
         "--min-damping", a->targets.min_damping, "every mode a loop acts on damped at least this")
      ->capture_default_str()
      ->check(InRange({0.0, 0.99, "a damping ratio", ""}));
  sub->add_option("--min-gain-margin", a->targets.min_gain_margin_db, "gain margin floor, dB")
      ->capture_default_str()
      ->check(InRange({0.0, 40.0, "a gain margin", "dB"}));
  sub->add_option("--min-phase-margin", a->targets.min_phase_margin_deg, "phase margin floor, deg")
      ->capture_default_str()
      ->check(InRange({0.0, 90.0, "a phase margin", "deg"}));
  sub->add_option(
         "--max-evaluations", a->targets.max_evaluations, "of the linear model by the optimiser")
      ->capture_default_str()
      ->check(InRange({10.0, 100000.0, "an evaluation count", "", false, true}));
  sub->add_option("--out", a->out, "output folder (default: out/design_<vehicle>)");
  sub->callback([a, action] { *action = [a] { return RunDesign(*a); }; });
}

}  // namespace simauv::cli
