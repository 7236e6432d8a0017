// Closed-loop linearisation by central differences through one controller tick of the real
// code (see closed_loop.h and design/README.md for the equations).
#include "design/closed_loop.h"

#include <fmt/core.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/trim.h"
#include "core/units.h"

namespace simauv::design {

namespace {

using I = StateIndex;
using Memory = Controller::Memory;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Which integrators and memories the law actually uses: the others never feed back and
// would only add roots at z = 1 (or 0) that belong to no motion.
struct Layout {
  int planes = 0;
  std::vector<int> integral_channels;
  bool speed_derivative = false;

  explicit Layout(const Vehicle& v, const ControllerGains& g)
      : planes(static_cast<int>(v.planes.size())) {
    for (int c = 0; c < kNumChannels; ++c)
      if (g.integral.col(c).cwiseAbs().maxCoeff() > 0) integral_channels.push_back(c);
    speed_derivative = g.speed_kd_rpm_s_per_mps != 0.0;
  }
  int PlantSize() const { return 10 + 2 * planes + 2; }
  int Size() const {
    return PlantSize() + static_cast<int>(integral_channels.size()) + 4 + (speed_derivative ? 1 : 0);
  }
  /// The shaped depth set point: the last but one coordinate (ToCoordinates' order).
  int SetDepthIndex() const { return Size() - 2; }
};

ModeKind ChannelKind(int c) {
  switch (c) {
    case kYaw:
    case kYawRate:
      return ModeKind::kHeading;
    case kRoll:
    case kRollRate:
      return ModeKind::kRoll;
    default:
      return ModeKind::kDepthPitch;
  }
}

std::vector<Coordinate> Coordinates(const Layout& l) {
  std::vector<Coordinate> c = {{"u", "m/s", ModeKind::kSpeed}, {"v", "m/s", ModeKind::kHeading},
      {"w", "m/s", ModeKind::kDepthPitch}, {"p", "rad/s", ModeKind::kRoll},
      {"q", "rad/s", ModeKind::kDepthPitch}, {"r", "rad/s", ModeKind::kHeading},
      {"depth", "m", ModeKind::kDepthPitch}, {"roll", "rad", ModeKind::kRoll},
      {"pitch", "rad", ModeKind::kDepthPitch}, {"yaw", "rad", ModeKind::kHeading}};
  for (int i = 0; i < l.planes; ++i)
    c.push_back({fmt::format("plane{}", i + 1), "rad", ModeKind::kActuator});
  for (int i = 0; i < l.planes; ++i)
    c.push_back({fmt::format("plane{}_rate", i + 1), "rad/s", ModeKind::kActuator});
  c.push_back({"propeller_n", "rev/s", ModeKind::kSpeed});
  c.push_back({"propeller_ndot", "rev/s^2", ModeKind::kSpeed});
  for (int ch : l.integral_channels)
    c.push_back({fmt::format("integral_{}", kControlChannelNames[ch]), ch >= kDepth ? "m s" : "rad s",
        ChannelKind(ch)});
  c.push_back({"speed_integral", "m", ModeKind::kSpeed});
  c.push_back({"set_sog", "m/s", ModeKind::kSpeed});
  if (l.speed_derivative) c.push_back({"last_speed_error", "m/s", ModeKind::kSpeed});
  c.push_back({"set_depth", "m", ModeKind::kDepthPitch});
  c.push_back({"set_heading", "rad", ModeKind::kHeading});
  return c;
}

// The state and controller memory <-> the coordinates.  North, east, the tanks and the
// energy drawn do not feed back in straight flight on a heading and stay at the base values.
Eigen::VectorXd ToCoordinates(const Layout& l, const StateVector<double>& x, const Memory& m) {
  Eigen::VectorXd c(l.Size());
  int k = 0;
  for (int i = 0; i < 6; ++i) c(k++) = x(I::kU + i);
  c(k++) = x(I::kDown);
  const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  for (int i = 0; i < 3; ++i) c(k++) = e(i);
  for (int i = 0; i < l.planes; ++i) c(k++) = x(I::kDelta + i);
  for (int i = 0; i < l.planes; ++i) c(k++) = x(I::kDeltaDot + i);
  c(k++) = x(I::kPropN);
  c(k++) = x(I::kPropNDot);
  for (int ch : l.integral_channels) c(k++) = m.integral(ch);
  c(k++) = m.speed_integral;
  c(k++) = m.shaped.sog_mps;
  if (l.speed_derivative) c(k++) = m.last_speed_error;
  c(k++) = m.shaped.depth_m;
  c(k++) = m.shaped.heading_rad;
  return c;
}

void FromCoordinates(const Layout& l, const Eigen::VectorXd& c, StateVector<double>* x, Memory* m) {
  int k = 0;
  for (int i = 0; i < 6; ++i) (*x)(I::kU + i) = c(k++);
  (*x)(I::kDown) = c(k++);
  const double roll = c(k++), pitch = c(k++), yaw = c(k++);
  x->segment<4>(I::kQw) = QuaternionFromEuler(roll, pitch, yaw);
  for (int i = 0; i < l.planes; ++i) (*x)(I::kDelta + i) = c(k++);
  for (int i = 0; i < l.planes; ++i) (*x)(I::kDeltaDot + i) = c(k++);
  (*x)(I::kPropN) = c(k++);
  (*x)(I::kPropNDot) = c(k++);
  for (int ch : l.integral_channels) m->integral(ch) = c(k++);
  m->speed_integral = c(k++);
  m->shaped.sog_mps = c(k++);
  if (l.speed_derivative) m->last_speed_error = c(k++);
  m->shaped.depth_m = c(k++);
  m->shaped.heading_rad = c(k++);
}

// Tolerances 1000 times tighter than a mission's, so that central differences with steps of
// 1e-4 are accurate to about 1e-5 relative.
IntegratorOptions TightOptions() {
  IntegratorOptions o;
  o.relative_tolerance = 1e-9;
  o.abs_tol_velocity = 1e-10;
  o.abs_tol_position = 1e-9;
  o.abs_tol_quaternion = 1e-11;
  o.abs_tol_actuator = 1e-10;
  o.abs_tol_tank = 1e-8;
  o.abs_tol_energy = 1e-2;
  o.max_step_s = 0.05;
  return o;
}

// One controller tick of the real code from coordinates c: what the missions do between two
// ticks (core/mission.cc), with the loop `channel` opened at the injected value w.
class TickMap {
 public:
  TickMap(const Vehicle& v, const ControllerGains& g, const Environment& env, const SetPoints& sp,
      std::vector<double> ff_v, std::vector<double> ff_rpm)
      : layout_(v, g),
        env_(env),
        sp_(sp),
        dt_(1.0 / g.rate_hz),
        controller_(v, g, std::move(ff_v), std::move(ff_rpm)),
        integ_(v, env, TightOptions()) {}

  void set_set_points(const SetPoints& sp) { sp_ = sp; }

  void SetBase(const StateVector<double>& x, const Memory& m, const ActuatorCommand& cmd) {
    base_x_ = x;
    base_m_ = m;
    base_cmd_ = cmd;
  }

  Eigen::VectorXd operator()(const Eigen::VectorXd& c, int channel, double w, double* y) {
    StateVector<double> x = base_x_;
    Memory m = base_m_;
    FromCoordinates(layout_, c, &x, &m);
    controller_.set_memory(m);
    controller_.BreakLoop(channel, w);
    ActuatorCommand cmd = base_cmd_;
    controller_.Update(Measure(x, env_), sp_, dt_, &cmd);
    if (y)
      *y = channel == Controller::kBreakPropeller ? controller_.computed_rpm()
           : channel >= 0                         ? controller_.virtual_command()(channel)
                                                  : 0.0;
    integ_.Reset(0.0, x);
    integ_.SetCommand(cmd);
    const AdvanceResult r = integ_.AdvanceTo(dt_);
    if (!r.ok) throw std::runtime_error("linearise: the integrator failed over one tick: " + r.message);
    return ToCoordinates(layout_, integ_.state(), controller_.memory());
  }

  const Layout& layout() const { return layout_; }
  double dt() const { return dt_; }
  /// The law's virtual commands at the last tick.
  Eigen::Vector4d last_virtual() const { return controller_.virtual_command(); }

 private:
  Layout layout_;
  Environment env_;
  SetPoints sp_;
  double dt_;
  Controller controller_;
  Integrator integ_;
  StateVector<double> base_x_;
  Memory base_m_;
  ActuatorCommand base_cmd_;
};

double Step(double value) { return 1e-4 * std::max(1.0, std::abs(value)); }

// The step of coordinate j of the tick map.  1e-4 of its size (at least 1e-4), except the
// shaped depth set point: the law sees it only through differences (the depth error, and the
// depth-rate set point, its change over the tick / dt), so its size (50 m) is no scale for
// it.  A 1e-4 x 50 m step moved the bowplane command by 2 / s x 5e-3 m = 0.01 rad in one tick,
// where the planes' smooth rate limit (core/hydroplanes.h, tanh) is no longer linear: the
// bowplane's open loop then closed back to the closed loop only to 0.7 % (design/README.md).
double ColumnStep(const Layout& layout, int j, double value) {
  return j == layout.SetDepthIndex() ? 1e-4 : Step(value);
}

// Central differences of the tick map at c (loop `channel` open at w): A, and B and C when
// the loop is open.
void Jacobian(TickMap& f, const Eigen::VectorXd& c, int channel, double w, Eigen::MatrixXd* A,
    Eigen::VectorXd* B, Eigen::RowVectorXd* C) {
  const int n = static_cast<int>(c.size());
  A->resize(n, n);
  if (C) C->resize(n);
  for (int j = 0; j < n; ++j) {
    const double h = ColumnStep(f.layout(), j, c(j));
    Eigen::VectorXd cp = c, cm = c;
    cp(j) += h;
    cm(j) -= h;
    double yp = 0, ym = 0;
    A->col(j) = (f(cp, channel, w, &yp) - f(cm, channel, w, &ym)) / (2 * h);
    if (C) (*C)(j) = (yp - ym) / (2 * h);
  }
  if (B) {
    const double h = Step(w);
    *B = (f(c, channel, w + h, nullptr) - f(c, channel, w - h, nullptr)) / (2 * h);
  }
}

}  // namespace

std::vector<Mode> ModesOf(const Eigen::MatrixXd& A, double dt, const std::vector<Coordinate>& coords) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  const Eigen::VectorXcd z = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd W = V.inverse();  // rows: left eigenvectors
  std::vector<Mode> modes;
  for (int i = 0; i < z.size(); ++i) {
    if (z(i).imag() < -1e-12) continue;   // the conjugate of a pair kept once
    if (std::abs(z(i)) < 1e-6) continue;  // dead-beat: gone within one tick
    Mode m;
    m.z = z(i);
    m.s = std::log(z(i)) / dt;
    m.natural_frequency_radps = std::abs(m.s);
    m.damping_ratio = m.natural_frequency_radps > 0 ? -m.s.real() / m.natural_frequency_radps : 1.0;
    m.period_s = m.s.imag() > 1e-9 ? 2 * M_PI / m.s.imag() : 0.0;
    m.time_constant_s = m.s.real() != 0 ? -1.0 / m.s.real() : kInf;
    m.stable = std::abs(z(i)) < 1.0;
    double share[5] = {0, 0, 0, 0, 0}, total = 0;
    for (int k = 0; k < z.size(); ++k) {
      const double p = std::abs(V(k, i) * W(i, k));
      share[static_cast<int>(coords[k].kind)] += p;
      total += p;
    }
    const int best = static_cast<int>(std::max_element(share, share + 5) - share);
    m.kind = static_cast<ModeKind>(best);
    m.participation = total > 0 ? share[best] / total : 0;
    modes.push_back(m);
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    return a.natural_frequency_radps < b.natural_frequency_radps;
  });
  return modes;
}

namespace {

int UnstablePoles(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  int n = 0;
  for (int i = 0; i < z.size(); ++i)
    if (std::abs(z(i)) > 1 + 1e-6) ++n;
  return n;
}

}  // namespace

bool OperatingPoint::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(stw_mps > 0.05 && stw_mps < 20))
    return fail(fmt::format("stw_mps = {}: expected a speed in (0.05, 20) m/s", stw_mps));
  if (!(depth_m >= 0 && depth_m <= 11000))
    return fail(fmt::format("depth_m = {}: expected a depth in [0, 11000] m", depth_m));
  if (!(settle_s >= 0 && settle_s <= 1e5))
    return fail(fmt::format("settle_s = {}: expected [0, 1e5] s", settle_s));
  if (!(min_damping >= 0 && min_damping < 1))
    return fail(fmt::format("min_damping = {}: expected [0, 1)", min_damping));
  return true;
}

const char* ModeKindName(ModeKind kind) {
  switch (kind) {
    case ModeKind::kSpeed:
      return "speed";
    case ModeKind::kDepthPitch:
      return "depth/pitch";
    case ModeKind::kHeading:
      return "heading";
    case ModeKind::kRoll:
      return "roll";
    case ModeKind::kActuator:
      return "actuator";
  }
  return "?";
}

int CoordinateIndex(const Linearisation& lin, const std::string& name) {
  for (std::size_t i = 0; i < lin.coordinates.size(); ++i)
    if (lin.coordinates[i].name == name) return static_cast<int>(i);
  return -1;
}

LoopMargins MarginsOf(const OpenLoop& loop, double dt, int points) {
  LoopMargins out;
  out.name = loop.name;
  out.gain_margin_db = kInf;
  out.lower_gain_margin_db = kInf;
  out.phase_margin_deg = kInf;
  out.open_loop_unstable_poles = UnstablePoles(loop.A);
  const double w_max = M_PI / dt * 0.9999, w_min = 1e-4;
  const int kPoints = std::max(points, 10);
  std::complex<double> prev_L;
  double prev_w = 0;
  for (int k = 0; k < kPoints; ++k) {
    const double w = w_min * std::pow(w_max / w_min, static_cast<double>(k) / (kPoints - 1));
    const std::complex<double> z = std::exp(std::complex<double>(0, w * dt));
    Eigen::MatrixXcd M = -loop.A.cast<std::complex<double>>();
    M.diagonal().array() += z;
    const Eigen::VectorXcd xr = M.partialPivLu().solve(loop.B.cast<std::complex<double>>());
    const std::complex<double> L = -(loop.C.cast<std::complex<double>>() * xr)(0);
    if (k > 0) {
      // Phase crossover: L crosses the negative real axis.
      if ((prev_L.imag() > 0) != (L.imag() > 0) && (prev_L.real() + L.real()) < 0) {
        const double f = prev_L.imag() / (prev_L.imag() - L.imag());
        const double mag = std::abs(prev_L) + f * (std::abs(L) - std::abs(prev_L));
        const double wc = prev_w + f * (w - prev_w);
        const double gm = -20 * std::log10(mag);
        if (gm >= 0 && gm < out.gain_margin_db) {
          out.gain_margin_db = gm;
          out.phase_crossover_radps = wc;
        } else if (gm < 0 && -gm < out.lower_gain_margin_db) {
          out.lower_gain_margin_db = -gm;
          out.lower_crossover_radps = wc;
        }
      }
      // Gain crossover: |L| crosses 1.
      if ((std::abs(prev_L) > 1) != (std::abs(L) > 1)) {
        const double f = (std::abs(prev_L) - 1) / (std::abs(prev_L) - std::abs(L));
        const std::complex<double> Lc = prev_L + f * (L - prev_L);
        const double pm = 180.0 + std::arg(Lc) * kDegPerRad;
        const double pm_wrapped = pm > 180 ? pm - 360 : pm;
        if (pm_wrapped < out.phase_margin_deg) {
          out.phase_margin_deg = pm_wrapped;
          out.gain_crossover_radps = prev_w + f * (w - prev_w);
        }
      }
    }
    prev_L = L;
    prev_w = w;
  }
  return out;
}

Linearisation Linearise(const Vehicle& vehicle, const ControllerGains& gains,
    const OperatingPoint& point, const Environment& env_in) {
  std::string why;
  if (!point.IsValid(&why)) throw std::invalid_argument("linearise: " + why);
  if (!gains.IsValid(&why)) throw std::invalid_argument("linearise: controller gains: " + why);
  Environment env = env_in;
  env.current_N_mps.setZero();
  env.current_rate_N_mps2.setZero();

  Linearisation lin;
  lin.point = point;
  lin.dt_s = 1.0 / gains.rate_hz;

  TrimOptions to;
  to.stw_mps = point.stw_mps;
  to.depth_m = point.depth_m;
  to.controller = &gains;
  const TrimResult trim = SolveTrim(vehicle, env, to);
  if (!trim.converged)
    throw std::runtime_error(
        fmt::format("linearise: the trim at {:.3f} m/s, {:.1f} m did not converge: {}", point.stw_mps,
            point.depth_m, trim.message));

  SetPoints sp;
  sp.depth_m = point.depth_m;
  sp.heading_rad = 0.0;
  sp.speed_control = true;
  sp.sog_mps = point.stw_mps;
  std::vector<double> ff_v, ff_rpm;
  SpeedFeedForward(vehicle, env, &ff_v, &ff_rpm);

  // The loop's own equilibrium: fly it from the trim for settle_s, as a mission would.
  Controller controller(vehicle, gains, ff_v, ff_rpm);
  Integrator integ(vehicle, env);  // a mission's tolerances: Newton below refines the end point
  StateVector<double> x = trim.state;
  x(I::kDown) = point.depth_m;
  ActuatorCommand cmd = trim.command;
  controller.Reset(Measure(x, env), sp);
  controller.Update(Measure(x, env), sp, lin.dt_s, &cmd);
  integ.Reset(0.0, x);
  integ.SetCommand(cmd);
  const long ticks = std::lround(point.settle_s * gains.rate_hz);
  for (long k = 1; k <= ticks; ++k) {
    const AdvanceResult r = integ.AdvanceTo(k * lin.dt_s);
    if (!r.ok) throw std::runtime_error("linearise: the integrator failed while settling: " + r.message);
    controller.Update(Measure(integ.state(), env), sp, lin.dt_s, &cmd);
    integ.SetCommand(cmd);
  }

  TickMap f(vehicle, gains, env, sp, ff_v, ff_rpm);
  const Layout& layout = f.layout();
  f.SetBase(integ.state(), controller.memory(), cmd);
  lin.base_state = integ.state();
  lin.base_memory = controller.memory();
  lin.base_command = cmd;
  lin.coordinates = Coordinates(layout);
  Eigen::VectorXd c = ToCoordinates(layout, integ.state(), controller.memory());

  // Newton on the tick map's fixed point c = F(c), from where the flight left it; it also
  // finds an unstable equilibrium, which is the one to linearise about.
  Eigen::MatrixXd A;
  for (int it = 0; it < 4; ++it) {
    Jacobian(f, c, -1, 0.0, &A, nullptr, nullptr);
    const Eigen::VectorXd r = f(c, -1, 0.0, nullptr) - c;
    lin.settle_residual = r.cwiseAbs().maxCoeff();
    if (lin.settle_residual < 1e-10) break;
    const Eigen::MatrixXd J = A - Eigen::MatrixXd::Identity(A.rows(), A.cols());
    c -= J.fullPivLu().solve(r);
  }
  const Eigen::VectorXd moved = f(c, -1, 0.0, nullptr) - c;
  Eigen::Index worst = 0;
  lin.settle_residual = moved.cwiseAbs().maxCoeff(&worst);
  lin.settle_coordinate = lin.coordinates[worst].name;
  lin.settled = lin.settle_residual < 1e-7;
  Jacobian(f, c, -1, 0.0, &A, nullptr, nullptr);
  lin.equilibrium = c;
  lin.A = A;
  lin.pitch_rad = c(8);
  lin.rpm = c(layout.PlantSize() - 2) * 60;
  lin.modes = ModesOf(A, lin.dt_s, lin.coordinates);
  f(c, -1, 0.0, nullptr);
  lin.virtual_command = f.last_virtual();

  // One open loop per loop the control file closes.
  for (int ch = 0; ch <= Controller::kBreakPropeller; ++ch) {
    const bool used =
        ch == Controller::kBreakPropeller
            ? (gains.speed_kp_rpm_per_mps != 0 || gains.speed_ki_rpm_per_m != 0)
            : (gains.feedback.row(ch).cwiseAbs().maxCoeff() > 0 ||
                  gains.integral.row(ch).cwiseAbs().maxCoeff() > 0) &&
                  vehicle.mixing[gains.mode].col(ch).head(layout.planes).cwiseAbs().maxCoeff() > 0;
    if (!used) continue;
    OpenLoop ol;
    ol.name = ch == Controller::kBreakPropeller ? "propeller" : kVirtualCommandNames[ch];
    double y0 = 0;
    f(c, ch, 0.0, &y0);  // what the law computes at the equilibrium: the open loop's operating input
    Jacobian(f, c, ch, y0, &ol.A, &ol.B, &ol.C);
    lin.open_loops.push_back(ol);
    lin.margins.push_back(MarginsOf(ol, lin.dt_s, point.margin_points));
  }

  // Warnings, with the figures they are judged against.
  for (int ch = 0; ch < kNumVirtualCommands; ++ch)
    if (std::abs(lin.virtual_command(ch)) >= gains.virtual_limit_rad - 1e-9)
      lin.warnings.push_back(
          fmt::format("the {} command sits on its limit of {:.1f} deg at the equilibrium: that loop is "
                      "saturated and its "
                      "linearisation does not hold",
              kVirtualCommandNames[ch], gains.virtual_limit_rad * kDegPerRad));
  if (!lin.settled)
    lin.warnings.push_back(
        fmt::format("no equilibrium of the closed loop found at {:.2f} m/s, {:.0f} m: {} still moves by "
                    "{:.2g} per tick",
            point.stw_mps, point.depth_m, lin.settle_coordinate, lin.settle_residual));
  // A kind of mode is a loop's when a closed loop acts on it; other modes are the vehicle's
  // own (a passive roll) and are noted, not warned about.
  bool controlled[5] = {false, false, false, false, true};
  for (const LoopMargins& mg : lin.margins) {
    if (mg.name == "rudder") controlled[static_cast<int>(ModeKind::kHeading)] = true;
    if (mg.name == "sternplane" || mg.name == "bowplane")
      controlled[static_cast<int>(ModeKind::kDepthPitch)] = true;
    if (mg.name == "roll") controlled[static_cast<int>(ModeKind::kRoll)] = true;
    if (mg.name == "propeller") controlled[static_cast<int>(ModeKind::kSpeed)] = true;
  }
  for (const Mode& m : lin.modes) {
    if (!m.stable) {
      lin.stable = false;
      lin.warnings.push_back(
          m.period_s > 0
              ? fmt::format("unstable {} mode: it grows by a factor e every {:.1f} s, period {:.1f} s",
                    ModeKindName(m.kind), -m.time_constant_s, m.period_s)
              : fmt::format("unstable {} mode: it grows by a factor e every {:.1f} s",
                    ModeKindName(m.kind), -m.time_constant_s));
    } else if (m.period_s > 0 && m.kind != ModeKind::kActuator && m.damping_ratio < point.min_damping) {
      const std::string text =
          fmt::format("lightly damped {} mode: damping ratio {:.3f} (below {:.2f}), period {:.1f} s",
              ModeKindName(m.kind), m.damping_ratio, point.min_damping, m.period_s);
      if (controlled[static_cast<int>(m.kind)]) lin.warnings.push_back(text);
      else lin.notes.push_back(text + ": no loop of the control file acts on it");
    }
  }
  constexpr double kMinGainMarginDb = 6.0, kMinPhaseMarginDeg = 30.0;  // the usual design floors
  for (const LoopMargins& mg : lin.margins) {
    if (mg.gain_margin_db < kMinGainMarginDb)
      lin.warnings.push_back(
          fmt::format("the {} loop's gain margin is {:.1f} dB at {:.3f} rad/s (below {:.0f} dB)",
              mg.name, mg.gain_margin_db, mg.phase_crossover_radps, kMinGainMarginDb));
    if (mg.lower_gain_margin_db < kMinGainMarginDb)
      lin.warnings.push_back(fmt::format(
          "the {} loop goes unstable if its gain falls by {:.1f} dB (at {:.3f} rad/s; below {:.0f} dB)",
          mg.name, mg.lower_gain_margin_db, mg.lower_crossover_radps, kMinGainMarginDb));
    if (mg.phase_margin_deg < kMinPhaseMarginDeg)
      lin.warnings.push_back(
          fmt::format("the {} loop's phase margin is {:.1f} deg at {:.3f} rad/s (below {:.0f} deg)",
              mg.name, mg.phase_margin_deg, mg.gain_crossover_radps, kMinPhaseMarginDeg));
  }
  return lin;
}

Eigen::MatrixXd ErrorRows(const Vehicle& vehicle, const ControllerGains& gains, const Linearisation& lin,
    const Environment& env_in) {
  Environment env = env_in;
  env.current_N_mps.setZero();
  env.current_rate_N_mps2.setZero();
  const Layout layout(vehicle, gains);  // the coordinates as linearised
  SetPoints sp;
  sp.depth_m = lin.point.depth_m;
  sp.speed_control = true;
  sp.sog_mps = lin.point.stw_mps;
  std::vector<double> ff_v, ff_rpm;
  SpeedFeedForward(vehicle, env, &ff_v, &ff_rpm);
  const int n = static_cast<int>(lin.equilibrium.size());
  Eigen::MatrixXd D(kNumChannels, n);
  for (int ch = 0; ch < kNumChannels; ++ch) {
    // The law with one unit entry: its rudder command is that channel's error.
    ControllerGains unit = gains;
    unit.feedback.setZero();
    unit.integral.setZero();
    unit.feedforward.setZero();
    unit.pitch_correction_rad = 0;
    unit.virtual_limit_rad = 10;  // no clamp on the error itself
    unit.feedback(kRudder, ch) = 1;
    Controller controller(vehicle, unit, ff_v, ff_rpm);
    auto error = [&](const Eigen::VectorXd& c) {
      StateVector<double> x = lin.base_state;
      Memory m = lin.base_memory;
      FromCoordinates(layout, c, &x, &m);
      controller.set_memory(m);
      ActuatorCommand cmd = lin.base_command;
      controller.Update(Measure(x, env), sp, lin.dt_s, &cmd);
      return controller.virtual_command()(kRudder);
    };
    for (int j = 0; j < n; ++j) {
      const double h = Step(lin.equilibrium(j));
      Eigen::VectorXd cp = lin.equilibrium, cm = lin.equilibrium;
      cp(j) += h;
      cm(j) -= h;
      D(ch, j) = (error(cp) - error(cm)) / (2 * h);
    }
  }
  return D;
}

FreeResponse RespondFrom(const Vehicle& vehicle, const ControllerGains& gains, const Linearisation& lin,
    const Eigen::VectorXd& disturbance, int ticks, const Environment& env_in) {
  if (disturbance.size() != lin.equilibrium.size())
    throw std::invalid_argument("linearise: the disturbance has the wrong number of coordinates");
  Environment env = env_in;
  env.current_N_mps.setZero();
  env.current_rate_N_mps2.setZero();
  SetPoints sp;
  sp.depth_m = lin.point.depth_m;
  sp.speed_control = true;
  sp.sog_mps = lin.point.stw_mps;
  std::vector<double> ff_v, ff_rpm;
  SpeedFeedForward(vehicle, env, &ff_v, &ff_rpm);
  TickMap f(vehicle, gains, env, sp, ff_v, ff_rpm);
  f.SetBase(lin.base_state, lin.base_memory, lin.base_command);

  FreeResponse r;
  const int n = static_cast<int>(disturbance.size());
  r.linear.resize(ticks + 1, n);
  r.nonlinear.resize(ticks + 1, n);
  Eigen::VectorXd d = disturbance, c = lin.equilibrium + disturbance;
  for (int k = 0; k <= ticks; ++k) {
    r.t_s.push_back(k * lin.dt_s);
    r.linear.row(k) = d.transpose();
    r.nonlinear.row(k) = (c - lin.equilibrium).transpose();
    d = lin.A * d;
    c = f(c, -1, 0.0, nullptr);
  }
  return r;
}

}  // namespace simauv::design
