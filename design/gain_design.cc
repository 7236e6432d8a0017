// The gain-design aid: [G] entries of the heading, pitch and depth loops scaled by a bounded
// derivative-free optimisation (NLopt's Sbplx) on the linear closed loop, so that each loop's
// free response from an error follows its second-order target while every mode a loop acts
// on keeps the damping floor and every loop its margins (design/README.md §6).
#include "design/gain_design.h"

#include <fmt/core.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>
#include <stdexcept>

#include "core/units.h"

namespace simauv::design {

namespace {

constexpr double kLogBound = 3.0;  // a gain may move by e^3 = 20 times either way

// The error and rate columns of each loop's [G] entries, and the coordinate its free
// response starts from.
struct LoopColumns {
  int error, rate;
  const char* coordinate;
};
constexpr LoopColumns kColumns[kNumDesignLoops] = {
    {kYaw, kYawRate, "yaw"}, {kPitch, kPitchRate, "pitch"}, {kDepth, kDepthRate, "depth"}};

// Defaults (design/README.md §6): multiples of U/L, and dampings.
constexpr double kDefaultWnPerUL[kNumDesignLoops] = {0.8, 1.5, 0.25};
constexpr double kDefaultZeta[kNumDesignLoops] = {0.7, 0.7, 0.8};

int OpenLoopIndex(const Linearisation& lin, int command) {
  for (std::size_t i = 0; i < lin.open_loops.size(); ++i)
    if (lin.open_loops[i].name == kVirtualCommandNames[command]) return static_cast<int>(i);
  return -1;
}

// The closed loop as a function of [G] about the linearisation's gains:
// A(G) = A0 + sum_v B_v (G - G0)(v, :) D (exact to first order: the law is linear in G).
struct LinearModel {
  Eigen::MatrixXd A0, D;
  GainMatrix G0;
  std::vector<int> open_index;  // per virtual command: index in lin.open_loops, or -1
  const Linearisation* lin = nullptr;

  Eigen::MatrixXd Closed(const GainMatrix& G) const {
    Eigen::MatrixXd A = A0;
    for (int v = 0; v < kNumVirtualCommands; ++v) {
      if (open_index[v] < 0) continue;
      const Eigen::RowVectorXd dC = (G - G0).row(v) * D;
      if (dC.cwiseAbs().maxCoeff() > 0) A += lin->open_loops[open_index[v]].B * dC;
    }
    return A;
  }
  // Loop v opened with the others closed at G.
  OpenLoop Open(int v, const GainMatrix& G, const Eigen::MatrixXd& closed) const {
    const OpenLoop& o = lin->open_loops[open_index[v]];
    OpenLoop out;
    out.name = o.name;
    out.B = o.B;
    out.C = o.C + (G - G0).row(v) * D;
    out.A = closed - out.B * out.C;
    return out;
  }
};

// The response of coordinate i from a unit error in it, `ticks` long.
std::vector<double> FreeFrom(const Eigen::MatrixXd& A, int i, int ticks) {
  std::vector<double> y;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(A.rows());
  d(i) = 1;
  for (int k = 0; k <= ticks; ++k) {
    y.push_back(d(i));
    d = A * d;
  }
  return y;
}

int WindowTicks(double wn, double zeta, double dt) {
  const double t = 10.0 / (std::max(zeta, 0.2) * wn);  // about 2.5 settling times
  return std::clamp(static_cast<int>(std::ceil(t / dt)), 20, 20000);
}

std::vector<double> Times(int ticks, double dt) {
  std::vector<double> t;
  for (int k = 0; k <= ticks; ++k) t.push_back(k * dt);
  return t;
}

// The kinds of mode the control file's loops act on (as Linearise decides it).
std::array<bool, 5> Controlled(const Linearisation& lin) {
  std::array<bool, 5> c = {false, false, false, false, false};
  for (const OpenLoop& o : lin.open_loops) {
    if (o.name == "rudder") c[static_cast<int>(ModeKind::kHeading)] = true;
    if (o.name == "sternplane" || o.name == "bowplane")
      c[static_cast<int>(ModeKind::kDepthPitch)] = true;
    if (o.name == "roll") c[static_cast<int>(ModeKind::kRoll)] = true;
    if (o.name == "propeller") c[static_cast<int>(ModeKind::kSpeed)] = true;
  }
  return c;
}

struct Problem {
  const LinearModel* model;
  const Linearisation* lin;
  DesignTargets targets;
  std::vector<GainChange> entries;  // the designed entries (before = the file's value)
  int coordinate[kNumDesignLoops] = {-1, -1, -1};
  bool designed[kNumDesignLoops] = {false, false, false};
  std::array<bool, 5> controlled{};
  int evaluations = 0;

  GainMatrix Gains(const std::vector<double>& p) const {
    GainMatrix G = model->G0;
    for (std::size_t i = 0; i < entries.size(); ++i)
      G(entries[i].command, entries[i].channel) = entries[i].before * std::exp(p[i]);
    return G;
  }

  double Cost(const std::vector<double>& p) {
    ++evaluations;
    const GainMatrix G = Gains(p);
    const Eigen::MatrixXd A = model->Closed(G);
    const double dt = lin->dt_s;
    double cost = 0;
    for (int l = 0; l < kNumDesignLoops; ++l) {
      if (!designed[l]) continue;
      const LoopTarget& t = targets.loops[l];
      const int ticks = WindowTicks(t.natural_frequency_radps, t.damping_ratio, dt);
      const std::vector<double> y = FreeFrom(A, coordinate[l], ticks);
      double j = 0;
      for (int k = 0; k <= ticks; ++k) {
        const double e = y[k] - SecondOrderFree(t.natural_frequency_radps, t.damping_ratio, k * dt);
        j += std::isfinite(e) ? std::min(e * e, 1e6) : 1e6;
      }
      cost += j / (ticks + 1);
    }
    // Floors: every mode stable, the modes the loops act on damped, the margins kept.
    for (const Mode& m : ModesOf(A, dt, lin->coordinates)) {
      if (!m.stable) cost += 10 + 100 * (std::abs(m.z) - 1);
      else if (m.period_s > 0 && m.kind != ModeKind::kActuator && controlled[static_cast<int>(m.kind)] &&
               m.damping_ratio < targets.min_damping + 0.01)
        cost += std::pow((targets.min_damping + 0.01 - m.damping_ratio) / targets.min_damping, 2);
    }
    for (int v = 0; v < kNumVirtualCommands; ++v) {
      if (model->open_index[v] < 0) continue;
      const LoopMargins mg = MarginsOf(model->Open(v, G, A), dt, 400);
      // A cushion of 0.5 dB and 2 deg: these margins are read on 400 frequencies, the exact
      // check on 3000.
      const double gm = targets.min_gain_margin_db + 0.5, pm = targets.min_phase_margin_deg + 2;
      if (mg.gain_margin_db < gm) cost += std::pow((gm - mg.gain_margin_db) / gm, 2);
      if (mg.lower_gain_margin_db < gm) cost += std::pow((gm - mg.lower_gain_margin_db) / gm, 2);
      if (mg.phase_margin_deg < pm) cost += std::pow((pm - mg.phase_margin_deg) / pm, 2);
    }
    return std::isfinite(cost) ? cost : 1e9;
  }
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free
  return static_cast<Problem*>(data)->Cost(std::vector<double>(x, x + n));
}

SecondOrder FitOf(const Eigen::MatrixXd& A, int coordinate, const LoopTarget& t, double dt) {
  const int ticks = WindowTicks(t.natural_frequency_radps, t.damping_ratio, dt);
  return FitSecondOrder(Times(ticks, dt), FreeFrom(A, coordinate, ticks));
}

const char* StopName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return "converged (the cost changed less than its tolerance)";
    case nlopt::STOPVAL_REACHED:
      return "converged (the cost reached its floor)";
    case nlopt::MAXEVAL_REACHED:
      return "stopped at its evaluation limit";
    case nlopt::MAXTIME_REACHED:
      return "stopped at its time limit";
    default:
      return "stopped";
  }
}

}  // namespace

const char* DesignLoopName(DesignLoop loop) {
  switch (loop) {
    case DesignLoop::kHeading:
      return "heading";
    case DesignLoop::kPitch:
      return "pitch";
    case DesignLoop::kDepth:
      return "depth";
  }
  return "?";
}

bool DesignTargets::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  for (int l = 0; l < kNumDesignLoops; ++l) {
    const LoopTarget& t = loops[l];
    const char* name = DesignLoopName(static_cast<DesignLoop>(l));
    if (!std::isnan(t.natural_frequency_radps) &&
        !(t.natural_frequency_radps > 0 && t.natural_frequency_radps < 100))
      return fail(fmt::format(
          "{} natural frequency = {}: expected (0, 100) rad/s", name, t.natural_frequency_radps));
    if (!std::isnan(t.damping_ratio) && !(t.damping_ratio >= 0.1 && t.damping_ratio <= 2))
      return fail(fmt::format("{} damping = {}: expected [0.1, 2]", name, t.damping_ratio));
  }
  if (!(min_damping >= 0 && min_damping < 1))
    return fail(fmt::format("min damping = {}: expected [0, 1)", min_damping));
  if (!(min_gain_margin_db >= 0 && min_gain_margin_db <= 40))
    return fail(fmt::format("gain margin floor = {}: expected [0, 40] dB", min_gain_margin_db));
  if (!(min_phase_margin_deg >= 0 && min_phase_margin_deg <= 90))
    return fail(fmt::format("phase margin floor = {}: expected [0, 90] deg", min_phase_margin_deg));
  if (!(max_evaluations >= 10 && max_evaluations <= 100000))
    return fail(fmt::format("evaluation limit = {}: expected [10, 100000]", max_evaluations));
  return true;
}

double SecondOrderFree(double wn, double zeta, double t) {
  if (zeta < 1 - 1e-9) {
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    return std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
  }
  if (zeta < 1 + 1e-9) return std::exp(-wn * t) * (1 + wn * t);
  const double r = std::sqrt(zeta * zeta - 1);
  const double s1 = -wn * (zeta - r), s2 = -wn * (zeta + r);
  return (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1);
}

SecondOrder FitSecondOrder(const std::vector<double>& t, const std::vector<double>& y) {
  if (t.size() != y.size() || t.size() < 3 || y[0] == 0)
    throw std::invalid_argument("FitSecondOrder: needs three or more samples from a non-zero start");
  auto rms = [&](double wn, double zeta) {
    double s = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double e = y[k] / y[0] - SecondOrderFree(wn, zeta, t[k]);
      s += e * e;
    }
    return std::sqrt(s / t.size());
  };
  // A grid over the frequencies the record can show, then Nelder-Mead in (log wn, zeta).
  const double span = t.back() - t.front();
  double best_w = 1, best_z = 1, best = INFINITY;
  for (int i = 0; i <= 60; ++i) {
    const double w = 0.5 / span * std::pow(2000.0, i / 60.0);
    for (int j = 0; j <= 38; ++j) {
      const double z = 0.05 + j * 0.05;
      const double e = rms(w, z);
      if (e < best) best = e, best_w = w, best_z = z;
    }
  }
  nlopt::opt opt(nlopt::LN_NELDERMEAD, 2);
  opt.set_lower_bounds({std::log(0.1 / span), 0.01});
  opt.set_upper_bounds({std::log(1e4 / span), 3.0});
  opt.set_xtol_rel(1e-9);
  opt.set_maxeval(2000);
  auto f = [](unsigned, const double* x, double*, void* data) {
    const auto& g = *static_cast<const decltype(rms)*>(data);
    return g(std::exp(x[0]), x[1]);
  };
  opt.set_min_objective(f, &rms);
  std::vector<double> x = {std::log(best_w), best_z};
  double fx = best;
  try {
    opt.optimize(x, fx);
  } catch (const std::exception&) {
    // keep the grid's best (a roundoff-limited stop)
  }
  SecondOrder out;
  out.natural_frequency_radps = std::exp(x[0]);
  out.damping_ratio = x[1];
  out.rms_error = rms(out.natural_frequency_radps, out.damping_ratio);
  return out;
}

std::vector<StepResponse> StepResponses(const Vehicle& vehicle, const ControllerGains& gains,
    const Linearisation& lin, const Environment& env_in) {
  Environment env = env_in;
  env.current_N_mps.setZero();
  env.current_rate_N_mps2.setZero();
  const double dt = lin.dt_s;
  const Eigen::MatrixXd D = ErrorRows(vehicle, gains, lin, env);
  struct PlaneCoordinates {
    int angle, rate;
  };
  std::vector<PlaneCoordinates> planes;
  for (std::size_t p = 0; p < vehicle.planes.size(); ++p)
    planes.push_back({CoordinateIndex(lin, fmt::format("plane{}", p + 1)),
        CoordinateIndex(lin, fmt::format("plane{}_rate", p + 1))});
  const int i_depth = CoordinateIndex(lin, "depth"), i_yaw = CoordinateIndex(lin, "yaw");

  // The start of every flight: the equilibrium's depth, speed and heading (north).
  MissionSpec base;
  base.name = "step response";
  base.start_depth_m = lin.point.depth_m;
  base.start_stw_mps = lin.point.stw_mps;
  base.mode = NavigationMode::kHeading;
  base.environment = env;
  base.output_interval_s = dt;
  base.stop.at_last_waypoint = false;
  TimedSetPoints first;
  first.set_points.depth_m = lin.point.depth_m;
  first.set_points.heading_rad = 0;
  first.set_points.speed_control = true;
  first.set_points.sog_mps = lin.point.stw_mps;
  base.schedule = {first};
  // The order after the loops have settled from the start, half a tick before a tick.
  const double settle_s = 60.0;
  const long order_tick = std::lround(settle_s / dt);
  const double order_s = (order_tick + 0.5) * dt;

  std::vector<StepResponse> out;
  for (int which = 0; which < 2; ++which) {
    StepResponse r;
    r.loop = which == 0 ? "depth" : "heading";
    const int i = which == 0 ? i_depth : i_yaw;
    const double rate_limit = which == 0 ? gains.depth_rate_limit_mps : gains.heading_rate_limit_radps;
    // The linear prediction.  A small order (the shaper unsaturated) is, shifted to the new
    // set point, the free response from d0 = -(e_i + e_order): the vehicle and the shaper's
    // memory one unit short of the order (the same map F, shift-invariant to first order; the
    // diagnosis that a dF/d(order) column by differences is not accurate enough: its step
    // drives the plane servo's tanh out of its linear range).  A rate-limited order is the
    // sum of its ticks' increments a_j, each such a step from the tick it is ordered.
    const int i_order = CoordinateIndex(lin, which == 0 ? "set_depth" : "set_heading");
    auto predict = [&](double step, int ticks, std::vector<double>* y, double* peak) {
      std::vector<double> a;  // the shaped order's increment ordered at each tick
      for (double s = 0; std::abs(step - s) > 1e-15 * std::max(1.0, std::abs(step));) {
        const double next = s + std::clamp(step - s, -rate_limit * dt, rate_limit * dt);
        a.push_back(next - s);
        s = next;
      }
      Eigen::VectorXd v0 = Eigen::VectorXd::Zero(lin.A.rows());
      v0(i) = -1;
      v0(i_order) = -1;
      std::vector<Eigen::VectorXd> V;  // V[m] = A^m v0
      V.push_back(v0);
      for (int m = 1; m <= ticks; ++m) V.push_back(lin.A * V.back());
      *peak = 0;
      y->clear();
      for (int k = 0; k <= ticks; ++k) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(lin.A.rows());  // from the final set point
        Eigen::Matrix<double, kNumChannels, 1> dy = Eigen::Matrix<double, kNumChannels, 1>::Zero();
        for (int j = 0; j < static_cast<int>(a.size()); ++j) {
          if (j <= k) {
            x += a[j] * V[k - j];
            dy += a[j] * (D * V[k - j]);
          } else {
            x += a[j] * v0;  // not yet ordered: short of it, and no error yet
          }
        }
        y->push_back(x(i));
        const Eigen::VectorXd virt = gains.feedback * dy;
        // How hard each plane is driven: the rate its servo asks for, (wn / 2 zeta)(cmd - delta),
        // passes a smooth saturation (core/hydroplanes.h), so keep it well inside the limit, and
        // the command inside half the travel to the stop.
        for (std::size_t p = 0; p < planes.size(); ++p) {
          if (planes[p].angle < 0) continue;
          const auto& pl = vehicle.planes[p];
          const double cmd = vehicle.mixing[gains.mode].row(static_cast<int>(p)).dot(virt.transpose());
          const double wanted =
              pl.natural_frequency_radps / (2 * pl.damping_ratio) * (cmd - x(planes[p].angle));
          const double room =
              std::max(pl.max_deflection_rad - std::abs(lin.equilibrium(planes[p].angle)), 1e-6);
          *peak = std::max(
              {*peak, std::abs(cmd) / (0.5 * room), std::abs(wanted) / (0.3 * pl.max_rate_radps)});
        }
      }
    };
    // Window: until the linear response stays within 2 % of a unit step, and half as long again.
    std::vector<double> y;
    double peak = 0;
    const double unit = which == 0 ? 1.0 : 2 * kRadPerDeg;
    const int max_ticks = static_cast<int>(std::ceil(600 / dt));
    predict(unit, max_ticks, &y, &peak);
    int last_out = 0;
    for (int k = 0; k <= max_ticks; ++k)
      if (std::abs(y[k]) > 0.02 * unit) last_out = k;
    const int ticks = std::clamp(static_cast<int>(1.5 * last_out), static_cast<int>(20 / dt), max_ticks);
    // Small enough that, by the linear model, every plane's command stays within half its
    // travel and the rate its servo asks for within 0.3 of the rate limit (tanh(0.3) = 0.29:
    // the servo is linear to 3 %); at most 1 m or 2 deg (REMUS's quadratic yaw damping already
    // shows at 10 deg).  A depth order's first tick asks for its whole depth-rate set point,
    // so that step is small.
    // The shaper's rate limit makes this non-linear in the step: bisect (in log) for the
    // largest step that passes.
    predict(unit, ticks, &y, &peak);
    r.step = unit;
    if (peak > 1) {
      double lo = 1e-6 * unit, hi = unit;
      for (int it = 0; it < 40; ++it) {
        const double mid = std::sqrt(lo * hi);
        predict(mid, ticks, &y, &peak);
        (peak > 1 ? hi : lo) = mid;
      }
      r.step = lo;
    }
    predict(r.step, ticks, &y, &peak);
    r.linear = y;
    r.start_s = order_s;
    for (int k = 0; k <= ticks; ++k) r.t_s.push_back(k * dt);

    // The flights: with the order, and without it (the baseline, whose slow start transients
    // are taken out of the step's response).
    MissionSpec with = base, without = base;
    with.stop.max_time_s = without.stop.max_time_s = order_s + (ticks + 1.5) * dt;
    TimedSetPoints order = first;
    order.t_s = order_s;
    if (which == 0) order.set_points.depth_m += r.step;
    else order.set_points.heading_rad += r.step;
    with.schedule.push_back(order);
    const MissionResult a = RunMission(vehicle, gains, with), b = RunMission(vehicle, gains, without);
    if (!a.ok || !b.ok)
      throw std::runtime_error("step response: the mission failed: " + (a.ok ? b.message : a.message));
    auto at = [&](const MissionResult& m, double t) -> const MissionSample* {
      for (const MissionSample& s : m.samples)
        if (std::abs(s.t_s - t) < 0.25 * dt) return &s;
      return nullptr;
    };
    const double first_tick = (order_tick + 1) * dt;  // the first tick that sees the order
    for (int k = 0; k <= ticks; ++k) {
      const double t = first_tick + k * dt;  // the state the k-th tick with the order reads
      const MissionSample* sa = at(a, t);
      const MissionSample* sb = at(b, t);
      if (!sa || !sb) throw std::runtime_error(fmt::format("step response: no sample at {:.2f} s", t));
      double dv = 0;
      if (which == 0) {
        dv = sa->x(StateIndex::kDown) - sb->x(StateIndex::kDown);
      } else {
        const auto ea = EulerFromQuaternion<double>(sa->x(StateIndex::kQw), sa->x(StateIndex::kQx),
            sa->x(StateIndex::kQy), sa->x(StateIndex::kQz));
        const auto eb = EulerFromQuaternion<double>(sb->x(StateIndex::kQw), sb->x(StateIndex::kQx),
            sb->x(StateIndex::kQy), sb->x(StateIndex::kQz));
        dv = WrapAngle(ea(2) - eb(2));
      }
      r.nonlinear.push_back(dv - r.step);
    }
    r.fit_linear = FitSecondOrder(r.t_s, r.linear);
    r.fit_nonlinear = FitSecondOrder(r.t_s, r.nonlinear);
    for (int k = 0; k <= ticks; ++k) {
      r.overshoot_linear = std::max(r.overshoot_linear, r.linear[k] / r.step);
      r.overshoot_nonlinear = std::max(r.overshoot_nonlinear, r.nonlinear[k] / r.step);
      r.max_difference = std::max(r.max_difference, std::abs(r.nonlinear[k] - r.linear[k]) / r.step);
    }
    out.push_back(r);
  }
  return out;
}

GainDesign DesignGains(const Vehicle& vehicle, const ControllerGains& gains, const OperatingPoint& point,
    const DesignTargets& targets_in, const Environment& env) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  if (!targets_in.IsValid(&why)) throw std::invalid_argument("design: " + why);
  GainDesign out;
  out.targets = targets_in;
  const double u_over_l = point.stw_mps / vehicle.hull.length_m;
  for (int l = 0; l < kNumDesignLoops; ++l) {
    LoopTarget& t = out.targets.loops[l];
    if (std::isnan(t.natural_frequency_radps)) t.natural_frequency_radps = kDefaultWnPerUL[l] * u_over_l;
    if (std::isnan(t.damping_ratio)) t.damping_ratio = kDefaultZeta[l];
  }
  OperatingPoint p = point;
  p.min_damping = out.targets.min_damping;
  out.before = Linearise(vehicle, gains, p, env);
  const Linearisation& lin = out.before;

  LinearModel model;
  model.A0 = lin.A;
  model.D = ErrorRows(vehicle, gains, lin, env);
  model.G0 = gains.feedback;
  model.lin = &lin;
  for (int v = 0; v < kNumVirtualCommands; ++v) model.open_index.push_back(OpenLoopIndex(lin, v));

  Problem prob;
  prob.model = &model;
  prob.lin = &lin;
  prob.targets = out.targets;
  prob.controlled = Controlled(lin);
  for (int l = 0; l < kNumDesignLoops; ++l) {
    LoopResult r;
    r.loop = static_cast<DesignLoop>(l);
    r.target_wn_radps = out.targets.loops[l].natural_frequency_radps;
    r.target_zeta = out.targets.loops[l].damping_ratio;
    prob.coordinate[l] = CoordinateIndex(lin, kColumns[l].coordinate);
    for (int v = 0; v < kNumVirtualCommands; ++v)
      for (int ch : {kColumns[l].error, kColumns[l].rate})
        if (gains.feedback(v, ch) != 0 && model.open_index[v] >= 0) {
          GainChange g;
          g.command = v, g.channel = ch, g.before = gains.feedback(v, ch);
          prob.entries.push_back(g);
          r.changes.push_back(g);
        }
    r.designed = !r.changes.empty();
    prob.designed[l] = r.designed;
    if (!r.designed)
      r.note = fmt::format(
          "the control file closes no {0} loop ([G] has no {0} or {0}_rate entry on a plane "
          "row): give sign-correct starting gains to design it",
          DesignLoopName(r.loop));
    out.loops.push_back(r);
  }
  if (prob.entries.empty())
    throw std::invalid_argument(
        "design: the control file's [G] closes none of the heading, pitch and depth loops");

  const unsigned n = static_cast<unsigned>(prob.entries.size());
  std::vector<double> x(n, 0.0);
  out.cost_before = prob.Cost(x);
  nlopt::opt opt(nlopt::LN_SBPLX, n);
  opt.set_lower_bounds(std::vector<double>(n, -kLogBound));
  opt.set_upper_bounds(std::vector<double>(n, kLogBound));
  opt.set_initial_step(0.3);
  opt.set_ftol_rel(1e-5);
  opt.set_xtol_abs(1e-3);
  opt.set_maxeval(out.targets.max_evaluations);
  opt.set_min_objective(Objective, &prob);
  double f = out.cost_before;
  nlopt::result res = nlopt::FAILURE;
  try {
    res = opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    res = nlopt::SUCCESS;
  }
  out.converged = res != nlopt::MAXEVAL_REACHED && res != nlopt::MAXTIME_REACHED && res > 0;
  out.message =
      fmt::format("Sbplx {} after {} evaluations of the linear model", StopName(res), prob.evaluations);
  out.evaluations = prob.evaluations;
  out.cost_after = f;

  out.gains = gains;
  out.gains.feedback = prob.Gains(x);
  // Four significant digits, as written to control.yaml: the figures below are of these.
  for (const GainChange& g : prob.entries) {
    double& e = out.gains.feedback(g.command, g.channel);
    e = std::stod(fmt::format("{:.4g}", e));
  }
  for (LoopResult& r : out.loops)
    for (GainChange& g : r.changes) g.after = out.gains.feedback(g.command, g.channel);
  // The proposal checked by the exact linearisation and by the mission loop.
  out.after = Linearise(vehicle, out.gains, p, env);
  for (LoopResult& r : out.loops) {
    const int l = static_cast<int>(r.loop);
    if (prob.coordinate[l] < 0) continue;
    r.before = FitOf(out.before.A, prob.coordinate[l], out.targets.loops[l], lin.dt_s);
    r.after = FitOf(out.after.A, CoordinateIndex(out.after, kColumns[l].coordinate),
        out.targets.loops[l], out.after.dt_s);
  }
  for (const LoopMargins& m : out.after.margins) {
    const double gm = out.targets.min_gain_margin_db, pm = out.targets.min_phase_margin_deg;
    if (m.gain_margin_db < gm + 1)
      out.binding.push_back(fmt::format(
          "the {} loop's gain margin, {:.1f} dB (floor {:.0f})", m.name, m.gain_margin_db, gm));
    if (m.lower_gain_margin_db < gm + 1)
      out.binding.push_back(
          fmt::format("the {} loop's lower gain margin, {:.1f} dB (floor {:.0f}): the open loop is "
                      "unstable, so its gain may not fall further",
              m.name, m.lower_gain_margin_db, gm));
    if (m.phase_margin_deg < pm + 3)
      out.binding.push_back(fmt::format(
          "the {} loop's phase margin, {:.1f} deg (floor {:.0f})", m.name, m.phase_margin_deg, pm));
  }
  for (const Mode& m : out.after.modes)
    if (m.period_s > 0 && m.kind != ModeKind::kActuator && prob.controlled[static_cast<int>(m.kind)] &&
        m.damping_ratio < out.targets.min_damping + 0.03)
      out.binding.push_back(fmt::format("a {} mode's damping, {:.3f} (floor {:.2f})",
          ModeKindName(m.kind), m.damping_ratio, out.targets.min_damping));
  out.steps = StepResponses(vehicle, out.gains, out.after, env);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace simauv::design
