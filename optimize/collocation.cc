// Direct collocation over distance: layout, bounds, Jet Jacobian blocks, exact Hessian blocks.
#include "optimize/collocation.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"
#include "optimize/second_order.h"
#include "optimize/steady_point.h"

namespace simauv::optimize {

namespace {

using Jet2 = ceres::Jet<double, 2>;
using SO2 = SecondOrder<2>;

constexpr double kNScaledMin = 0.01;  // lowest propeller speed, fraction of the top (never 0)

// One collocation point: a node (with states) or a Hermite-Simpson midpoint.
struct Point {
  int segment = 0;
  double fraction = 0;  // position within the segment, 0..1
  int iv = 0, in = 0, ip = 0;
  int it = -1, ie = -1;  // states: nodes only
  bool midpoint = false;
  double hotel_W = 0;
  double v_lo = 0, v_hi = 0;
  double along = 0, cross = 0;
  int row0 = 0;   // first point row
  int nrows = 2;  // 2, or kPointRows with the motor-limit rows
};

struct Interval {
  int a = 0, b = 0, m = -1;  // point indices: nodes and midpoint
  int segment = 0;
  IntervalData data;
  int vars[11] = {};
  int nvars = 0;
};

template <int K>
bool IntervalValuesK(const IntervalData& d, const double* zv, double* out) {
  IntervalDefects<double>(d, zv, out);
  return std::isfinite(out[0]) && std::isfinite(out[1]);
}

template <int K>
bool IntervalJacobianK(const IntervalData& d, const double* zv, double* jac) {
  using J = ceres::Jet<double, K>;
  J z[K];
  for (int i = 0; i < K; ++i) z[i] = J(zv[i], i);
  J out[2];
  IntervalDefects<J>(d, z, out);
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < K; ++i) {
      jac[r * K + i] = out[r].v[i];
      if (!std::isfinite(jac[r * K + i])) return false;
    }
  return true;
}

// Lambda-weighted Hessian of the interval's two defects, full K x K, row-major into hess.
template <int K>
bool IntervalHessianK(const IntervalData& d, const double* zv, double l0, double l1, double* hess) {
  using S = SecondOrder<K>;
  S z[K];
  for (int i = 0; i < K; ++i) z[i] = S::Variable(zv[i], i);
  S out[2];
  IntervalDefects<S>(d, z, out);
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) {
      hess[i * K + j] = l0 * out[0].h(i, j) + l1 * out[1].h(i, j);
      if (!std::isfinite(hess[i * K + j])) return false;
    }
  return true;
}

// Runtime K (8 to 11) to the templates.
template <template <int> class F, typename... Args>
bool DispatchK(int k, Args&&... args) {
  switch (k) {
    case 8:
      return F<8>::Run(args...);
    case 9:
      return F<9>::Run(args...);
    case 10:
      return F<10>::Run(args...);
    case 11:
      return F<11>::Run(args...);
  }
  return false;
}
template <int K>
struct ValuesOp {
  static bool Run(const IntervalData& d, const double* z, double* out) {
    return IntervalValuesK<K>(d, z, out);
  }
};
template <int K>
struct JacobianOp {
  static bool Run(const IntervalData& d, const double* z, double* out) {
    return IntervalJacobianK<K>(d, z, out);
  }
};
template <int K>
struct HessianOp {
  static bool Run(const IntervalData& d, const double* z, double l0, double l1, double* out) {
    return IntervalHessianK<K>(d, z, l0, l1, out);
  }
};

// The nonlinear local variables of an interval (its Hessian block): V, P at both nodes,
// the midpoint's V, P and the free length.
int NonlinearLocals(const Interval& q, int* locals) {
  int n = 0;
  for (int i : {2, 3, 6, 7}) locals[n++] = i;
  for (int i = 8; i < q.nvars; ++i) locals[n++] = i;
  return n;
}

}  // namespace

bool CollocationOptions::IsValid(std::string* why) const {
  if (nodes < 3 || nodes > 1000000) {
    if (why) *why = "nodes must be in [3, 1000000]";
    return false;
  }
  return true;
}

const char* SchemeName(Scheme scheme) {
  return scheme == Scheme::kTrapezoidal ? "trapezoidal" : "hermite-simpson";
}

struct CollocationProblem::Impl {
  const PlanningProblem& plan;
  CollocationOptions options;
  MotorLimits motor;
  PointScales point_scales;
  std::shared_ptr<const SteadyPerformance> table;
  double distribution_efficiency = 1;
  std::vector<Point> points;
  std::vector<Interval> intervals;
  std::vector<std::pair<int, int>> links;  // (last node of k, first node of k+1)
  std::vector<int> segment_first_point, segment_last_point, segment_intervals;
  std::vector<double> segment_length;  // fixed lengths (guess for the free one)
  int free_var = -1;
  double free_scale = 1, free_hi = kInf;
  int n_vars = 0;
  int interval_row0 = 0, link_row0 = 0, n_rows = 0;
  double time_scale = 1, energy_scale = 1;
  int last_node = 0;
  std::vector<double> x0;

  Impl(const PlanningProblem& p, const CollocationOptions& o) : plan(p), options(o) {}

  double SegmentLength(int k, const double* x) const {
    const Segment& s = plan.segments[k];
    return s.free ? x[free_var] * free_scale : s.length_m;
  }

  // The current and the speed bounds of a point.
  void SetPointConditions(Point* pt) const {
    const Segment& s = plan.segments[pt->segment];
    const double x_local = s.free ? 0.0 : pt->fraction * s.length_m;
    s.CurrentAt(x_local, &pt->along, &pt->cross);
    pt->v_lo = plan.SpeedLowerBound(s, x_local);
    pt->v_hi = s.stw_max_mps;
  }

  bool PointValues(const Point& pt, const double* x, double* g) const {
    double rows[kPointRows];
    PointRows<double>(
        *table, distribution_efficiency, motor, point_scales, pt.hotel_W, x[pt.iv], x[pt.in], rows);
    rows[1] -= x[pt.ip];
    for (int i = 0; i < pt.nrows; ++i) {
      if (!std::isfinite(rows[i])) return false;
      g[pt.row0 + i] = rows[i];
    }
    return true;
  }

  void LocalVector(const Interval& q, const double* x, double* z) const {
    for (int i = 0; i < q.nvars; ++i) z[i] = x[q.vars[i]];
  }
};

CollocationProblem::CollocationProblem(
    const PlanningProblem& plan, const CollocationOptions& options, const CollocationGuess& guess)
    : impl_(std::make_unique<Impl>(plan, options)) {
  Impl& m = *impl_;
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("collocation options: " + why);
  if (plan.vehicle == nullptr || plan.segments.empty())
    throw std::invalid_argument("collocation: the plan has no vehicle or no segments");
  const int S = static_cast<int>(plan.segments.size());
  if (static_cast<int>(guess.stw_mps.size()) != S)
    throw std::invalid_argument("collocation: the guess needs one speed per segment");
  if (plan.goal == Goal::kMaxRange && !plan.HasFree())
    throw std::invalid_argument("collocation: a max_range plan needs a free segment");
  const Vehicle& v = *plan.vehicle;
  m.motor = MotorLimits::Of(v.propulsion);
  m.table = plan.performance ? plan.performance : SteadyModel(v, plan.env).shared_table();
  m.distribution_efficiency = v.power.distribution_efficiency;
  const SteadyModel steady(m.table);
  const double n_top = RpsFromRpm(v.propulsion.motor_speed_max_rpm / v.propulsion.gear_ratio);

  // Free length: the guess, within its bounds.
  double free_upper = kInf;
  for (const Segment& s : plan.segments)
    if (s.free) free_upper = std::min(free_upper, s.length_m);
  double free_guess =
      std::clamp(guess.free_length_m, 1.0, std::isfinite(free_upper) ? free_upper : 1e12);

  // Intervals per segment, shared out by length.
  double total = 0;
  for (int k = 0; k < S; ++k) {
    const Segment& s = plan.segments[k];
    m.segment_length.push_back(s.free ? free_guess : s.length_m);
    total += m.segment_length.back();
  }
  const int target = std::max(2 * S, options.nodes - S);
  const bool hs = options.scheme == Scheme::kHermiteSimpson;

  // Layout: per node [t E V n P], after each node but the last a midpoint [V n P] (H-S).
  int nv = 0;
  for (int k = 0; k < S; ++k) {
    const Segment& s = plan.segments[k];
    const int mk_wanted =
        std::max(2, static_cast<int>(std::lround(target * m.segment_length[k] / total)));
    // Node positions (fractions of the segment): a current profile's breakpoints are nodes,
    // so no interval straddles a kink of the current; intervals shared out by piece length.
    std::vector<double> cuts = {0.0};
    if (!s.free)
      for (double x : s.current_x_m)
        if (x > 1e-9 * s.length_m && x < s.length_m * (1 - 1e-9)) cuts.push_back(x / s.length_m);
    cuts.push_back(1.0);
    std::vector<double> fractions = {0.0};
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const int mc = std::max(1, static_cast<int>(std::lround(mk_wanted * (cuts[c + 1] - cuts[c]))));
      for (int j = 1; j <= mc; ++j) fractions.push_back(cuts[c] + (cuts[c + 1] - cuts[c]) * j / mc);
    }
    const int mk = static_cast<int>(fractions.size()) - 1;
    m.segment_intervals.push_back(mk);
    m.segment_first_point.push_back(static_cast<int>(m.points.size()));
    for (int j = 0; j <= mk; ++j) {
      Point node;
      node.segment = k;
      node.fraction = fractions[j];
      node.it = nv++;
      node.ie = nv++;
      node.iv = nv++;
      node.in = nv++;
      node.ip = nv++;
      node.hotel_W = s.hotel_W;
      m.SetPointConditions(&node);
      m.points.push_back(node);
      if (hs && j < mk) {
        Point mid;
        mid.segment = k;
        mid.fraction = 0.5 * (fractions[j] + fractions[j + 1]);
        mid.midpoint = true;
        mid.iv = nv++;
        mid.in = nv++;
        mid.ip = nv++;
        mid.hotel_W = s.hotel_W;
        m.SetPointConditions(&mid);
        m.points.push_back(mid);
      }
    }
    m.segment_last_point.push_back(static_cast<int>(m.points.size()) - 1);
  }
  if (plan.HasFree()) m.free_var = nv++;
  m.n_vars = nv;
  m.last_node = m.segment_last_point.back();

  // Motor limits: a speed bound where the torque margin is monotone in V, else the rows.
  {
    double v_min = kInf, v_max = 0;
    for (const Point& pt : m.points) v_min = std::min(v_min, pt.v_lo), v_max = std::max(v_max, pt.v_hi);
    int changes = 0;
    bool prev_ok = true, monotone = true;
    for (int i = 0; i <= 64; ++i) {
      const SteadyPoint sp = steady.At(v_min + (v_max - v_min) * i / 64.0);
      const bool ok = sp.ok && sp.within_motor_limits;
      if (ok != prev_ok) ++changes;
      if (ok && !prev_ok) monotone = false;
      prev_ok = ok;
    }
    const bool rows = options.motor_limit == MotorLimit::kRows || !monotone || changes > 1;
    const double v_top = rows ? kInf : steady.TopSpeed(v_min, v_max, 0.0, kInf);
    int row = 0;
    for (Point& pt : m.points) {
      pt.v_hi = std::min(pt.v_hi, v_top);
      pt.nrows = rows ? kPointRows : 2;
      pt.row0 = row;
      row += pt.nrows;
    }
    m.interval_row0 = row;
  }

  // Guess values in physical units, then the scales.
  struct GuessPoint {
    double V, n, P, ft, fe, fp;
  };
  std::vector<GuessPoint> gp(m.points.size());
  double p_max = 1.0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Point& pt = m.points[i];
    const double V = std::clamp(guess.stw_mps[pt.segment], pt.v_lo, pt.v_hi);
    const SteadyPoint sp = steady.At(V);
    if (!sp.ok) throw std::invalid_argument("collocation: the steady balance failed at the guess speed");
    const double P = sp.ElectricalPower(v, pt.hotel_W);
    const double w = GroundSpeed<double>(V, pt.along, pt.cross);
    gp[i] = {V, std::clamp(sp.n_rps, kNScaledMin * n_top, n_top), P, 1.0 / w,
        plan.battery.Drain<double>(P) / w, P / w};
    p_max = std::max(p_max, P);
  }
  // Guess time and energy by the scheme's own rule.
  std::vector<double> t_guess(m.points.size(), 0.0), e_guess(m.points.size(), 0.0);
  double t_acc = 0, e_acc = 0;
  for (int k = 0; k < S; ++k) {
    int i = m.segment_first_point[k];
    t_guess[i] = t_acc;
    e_guess[i] = e_acc;
    while (i < m.segment_last_point[k]) {
      const int mid = hs ? i + 1 : -1;
      const int next = hs ? i + 2 : i + 1;
      const double h = (m.points[next].fraction - m.points[i].fraction) * m.segment_length[k];
      if (hs) {
        t_acc += h * (gp[i].ft + 4 * gp[mid].ft + gp[next].ft) / 6;
        e_acc += h * (gp[i].fe + 4 * gp[mid].fe + gp[next].fe) / 6;
      } else {
        t_acc += h * (gp[i].ft + gp[next].ft) / 2;
        e_acc += h * (gp[i].fe + gp[next].fe) / 2;
      }
      t_guess[next] = t_acc;
      e_guess[next] = e_acc;
      i = next;
    }
  }
  m.time_scale = std::max(1.0, t_acc);
  m.energy_scale = std::max({1.0, e_acc, plan.energy_capped ? plan.battery.budget_J : 0.0});
  m.point_scales.stw_mps = 1.0;
  m.point_scales.n_rps = n_top;
  m.point_scales.power_W = p_max;
  if (m.free_var >= 0) {
    m.free_scale = free_guess;
    m.free_hi = free_upper / free_guess;
  }

  // Intervals.
  const int total_intervals = [&] {
    int sum = 0;
    for (int mk : m.segment_intervals) sum += mk;
    return sum;
  }();
  for (int k = 0; k < S; ++k) {
    const Segment& s = plan.segments[k];
    int i = m.segment_first_point[k];
    while (i < m.segment_last_point[k]) {
      Interval q;
      q.segment = k;
      q.a = i;
      q.m = hs ? i + 1 : -1;
      q.b = hs ? i + 2 : i + 1;
      IntervalData& d = q.data;
      d.scheme = options.scheme;
      d.free = s.free;
      const Point& pa = m.points[q.a];
      const Point& pb = m.points[q.b];
      d.h_m = s.free ? 0.0 : (pb.fraction - pa.fraction) * s.length_m;
      d.h_per_free = s.free ? (pb.fraction - pa.fraction) * m.free_scale : 0.0;
      d.along_mps[0] = pa.along;
      d.cross_mps[0] = pa.cross;
      d.along_mps[2] = pb.along;
      d.cross_mps[2] = pb.cross;
      if (hs) {
        d.along_mps[1] = m.points[q.m].along;
        d.cross_mps[1] = m.points[q.m].cross;
      } else {
        s.CurrentAt(s.free ? 0.0 : 0.5 * (pa.fraction + pb.fraction) * s.length_m, &d.along_mps[1],
            &d.cross_mps[1]);
      }
      d.speed_scale = m.point_scales.stw_mps;
      d.power_scale = m.point_scales.power_W;
      d.time_scale = m.time_scale;
      d.energy_scale = m.energy_scale;
      d.row_scale = total_intervals;
      d.battery = &plan.battery;
      int* z = q.vars;
      int n = 0;
      z[n++] = pa.it;
      z[n++] = pa.ie;
      z[n++] = pa.iv;
      z[n++] = pa.ip;
      z[n++] = pb.it;
      z[n++] = pb.ie;
      z[n++] = pb.iv;
      z[n++] = pb.ip;
      if (hs) {
        z[n++] = m.points[q.m].iv;
        z[n++] = m.points[q.m].ip;
      }
      if (s.free) z[n++] = m.free_var;
      q.nvars = n;
      m.intervals.push_back(q);
      i = q.b;
    }
  }
  for (int k = 0; k + 1 < S; ++k)
    m.links.emplace_back(m.segment_last_point[k], m.segment_first_point[k + 1]);
  m.link_row0 = m.interval_row0 + kIntervalRows * static_cast<int>(m.intervals.size());
  m.n_rows = m.link_row0 + 2 * static_cast<int>(m.links.size());

  // The initial point in scaled units.
  m.x0.assign(m.n_vars, 0.0);
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Point& pt = m.points[i];
    m.x0[pt.iv] = gp[i].V / m.point_scales.stw_mps;
    m.x0[pt.in] = gp[i].n / m.point_scales.n_rps;
    m.x0[pt.ip] = gp[i].P / m.point_scales.power_W;
    if (pt.it >= 0) {
      m.x0[pt.it] = t_guess[i] / m.time_scale;
      m.x0[pt.ie] = e_guess[i] / m.energy_scale;
    }
  }
  if (m.free_var >= 0) m.x0[m.free_var] = 1.0;
}

CollocationProblem::~CollocationProblem() = default;

int CollocationProblem::NumVariables() const { return impl_->n_vars; }
int CollocationProblem::NumConstraints() const { return impl_->n_rows; }
int CollocationProblem::NumIntervals() const { return static_cast<int>(impl_->intervals.size()); }
int CollocationProblem::NumMotorLimitPoints() const {
  int n = 0;
  for (const Point& pt : impl_->points) n += pt.nrows > 2 ? 1 : 0;
  return n;
}
int CollocationProblem::NumNodes() const {
  return NumIntervals() + static_cast<int>(impl_->plan.segments.size());
}
const PlanningProblem& CollocationProblem::plan() const { return impl_->plan; }
const CollocationOptions& CollocationProblem::options() const { return impl_->options; }

void CollocationProblem::Bounds(double* x_lo, double* x_hi, double* g_lo, double* g_hi) const {
  const Impl& m = *impl_;
  const PlanningProblem& plan = m.plan;
  const double ceiling = plan.battery.power_ceiling_W / m.point_scales.power_W;
  const double e_hi = plan.energy_capped ? std::max(0.0, plan.battery.budget_J) / m.energy_scale : kInf;
  for (const Point& pt : m.points) {
    x_lo[pt.iv] = pt.v_lo / m.point_scales.stw_mps;
    x_hi[pt.iv] = pt.v_hi / m.point_scales.stw_mps;
    x_lo[pt.in] = kNScaledMin;
    x_hi[pt.in] = 1.0;
    x_lo[pt.ip] = 0.0;
    x_hi[pt.ip] = ceiling;
    // t and E increase along the route by their dynamics, so only the start, the leg-end
    // windows and the end carry bounds (bounds near small early values would make Ipopt's
    // initial bound push break the defects).
    if (pt.it >= 0) {
      x_lo[pt.it] = x_lo[pt.ie] = -kInf;
      x_hi[pt.it] = x_hi[pt.ie] = kInf;
    }
  }
  const Point& first = m.points.front();
  x_lo[first.it] = x_hi[first.it] = 0.0;
  x_lo[first.ie] = x_hi[first.ie] = 0.0;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& s = plan.segments[k];
    if (!s.ends_leg) continue;
    const Point& end = m.points[m.segment_last_point[k]];
    x_lo[end.it] = std::max(x_lo[end.it], (s.arrive_after_s - plan.start_time_s) / m.time_scale);
    x_hi[end.it] = std::min(x_hi[end.it], (s.arrive_by_s - plan.start_time_s) / m.time_scale);
  }
  const Point& last = m.points[m.last_node];
  x_hi[last.it] = std::min(x_hi[last.it], (plan.time_limit_s - plan.start_time_s) / m.time_scale);
  x_hi[last.ie] = e_hi;
  if (m.free_var >= 0) {
    x_lo[m.free_var] = 0.0;
    x_hi[m.free_var] = m.free_hi;
  }
  for (const Point& pt : m.points) {
    double lo[kPointRows], hi[kPointRows];
    PointRowBounds(lo, hi);
    std::copy(lo, lo + pt.nrows, g_lo + pt.row0);
    std::copy(hi, hi + pt.nrows, g_hi + pt.row0);
  }
  for (int r = m.interval_row0; r < m.n_rows; ++r) g_lo[r] = g_hi[r] = 0.0;
}

void CollocationProblem::InitialPoint(double* x) const {
  std::copy(impl_->x0.begin(), impl_->x0.end(), x);
}

bool CollocationProblem::Objective(const double* x, double* f) const {
  const Impl& m = *impl_;
  const Point& last = m.points[m.last_node];
  switch (m.plan.goal) {
    case Goal::kMinEnergy:
      *f = x[last.ie];
      break;
    case Goal::kMinTime:
      *f = x[last.it];
      break;
    case Goal::kMaxRange:
      *f = -x[m.free_var];
      break;
  }
  return std::isfinite(*f);
}

bool CollocationProblem::ObjectiveGradient(const double*, double* grad) const {
  const Impl& m = *impl_;
  std::fill(grad, grad + m.n_vars, 0.0);
  const Point& last = m.points[m.last_node];
  switch (m.plan.goal) {
    case Goal::kMinEnergy:
      grad[last.ie] = 1.0;
      break;
    case Goal::kMinTime:
      grad[last.it] = 1.0;
      break;
    case Goal::kMaxRange:
      grad[m.free_var] = -1.0;
      break;
  }
  return true;
}

bool CollocationProblem::Constraints(const double* x, double* g) const {
  const Impl& m = *impl_;
  for (const Point& pt : m.points)
    if (!m.PointValues(pt, x, g)) return false;
  double z[11];
  for (std::size_t q = 0; q < m.intervals.size(); ++q) {
    const Interval& iv = m.intervals[q];
    m.LocalVector(iv, x, z);
    if (!DispatchK<ValuesOp>(iv.nvars, iv.data, z, g + m.interval_row0 + kIntervalRows * q))
      return false;
  }
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const Point& a = m.points[m.links[l].first];
    const Point& b = m.points[m.links[l].second];
    g[m.link_row0 + 2 * l] = x[b.it] - x[a.it];
    g[m.link_row0 + 2 * l + 1] = x[b.ie] - x[a.ie];
  }
  return true;
}

int CollocationProblem::JacobianNonzeros() const {
  const Impl& m = *impl_;
  int n = 4 * static_cast<int>(m.links.size());
  for (const Point& pt : m.points) n += 2 * pt.nrows + 1;
  for (const Interval& q : m.intervals) n += kIntervalRows * q.nvars;
  return n;
}

void CollocationProblem::JacobianStructure(int* rows, int* cols) const {
  const Impl& m = *impl_;
  int e = 0;
  for (const Point& pt : m.points) {
    const int r0 = pt.row0;
    for (int i = 0; i < pt.nrows; ++i) {
      rows[e] = r0 + i, cols[e++] = pt.iv;
      rows[e] = r0 + i, cols[e++] = pt.in;
    }
    rows[e] = r0 + 1, cols[e++] = pt.ip;
  }
  for (std::size_t q = 0; q < m.intervals.size(); ++q) {
    const Interval& iv = m.intervals[q];
    for (int r = 0; r < kIntervalRows; ++r)
      for (int i = 0; i < iv.nvars; ++i)
        rows[e] = m.interval_row0 + kIntervalRows * static_cast<int>(q) + r, cols[e++] = iv.vars[i];
  }
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const Point& a = m.points[m.links[l].first];
    const Point& b = m.points[m.links[l].second];
    const int r = m.link_row0 + 2 * static_cast<int>(l);
    rows[e] = r, cols[e++] = b.it;
    rows[e] = r, cols[e++] = a.it;
    rows[e] = r + 1, cols[e++] = b.ie;
    rows[e] = r + 1, cols[e++] = a.ie;
  }
}

bool CollocationProblem::JacobianValues(const double* x, double* values) const {
  const Impl& m = *impl_;
  int e = 0;
  Jet2 rows[kPointRows];
  for (const Point& pt : m.points) {
    PointRows<Jet2>(*m.table, m.distribution_efficiency, m.motor, m.point_scales, pt.hotel_W,
        Jet2(x[pt.iv], 0), Jet2(x[pt.in], 1), rows);
    for (int i = 0; i < pt.nrows; ++i) {
      values[e++] = rows[i].v[0];
      values[e++] = rows[i].v[1];
    }
    values[e++] = -1.0;
  }
  double z[11], jac[22];
  for (const Interval& iv : m.intervals) {
    m.LocalVector(iv, x, z);
    if (!DispatchK<JacobianOp>(iv.nvars, iv.data, z, jac)) return false;
    for (int r = 0; r < kIntervalRows; ++r)
      for (int i = 0; i < iv.nvars; ++i) values[e++] = jac[r * iv.nvars + i];
  }
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    values[e++] = 1.0;
    values[e++] = -1.0;
    values[e++] = 1.0;
    values[e++] = -1.0;
  }
  for (int i = 0; i < e; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

int CollocationProblem::HessianNonzeros() const {
  const Impl& m = *impl_;
  int n = 3 * static_cast<int>(m.points.size());
  int locals[11];
  for (const Interval& q : m.intervals) {
    const int k = NonlinearLocals(q, locals);
    n += k * (k + 1) / 2;
  }
  return n;
}

void CollocationProblem::HessianStructure(int* rows, int* cols) const {
  const Impl& m = *impl_;
  int e = 0;
  for (const Point& pt : m.points) {
    rows[e] = pt.iv, cols[e++] = pt.iv;
    rows[e] = std::max(pt.iv, pt.in), cols[e++] = std::min(pt.iv, pt.in);
    rows[e] = pt.in, cols[e++] = pt.in;
  }
  int locals[11];
  for (const Interval& q : m.intervals) {
    const int k = NonlinearLocals(q, locals);
    for (int a = 0; a < k; ++a)
      for (int b = 0; b <= a; ++b) {
        const int i = q.vars[locals[a]], j = q.vars[locals[b]];
        rows[e] = std::max(i, j), cols[e++] = std::min(i, j);
      }
  }
}

bool CollocationProblem::HessianValues(
    const double* x, double, const double* lambda, double* values) const {
  const Impl& m = *impl_;
  int e = 0;
  SO2 rows[kPointRows];
  for (std::size_t p = 0; p < m.points.size(); ++p) {
    const Point& pt = m.points[p];
    PointRows<SO2>(*m.table, m.distribution_efficiency, m.motor, m.point_scales, pt.hotel_W,
        SO2::Variable(x[pt.iv], 0), SO2::Variable(x[pt.in], 1), rows);
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
    for (int i = 0; i < pt.nrows; ++i) H += lambda[pt.row0 + i] * rows[i].h;
    values[e++] = H(0, 0);
    values[e++] = H(1, 0);
    values[e++] = H(1, 1);
  }
  double z[11], hess[121];
  int locals[11];
  for (std::size_t q = 0; q < m.intervals.size(); ++q) {
    const Interval& iv = m.intervals[q];
    m.LocalVector(iv, x, z);
    const double l0 = lambda[m.interval_row0 + kIntervalRows * q];
    const double l1 = lambda[m.interval_row0 + kIntervalRows * q + 1];
    if (!DispatchK<HessianOp>(iv.nvars, iv.data, z, l0, l1, hess)) return false;
    const int k = NonlinearLocals(iv, locals);
    for (int a = 0; a < k; ++a)
      for (int b = 0; b <= a; ++b) values[e++] = hess[locals[a] * iv.nvars + locals[b]];
  }
  for (int i = 0; i < e; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

void CollocationProblem::Extract(const double* x, Schedule* out) const {
  const Impl& m = *impl_;
  const PlanningProblem& plan = m.plan;
  const bool hs = m.options.scheme == Scheme::kHermiteSimpson;
  out->nodes.clear();
  out->interpolation = hs ? ControlInterpolation::kQuadratic : ControlInterpolation::kLinear;
  out->start_distance_m = plan.start_distance_m;
  double s0 = plan.start_distance_m;
  double electrical = 0;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const Segment& seg = plan.segments[k];
    const double L = m.SegmentLength(static_cast<int>(k), x);
    auto row = [&](const Point& pt) {
      ScheduleNode n;
      n.distance_m = s0 + pt.fraction * L;
      n.leg = seg.leg;
      n.segment = static_cast<int>(k);
      n.outbound = seg.outbound;
      n.midpoint = pt.midpoint;
      n.stw_mps = x[pt.iv] * m.point_scales.stw_mps;
      n.sog_mps = GroundSpeed<double>(n.stw_mps, pt.along, pt.cross);
      n.rpm = RpmFromRps(x[pt.in]) * m.point_scales.n_rps;
      n.power_W = x[pt.ip] * m.point_scales.power_W;
      n.current_along_mps = pt.along;
      n.current_cross_mps = pt.cross;
      n.depth_m = seg.depth_m;
      n.heading_rad = seg.heading_rad;
      n.payload_kg = seg.payload_kg;
      n.hotel_W = seg.hotel_W;
      if (pt.it >= 0) {
        n.time_s = plan.start_time_s + x[pt.it] * m.time_scale;
        n.energy_J = x[pt.ie] * m.energy_scale;
      }
      return n;
    };
    const int first = m.segment_first_point[k], last = m.segment_last_point[k];
    std::vector<ScheduleNode> rows;
    for (int i = first; i <= last; ++i) rows.push_back(row(m.points[i]));
    // Electrical energy by the scheme's rule; Hermite midpoint states from the cubic.
    rows.front().electrical_energy_J = electrical;
    const int step = hs ? 2 : 1;
    for (std::size_t i = 0; i + step < rows.size(); i += step) {
      ScheduleNode& a = rows[i];
      ScheduleNode& b = rows[i + step];
      const double h = b.distance_m - a.distance_m;
      const double fa = a.power_W / a.sog_mps, fb = b.power_W / b.sog_mps;
      if (hs) {
        ScheduleNode& mid = rows[i + 1];
        const double fm = mid.power_W / mid.sog_mps;
        electrical += h * (fa + 4 * fm + fb) / 6;
        const double ta = 1 / a.sog_mps, tb = 1 / b.sog_mps;
        const double ea = plan.battery.Drain(a.power_W) / a.sog_mps,
                     eb = plan.battery.Drain(b.power_W) / b.sog_mps;
        mid.time_s = 0.5 * (a.time_s + b.time_s) + h / 8 * (ta - tb);
        mid.energy_J = 0.5 * (a.energy_J + b.energy_J) + h / 8 * (ea - eb);
        mid.electrical_energy_J = 0.5 * (a.electrical_energy_J + electrical) + h / 8 * (fa - fb);
      } else {
        electrical += h * (fa + fb) / 2;
      }
      b.electrical_energy_J = electrical;
    }
    for (ScheduleNode& n : rows) {
      n.soc = plan.battery.Soc(n.energy_J);
      out->nodes.push_back(n);
    }
    s0 += L;
  }
  const ScheduleNode& end = out->nodes.back();
  out->end_distance_m = end.distance_m;
  out->range_m = end.distance_m - plan.start_distance_m;
  out->energy_J = end.energy_J;
  out->electrical_energy_J = end.electrical_energy_J;
  out->duration_s = end.time_s - plan.start_time_s;
  out->budget_J = plan.battery.budget_J;
  out->final_soc = end.soc;
}

}  // namespace simauv::optimize
