// NLopt back end: constant speed per piece, exact piece integrals, SLSQP, re-checked.
#include "optimize/nlopt_solver.h"

#include <ceres/jet.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>
#include <stdexcept>

#include "core/stop_request.h"
#include "core/units.h"
#include "optimize/constant_speed.h"

namespace simauv::optimize {

namespace {

constexpr double kGaussX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
    -0.1834346424956498, 0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double kGaussW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
    0.3626837833783620, 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

struct Piece {
  int segment = 0;
  double a_m = 0, b_m = 0;  // local extent (fixed segment)
  double fraction = 1;      // share of the free length (free segment)
  bool free = false;
  bool last_of_segment = false;
  double v_lo = 0, v_hi = 0;
  double hotel_W = 0;
};

// Time over [a, b] of a segment at V and its derivative dT/dV.
void PieceTime(const Segment& s, double V, double a, double b, double* T, double* dT) {
  auto at = [&](double x, double* f, double* df) {
    double along = 0, cross = 0;
    s.CurrentAt(x, &along, &cross);
    const double root = std::sqrt(V * V - cross * cross);
    const double w = along + root;
    *f = 1.0 / w;
    *df = -(V / root) / (w * w);
  };
  *T = 0;
  *dT = 0;
  if (s.ConstantCurrent()) {
    double f, df;
    at(a, &f, &df);
    *T = (b - a) * f;
    *dT = (b - a) * df;
    return;
  }
  std::vector<double> cuts = {a};
  for (double x : s.current_x_m)
    if (x > a && x < b) cuts.push_back(x);
  cuts.push_back(b);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double half = 0.5 * (cuts[k + 1] - cuts[k]), mid = 0.5 * (cuts[k + 1] + cuts[k]);
    for (int i = 0; i < 8; ++i) {
      double f, df;
      at(mid + half * kGaussX[i], &f, &df);
      *T += half * kGaussW[i] * f;
      *dT += half * kGaussW[i] * df;
    }
  }
}

enum class RowKind { kEnergy, kArriveBy, kArriveAfter, kTimeLimit };
struct Row {
  RowKind kind;
  int last_piece;  // the row's time is the sum up to and including this piece
  double bound;
};

struct Reduced {
  const PlanningProblem& plan;
  const SteadyModel& steady;
  std::vector<Piece> pieces;
  std::vector<Row> rows;
  int n = 0;  // variables
  int free_var = -1;
  double length_scale = 1, time_scale = 1, energy_scale = 1;
  int evaluations = 0;

  Reduced(const PlanningProblem& p, const SteadyModel& s) : plan(p), steady(s) {}

  // Per-piece time and energy and their partial derivatives at x.
  struct Eval {
    std::vector<double> T, E, dT_dv, dE_dv, dT_dx, dE_dx, P, n_rps, v;
    bool ok = true;
  };
  Eval Evaluate(const double* x) {
    ++evaluations;
    const Vehicle& veh = steady.vehicle();
    const std::size_t np = pieces.size();
    Eval e;
    e.T.resize(np), e.E.resize(np), e.dT_dv.resize(np), e.dE_dv.resize(np), e.dT_dx.resize(np),
        e.dE_dx.resize(np), e.P.resize(np), e.n_rps.resize(np), e.v.resize(np);
    for (std::size_t j = 0; j < np; ++j) {
      const Piece& pc = pieces[j];
      const Segment& s = plan.segments[pc.segment];
      const double V = x[j];
      const SteadyPoint sp = steady.At(V);
      if (!sp.ok) {
        e.ok = false;
        return e;
      }
      double T = 0, dT = 0, dTdx = 0;
      if (pc.free) {
        const double L = pc.fraction * x[free_var] * length_scale;
        PieceTime(s, V, 0.0, 1.0, &T, &dT);  // per metre (constant current)
        dTdx = T * pc.fraction * length_scale;
        T *= L;
        dT *= L;
      } else {
        PieceTime(s, V, pc.a_m, pc.b_m, &T, &dT);
      }
      const double P = sp.ElectricalPower(veh, pc.hotel_W);
      using J1 = ceres::Jet<double, 1>;
      const J1 g = plan.battery.Drain<J1>(J1(P, 0));
      e.v[j] = V;
      e.P[j] = P;
      e.n_rps[j] = sp.n_rps;
      e.T[j] = T;
      e.dT_dv[j] = dT;
      e.dT_dx[j] = dTdx;
      e.E[j] = g.a * T;
      e.dE_dv[j] = g.v[0] * sp.dpower_dstw * T + g.a * dT;
      e.dE_dx[j] = g.a * dTdx;
      if (!std::isfinite(e.E[j]) || !std::isfinite(e.dE_dv[j]) || !(T >= 0)) e.ok = false;
    }
    return e;
  }

  double Objective(const double* x, double* grad) {
    const Eval e = Evaluate(x);
    if (grad) std::fill(grad, grad + n, 0.0);
    if (!e.ok) return kInf;
    double f = 0;
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      switch (plan.goal) {
        case Goal::kMinEnergy:
          f += e.E[j] / energy_scale;
          if (grad) {
            grad[j] = e.dE_dv[j] / energy_scale;
            if (free_var >= 0) grad[free_var] += e.dE_dx[j] / energy_scale;
          }
          break;
        case Goal::kMinTime:
          f += e.T[j] / time_scale;
          if (grad) {
            grad[j] = e.dT_dv[j] / time_scale;
            if (free_var >= 0) grad[free_var] += e.dT_dx[j] / time_scale;
          }
          break;
        case Goal::kMaxRange:
          break;
      }
    }
    if (plan.goal == Goal::kMaxRange) {
      f = -x[free_var];
      if (grad) grad[free_var] = -1.0;
    }
    return f;
  }

  void Constraints(const double* x, double* c, double* grad) {
    const Eval e = Evaluate(x);
    const std::size_t m = rows.size();
    if (grad) std::fill(grad, grad + m * n, 0.0);  // NLopt does not zero it
    for (std::size_t r = 0; r < m; ++r) {
      const Row& row = rows[r];
      if (!e.ok) {
        c[r] = kInf;
        continue;
      }
      double sum = 0;
      double* g = grad ? grad + r * n : nullptr;
      const bool energy = row.kind == RowKind::kEnergy;
      const double scale = energy ? energy_scale : time_scale;
      const double sign = row.kind == RowKind::kArriveAfter ? -1.0 : 1.0;
      for (int j = 0; j <= row.last_piece; ++j) {
        sum += energy ? e.E[j] : e.T[j];
        if (g) {
          g[j] = sign * (energy ? e.dE_dv[j] : e.dT_dv[j]) / scale;
          if (free_var >= 0) g[free_var] += sign * (energy ? e.dE_dx[j] : e.dT_dx[j]) / scale;
        }
      }
      if (!energy) sum += plan.start_time_s;
      c[r] = sign * (sum - row.bound) / scale;
    }
  }
};

// At SIGINT / SIGTERM (core/stop_request.h) the next evaluation stops NLopt (forced_stop);
// the solve then throws Interrupted.
double ObjectiveThunk(unsigned, const double* x, double* grad, void* data) {
  if (StopSignal() != 0) throw nlopt::forced_stop();
  return static_cast<Reduced*>(data)->Objective(x, grad);
}
void ConstraintThunk(unsigned, double* c, unsigned, const double* x, double* grad, void* data) {
  static_cast<Reduced*>(data)->Constraints(x, c, grad);
}

const char* ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    case nlopt::FAILURE:
      return "FAILURE";
    case nlopt::INVALID_ARGS:
      return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "FORCED_STOP";
    default:
      return "unknown";
  }
}

}  // namespace

bool NloptSettings::IsValid(std::string* why) const {
  auto fail = [&](const char* t) {
    if (why) *why = t;
    return false;
  };
  if (pieces_per_segment < 1 || pieces_per_segment > 1000)
    return fail("nlopt: pieces per segment in [1, 1000]");
  if (!(xtol_rel > 0 && ftol_rel > 0)) return fail("nlopt: xtol_rel and ftol_rel must be > 0");
  if (maxeval < 1) return fail("nlopt: maxeval >= 1");
  if (!(constraint_tol > 0 && recheck_tol > 0)) return fail("nlopt: tolerances must be > 0");
  return true;
}

NloptSize ReducedNloptSize(const PlanningProblem& plan, const NloptSettings& settings) {
  // As SolveReducedNlopt counts its pieces and rows.
  NloptSize size;
  for (const Segment& s : plan.segments) {
    size.variables += s.free ? 1 : settings.pieces_per_segment;
    if (s.ends_leg) size.constraints += std::isfinite(s.arrive_by_s) + std::isfinite(s.arrive_after_s);
  }
  if (plan.HasFree()) ++size.variables;
  size.constraints += plan.energy_capped + std::isfinite(plan.time_limit_s);
  return size;
}

NloptOutcome SolveReducedNlopt(const PlanningProblem& plan, const SteadyModel& steady,
    const NloptSettings& settings, const CollocationGuess& guess) {
  std::string why;
  if (!settings.IsValid(&why)) throw std::invalid_argument(why);
  if (guess.stw_mps.size() != plan.segments.size())
    throw std::invalid_argument("nlopt: the guess needs one speed per segment");
  NloptOutcome out;
  SolverReport& rep = out.report;
  rep.solver = "nlopt";
  rep.scheme = "piecewise-constant";
  Reduced red(plan, steady);

  // Pieces and their speed bounds.
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& s = plan.segments[k];
    const int np = s.free ? 1 : settings.pieces_per_segment;
    const double top =
        steady.TopSpeed(s.stw_min_mps, s.stw_max_mps, s.hotel_W, plan.battery.power_ceiling_W);
    for (int i = 0; i < np; ++i) {
      Piece pc;
      pc.segment = static_cast<int>(k);
      pc.free = s.free;
      pc.fraction = 1.0 / np;
      pc.a_m = s.free ? 0 : s.length_m * i / np;
      pc.b_m = s.free ? 0 : s.length_m * (i + 1) / np;
      pc.last_of_segment = i + 1 == np;
      pc.hotel_W = s.hotel_W;
      pc.v_lo = plan.SpeedLowerBound(s, pc.a_m);
      if (!s.free) {
        pc.v_lo = std::max(pc.v_lo, plan.SpeedLowerBound(s, pc.b_m));
        for (double x : s.current_x_m)
          if (x > pc.a_m && x < pc.b_m) pc.v_lo = std::max(pc.v_lo, plan.SpeedLowerBound(s, x));
      }
      pc.v_hi = std::min(s.stw_max_mps, top);
      red.pieces.push_back(pc);
    }
  }
  const int np = static_cast<int>(red.pieces.size());
  red.n = np;
  if (plan.HasFree()) red.free_var = red.n++;
  rep.nodes = np;
  rep.variables = red.n;
  for (const Piece& pc : red.pieces)
    if (!(pc.v_hi >= pc.v_lo)) {
      out.message = "nlopt: a piece has no admissible speed (lower bound above the upper)";
      rep.status = "not run";
      return out;
    }

  // Scales from the guess.
  std::vector<double> x(red.n);
  for (int j = 0; j < np; ++j)
    x[j] = std::clamp(guess.stw_mps[red.pieces[j].segment], red.pieces[j].v_lo, red.pieces[j].v_hi);
  double free_upper = kInf;
  for (const Segment& s : plan.segments)
    if (s.free) free_upper = std::min(free_upper, s.length_m);
  if (red.free_var >= 0) {
    red.length_scale = std::max(1.0, guess.free_length_m);
    x[red.free_var] = 1.0;
  }
  {
    const Reduced::Eval e = red.Evaluate(x.data());
    double T = 0, E = 0;
    for (int j = 0; j < np; ++j) T += e.T[j], E += e.E[j];
    red.time_scale = std::max(1.0, T);
    red.energy_scale = std::max({1.0, E, plan.energy_capped ? plan.battery.budget_J : 0.0});
  }

  // Rows.
  if (plan.energy_capped) red.rows.push_back({RowKind::kEnergy, np - 1, plan.battery.budget_J});
  for (int j = 0; j < np; ++j) {
    const Piece& pc = red.pieces[j];
    const Segment& s = plan.segments[pc.segment];
    if (!pc.last_of_segment || !s.ends_leg) continue;
    if (std::isfinite(s.arrive_by_s)) red.rows.push_back({RowKind::kArriveBy, j, s.arrive_by_s});
    if (std::isfinite(s.arrive_after_s))
      red.rows.push_back({RowKind::kArriveAfter, j, s.arrive_after_s});
  }
  if (std::isfinite(plan.time_limit_s))
    red.rows.push_back({RowKind::kTimeLimit, np - 1, plan.time_limit_s});
  rep.constraints = static_cast<int>(red.rows.size());

  std::vector<double> lo(red.n), hi(red.n);
  for (int j = 0; j < np; ++j) lo[j] = red.pieces[j].v_lo, hi[j] = red.pieces[j].v_hi;
  if (red.free_var >= 0) {
    lo[red.free_var] = 0;
    hi[red.free_var] = std::isfinite(free_upper) ? free_upper / red.length_scale : HUGE_VAL;
  }

  nlopt::opt opt(nlopt::LD_SLSQP, red.n);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(ObjectiveThunk, &red);
  if (!red.rows.empty())
    opt.add_inequality_mconstraint(
        ConstraintThunk, &red, std::vector<double>(red.rows.size(), settings.constraint_tol));
  opt.set_xtol_rel(settings.xtol_rel);
  opt.set_ftol_rel(settings.ftol_rel);
  opt.set_maxeval(settings.maxeval);

  double f = 0;
  nlopt::result result = nlopt::FAILURE;
  bool roundoff = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    result = opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    // 2.7.1 throws after x has been overwritten with the last iterate: keep it, re-check.
    roundoff = true;
    result = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    result = nlopt::FORCED_STOP;
  } catch (const std::runtime_error&) {
    result = nlopt::FAILURE;
  }
  ThrowIfStopRequested();
  rep.solve_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.status = ResultName(result);
  rep.evaluations = red.evaluations;
  rep.iterations = opt.get_numevals();
  for (double& xi : x) xi = std::isfinite(xi) ? xi : 0.0;

  // Re-check every bound and constraint: SLSQP can report success with a violated one.
  double worst = 0;
  for (int i = 0; i < red.n; ++i) worst = std::max({worst, lo[i] - x[i], x[i] - hi[i]});
  std::vector<double> c(red.rows.size());
  if (!red.rows.empty()) red.Constraints(x.data(), c.data(), nullptr);
  for (double ci : c) worst = std::max(worst, ci);
  rep.max_constraint_violation = worst;
  rep.objective = red.Objective(x.data(), nullptr);
  const bool converged = result == nlopt::SUCCESS || result == nlopt::FTOL_REACHED ||
                         result == nlopt::XTOL_REACHED || result == nlopt::STOPVAL_REACHED;
  if (!(worst <= settings.recheck_tol)) {
    out.status = PlanStatus::kSolverFailure;
    out.message = std::string("NLopt ") + ResultName(result) + " but a constraint is violated by " +
                  std::to_string(worst) + " (scaled) on re-check";
  } else if (converged) {
    out.status = PlanStatus::kOptimal;
    out.message = std::string("NLopt SLSQP: ") + ResultName(result) + ", constraints re-checked";
  } else if (roundoff) {
    out.status = PlanStatus::kAcceptable;
    out.message =
        "NLopt SLSQP: roundoff-limited; the last iterate satisfies every constraint on re-check";
  } else {
    out.status = PlanStatus::kSolverFailure;
    out.message = std::string("NLopt SLSQP stopped: ") + ResultName(result);
  }

  // The schedule: two rows per piece (and the profile points inside), speed constant.
  const Reduced::Eval e = red.Evaluate(x.data());
  if (!e.ok) {
    out.status = PlanStatus::kSolverFailure;
    out.message = "NLopt's final iterate is outside the model's domain";
    return out;
  }
  out.piece_stw_mps.assign(x.begin(), x.begin() + np);
  out.free_length_m = red.free_var >= 0 ? x[red.free_var] * red.length_scale : 0.0;
  Schedule& sch = out.schedule;
  sch.interpolation = ControlInterpolation::kPiecewiseConstant;
  sch.start_distance_m = plan.start_distance_m;
  double s0 = plan.start_distance_m, t = plan.start_time_s, energy = 0, electrical = 0;
  for (int j = 0; j < np; ++j) {
    const Piece& pc = red.pieces[j];
    const Segment& seg = plan.segments[pc.segment];
    const double a = pc.free ? 0.0 : pc.a_m;
    const double b = pc.free ? pc.fraction * out.free_length_m : pc.b_m;
    std::vector<double> xs = {a};
    if (!pc.free)
      for (double xp : seg.current_x_m)
        if (xp > a && xp < b) xs.push_back(xp);
    xs.push_back(b);
    const double drain = plan.battery.Drain(e.P[j]);
    const double seg_start = s0 - a;  // route distance of the segment's local 0
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (i > 0) {
        double dt = 0, dummy = 0;
        if (pc.free) {
          PieceTime(seg, e.v[j], 0.0, 1.0, &dt, &dummy);
          dt *= xs[i] - xs[i - 1];
        } else {
          PieceTime(seg, e.v[j], xs[i - 1], xs[i], &dt, &dummy);
        }
        t += dt;
        energy += drain * dt;
        electrical += e.P[j] * dt;
      }
      ScheduleNode n;
      n.distance_m = seg_start + xs[i];
      n.time_s = t;
      n.leg = seg.leg;
      n.segment = pc.segment;
      n.outbound = seg.outbound;
      n.stw_mps = e.v[j];
      seg.CurrentAt(xs[i], &n.current_along_mps, &n.current_cross_mps);
      n.sog_mps = GroundSpeed<double>(e.v[j], n.current_along_mps, n.current_cross_mps);
      n.rpm = RpmFromRps(e.n_rps[j]);
      n.power_W = e.P[j];
      n.energy_J = energy;
      n.electrical_energy_J = electrical;
      n.soc = plan.battery.Soc(energy);
      n.depth_m = seg.depth_m;
      n.heading_rad = seg.heading_rad;
      n.payload_kg = seg.payload_kg;
      n.hotel_W = seg.hotel_W;
      sch.nodes.push_back(n);
    }
    s0 = seg_start + b;
  }
  const ScheduleNode& end = sch.nodes.back();
  sch.end_distance_m = end.distance_m;
  sch.range_m = end.distance_m - plan.start_distance_m;
  sch.energy_J = end.energy_J;
  sch.electrical_energy_J = end.electrical_energy_J;
  sch.duration_s = end.time_s - plan.start_time_s;
  sch.budget_J = plan.battery.budget_J;
  sch.final_soc = end.soc;
  return out;
}

}  // namespace simauv::optimize
