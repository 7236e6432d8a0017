// identify/ on logs it did not make (issue 11): a truth vehicle FOLDER (the declared one with a
// quantity rewritten by the folder writer) flown closed loop by core's RunMission (CVODE), with
// seeded coloured AR(1) sensor noise added here, not by identify's synthetic generator.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "core/mission.h"
#include "identify/effects.h"
#include "identify/residual_analysis.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/identify/truth_logs.h"
#include "missions/vehicle_writer.h"

namespace simauv::identify {
namespace {

namespace fs = std::filesystem;

const fs::path kTheseus = test::TheseusFolder();

using test::Gains;
using test::Theseus;

// The truth vehicle as a folder: theseus with its cg moved `dx_m` aft-to-fore, written and read
// back, so the truth comes from files as a user's would.
Vehicle TruthFolder(double dx_m, const std::string& tag) {
  Vehicle v = Theseus();
  v.mass.cg_m(0) += dx_m;
  const fs::path out = fs::temp_directory_path() / ("simauv_identify_truth_" + tag);
  fs::remove_all(out);
  WriteVehicleFolder(kTheseus, v, {VehicleQuantityKey("cg_x", v, "truth for the test")}, out);
  return ReadVehicle(out);
}

struct Leg {
  double stw_mps, heading_deg;
};

// Four legs on four headings at two speeds, each with a 5 m depth step, a 30 deg heading step
// and a 0.3 m/s speed step; sampled at 2 Hz (noise-free).
std::vector<LoggedRun> Fly(const Vehicle& truth, const Eigen::Vector3d& current_N_mps, double seconds) {
  const std::vector<Leg> legs = {{1.5, 0}, {2.0, 90}, {1.5, 180}, {2.0, 270}};
  std::vector<LoggedRun> out;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    MissionSpec m;
    m.name = "leg";
    m.start_depth_m = 50;
    m.start_heading_rad = legs[k].heading_deg / kDegPerRad;
    m.start_stw_mps = legs[k].stw_mps;
    m.environment.current_N_mps = current_N_mps;
    m.mode = NavigationMode::kHeading;
    auto sp = [&](double t, double depth, double dpsi_deg, double dspeed) {
      TimedSetPoints ts;
      ts.t_s = t;
      ts.set_points.depth_m = depth;
      ts.set_points.heading_rad = (legs[k].heading_deg + dpsi_deg) / kDegPerRad;
      ts.set_points.speed_control = true;
      ts.set_points.sog_mps = legs[k].stw_mps + dspeed;
      return ts;
    };
    const double T = seconds;
    m.schedule = {sp(0, 50, 0, 0), sp(0.2 * T, 55, 0, 0), sp(0.4 * T, 55, 30, 0), sp(0.6 * T, 50, 30, 0),
        sp(0.75 * T, 50, 30, 0.3)};
    m.output_interval_s = 0.5;
    m.stop.max_time_s = T;
    ControllerGains g = Gains();
    g.rate_hz = std::max(g.rate_hz, 2.0);
    const MissionResult res = RunMission(truth, g, m);
    EXPECT_TRUE(res.ok) << res.message;
    LoggedRun lr;
    lr.label = "leg " + std::to_string(k + 1);
    lr.plane_rad.assign(truth.planes.size(), {});
    using I = StateIndex;
    for (const MissionSample& s : res.samples) {
      const auto& x = s.x;
      const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
      const Eigen::Matrix3d R =
          RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
      const Eigen::Vector3d vg = R * x.segment<3>(I::kU) + current_N_mps;
      lr.t_s.push_back(s.t_s);
      const double y[kNumLogChannels] = {x(I::kNorth), x(I::kEast), x(I::kDown), e(0), e(1),
          std::fmod(e(2) + 4 * M_PI, 2 * M_PI), x(I::kU), x(I::kV), x(I::kW), x(I::kP), x(I::kQ),
          x(I::kR), vg.head<2>().norm(), x.segment<3>(I::kU).norm()};
      for (int c = 0; c < kNumLogChannels; ++c) lr.y[c].push_back(y[c]);
      for (std::size_t i = 0; i < truth.planes.size(); ++i)
        lr.plane_rad[i].push_back(x(I::kDelta + static_cast<int>(i)));
      lr.rpm.push_back(x(I::kPropN) * 60.0);
      lr.fore_kg.push_back(x(I::kFore));
      lr.aft_kg.push_back(x(I::kAft));
    }
    out.push_back(std::move(lr));
  }
  return out;
}

// Coloured sensor noise: AR(1) with coefficient phi per sample and stationary sigma per channel
// (an INS/DVL-like level: 0.5 m position, 0.02 m depth, 0.05 deg roll and pitch, 0.1 deg
// heading, 0.01 m/s velocity, 0.02 deg/s rates, 0.02 m/s speeds), 0.05 deg on the planes.
std::vector<LoggedRun> WithAr1Noise(std::vector<LoggedRun> runs, double phi, unsigned long seed) {
  const double d = 1 / kDegPerRad;
  const std::array<double, kNumLogChannels> sigma = {0.5, 0.5, 0.02, 0.05 * d, 0.05 * d, 0.1 * d, 0.01,
      0.01, 0.01, 0.02 * d, 0.02 * d, 0.02 * d, 0.02, 0.02};
  return test::WithAr1Noise(std::move(runs), phi, sigma, 0.05 * d, seed);
}

std::string Added(const LogEffectSearch& s) {
  std::string a;
  for (const AddedEffect& e : s.added) a += e.name + " (" + e.evidence + "); ";
  return a;
}

std::string Unexplained(const ResidualAnalysis& ra) {
  std::string a;
  for (const auto& u : ra.unexplained) a += u + "\n";
  return a;
}

TEST(IdentifySimulatedLogs, LargeCgOffsetAndSmallCurrentAreBothFound) {
  // 10 mm of cg shift (119 kg m of trim moment: pitch residuals of degrees) and a 0.08 m/s
  // current: with the channel weights frozen at the declared model's misfit, the current
  // could not become significant after the cg offset.
  const double dx = 0.010, current = 0.08;
  const Vehicle truth = TruthFolder(dx, "cg_current");
  const std::vector<LoggedRun> runs =
      WithAr1Noise(Fly(truth, Eigen::Vector3d(current, 0, 0), 150), 0.6, 11);
  const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  bool cg = false, cur = false;
  for (const AddedEffect& e : s.added) {
    if (e.name == "longitudinal cg offset (static trim)") {
      cg = true;
      const FittedParameter& p = e.parameters.at(0);
      EXPECT_NEAR(p.value, truth.mass.cg_m(0), std::max(5 * p.sigma_inflated, 0.1 * dx)) << p.label;
    }
    if (e.name == "ocean current") {
      cur = true;
      for (const FittedParameter& p : e.parameters) {
        const double want = p.label.rfind("current_north", 0) == 0 ? current : 0.0;
        EXPECT_NEAR(p.value, want, std::max(5 * p.sigma_inflated, 0.02)) << p.label;
      }
    }
  }
  EXPECT_TRUE(cg) << Added(s);
  EXPECT_TRUE(cur) << Added(s);
  // The weights were re-estimated after the first effect: the SOG sigma fell.
  ASSERT_GE(s.sigma_rounds.size(), 2u);
  EXPECT_LT(s.sigma_rounds.back()[kChSog], s.sigma_rounds.front()[kChSog]);
  const ResidualAnalysis after = AnalyseResiduals(s.final);
  EXPECT_TRUE(after.unexplained.empty()) << Unexplained(after);
}

class IdentifyCleanSeeds : public ::testing::TestWithParam<unsigned long> {};

TEST_P(IdentifyCleanSeeds, NothingAddedAndNothingUnexplained) {
  const std::vector<LoggedRun> runs =
      WithAr1Noise(Fly(Theseus(), Eigen::Vector3d::Zero(), 150), 0.6, GetParam());
  const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  EXPECT_TRUE(s.added.empty()) << Added(s);
  const ResidualAnalysis after = AnalyseResiduals(s.final);
  EXPECT_TRUE(after.unexplained.empty()) << Unexplained(after);
  EXPECT_TRUE(s.converged);
  // The model-free noise of pitch against the noise put in (0.05 deg, AR(1) 0.6).
  for (const ChannelResiduals& c : after.channels)
    if (c.channel == kChPitch) {
      EXPECT_NEAR(c.noise, 0.05, 0.025) << "pitch noise";
      EXPECT_NEAR(c.noise_phi, 0.6, 0.25) << "pitch noise phi";
    }
}

INSTANTIATE_TEST_SUITE_P(TwoSeeds, IdentifyCleanSeeds, ::testing::Values(3ul, 4ul));

TEST(IdentifySimulatedLogs, PeriodicPitchDisturbanceIsReportedAsUnexplained) {
  // A 0.3 deg, 23 s periodic disturbance in the logged pitch (a sensor mounting resonance,
  // say): no candidate explains it.  It must be said, and nothing spurious added.
  std::vector<LoggedRun> runs = WithAr1Noise(Fly(Theseus(), Eigen::Vector3d::Zero(), 150), 0.6, 5);
  for (LoggedRun& r : runs)
    for (std::size_t j = 0; j < r.size(); ++j)
      r.y[kChPitch][j] += 0.3 / kDegPerRad * std::sin(2 * M_PI * r.t_s[j] / 23.0);
  const LogProblem P(Theseus(), Environment{}, runs, LogFitOptions{});
  const LogEffectSearch s = SearchLogEffects(P, {}, EffectSearchOptions{});
  EXPECT_TRUE(s.added.empty()) << Added(s);
  const ResidualAnalysis after = AnalyseResiduals(s.final);
  bool pitch = false;
  for (const ChannelResiduals& c : after.channels)
    if (c.channel == kChPitch) {
      pitch = c.unexplained;
      // The disturbance's RMS is 0.21 deg against 0.05 deg of noise: the model-free noise must
      // not swallow it (at most 1.5 of the truth), and the period is the one put in.
      EXPECT_LT(c.noise, 0.075) << c.statement;
      EXPECT_NEAR(c.period_s, 23.0, 3.0) << c.statement;
    }
  EXPECT_TRUE(pitch) << Unexplained(after);
}

}  // namespace
}  // namespace simauv::identify
