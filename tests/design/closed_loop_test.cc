// The closed-loop linearisation against the nonlinear closed loop it comes from, and its
// margins against a second computation (the roots of the loop with the gain scaled).
#include "design/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/design/built_in_vehicle.h"

namespace simauv::design {
namespace {

// Period and decay of a free oscillation from its successive extrema (after the first):
// period = twice the mean spacing of extrema, decay per second from the log ratio of
// successive extremum magnitudes.
struct Oscillation {
  double period_s = 0, decay_per_s = 0;
  int extrema = 0;
};
Oscillation MeasureOscillation(const std::vector<double>& t, const Eigen::VectorXd& y, double t_from) {
  std::vector<double> te, ye;
  for (int k = 1; k + 1 < y.size(); ++k) {
    if (t[k] < t_from) continue;
    const bool max = y(k) > y(k - 1) && y(k) >= y(k + 1);
    const bool min = y(k) < y(k - 1) && y(k) <= y(k + 1);
    if (!max && !min) continue;
    // Parabola through the three samples for the extremum's time and value.
    const double a = 0.5 * (y(k + 1) - 2 * y(k) + y(k - 1)), b = 0.5 * (y(k + 1) - y(k - 1));
    const double dk = a != 0 ? -b / (2 * a) : 0.0;
    const double dt = t[k + 1] - t[k];
    te.push_back(t[k] + dk * dt);
    ye.push_back(std::abs(y(k) + b * dk + a * dk * dk));
  }
  Oscillation o;
  o.extrema = static_cast<int>(te.size());
  if (te.size() < 2) return o;
  o.period_s = 2 * (te.back() - te.front()) / static_cast<double>(te.size() - 1);
  o.decay_per_s = std::log(ye.front() / ye.back()) / (te.back() - te.front());
  return o;
}

// The least damped oscillatory mode of a kind.
const Mode* LeastDamped(const Linearisation& lin, ModeKind kind) {
  const Mode* best = nullptr;
  for (const Mode& m : lin.modes)
    if (m.kind == kind && m.period_s > 0 && (!best || -m.s.real() < -best->s.real())) best = &m;
  return best;
}

TEST(ClosedLoop, TheseusSettlesAndOpenLoopsCloseBackToTheClosedLoop) {
  const Loaded l = Load("theseus");
  OperatingPoint p;
  p.stw_mps = 2.0;
  p.depth_m = 50;
  const Linearisation lin = Linearise(l.vehicle, l.gains, p);
  EXPECT_TRUE(lin.settled) << lin.settle_residual;
  EXPECT_TRUE(lin.stable);
  ASSERT_FALSE(lin.open_loops.empty());
  // Closing each loop (w = y) gives back the closed loop to the central differences'
  // accuracy: about 1e-5 of the largest entry, 8e-5 for the rudder (its 6 s yaw-rate gain turns
  // the 1e-4 rad/s step of r into a 6e-4 rad command, where the planes' tanh rate limit bends
  // the secant by that much; half the steps give 6e-6).  Before the shaped depth set point got
  // an absolute step (design/closed_loop.cc ColumnStep) the bowplane closed back only to 0.7 %.
  for (const OpenLoop& o : lin.open_loops) {
    const Eigen::MatrixXd closed = o.A + o.B * o.C;
    Eigen::Index r = 0, c = 0;
    const double worst = (closed - lin.A).cwiseAbs().maxCoeff(&r, &c);
    EXPECT_LT(worst, 2e-4 * std::max(1.0, lin.A.cwiseAbs().maxCoeff()))
        << o.name << " at (" << lin.coordinates[r].name << ", " << lin.coordinates[c].name << ")";
  }
}

// The slowest mode of a kind (oscillatory or not) and the least damped oscillatory one.
const Mode* Slowest(const Linearisation& lin, ModeKind kind) {
  const Mode* best = nullptr;
  for (const Mode& m : lin.modes)
    if (m.kind == kind && (!best || -m.s.real() < -best->s.real())) best = &m;
  return best;
}

// Small pitch and heading disturbances: the nonlinear closed loop's period and decay against
// the linear model's, within 5 %, and the whole linear response within 5 % of the nonlinear.
TEST(ClosedLoop, TheseusDisturbancesFollowTheLinearModes) {
  const Loaded l = Load("theseus");
  OperatingPoint p;
  p.stw_mps = 2.0;
  const Linearisation lin = Linearise(l.vehicle, l.gains, p);
  struct Case {
    const char* coordinate;
    double size;
    ModeKind kind;
  };
  for (const Case& c : {Case{"pitch", 0.5 / kDegPerRad, ModeKind::kDepthPitch},
           Case{"yaw", 1.0 / kDegPerRad, ModeKind::kHeading}}) {
    const int k = CoordinateIndex(lin, c.coordinate);
    ASSERT_GE(k, 0);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(lin.equilibrium.size());
    d(k) = c.size;
    const Mode* osc = LeastDamped(lin, c.kind);
    const Mode* slow = Slowest(lin, c.kind);
    ASSERT_NE(slow, nullptr);
    const bool oscillates = osc && osc == slow;
    // A well-damped mode falls to 1e-3 within about a period: measure over 1.6 periods so the
    // extrema stay far above the integrator's tolerance.
    const double span = oscillates ? 1.6 * osc->period_s : 3 * slow->time_constant_s;
    const FreeResponse r =
        RespondFrom(l.vehicle, l.gains, lin, d, static_cast<int>(std::ceil(span / lin.dt_s)));
    if (oscillates) {
      const Oscillation nl = MeasureOscillation(r.t_s, r.nonlinear.col(k), 0.1 * osc->period_s);
      const Oscillation li = MeasureOscillation(r.t_s, r.linear.col(k), 0.1 * osc->period_s);
      ASSERT_GE(nl.extrema, 2) << c.coordinate;
      EXPECT_NEAR(nl.period_s / li.period_s, 1.0, 0.05) << c.coordinate;
      EXPECT_NEAR(nl.decay_per_s / li.decay_per_s, 1.0, 0.05) << c.coordinate;
      // The measured linear oscillation is the mode the table prints.
      EXPECT_NEAR(li.period_s / osc->period_s, 1.0, 0.05) << c.coordinate;
    } else {
      // Decay rate between one and three time constants of the slowest mode.
      const int a = static_cast<int>(slow->time_constant_s / lin.dt_s),
                b = static_cast<int>(r.t_s.size()) - 1;
      auto rate = [&](const Eigen::MatrixXd& y) {
        return std::log(std::abs(y(a, k)) / std::abs(y(b, k))) / (r.t_s[b] - r.t_s[a]);
      };
      EXPECT_NEAR(rate(r.nonlinear) / rate(r.linear), 1.0, 0.05) << c.coordinate;
      EXPECT_NEAR(rate(r.linear) / -slow->s.real(), 1.0, 0.10) << c.coordinate;
    }
    const double scale = r.nonlinear.col(k).cwiseAbs().maxCoeff();
    EXPECT_LT((r.linear.col(k) - r.nonlinear.col(k)).cwiseAbs().maxCoeff(), 0.05 * scale)
        << c.coordinate;
  }
}

// The gain margin from the frequency response, against the roots: with the loop's gains
// multiplied by the margin the closed loop has a root on the unit circle.
TEST(ClosedLoop, GainMarginPutsARootOnTheUnitCircle) {
  const Loaded l = Load("theseus");
  OperatingPoint p;
  p.stw_mps = 2.0;
  const Linearisation lin = Linearise(l.vehicle, l.gains, p);
  int checked = 0;
  for (const LoopMargins& m : lin.margins) {
    if (!std::isfinite(m.gain_margin_db) || m.gain_margin_db > 30 || m.name == "propeller") continue;
    int ch = -1;
    for (int c = 0; c < kNumVirtualCommands; ++c)
      if (m.name == kVirtualCommandNames[c]) ch = c;
    ASSERT_GE(ch, 0);
    ControllerGains g = l.gains;
    const double factor = std::pow(10.0, m.gain_margin_db / 20);
    g.feedback.row(ch) *= factor;
    g.integral.row(ch) *= factor;
    g.virtual_limit_rad = 10;  // the equilibrium must not sit on the clamp
    p.settle_s = 0;            // Newton finds the equilibrium; no need to fly a marginal loop
    const Linearisation marginal = Linearise(l.vehicle, g, p);
    // The root nearest the phase crossover frequency sits on the unit circle.
    const Mode* nearest = nullptr;
    for (const Mode& mode : marginal.modes)
      if (!nearest || std::abs(mode.s.imag() - m.phase_crossover_radps) <
                          std::abs(nearest->s.imag() - m.phase_crossover_radps))
        nearest = &mode;
    ASSERT_NE(nearest, nullptr);
    EXPECT_NEAR(std::abs(nearest->z), 1.0, 2e-3) << m.name;
    EXPECT_NEAR(nearest->s.imag(), m.phase_crossover_radps, 0.03 * m.phase_crossover_radps) << m.name;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(ClosedLoop, BadPointIsRefused) {
  const Loaded l = Load("theseus");
  OperatingPoint p;
  p.stw_mps = 0;
  EXPECT_THROW(Linearise(l.vehicle, l.gains, p), std::invalid_argument);
}

}  // namespace
}  // namespace simauv::design
