// The candidate library and the greedy search with BIC, significance and leave-one-out.
#include "identify/effects.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "core/stop_request.h"
#include "core/units.h"

namespace simauv::identify {

const std::vector<CandidateEffect>& CandidateLibrary() {
  static const std::vector<CandidateEffect> lib = {
      {"longitudinal cg offset (static trim)", {"cg_x"},
          "a pitch-moment bias that the planes must hold: pitch bias shrinking with speed in closed "
          "loop, plane angle ~ 1/u^2 at held pitch",
          true},
      {"lateral cg offset", {"cg_y"}, "a roll bias constant in speed and rpm", true},
      {"net weight-buoyancy offset", {"net_weight_kg"},
          "angle of attack ~ 1/u^2: depth-rate and heave bias with w != 0", true},
      {"ocean current", {"current_north_mps", "current_east_mps"},
          "ground track and speed-over-ground residuals ~ cos/sin(heading), none in the water-relative "
          "channels",
          false},
      {"added drag (towed float or wire)", {"towed_drag_m2"},
          "speed low at a given rpm, ~ u^2, heading-independent, no moment (axial)", true},
      {"pitch sensor offset", {"pitch_offset_deg"},
          "a constant pitch bias inconsistent with the depth rate", true},
      {"roll sensor offset", {"roll_offset_deg"},
          "a constant roll bias with no lateral dynamics behind it", true},
      {"heading sensor offset", {"heading_offset_deg"},
          "a lateral ground-track drift ~ speed, fixed in the body frame", false},
      {"sternplane zero offset", {"sternplane.offset_deg"},
          "a pitch-moment bias ~ u^2 at the logged plane angles", true},
      {"sternplane effectiveness change", {"tail.effectiveness"},
          "pitch and yaw responses to the tail planes scaled", true},
      // --- Trials effects of issue 11 part 1 (helper B1): quantity-table rows -------------
      {"propeller thrust loss (fouling)", {"thrust_factor"},
          "speed low at a given rpm, thrust ~ n^2 K_T(J): confusable with added drag unless rpm varies "
          "at one speed",
          true},
      {"propeller torque change (fouling)", {"torque_factor"},
          "roll bias ~ shaft torque (n^2 K_Q), rising with rpm", false},
      {"hull compression (depth-dependent buoyancy)", {"volume_loss_m3_per_m"},
          "net weight growing with depth: heave and pitch bias ~ depth, w != 0 at held depth", false},
      // --- end issue 11 part 1 block
      // --- Issue 11, session 5 (helper B1): the tide and the sensor scale factors ---------
      // A tide: one current for all runs at the logs' mid-time plus its rate (the log's t_s is
      // the clock).  With the per-run "ocean current" already in the model only the rates are
      // added (CandidateDefs); with the tide in, the per-run current is not a rival.
      {"tide (current changing linearly in time)",
          {"tide_north_mps", "tide_east_mps", "current_rate_north_mps_per_h",
              "current_rate_east_mps_per_h"},
          "ground-track and speed-over-ground residuals ~ cos/sin(heading) that grow linearly "
          "with the log's time, none in the water-relative channels",
          false, {"current_rate_north_mps_per_h", "current_rate_east_mps_per_h"}},
      {"speed log scale factor", {"speed_log_scale"},
          "water-speed channels (u, v, w, STW) off by a fixed fraction of the speed while the ground "
          "track agrees with the dynamics: confusable with thrust or drag where position is poor",
          false},
      {"depth sensor scale factor", {"depth_scale"},
          "depth changes (steps, the depth rate) read larger or smaller than the pitch and speed "
          "give, in proportion to the depth",
          false},
      {"tachometer scale factor", {"rpm_scale"},
          "the logged rpm off by a fraction: thrust and torque at the logged rpm off as n^2 K(J): "
          "confusable with the propeller's thrust and torque factors",
          false},
      // --- end issue 11 session 5 block
  };
  return lib;
}

// Minimum physical sizes: the smallest change a trials engineer would act on or could see.
double MinimumEffectSize(const std::string& parameter, const Vehicle& v) {
  const double mass = std::max(v.mass.mass_kg, 1.0);
  if (parameter == "cg_x" || parameter == "cg_y")
    return 1.0 / mass;  // m: the moment of 1 kg of trim ballast moved 1 m
  if (parameter == "net_weight_kg") return std::max(1.0, 1e-4 * mass);  // 0.01 % of displacement
  if (parameter == "current_north_mps" || parameter == "current_east_mps")
    return 0.02;  // m/s: a DVL's bottom-track accuracy, the smallest current a log can show
  if (parameter == "towed_drag_m2") {
    // 2 % of the hull's own drag area: the constant Xuu, or the friction line's A_F (C_F + dC_F)
    // at Re = 2e7 (C_F = 0.075 / (log10 2e7 - 2)^2 = 0.00269), about 2 m/s for a 10 m hull.
    const double L = v.hull.length_m;
    const double friction = v.hull.friction_area_m2 * (0.00269 + v.hull.friction_roughness);
    return 0.02 * (std::abs(v.hull.prime[HullIdx("Xuu")]) * L * L + friction);
  }
  // Issue 11's propulsion and hydrostatic quantities: what a trials log can show.
  if (parameter == "thrust_factor" || parameter == "torque_factor")
    return 0.02;  // 2 % of the declared thrust or torque: light fouling, a shaft-speed calibration
  if (parameter == "volume_loss_m3_per_m")
    return 0.5 / (kSeaWaterDensityKgpm3 * 100.0);  // m^3/m: 0.5 kg of buoyancy lost per 100 m of depth
  // Issue 11, session 5: the tide and the sensor scale factors.
  if (parameter == "tide_north_mps" || parameter == "tide_east_mps")
    return 0.02;  // m/s: as the ocean current (a DVL's bottom-track accuracy)
  // m/s per hour: the smallest current a log can show (0.02 m/s) gained in an hour; the search
  // raises it to 0.02 m/s over the logs' clock span when that is shorter (MinimumSizeOnTheseLogs).
  if (parameter == "current_rate_north_mps_per_h" || parameter == "current_rate_east_mps_per_h")
    return 0.02;
  if (parameter == "speed_log_scale")
    return 0.01;  // 1 %: an electromagnetic speed log's stated accuracy; a DVL water track's 0.3-1 %
  if (parameter == "depth_scale")
    return 0.002;  // 0.2 %: a strain-gauge pressure sensor's full-scale accuracy (0.1-0.25 % FS)
  if (parameter == "rpm_scale")
    return 0.01;  // 1 %: a tachogenerator's accuracy (a shaft encoder is exact: nothing to find)
  if (parameter == "pitch_offset_deg" || parameter == "roll_offset_deg")
    return 0.05;                                         // deg: a good AHRS's stated attitude accuracy
  if (parameter == "heading_offset_deg") return 0.2;     // deg: a fibre-optic compass's accuracy
  if (parameter == "sternplane.offset_deg") return 0.1;  // deg: plane rigging and encoder resolution
  if (parameter.find(".effectiveness") != std::string::npos) return 0.03;  // 3 % of the declared lift
  return 0;
}

bool EffectSearchOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(bic_threshold <= 0)) return fail("bic_threshold must be <= 0");
  if (!(min_significance >= 0)) return fail("min_significance must be >= 0");
  if (!(min_rms_reduction >= 0 && min_rms_reduction < 1))
    return fail("min_rms_reduction must be in [0, 1)");
  if (max_effects < 0 || tries_per_round < 1) return fail("max_effects >= 0 and tries_per_round >= 1");
  return true;
}

namespace {

bool Considered(const CandidateEffect& c, const EffectSearchOptions& o) {
  if (o.only.empty()) return true;
  for (const auto& n : o.only) {
    if (n == c.name) return true;
    for (const auto& p : c.parameters)
      if (p == n) return true;
  }
  return false;
}

bool Overlaps(const CandidateEffect& c, const std::vector<ParameterDef>& defs) {
  for (const auto& p : c.parameters)
    for (const auto& d : defs)
      if (d.name == p) return true;
  return false;
}

// Whether the runs' t_s can be one clock: in order, each run starting after the last ended.
bool OneClock(const LogProblem& P) {
  const std::vector<LoggedRun>& runs = P.runs();
  for (std::size_t r = 1; r < runs.size(); ++r)
    if (runs[r].t_s.empty() || runs[r - 1].t_s.empty() || runs[r].t_s.front() <= runs[r - 1].t_s.back())
      return false;
  return true;
}

// Why the runs' t_s cannot be one clock (empty when they can): the first pair out of order.
// LoggedRun carries no absolute time (the log format has t_s alone), so runs that each
// restart at 0 cannot be put on one clock here.
std::string WhyNotOneClock(const LogProblem& P) {
  const std::vector<LoggedRun>& runs = P.runs();
  for (std::size_t r = 1; r < runs.size(); ++r)
    if (!runs[r].t_s.empty() && !runs[r - 1].t_s.empty() &&
        runs[r].t_s.front() <= runs[r - 1].t_s.back())
      return fmt::format(
          "not considered: {} starts at t = {:.1f} s, before {} ended at {:.1f} s, so the runs' t_s are "
          "not one clock (each restarts?) and the log carries no absolute time; log every run on one "
          "clock (e.g. seconds of the trials day) to look for a tide",
          runs[r].label, runs[r].t_s.front(), runs[r - 1].label, runs[r - 1].t_s.back());
  return "";
}

bool IsCurrent(const ParameterDef& d) {
  return d.kind == ParameterKind::kCurrentNorth || d.kind == ParameterKind::kCurrentEast;
}

// The parameters candidate `c` adds to a model of `defs` (expanded per run), or false when it
// is not a candidate there: a parameter already in the model; the currents nest (the tide's
// one current is the ocean current's per-run currents made equal): with per-run currents in,
// the tide adds its rates only; with the tide's current in, the per-run current is no rival.
bool CandidateDefs(const CandidateEffect& c, const std::vector<ParameterDef>& defs, const LogProblem& P,
    std::vector<ParameterDef>* out) {
  if (Overlaps(c, defs)) return false;
  // A tide needs one clock for all runs: runs of one vehicle cannot overlap in time, so runs
  // that do (each restarting at t = 0) have no common clock and no tide is considered.
  for (const auto& n : c.parameters)
    if (n.rfind("current_rate_", 0) == 0 && !OneClock(P)) return false;
  bool per_run_current = false, shared_current = false;
  for (const ParameterDef& d : defs)
    if (IsCurrent(d)) (d.per_run ? per_run_current : shared_current) = true;
  out->clear();
  for (const auto& n : c.parameters) {
    const ParameterDef d = ResolveParameter(n, P.vehicle());
    if (IsCurrent(d) && d.per_run && shared_current) return false;
    if (IsCurrent(d) && !d.per_run && per_run_current) continue;
    out->push_back(d);
  }
  *out = P.Expand(*out);
  return !out->empty();
}

// A physical statement of an accepted effect whose parameters need one beyond their values:
// the tide's rate as a speed and direction, a scale factor as a percentage.  Empty otherwise.
std::string EffectStatement(const std::vector<FittedParameter>& ps) {
  const FittedParameter *rn = nullptr, *re = nullptr;
  for (const FittedParameter& p : ps) {
    if (p.label == "current_rate_north_mps_per_h") rn = &p;
    if (p.label == "current_rate_east_mps_per_h") re = &p;
  }
  std::string out;
  if (rn && re) {
    const double n = rn->value, e = re->value, rate = std::hypot(n, e);
    const double towards = std::fmod(std::atan2(e, n) * kDegPerRad + 360.0, 360.0);
    // sigma of the magnitude along the rate's direction (first order)
    const double sg = rate > 0 ? std::hypot(n * rn->sigma_inflated, e * re->sigma_inflated) / rate
                               : std::hypot(rn->sigma_inflated, re->sigma_inflated);
    out = fmt::format(
        "the current changed by {:.3f} +- {:.3f} m/s per hour towards {:.0f} deg "
        "(north {:+.3f} +- {:.3f}, east {:+.3f} +- {:.3f} m/s per hour)",
        rate, sg, towards, n, rn->sigma_inflated, e, re->sigma_inflated);
  }
  static const std::pair<const char*, const char*> kScales[] = {{"speed_log_scale", "the speed log"},
      {"depth_scale", "the depth sensor"}, {"rpm_scale", "the tachometer"}};
  for (const FittedParameter& p : ps)
    for (const auto& [name, what] : kScales)
      if (p.label == name) {
        const double pc = 100 * (p.value - 1);
        out += fmt::format("{}{} reads {:.2f} +- {:.2f} % {} (scale factor {:.4f} +- {:.4f})",
            out.empty() ? "" : "; ", what, std::abs(pc), 100 * p.sigma_inflated,
            pc >= 0 ? "high" : "low", p.value, p.sigma_inflated);
      }
  return out;
}

// Whether parameter `label` is one that must carry an effect's significance and size: every
// parameter, or only the candidate's `defining` ones (the tide's rates: a steady current that
// the tide's current carries with a zero rate is the ocean current's, not a tide).
bool Defining(const CandidateEffect* c, const std::string& label) {
  if (!c || c->defining.empty()) return true;
  return std::find(c->defining.begin(), c->defining.end(), label) != c->defining.end();
}

double Significance(
    const std::vector<FittedParameter>& ps, std::size_t first, const CandidateEffect* c = nullptr) {
  double best = 0;
  for (std::size_t k = first; k < ps.size(); ++k) {
    if (!Defining(c, ps[k].label)) continue;
    const double s = ps[k].sigma_inflated;
    if (s > 0 && std::isfinite(s)) best = std::max(best, std::abs(ps[k].value - ps[k].initial) / s);
  }
  return best;
}

// The channel whose RMS falls most from fit a to fit b, as a fraction of its RMS in the
// declared-vehicle fit `declared` (materiality is judged against the declared vehicle, not the
// previous step: a correction of a correction must remove a visible part of the first misfit).
std::pair<int, double> LargestRmsReduction(
    const LogFitResult& a, const LogFitResult& b, const LogFitResult& declared) {
  std::pair<int, double> best{-1, 0.0};
  for (int c = 0; c < kNumLogChannels; ++c)
    if (a.stats[c].n > 0 && b.stats[c].n > 0 && declared.stats[c].n > 0 && declared.stats[c].rms > 0) {
      const double r = (a.stats[c].rms - b.stats[c].rms) / declared.stats[c].rms;
      if (r > best.second) best = {c, r};
    }
  return best;
}

// The largest size of a candidate's parameters against its minimum (|change| / minimum), and
// the parameter that has it.  +inf when no parameter has a minimum.
// The logs' clock span (h): first to last t_s over all runs.
double ClockSpanHours(const LogProblem& P) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const LoggedRun& r : P.runs())
    if (!r.t_s.empty()) lo = std::min(lo, r.t_s.front()), hi = std::max(hi, r.t_s.back());
  return hi > lo ? (hi - lo) / kSecondsPerHour : 0.0;
}

// A tide's rate must also change the current by the smallest current a log can show
// (MinimumEffectSize of a current, 0.02 m/s) over the logs' clock span: a rate the span cannot
// turn into a visible current change is no tide (runs that each restart at t = 0 span minutes).
double MinimumSizeOnTheseLogs(const std::string& name, const Vehicle& v, double span_h) {
  const double m = MinimumEffectSize(name, v);
  if (name == "current_rate_north_mps_per_h" || name == "current_rate_east_mps_per_h")
    return span_h > 0 ? std::max(m, MinimumEffectSize("current_north_mps", v) / span_h)
                      : std::numeric_limits<double>::infinity();
  return m;
}

std::pair<double, std::string> SizeAgainstMinimum(const std::vector<ParameterDef>& defs,
    const std::vector<FittedParameter>& ps, std::size_t first, const Vehicle& v, double span_h,
    const CandidateEffect* c = nullptr) {
  std::pair<double, std::string> best{0.0, ""};
  bool any = false;
  for (std::size_t k = first; k < ps.size() && k < defs.size(); ++k) {
    if (!Defining(c, defs[k].name)) continue;
    const double m = MinimumSizeOnTheseLogs(defs[k].name, v, span_h);
    if (!(m > 0)) continue;
    any = true;
    const double r = std::abs(ps[k].value - ps[k].initial) / m;
    if (r >= best.first) best = {r, ps[k].label};
  }
  if (!any) best.first = std::numeric_limits<double>::infinity();
  return best;
}

// Channel sigmas re-estimated from a fit's residual RMS (channels with a given sigma keep it).
std::array<double, kNumLogChannels> ReestimatedSigma(
    const LogProblem& P, const LogFitResult& f, const std::array<double, kNumLogChannels>& prev) {
  std::array<double, kNumLogChannels> s = prev;
  for (int c = 0; c < kNumLogChannels; ++c)
    if (!(P.options().sigma[c] > 0) && f.stats[c].n > 0 && f.stats[c].rms > 0) s[c] = f.stats[c].rms;
  return s;
}

std::string LogEvidence(const LogFitResult& a, const LogFitResult& b) {
  struct Drop {
    int c;
    double frac;
  };
  std::vector<Drop> drops;
  for (int c = 0; c < kNumLogChannels; ++c)
    if (a.stats[c].n > 0 && b.stats[c].n > 0 && a.stats[c].rms > 0)
      drops.push_back({c, 1.0 - b.stats[c].rms / a.stats[c].rms});
  std::sort(drops.begin(), drops.end(), [](const Drop& x, const Drop& y) { return x.frac > y.frac; });
  std::string s;
  for (std::size_t i = 0; i < drops.size() && i < 3; ++i) {
    if (drops[i].frac < 0.02 && i > 0) break;
    const int c = drops[i].c;
    const double f = kChannelFileFactor[c];
    s += fmt::format("{}{} RMS {:.4g} -> {:.4g} {} (bias {:+.3g} -> {:+.3g})", s.empty() ? "" : "; ",
        kChannelNames[c], a.stats[c].rms * f, b.stats[c].rms * f, kChannelUnits[c], a.stats[c].bias * f,
        b.stats[c].bias * f);
  }
  // Per-run bias of the most improved channel: the pattern over the runs.
  if (!drops.empty() && a.run_stats.size() > 1) {
    const int c = drops[0].c;
    const double f = kChannelFileFactor[c];
    s += fmt::format("; {} bias per run", kChannelNames[c]);
    for (std::size_t r = 0; r < a.run_stats.size() && r < b.run_stats.size(); ++r)
      s += fmt::format("{} {} {:+.3g} -> {:+.3g}", r ? "," : ":", a.residuals[r].label,
          a.run_stats[r][c].bias * f, b.run_stats[r][c].bias * f);
  }
  return s;
}

int CountParameters(const std::vector<ParameterDef>& d) { return static_cast<int>(d.size()); }

// BIC change of the richer model b over a: each channel's chi-square change deflated by its
// own N_eff / N (coloured residuals overstate the evidence), plus k ln N_eff.
double LogDeltaBic(const LogFitResult& a, const LogFitResult& b, int dk) {
  double d = 0;
  for (int c = 0; c < kNumLogChannels; ++c) {
    if (b.n_channel[c] == 0) continue;
    const double n = static_cast<double>(b.n_channel[c]);
    d += (b.chi2_channel[c] - a.chi2_channel[c]) * EffectiveSampleSize(n, b.rho1_channel[c]) / n;
  }
  return d + dk * std::log(std::max(b.n_eff, 2.0));
}

// Leave-one-run-out chi-square: shared parameters refit without the run, then the run's own
// segment states and per-run parameters refit with the shared ones held.
double LeaveOneRunOut(const LogProblem& P, const std::vector<ParameterDef>& defs,
    const LogFitState& warm, const std::array<double, kNumLogChannels>& sigma) {
  const int nr = static_cast<int>(P.runs().size());
  if (nr < 2) return std::numeric_limits<double>::quiet_NaN();
  double total = 0;
  for (int fold = 0; fold < nr; ++fold) {
    std::vector<int> train;
    for (int r = 0; r < nr; ++r)
      if (r != fold) train.push_back(r);
    const LogFitResult t = defs.empty() ? LogFitResult{} : P.Fit(defs, &warm, sigma, train);
    std::vector<bool> held(defs.size(), false);
    for (std::size_t k = 0; k < defs.size(); ++k) held[k] = !(defs[k].per_run && defs[k].run == fold);
    const LogFitState& start = defs.empty() ? warm : t.state;
    const LogFitResult h = P.Fit(defs, &start, sigma, {fold}, held);
    total += h.chi2;
  }
  return total;
}

// Largest canonical correlation between the parameter blocks a and b of the information S
// (segment states already eliminated): the cosine of the smallest angle between the spans of
// their sensitivity columns.  1: some combination of a is a combination of b on these runs.
double CanonicalCorrelation(
    const Eigen::MatrixXd& S, const std::vector<int>& a, const std::vector<int>& b) {
  auto block = [&](const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd m(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) m(i, j) = S(r[i], c[j]);
    return m;
  };
  auto inv_sqrt = [](const Eigen::MatrixXd& m) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(m);
    const double lmax = es.eigenvalues().size() ? std::max(es.eigenvalues().maxCoeff(), 1e-300) : 1.0;
    Eigen::VectorXd d(es.eigenvalues().size());
    for (int i = 0; i < d.size(); ++i)
      d(i) = es.eigenvalues()(i) > 1e-12 * lmax ? 1 / std::sqrt(es.eigenvalues()(i)) : 0.0;
    return Eigen::MatrixXd(es.eigenvectors() * d.asDiagonal() * es.eigenvectors().transpose());
  };
  if (a.empty() || b.empty()) return 0;
  const Eigen::MatrixXd M = inv_sqrt(block(a, a)) * block(a, b) * inv_sqrt(block(b, b));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  return svd.singularValues().size() ? std::min(1.0, svd.singularValues()(0)) : 0.0;
}

// Leave-one-run-out chi-square to second order, without refits (issue 11, part 5): at the full
// fit, the reduced information and gradient of each run (segment states eliminated) give the
// training fit without run r as one Gauss-Newton step, delta = -(S - S_r)^+ (g - g_r) over the
// shared and the other runs' parameters, and run r's held-out chi-square with its own segment
// states and per-run parameters refit at theta + delta as the quadratic
//   chi2_r + 2 g_sh' d + d' S_sh,sh d - v' S_pr,pr^+ v,   v = g_pr + S_pr,sh d.
// Exact for a model linear in the parameters; LeaveOneRunOut refits (EffectSearchOptions::exact_loo).
double ApproximateLeaveOneRunOut(const LogProblem& P, const std::vector<ParameterDef>& defs,
    const LogFitResult& at, const std::array<double, kNumLogChannels>& sigma) {
  const int nr = static_cast<int>(P.runs().size());
  if (nr < 2) return std::numeric_limits<double>::quiet_NaN();
  const int np = static_cast<int>(defs.size());
  // The fit's own Jacobian already holds the total and each run's share (LogFitResult::
  // run_information) when it is a fit of these parameters at these weights: no evaluation.
  bool kept = np > 0 && at.sigma == sigma && static_cast<int>(at.run_information.size()) == nr &&
              at.information.S.rows() == np && at.defs.size() == defs.size();
  for (int k = 0; kept && k < np; ++k) kept = at.defs[k].Label() == defs[k].Label();
  const ReducedInformation tot =
      kept ? at.information : (np > 0 ? P.Score(defs, at.state, {}, sigma) : ReducedInformation{});
  double total = 0;
  for (int r = 0; r < nr; ++r) {
    double chi2_r = 0;
    for (const RunResiduals& rr : at.residuals)
      if (rr.label == P.runs()[r].label)
        for (int c = 0; c < kNumLogChannels; ++c)
          for (double v : rr.r[c])
            if (std::isfinite(v) && sigma[c] > 0) chi2_r += (v / sigma[c]) * (v / sigma[c]);
    if (np == 0) {
      total += chi2_r;
      continue;
    }
    const ReducedInformation one =
        kept ? at.run_information[r] : P.Score(defs, at.state, {}, sigma, {r}, /*with_priors=*/false);
    std::vector<int> train, sh, pr;
    for (int k = 0; k < np; ++k) {
      const bool own = defs[k].per_run && defs[k].run == r;
      if (!own) train.push_back(k);
      if (!defs[k].per_run) sh.push_back(k);
      if (own) pr.push_back(k);
    }
    auto sub = [](const Eigen::MatrixXd& M, const std::vector<int>& a, const std::vector<int>& b) {
      Eigen::MatrixXd out(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j) out(i, j) = M(a[i], b[j]);
      return out;
    };
    auto subv = [](const Eigen::VectorXd& v, const std::vector<int>& a) {
      Eigen::VectorXd out(a.size());
      for (std::size_t i = 0; i < a.size(); ++i) out(i) = v(a[i]);
      return out;
    };
    const Eigen::MatrixXd St = sub(tot.S - one.S, train, train);
    const Eigen::VectorXd gt = subv(tot.g - one.g, train);
    const Eigen::VectorXd dt = -(St.completeOrthogonalDecomposition().pseudoInverse() * gt);
    Eigen::VectorXd d(sh.size());
    for (std::size_t i = 0; i < sh.size(); ++i)
      d(i) = dt(std::find(train.begin(), train.end(), sh[i]) - train.begin());
    double f = chi2_r;
    if (!sh.empty()) f += 2 * subv(one.g, sh).dot(d) + d.dot(sub(one.S, sh, sh) * d);
    if (!pr.empty()) {
      Eigen::VectorXd v = subv(one.g, pr);
      if (!sh.empty()) v += sub(one.S, pr, sh) * d;
      f -= v.dot(sub(one.S, pr, pr).completeOrthogonalDecomposition().pseudoInverse() * v);
    }
    total += std::max(f, 0.0);
  }
  return total;
}

// The last score test of the search: the information over [defs, extra] at one state and
// weights.  FindConfusions asks for the same matrix when the last round accepted nothing
// (the usual end of the search): it takes its columns from here instead of a new Jacobian.
struct CachedScore {
  std::vector<std::string> labels;  // defs then extra
  int n_defs = 0;
  LogFitState state;
  std::array<double, kNumLogChannels> sigma{};
  ReducedInformation info;
};

bool SameState(const LogFitState& a, const LogFitState& b) {
  return a.s == b.s && a.segment_x0 == b.segment_x0;
}

// The information over [defs, extra] from the cache, if it holds every column at this state
// and these weights (the defs in the same order).
bool FromCache(const CachedScore* c, const std::vector<ParameterDef>& defs, const LogFitState& state,
    const std::vector<ParameterDef>& extra, const std::array<double, kNumLogChannels>& sigma,
    ReducedInformation* out) {
  if (!c || c->n_defs != static_cast<int>(defs.size()) || c->sigma != sigma ||
      !SameState(c->state, state))
    return false;
  std::vector<int> col;
  for (std::size_t k = 0; k < defs.size(); ++k) {
    if (c->labels[k] != defs[k].Label()) return false;
    col.push_back(static_cast<int>(k));
  }
  for (const ParameterDef& e : extra) {
    const auto it = std::find(c->labels.begin() + c->n_defs, c->labels.end(), e.Label());
    if (it == c->labels.end()) return false;
    col.push_back(static_cast<int>(it - c->labels.begin()));
  }
  const int n = static_cast<int>(col.size());
  out->S.resize(n, n);
  out->g.resize(n);
  for (int i = 0; i < n; ++i) {
    out->g(i) = c->info.g(col[i]);
    for (int j = 0; j < n; ++j) out->S(i, j) = c->info.S(col[i], col[j]);
  }
  return true;
}

std::vector<Confusion> FindConfusionsImpl(const LogProblem& P, const LogEffectSearch& search,
    const EffectSearchOptions& o, const CachedScore* cache);

}  // namespace

LogEffectSearch SearchLogEffects(
    const LogProblem& P, const std::vector<ParameterDef>& fit_in, const EffectSearchOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("effect search: " + why);
  LogEffectSearch out;
  const std::vector<ParameterDef> fit = P.Expand(fit_in);
  out.base = P.FitWithNoise(fit, &out.before);
  if (o.progress)
    o.progress(fmt::format("effect search: declared-vehicle fit: {} iterations, {:.1f} s",
        out.base.iterations, out.base.wall_s));
  out.final = out.base;
  out.folds = P.runs().size() >= 2
                  ? fmt::format("leave one run out over {} runs", P.runs().size())
                  : "a single run: no leave-one-run-out folds (BIC and significance only)";
  if (!out.base.ok || o.max_effects == 0) return out;
  std::array<double, kNumLogChannels> sigma = out.base.sigma;
  out.sigma_rounds.push_back(sigma);
  // Said plainly: a tide the runs' clock cannot carry (round 0: before the search).
  for (const CandidateEffect& c : CandidateLibrary())
    if (c.name.rfind("tide", 0) == 0 && Considered(c, o)) {
      const std::string why_not = WhyNotOneClock(P);
      if (!why_not.empty()) {
        EffectDecision dec;
        dec.effect = c.name;
        dec.reason = why_not;
        out.decisions.push_back(dec);
      }
    }
  auto progress = [&](const std::string& line) {
    ThrowIfStopRequested();  // between fits: SIGINT / SIGTERM (core/stop_request.h)
    if (o.progress) o.progress(line);
  };
  std::vector<ParameterDef> cur_defs = fit;
  LogFitResult cur = out.base;
  double cur_loo = std::numeric_limits<double>::quiet_NaN();
  bool have_loo = false;
  std::set<std::string> done;
  CachedScore cache;
  for (int round = 1; round <= o.max_effects; ++round) {
    // Score test over every remaining candidate at once.
    std::vector<const CandidateEffect*> cands;
    std::vector<std::vector<ParameterDef>> cand_defs;
    std::vector<ParameterDef> extra;
    std::vector<std::pair<int, int>> span;
    for (const CandidateEffect& c : CandidateLibrary()) {
      std::vector<ParameterDef> d;
      if (done.count(c.name) || !Considered(c, o) || !CandidateDefs(c, cur_defs, P, &d)) continue;
      cands.push_back(&c);
      span.push_back({static_cast<int>(extra.size()), static_cast<int>(d.size())});
      extra.insert(extra.end(), d.begin(), d.end());
      cand_defs.push_back(d);
    }
    if (cands.empty()) break;
    progress(fmt::format("effect search: round {}, score test of {} candidates", round, cands.size()));
    const ReducedInformation info = P.Score(cur_defs, cur.state, extra, sigma);
    cache.labels.clear();
    for (const ParameterDef& d : cur_defs) cache.labels.push_back(d.Label());
    for (const ParameterDef& d : extra) cache.labels.push_back(d.Label());
    cache.n_defs = static_cast<int>(cur_defs.size());
    cache.state = cur.state;
    cache.sigma = sigma;
    cache.info = info;
    const int nc = static_cast<int>(cur_defs.size());
    std::vector<int> ci;
    for (int k = 0; k < nc; ++k)
      if (info.S(k, k) > 0) ci.push_back(k);
    struct Ranked {
      int i;
      double pred;
    };
    std::vector<Ranked> ranked;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const int a = nc + span[i].first, m = span[i].second;
      Eigen::MatrixXd Sgg = info.S.block(a, a, m, m);
      Eigen::VectorXd gg = info.g.segment(a, m);
      if (!ci.empty()) {
        Eigen::MatrixXd Scc(ci.size(), ci.size()), Sgc(m, ci.size());
        Eigen::VectorXd gc(ci.size());
        for (std::size_t x = 0; x < ci.size(); ++x) {
          gc(x) = info.g(ci[x]);
          for (std::size_t y = 0; y < ci.size(); ++y) Scc(x, y) = info.S(ci[x], ci[y]);
          for (int y = 0; y < m; ++y) Sgc(y, x) = info.S(a + y, ci[x]);
        }
        const Eigen::MatrixXd Sinv = Scc.completeOrthogonalDecomposition().pseudoInverse();
        Sgg -= Sgc * Sinv * Sgc.transpose();
        gg -= Sgc * Sinv * gc;
      }
      const double drop =
          std::max(0.0, gg.dot(Sgg.completeOrthogonalDecomposition().pseudoInverse() * gg));
      const double frac = std::min(drop / std::max(cur.chi2, 1e-300), 0.999999);
      ranked.push_back({static_cast<int>(i), cur.n_eff * std::log(1 - frac) + m * std::log(cur.n_eff)});
    }
    std::sort(
        ranked.begin(), ranked.end(), [](const Ranked& x, const Ranked& y) { return x.pred < y.pred; });
    bool accepted = false;
    int tries = 0;
    for (const Ranked& rk : ranked) {
      EffectDecision dec;
      dec.round = round;
      dec.effect = cands[rk.i]->name;
      dec.predicted_delta_bic = rk.pred;
      if (accepted || tries >= o.tries_per_round || rk.pred > o.bic_threshold) {
        dec.reason = accepted ? "not refit: another effect was accepted this round"
                              : (rk.pred > o.bic_threshold
                                        ? "score test: predicted BIC change above the threshold"
                                        : "not refit: tries per round used up");
        out.decisions.push_back(dec);
        continue;
      }
      ++tries;
      progress(fmt::format("effect search: round {}, refit {}/{}: {}", round, tries,
          std::min<int>(o.tries_per_round, static_cast<int>(ranked.size())), dec.effect));
      dec.refit = true;
      std::vector<ParameterDef> trial = cur_defs;
      trial.insert(trial.end(), cand_defs[rk.i].begin(), cand_defs[rk.i].end());
      LogFitState warm = cur.state;
      warm.s.resize(trial.size(), 0.0);
      const LogFitResult f = P.Fit(trial, &warm, sigma);
      progress(fmt::format("effect search: round {}, refit of {}: {} iterations, {:.1f} s", round,
          dec.effect, f.iterations, f.wall_s));
      if (!f.ok) {
        dec.reason = "refit failed: " + f.message;
        out.decisions.push_back(dec);
        continue;
      }
      dec.delta_bic = LogDeltaBic(cur, f, CountParameters(trial) - CountParameters(cur_defs));
      dec.significance = Significance(f.parameters, cur_defs.size(), cands[rk.i]);
      const bool new_null = f.identifiability.warned && !cur.identifiability.warned;
      if (dec.delta_bic >= o.bic_threshold) {
        dec.reason = fmt::format("BIC change {:.1f} not below {:.0f}", dec.delta_bic, o.bic_threshold);
      } else if (dec.significance < o.min_significance) {
        dec.reason = fmt::format(
            "not significant: |estimate|/sigma {:.2f} < {:.0f}", dec.significance, o.min_significance);
        // A tide whose rate fails is a steady current, carried by its nested candidate (the
        // ocean current): it does not use up a try of the round.
        if (!cands[rk.i]->defining.empty()) --tries;
      } else if (new_null) {
        dec.reason = "creates a near-unidentifiable direction: " + f.identifiability.weakest_combination;
      } else if (const auto [size, label] = SizeAgainstMinimum(
                     trial, f.parameters, cur_defs.size(), P.vehicle(), ClockSpanHours(P), cands[rk.i]);
                 size < 1) {
        dec.reason = fmt::format(
            "below its minimum physical size: {} is {:.2g} of the smallest change that matters", label,
            size);
        if (!cands[rk.i]->defining.empty()) --tries;  // as above: a steady current, not a tide
      } else if (const auto [channel, reduction] = LargestRmsReduction(cur, f, out.before);
                 reduction < o.min_rms_reduction) {
        dec.reason = fmt::format(
            "immaterial: the largest RMS reduction is {:.1f} % of the declared vehicle's ({}), below "
            "{:.0f} %",
            100 * reduction, channel < 0 ? "-" : kChannelNames[channel], 100 * o.min_rms_reduction);
      } else {
        if (P.runs().size() >= 2) {
          progress(fmt::format("effect search: round {}, leave-one-run-out: {}", round, dec.effect));
          if (!have_loo) {
            cur_loo = o.exact_loo ? LeaveOneRunOut(P, cur_defs, cur.state, sigma)
                                  : ApproximateLeaveOneRunOut(P, cur_defs, cur, sigma);
            have_loo = true;
          }
          dec.loo_before = cur_loo;
          dec.loo_after = o.exact_loo ? LeaveOneRunOut(P, trial, f.state, sigma)
                                      : ApproximateLeaveOneRunOut(P, trial, f, sigma);
          if (!(dec.loo_after < dec.loo_before)) {
            dec.reason = fmt::format("leave-one-run-out chi-square does not improve ({:.1f} -> {:.1f})",
                dec.loo_before, dec.loo_after);
            out.decisions.push_back(dec);
            continue;
          }
        }
        dec.accepted = true;
        dec.reason = "accepted";
        AddedEffect e;
        e.name = cands[rk.i]->name;
        e.signature = cands[rk.i]->signature;
        e.parameters.assign(f.parameters.begin() + cur_defs.size(), f.parameters.end());
        e.evidence = LogEvidence(cur, f);
        e.delta_bic = dec.delta_bic;
        e.loo_before = dec.loo_before;
        e.loo_after = dec.loo_after;
        out.added.push_back(e);
        done.insert(e.name);
        cur_defs = trial;
        cur = f;
        // The noise afresh: each channel's sigma from the new fit's residuals, and the fit
        // redone with those weights (a big first effect must not leave the other channels
        // weighted by its misfit).  Leave-one-run-out is redone at the new weights.
        sigma = ReestimatedSigma(P, cur, sigma);
        out.sigma_rounds.push_back(sigma);
        if (const LogFitResult g = P.Fit(cur_defs, &cur.state, sigma); g.ok) {
          progress(
              fmt::format("effect search: round {}, refit at the new noise sigmas: {} iterations, "
                          "{:.1f} s",
                  round, g.iterations, g.wall_s));
          cur = g;
        }
        have_loo = false;
        accepted = true;
      }
      out.decisions.push_back(dec);
    }
    if (!accepted) break;
  }
  // Backward check: an effect accepted early may lose its significance once a later one
  // explains the same residual (they share a signature); drop it and refit.
  for (std::size_t e = 0; e < out.added.size();) {
    std::vector<int> idx;
    double best = 0;
    for (std::size_t k = 0; k < cur_defs.size(); ++k)
      for (const auto& p : out.added[e].parameters)
        if (cur_defs[k].Label() == p.label) {
          idx.push_back(static_cast<int>(k));
          const double sg = cur.parameters[k].sigma_inflated;
          if (sg > 0 && std::isfinite(sg)) best = std::max(best, std::abs(cur.parameters[k].value) / sg);
        }
    if (idx.empty() || best >= o.min_significance) {
      ++e;
      continue;
    }
    std::vector<ParameterDef> kept;
    LogFitState warm = cur.state;
    warm.s.clear();
    for (std::size_t k = 0; k < cur_defs.size(); ++k)
      if (std::find(idx.begin(), idx.end(), static_cast<int>(k)) == idx.end()) {
        kept.push_back(cur_defs[k]);
        warm.s.push_back(cur.state.s[k]);
      }
    const LogFitResult f = P.Fit(kept, &warm, sigma);
    if (!f.ok) break;
    EffectDecision dec;
    dec.round = static_cast<int>(out.decisions.empty() ? 0 : out.decisions.back().round) + 1;
    dec.effect = out.added[e].name;
    dec.refit = true;
    dec.significance = best;
    dec.delta_bic = LogDeltaBic(f, cur, static_cast<int>(idx.size()));
    dec.reason = fmt::format(
        "removed in the final check: |estimate|/sigma {:.2f} < {:.0f} once the later effects are in",
        best, o.min_significance);
    out.decisions.push_back(dec);
    out.added.erase(out.added.begin() + static_cast<long>(e));
    cur_defs = kept;
    cur = f;
  }
  // Convergence: the kept fit stopped at a tolerance, and no parameter sits at its start.
  out.converged = cur.converged;
  if (!cur.converged)
    out.warnings.push_back(fmt::format(
        "the final refit stopped at its iteration limit ({} iterations: {}): the estimates are not "
        "a minimum",
        cur.iterations, cur.message));
  for (std::size_t k = 0; k < cur.parameters.size() && k < cur_defs.size(); ++k)
    if (k < cur.state.s.size() && cur.state.s[k] == 0.0) {
      out.converged = false;
      out.warnings.push_back(fmt::format(
          "{} was left at its start value {:.5g} {}: the solver did not move it (no information "
          "in these runs, or a failed step)",
          cur.parameters[k].label, cur.parameters[k].initial, cur.parameters[k].unit));
    }
  // The accepted effects' parameters as finally estimated.
  for (AddedEffect& e : out.added) {
    for (FittedParameter& p : e.parameters)
      for (const FittedParameter& q : cur.parameters)
        if (q.label == p.label) p = q;
    e.statement = EffectStatement(e.parameters);
  }
  out.final = cur;
  out.confusions = FindConfusionsImpl(P, out, o, &cache);
  return out;
}

std::vector<Confusion> FindConfusions(
    const LogProblem& P, const LogEffectSearch& search, const EffectSearchOptions& o) {
  return FindConfusionsImpl(P, search, o, nullptr);
}

double LeaveOneRunOutChi2(const LogProblem& P, const std::vector<ParameterDef>& defs,
    const LogFitResult& at, const std::array<double, kNumLogChannels>& sigma, bool exact) {
  return exact ? LeaveOneRunOut(P, defs, at.state, sigma)
               : ApproximateLeaveOneRunOut(P, defs, at, sigma);
}

namespace {

std::vector<Confusion> FindConfusionsImpl(const LogProblem& P, const LogEffectSearch& search,
    const EffectSearchOptions& o, const CachedScore* cache) {
  std::vector<Confusion> out;
  const LogFitResult& cur = search.final;
  if (search.added.empty() || !cur.ok) return out;
  const std::vector<ParameterDef>& defs = cur.defs;
  // Every library effect: its columns in [defs, extra] (accepted ones are in defs).
  struct Group {
    const CandidateEffect* c;
    std::vector<int> cols;
    bool accepted;
  };
  std::vector<Group> groups;
  std::vector<ParameterDef> extra;
  const int nd = static_cast<int>(defs.size());
  for (const CandidateEffect& c : CandidateLibrary()) {
    Group g{&c, {}, false};
    for (const AddedEffect& e : search.added) g.accepted = g.accepted || e.name == c.name;
    if (g.accepted) {
      for (int k = 0; k < nd; ++k)
        for (const auto& n : c.parameters)
          if (defs[k].name == n) g.cols.push_back(k);
    } else {
      // A requested parameter, or one nested in the model (the currents): not a rival cause.
      std::vector<ParameterDef> d;
      if (!CandidateDefs(c, defs, P, &d)) continue;
      for (const ParameterDef& e : d) {
        g.cols.push_back(nd + static_cast<int>(extra.size()));
        extra.push_back(e);
      }
    }
    if (!g.cols.empty()) groups.push_back(g);
  }
  ReducedInformation info;
  if (!FromCache(cache, defs, cur.state, extra, cur.sigma, &info))
    info = P.Score(defs, cur.state, extra, cur.sigma);
  for (const Group& a : groups) {
    if (!a.accepted) continue;
    for (const Group& b : groups) {
      if (&a == &b || (b.accepted && b.c->name < a.c->name)) continue;  // each accepted pair once
      const double rho = CanonicalCorrelation(info.S, a.cols, b.cols);
      if (!(rho >= o.confusable_correlation)) continue;
      // Correlated is not yet confusable: fitted together with everything, can the runs still
      // pin the rival (or, for two accepted effects, the second) down to its minimum physical
      // size?  Then they are told apart, however parallel the sensitivities.
      const int t = b.cols.front();
      const double m = MinimumEffectSize(t < nd ? defs[t].name : extra[t - nd].name, P.vehicle());
      const Eigen::MatrixXd cov = info.S.completeOrthogonalDecomposition().pseudoInverse();
      const ParameterDef& td = t < nd ? defs[t] : extra[t - nd];
      const double inflate =
          cur.n_eff > 0 ? std::sqrt(static_cast<double>(cur.n_residuals) / cur.n_eff) : 1.0;
      const double sg = td.FileSigma(std::sqrt(std::max(0.0, cov(t, t)))) * inflate;
      if (m > 0 && 3 * sg < m) continue;
      Confusion cf;
      cf.parameter = td.Label();
      cf.unit = td.unit;
      cf.sigma_now = sg;
      cf.effect = a.c->name;
      cf.other = b.c->name;
      cf.other_accepted = b.accepted;
      cf.correlation = rho;
      cf.statement = fmt::format(
          "{} and {} cannot be told apart well on these runs (canonical correlation of their "
          "sensitivities {:.3f}; fitted together, sigma of {} {:.3g} {} against a minimum physical size "
          "of {:.3g}): the first shows as {}; the second as {}. {}",
          a.c->name, b.c->name, rho, td.Label(), sg, td.unit, m, a.c->signature, b.c->signature,
          b.accepted ? "Both are in the model; their estimates trade against each other."
                     : "The residual the first removed could partly be the second's.");
      out.push_back(cf);
    }
  }
  std::sort(out.begin(), out.end(),
      [](const Confusion& x, const Confusion& y) { return x.correlation > y.correlation; });
  return out;
}

}  // namespace

SteadyEffectSearch SearchSteadyEffects(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<SteadyRun>& runs, const std::vector<ParameterDef>& fit, const SteadyFitOptions& fo,
    const EffectSearchOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("effect search: " + why);
  SteadyEffectSearch out;
  out.base = FitSteadyRuns(vehicle, gains, runs, fit, fo);
  out.final = out.base;
  if (!out.base.ok) return out;
  bool any_roll = false;
  for (const auto& r : runs) any_roll = any_roll || r.has_roll;
  auto loo = [&](const std::vector<ParameterDef>& defs, const std::vector<double>& start) {
    double total = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      std::vector<int> train;
      for (std::size_t j = 0; j < runs.size(); ++j)
        if (j != i) train.push_back(static_cast<int>(j));
      const SteadyFitResult t = FitSteadyRuns(vehicle, gains, runs, defs, fo, train, start);
      total += SteadyRowChi2(vehicle, gains, runs[i], defs, t.s, fo);
    }
    return total;
  };
  std::vector<ParameterDef> cur_defs = fit;
  SteadyFitResult cur = out.base;
  const double N = cur.n_residuals;
  std::set<std::string> done;
  for (int round = 1; round <= o.max_effects; ++round) {
    struct Trial {
      const CandidateEffect* c;
      std::vector<ParameterDef> defs;
      SteadyFitResult f;
      double dbic;
    };
    std::vector<Trial> trials;
    for (const CandidateEffect& c : CandidateLibrary()) {
      if (!c.for_steady || done.count(c.name) || !Considered(c, o) || Overlaps(c, cur_defs)) continue;
      if (!any_roll && (c.parameters[0] == "cg_y" || c.parameters[0] == "roll_offset_deg")) continue;
      std::vector<ParameterDef> d = cur_defs;
      for (const auto& n : c.parameters) d.push_back(ResolveParameter(n, vehicle));
      std::vector<double> start = cur.s;
      start.resize(d.size(), 0.0);
      SteadyFitResult f = FitSteadyRuns(vehicle, gains, runs, d, fo, {}, start);
      const double dbic = f.ok ? Bic(f.chi2, N, N, static_cast<int>(d.size())) -
                                     Bic(cur.chi2, N, N, static_cast<int>(cur_defs.size()))
                               : std::numeric_limits<double>::infinity();
      trials.push_back({&c, d, f, dbic});
    }
    if (trials.empty()) break;
    std::sort(
        trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.dbic < b.dbic; });
    bool accepted = false;
    double cur_loo = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < trials.size(); ++k) {
      Trial& t = trials[k];
      EffectDecision dec;
      dec.round = round;
      dec.effect = t.c->name;
      dec.predicted_delta_bic = t.dbic;
      dec.delta_bic = t.dbic;
      dec.refit = true;
      dec.significance = Significance(t.f.parameters, cur_defs.size());
      if (accepted) {
        dec.reason = "not compared: another effect was accepted this round";
      } else if (!t.f.ok) {
        dec.reason = "refit failed: " + t.f.message;
      } else if (!(t.dbic < o.bic_threshold)) {
        dec.reason = fmt::format("BIC change {:.1f} not below {:.0f}", t.dbic, o.bic_threshold);
      } else if (dec.significance < o.min_significance) {
        dec.reason = fmt::format(
            "not significant: |estimate|/sigma {:.2f} < {:.0f}", dec.significance, o.min_significance);
      } else if (t.f.identifiability.warned && !cur.identifiability.warned) {
        dec.reason =
            "creates a near-unidentifiable direction: " + t.f.identifiability.weakest_combination;
      } else if (static_cast<int>(k) >= o.tries_per_round) {
        dec.reason = "not tried: tries per round used up";
      } else {
        if (runs.size() >= 2) {
          if (!std::isfinite(cur_loo)) cur_loo = loo(cur_defs, cur.s);
          dec.loo_before = cur_loo;
          std::vector<double> st = t.f.s;
          dec.loo_after = loo(t.defs, st);
        }
        if (runs.size() >= 2 && !(dec.loo_after < dec.loo_before)) {
          dec.reason = fmt::format("leave-one-row-out chi-square does not improve ({:.1f} -> {:.1f})",
              dec.loo_before, dec.loo_after);
        } else {
          dec.accepted = true;
          dec.reason = "accepted";
          AddedEffect e;
          e.name = t.c->name;
          e.signature = t.c->signature;
          e.parameters.assign(t.f.parameters.begin() + cur_defs.size(), t.f.parameters.end());
          std::string ev;
          for (const auto& ea : t.f.errors)
            for (const auto& eb : cur.errors)
              if (ea.channel == eb.channel && eb.rms_after > 0 && ea.rms_after < 0.9 * eb.rms_after)
                ev += fmt::format("{}{} RMS {:.3g} -> {:.3g} {} (bias {:+.3g} -> {:+.3g})",
                    ev.empty() ? "" : "; ", ea.channel, eb.rms_after, ea.rms_after, ea.unit,
                    eb.bias_after, ea.bias_after);
          e.evidence =
              ev.empty() ? "chi-square " + fmt::format("{:.1f} -> {:.1f}", cur.chi2, t.f.chi2) : ev;
          e.delta_bic = t.dbic;
          e.loo_before = dec.loo_before;
          e.loo_after = dec.loo_after;
          out.added.push_back(e);
          done.insert(e.name);
          cur_defs = t.defs;
          cur = t.f;
          accepted = true;
        }
      }
      out.decisions.push_back(dec);
    }
    if (!accepted) break;
  }
  out.final = cur;
  return out;
}

}  // namespace simauv::identify
