// The gain-design aid on REMUS 100 (about 10 s in Release: labelled heavy): the designed
// gains flown by the mission loop meet the heading target, the exact linearisation of the
// proposal keeps the floors.
#include <gtest/gtest.h>

#include <cmath>

#include "design/gain_design.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/heavy_test.h"

namespace simauv::design {
namespace {

TEST(GainDesignHeavy, RemusHeadingStepFlownWithTheDesignedGainsMeetsTheTarget) {
  SIMAUV_HEAVY_TEST();
  const std::filesystem::path folder = std::filesystem::path(SIMAUV_DATA_DIR) / "vehicles" / "remus100";
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains g = ReadControllerGains(folder, v);
  OperatingPoint p;
  p.stw_mps = 1.5;
  p.settle_s = 300;
  DesignTargets t;
  // A heading loop slower and better damped than the file's (wn 1.1 rad/s, zeta 0.60 by the
  // fit), so the design has to move it.  (A slower and less damped one, wn 0.7 and zeta 0.5,
  // is not reachable: the rudder loop's lower gain margin, REMUS being directionally unstable
  // with the rudder fixed, stops the yaw gains at zeta 0.59; `binding` says so.)
  t.loops[static_cast<int>(DesignLoop::kHeading)] = {0.9, 0.75};
  const GainDesign d = DesignGains(v, g, p, t);
  // The heading step of the mission loop (small: the planes linear), fitted by a second-order
  // response: within 12 % in frequency and 0.07 in damping of the target (the loop is PD on a
  // higher-order plant: a second-order shape is matched, not placed exactly).
  const StepResponse* heading = nullptr;
  for (const StepResponse& s : d.steps)
    if (s.loop == "heading") heading = &s;
  ASSERT_NE(heading, nullptr);
  EXPECT_NEAR(heading->fit_nonlinear.natural_frequency_radps, 0.9, 0.12 * 0.9);
  EXPECT_NEAR(heading->fit_nonlinear.damping_ratio, 0.75, 0.07);
  // Its overshoot is near the second-order one of that damping, exp(-zeta pi / sqrt(1 -
  // zeta^2)) = 2.8 %, within 2 points (the fit of the file's gains, zeta 0.60, would give 9.5 %).
  EXPECT_NEAR(heading->overshoot_nonlinear, std::exp(-0.75 * M_PI / std::sqrt(1 - 0.5625)), 0.02);
  // And the mission loop agrees with the linear model for that small step.
  EXPECT_LT(heading->max_difference, 0.03);
  // The proposal keeps every loop stable with its margins (the exact linearisation).
  EXPECT_TRUE(d.after.stable);
  for (const LoopMargins& m : d.after.margins) {
    EXPECT_GE(m.gain_margin_db, 6.0) << m.name;
    EXPECT_GE(m.phase_margin_deg, 30.0) << m.name;
  }
}

}  // namespace
}  // namespace simauv::design
