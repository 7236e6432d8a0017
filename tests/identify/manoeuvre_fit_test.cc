// The manoeuvre-metric fit recovers known control gains from dive-and-climb metrics flown
// with them (a shortened Table 2 manoeuvre at two speeds), and the cross-validation keeps a
// parameter only when it lowers the held-out error.
#include "identify/manoeuvre_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "missions/control_reader.h"
#include "missions/mission_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/heavy_test.h"

namespace simauv::identify {
namespace {

namespace fs = std::filesystem;

const fs::path kTheseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
const fs::path kMissions = fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus";

// Truth: a depth loop 30 % weaker and a pitch loop 60 % stiffer than control.yaml's.
constexpr double kTrueDepthGain = 0.07, kTruePitchGain = 0.8;

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(kTheseus);
  return v;
}

const ControllerGains& Declared() {
  static const ControllerGains g = ReadControllerGains(kTheseus, Theseus());
  return g;
}

ControllerGains Truth() {
  ControllerGains g = Declared();
  g.feedback(kBowplane, kDepth) = kTrueDepthGain;
  g.feedback(kSternplane, kPitch) = kTruePitchGain;
  return g;
}

// The Table 2 mission file, shortened: dive ordered at 20 s, climb at 170 s, stop at 260 s.
ManoeuvreCase ShortCase(const std::string& file, const std::string& label) {
  const MissionFile mf = ReadMission(kMissions / file);
  ManoeuvreCase c;
  c.label = label;
  c.spec = mf.spec;
  EXPECT_EQ(c.spec.schedule.size(), 3u);
  c.spec.schedule[1].t_s = 20;
  c.spec.schedule[2].t_s = 170;
  c.spec.stop.max_time_s = 260;
  c.request.dive_order_s = 20;
  c.request.climb_order_s = 170;
  const ManoeuvrePrediction p = PredictManoeuvre(Theseus(), Truth(), c, c.spec.environment);
  EXPECT_TRUE(p.ok) << p.message;
  c.measured = p.metrics;
  return c;
}

const std::vector<ManoeuvreCase>& Cases() {
  static const std::vector<ManoeuvreCase> cases = {
      ShortCase("dive_climb_1p5.yaml", "1.5 m/s"), ShortCase("dive_climb_2p3.yaml", "2.3 m/s")};
  return cases;
}

TEST(ManoeuvreFit, RecoversKnownGainsFromSimulatedMetrics) {
  const std::vector<ManoeuvreParameter> params = {
      ResolveManoeuvreParameter("control.feedback.bowplane.depth", Theseus(), Declared()),
      ResolveManoeuvreParameter("control.feedback.sternplane.pitch", Theseus(), Declared())};
  EXPECT_DOUBLE_EQ(params[0].def.reference, Declared().feedback(kBowplane, kDepth));
  const ManoeuvreFit fit = FitManoeuvres(Theseus(), Declared(), params, Cases());
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_TRUE(fit.converged) << fit.message;
  EXPECT_GT(fit.chi2_start, 100.0);  // the declared gains are visibly wrong for these metrics
  EXPECT_LT(fit.chi2, 1e-2 * fit.chi2_start);
  // Noise-free metrics: the truth within 3 % and well inside the measurement-sigma band.
  EXPECT_NEAR(fit.value[0], kTrueDepthGain, 0.03 * kTrueDepthGain);
  EXPECT_NEAR(fit.value[1], kTruePitchGain, 0.03 * kTruePitchGain);
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(fit.sigma[k], 0);
    EXPECT_TRUE(std::isfinite(fit.sigma[k]));
    EXPECT_LT(std::abs(fit.value[k] - (k == 0 ? kTrueDepthGain : kTruePitchGain)), 3 * fit.sigma[k]);
  }
  EXPECT_EQ(fit.identifiability.correlation.rows(), 2);
}

TEST(ManoeuvreFit, CrossValidationKeepsOnlyWhatLowersTheHeldOutError) {
  SIMAUV_HEAVY_TEST();  // lighter: ManoeuvreFit.RecoversKnownGainsFromSimulatedMetrics
  // The depth gain is wrong in the declared loop, the yaw gain plays no part in a dive at
  // constant heading: the first is kept, the second cannot lower the held-out error.
  ControllerGains truth = Declared();
  truth.feedback(kBowplane, kDepth) = kTrueDepthGain;
  std::vector<ManoeuvreCase> cases = Cases();
  for (ManoeuvreCase& c : cases)
    c.measured = PredictManoeuvre(Theseus(), truth, c, c.spec.environment).metrics;
  ManoeuvreFitOptions o;
  o.max_iterations = 8;
  const ManoeuvreCrossValidation cv = CrossValidateManoeuvres(Theseus(), Declared(),
      {"control.feedback.rudder.yaw", "control.feedback.bowplane.depth"}, cases, o);
  ASSERT_TRUE(cv.ok) << cv.message;
  ASSERT_EQ(cv.kept.size(), 1u);
  EXPECT_EQ(cv.kept[0], "control.feedback.bowplane.depth");
  EXPECT_LT(cv.held_out_rms, 0.05 * cv.baseline_held_out_rms);
  ASSERT_EQ(cv.folds.size(), 2u);
  for (const ManoeuvreFold& f : cv.folds)
    EXPECT_NEAR(f.fit.value[0], kTrueDepthGain, 0.03 * kTrueDepthGain);
}

TEST(ManoeuvreFit, UnknownParameterIsNamed) {
  try {
    ResolveManoeuvreParameter("control.feedback.bowplane.dpeth", Theseus(), Declared());
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.feedback.bowplane.dpeth"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace simauv::identify
