// The gain design's outputs: the vehicle folder with the derived gains, design.json, the steps.
#include "missions/design_io.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "core/units.h"
#include "missions/output_files.h"
#include "missions/vehicle_writer.h"

namespace simauv {

namespace {

using nlohmann::json;
using namespace simauv::design;

json Num(double x) { return JsonNumber(x); }

json ModesJson(const Linearisation& lin) {
  json modes = json::array();
  for (const Mode& m : lin.modes)
    modes.push_back(
        {{"kind", ModeKindName(m.kind)}, {"natural_frequency_radps", Num(m.natural_frequency_radps)},
            {"damping_ratio", Num(m.damping_ratio)}, {"period_s", Num(m.period_s)},
            {"time_constant_s", Num(m.time_constant_s)}, {"stable", m.stable}});
  json margins = json::array();
  for (const LoopMargins& g : lin.margins)
    margins.push_back({{"loop", g.name}, {"gain_margin_db", Num(g.gain_margin_db)},
        {"lower_gain_margin_db", Num(g.lower_gain_margin_db)},
        {"phase_margin_deg", Num(g.phase_margin_deg)},
        {"open_loop_unstable_poles", g.open_loop_unstable_poles}});
  return {{"settled", lin.settled}, {"stable", lin.stable}, {"modes", modes}, {"margins", margins},
      {"warnings", lin.warnings}, {"notes", lin.notes}};
}

json FitJson(const SecondOrder& f) {
  return {{"natural_frequency_radps", Num(f.natural_frequency_radps)},
      {"damping_ratio", Num(f.damping_ratio)}, {"rms_error", Num(f.rms_error)}};
}

}  // namespace

std::string DesignNote(const GainDesign& d) {
  std::string targets;
  for (const LoopResult& r : d.loops)
    if (r.designed)
      targets += fmt::format("{}{} wn {:.3g} rad/s zeta {:.2g}", targets.empty() ? "" : ", ",
          DesignLoopName(r.loop), r.target_wn_radps, r.target_zeta);
  return fmt::format(
      "derived by simauv design at {:.2f} m/s, {:.0f} m: the [G] entries of each loop scaled by Sbplx "
      "on the linear "
      "closed loop (design/closed_loop, the real control computer's tick) so that each loop's free "
      "response "
      "follows its second-order target ({}), every mode a loop acts on damped >= {:.2g}, margins >= "
      "{:.0f} dB "
      "and {:.0f} deg; {}",
      d.before.point.stw_mps, d.before.point.depth_m, targets, d.targets.min_damping,
      d.targets.min_gain_margin_db, d.targets.min_phase_margin_deg, d.message);
}

std::string GainDesignJson(const std::string& vehicle_name, const GainDesign& d) {
  json loops = json::array();
  for (const LoopResult& r : d.loops) {
    json changes = json::array();
    for (const GainChange& g : r.changes)
      changes.push_back(
          {{"command", kVirtualCommandNames[g.command]}, {"channel", kControlChannelNames[g.channel]},
              {"before", Num(g.before)}, {"after", Num(g.after)}});
    loops.push_back({{"loop", DesignLoopName(r.loop)}, {"designed", r.designed}, {"note", r.note},
        {"target", {{"natural_frequency_radps", Num(r.target_wn_radps)},
                       {"damping_ratio", Num(r.target_zeta)}}},
        {"changes", changes}, {"before", FitJson(r.before)}, {"after", FitJson(r.after)}});
  }
  json steps = json::array();
  for (const StepResponse& s : d.steps)
    steps.push_back({{"loop", s.loop}, {"step", Num(s.loop == "heading" ? s.step * kDegPerRad : s.step)},
        {"unit", s.loop == "heading" ? "deg" : "m"}, {"linear", FitJson(s.fit_linear)},
        {"nonlinear", FitJson(s.fit_nonlinear)}, {"overshoot_linear", Num(s.overshoot_linear)},
        {"overshoot_nonlinear", Num(s.overshoot_nonlinear)}, {"max_difference", Num(s.max_difference)}});
  const json j = {{"kind", "gain_design"}, {"vehicle", vehicle_name},
      {"stw_mps", Num(d.before.point.stw_mps)}, {"depth_m", Num(d.before.point.depth_m)},
      {"converged", d.converged}, {"message", d.message}, {"evaluations", d.evaluations},
      {"cost_before", Num(d.cost_before)}, {"cost_after", Num(d.cost_after)},
      {"floors", {{"min_damping", Num(d.targets.min_damping)},
                     {"min_gain_margin_db", Num(d.targets.min_gain_margin_db)},
                     {"min_phase_margin_deg", Num(d.targets.min_phase_margin_deg)}}},
      {"binding", d.binding}, {"loops", loops}, {"before", ModesJson(d.before)},
      {"after", ModesJson(d.after)}, {"steps", steps}};
  return j.dump(2) + "\n";
}

std::string StepResponsesCsv(const std::vector<StepResponse>& steps) {
  std::string csv = "loop,t_s,step,linear,nonlinear\n";
  for (const StepResponse& s : steps) {
    const double f = s.loop == "heading" ? kDegPerRad : 1.0;
    for (std::size_t k = 0; k < s.t_s.size(); ++k)
      csv += fmt::format(
          "{},{},{},{},{}\n", s.loop, s.t_s[k], s.step * f, s.linear[k] * f, s.nonlinear[k] * f);
  }
  return csv;
}

void WriteGainDesign(const std::filesystem::path& dir, const std::filesystem::path& vehicle_folder,
    const Vehicle& vehicle, const GainDesign& d) {
  std::filesystem::create_directories(dir);
  std::set<int> rows;
  for (const LoopResult& r : d.loops)
    for (const GainChange& g : r.changes)
      if (g.after != g.before) rows.insert(g.command);
  std::vector<CalibratedQuantity> changed;
  for (int v : rows) {
    // The row as the file had it: the proposal's with the changed entries put back.
    Eigen::Matrix<double, 1, kNumChannels> was = d.gains.feedback.row(v);
    for (const LoopResult& r : d.loops)
      for (const GainChange& g : r.changes)
        if (g.command == v) was(g.channel) = g.before;
    std::vector<std::string> text;
    for (int c = 0; c < kNumChannels; ++c) text.push_back(fmt::format("{}", was(c)));
    changed.push_back({"control.yaml", std::string("feedback.") + kVirtualCommandNames[v],
        DesignNote(d) + fmt::format("; the file had [{}]", fmt::join(text, ", ")), "derived"});
  }
  WriteVehicleFolder(vehicle_folder, vehicle, changed, dir / "vehicle", &d.gains);
  WriteFileAtomically(dir / "design.json", GainDesignJson(vehicle.name, d));
  WriteFileAtomically(dir / "step_responses.csv", StepResponsesCsv(d.steps));
}

}  // namespace simauv
