// The gain-design aid's parts: the second-order fit against analytic responses, and the
// closed loop as a function of [G] (A0 + sum_v B_v dG D, design/README.md §6) against the
// exact linearisation with the changed gains.
#include "design/gain_design.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/design/built_in_vehicle.h"

namespace simauv::design {
namespace {

TEST(GainDesign, SecondOrderFreeResponseMatchesItsOwnEquation) {
  // x'' + 2 zeta wn x' + wn^2 x = 0 from x = 1, x' = 0, by central differences of the formula,
  // for an underdamped, a critical and an overdamped case.
  for (const double zeta : {0.3, 1.0, 1.8}) {
    const double wn = 0.7, h = 1e-4;
    EXPECT_NEAR(SecondOrderFree(wn, zeta, 0), 1.0, 1e-12);
    EXPECT_NEAR((SecondOrderFree(wn, zeta, h) - SecondOrderFree(wn, zeta, -h)) / (2 * h), 0.0, 1e-6);
    for (const double t : {0.5, 2.0, 7.0}) {
      const double x = SecondOrderFree(wn, zeta, t);
      const double xd = (SecondOrderFree(wn, zeta, t + h) - SecondOrderFree(wn, zeta, t - h)) / (2 * h);
      const double xdd =
          (SecondOrderFree(wn, zeta, t + h) - 2 * x + SecondOrderFree(wn, zeta, t - h)) / (h * h);
      EXPECT_NEAR(xdd + 2 * zeta * wn * xd + wn * wn * x, 0.0, 1e-5) << zeta << " " << t;
    }
  }
}

TEST(GainDesign, TheFitRecoversASecondOrderResponse) {
  for (const auto& [wn, zeta] : {std::pair{0.9, 0.7}, std::pair{0.25, 0.4}, std::pair{2.0, 1.3}}) {
    std::vector<double> t, y;
    for (int k = 0; k <= 400; ++k) {
      t.push_back(k * 12.0 / (wn * 400));
      y.push_back(-0.3 * SecondOrderFree(wn, zeta, t.back()));  // any scale and sign
    }
    const SecondOrder f = FitSecondOrder(t, y);
    EXPECT_NEAR(f.natural_frequency_radps, wn, 1e-4 * wn);
    EXPECT_NEAR(f.damping_ratio, zeta, 1e-4);
    EXPECT_LT(f.rms_error, 1e-6);
  }
}

// The least damped oscillatory mode of a kind.
const Mode* Oscillatory(const std::vector<Mode>& modes, ModeKind kind) {
  const Mode* best = nullptr;
  for (const Mode& m : modes)
    if (m.kind == kind && m.period_s > 0 && (!best || m.damping_ratio < best->damping_ratio)) best = &m;
  return best;
}

TEST(GainDesign, TheClosedLoopAsAFunctionOfTheGainsIsTheRelinearisedOne) {
  // REMUS 100 at 1.5 m/s: the rudder's yaw and yaw-rate gains and the sternplane's pitch-rate
  // gain changed by 30-50 %; A0 + sum_v B_v dG(v, :) D against Linearise at the new gains.
  const Loaded r = Load("remus100");
  OperatingPoint p;
  p.stw_mps = 1.5;
  p.settle_s = 300;
  const Linearisation lin = Linearise(r.vehicle, r.gains, p);
  const Eigen::MatrixXd D = ErrorRows(r.vehicle, r.gains, lin);
  ControllerGains g = r.gains;
  g.feedback(kRudder, kYaw) *= 1.5;
  g.feedback(kRudder, kYawRate) *= 0.7;
  g.feedback(kSternplane, kPitchRate) *= 1.4;
  Eigen::MatrixXd A = lin.A;
  for (const OpenLoop& o : lin.open_loops)
    for (int v = 0; v < kNumVirtualCommands; ++v)
      if (o.name == kVirtualCommandNames[v]) A += o.B * ((g.feedback - r.gains.feedback).row(v) * D);
  const Linearisation exact = Linearise(r.vehicle, g, p);
  const std::vector<Mode> predicted = ModesOf(A, lin.dt_s, lin.coordinates);
  for (const ModeKind kind : {ModeKind::kHeading, ModeKind::kDepthPitch}) {
    const Mode* a = Oscillatory(predicted, kind);
    const Mode* b = Oscillatory(exact.modes, kind);
    ASSERT_TRUE(a && b) << ModeKindName(kind);
    EXPECT_NEAR(
        a->natural_frequency_radps, b->natural_frequency_radps, 1e-3 * b->natural_frequency_radps);
    EXPECT_NEAR(a->damping_ratio, b->damping_ratio, 1e-3);
  }
  // The changed heading loop moved: the test is not of two equal matrices.
  EXPECT_GT(std::abs(Oscillatory(exact.modes, ModeKind::kHeading)->damping_ratio -
                     Oscillatory(lin.modes, ModeKind::kHeading)->damping_ratio),
      0.02);
}

TEST(GainDesign, ADepthDisplacementFliesAsTheLinearModelSays) {
  // A 2 cm depth error from the equilibrium, flown by the real tick map: within 1 % of the
  // initial error of the linear model's A^k d over 20 s.
  const Loaded r = Load("remus100");
  OperatingPoint p;
  p.stw_mps = 1.5;
  p.settle_s = 300;
  const Linearisation lin = Linearise(r.vehicle, r.gains, p);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(lin.equilibrium.size());
  const int i = CoordinateIndex(lin, "depth");
  d(i) = -0.02;
  const FreeResponse fr = RespondFrom(r.vehicle, r.gains, lin, d, 200);
  double worst = 0;
  for (int k = 0; k <= 200; ++k) worst = std::max(worst, std::abs(fr.linear(k, i) - fr.nonlinear(k, i)));
  EXPECT_LT(worst, 0.01 * 0.02);
  EXPECT_LT(std::abs(fr.linear(200, i)), 0.2 * 0.02);  // and it did return
}

}  // namespace
}  // namespace simauv::design
