// The dead-reckoning EKF against analytic dead-reckoning drift: a DVL scale factor error k
// makes the estimate run ahead by k x distance travelled, a heading bias b puts it off to the
// side by 2 sin(b/2) x distance; both errors are a linear map of the displacement, so they
// cancel on an out-and-back track; a fix pulls the error down to the fix's accuracy and a
// few fixes along a leg teach the filter the scale factor.
#include "core/navigation_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/navigation.h"
#include "core/sensors.h"

namespace simauv {
namespace {

using I = StateIndex;
constexpr double kDeg = M_PI / 180;

// A kinematic truth: level, at `speed` through still water on heading `psi`, at (n, e).
StateVector<double> Straight(double n, double e, double psi, double speed, double depth = 50) {
  StateVector<double> x = StateVector<double>::Zero();
  x(I::kU) = speed;
  x(I::kNorth) = n;
  x(I::kEast) = e;
  x(I::kDown) = depth;
  x.segment<4>(I::kQw) = QuaternionFromEuler(0, 0, psi);
  return x;
}

struct Track {
  SensorSpec spec;
  SensorErrors errors;
  FixSources fixes;
  double bottom_m = 100;
};

// Flies the kinematic track: `legs` of (heading, seconds) at 2 m/s from the origin at 2 Hz,
// feeding the filter from the instruments; calls `each(t, true_ne, filter, distance)` after
// every tick.
template <typename F>
void Fly(const std::vector<std::pair<double, double>>& legs, NavigationFilter* filter,
    SensorSuite* sensors, F each) {
  const double dt = 0.5, speed = 2.0;
  Eigen::Vector2d ne(0, 0);
  double t = 0, distance = 0;
  Environment env;
  for (const auto& [psi, duration] : legs) {
    for (int k = 0; k < std::lround(duration / dt); ++k) {
      ne += dt * speed * Eigen::Vector2d(std::cos(psi), std::sin(psi));
      t += dt;
      distance += dt * speed;
      const SensorReadings r = sensors->Read(t, Straight(ne(0), ne(1), psi, speed), env);
      filter->Predict(dt, r.dvl_B, r.roll_rad, r.pitch_rad, r.heading_rad);
      if (r.fix_ne_m) filter->UpdateFix(*r.fix_ne_m, r.fix_noise_m);
      each(t, ne, *filter, distance);
    }
  }
}

SensorSpec Noisy() {
  SensorSpec s;
  s.dvl_max_altitude_m = 200;
  s.dvl_noise_mps = 0.005;
  s.heading_noise_rad = 0.02 * kDeg;
  s.dvl_scale_error = 0.005;  // the filter's prior only: the run's error is set below
  s.beacon_fix_noise_m = 2.0;
  s.beacon_fix_interval_s = 1e9;  // one fix, the first tick within range
  return s;
}

// error(d) = k d along the track for a DVL reading (1 + k) x the true velocity, within a band
// of 2 % of k d plus 0.5 m for the DVL's white noise (sigma dt sqrt(N): 0.1 m after 5 km).
TEST(NavigationFilter, ScaleFactorErrorDriftsAsScaleTimesDistance) {
  Track run;
  run.spec = Noisy();
  run.errors.dvl_scale_error = 0.01;
  SensorSuite sensors(run.spec, run.errors, 7, run.fixes, run.bottom_m);
  NavigationFilter filter(FilterOptionsFor(run.spec, 1.0), 0, 0);
  int checked = 0;
  Fly({{30 * kDeg, 2500}}, &filter, &sensors,
      [&](double, const Eigen::Vector2d& ne, const NavigationFilter& f, double d) {
        if (std::fmod(d, 500.0) > 1e-9) return;
        const double err = std::hypot(f.north_m() - ne(0), f.east_m() - ne(1));
        EXPECT_NEAR(err, 0.01 * d, 0.02 * 0.01 * d + 0.5) << "at " << d << " m";
        // ... and it runs ahead, along the track.
        const double along =
            (f.north_m() - ne(0)) * std::cos(30 * kDeg) + (f.east_m() - ne(1)) * std::sin(30 * kDeg);
        EXPECT_GT(along, 0.9 * 0.01 * d - 0.5);
        ++checked;
      });
  EXPECT_EQ(checked, 10);
}

// A constant heading bias b: the estimate is off by the chord 2 sin(b/2) d.
TEST(NavigationFilter, HeadingBiasDriftsAsChordTimesDistance) {
  Track run;
  run.spec = Noisy();
  run.errors.heading_bias_rad = 0.5 * kDeg;
  SensorSuite sensors(run.spec, run.errors, 3, run.fixes, run.bottom_m);
  NavigationFilter filter(FilterOptionsFor(run.spec, 1.0), 0, 0);
  double last_err = 0, last_d = 0;
  Fly({{-100 * kDeg, 2000}}, &filter, &sensors,
      [&](double, const Eigen::Vector2d& ne, const NavigationFilter& f, double d) {
        last_err = std::hypot(f.north_m() - ne(0), f.east_m() - ne(1));
        last_d = d;
      });
  EXPECT_NEAR(last_err, 2 * std::sin(0.25 * kDeg) * last_d, 0.02 * 0.0087 * last_d + 0.5);
}

// Out 3 km and back on the reciprocal heading: the constant errors are a linear map of the
// displacement ((1 + k) Rz(b) - I), so the return error is the noise's, not k x 6 km = 60 m.
TEST(NavigationFilter, ConstantErrorsCancelOnAnOutAndBackTrack) {
  Track run;
  run.spec = Noisy();
  run.errors.dvl_scale_error = 0.01;
  run.errors.heading_bias_rad = 0.5 * kDeg;
  SensorSuite sensors(run.spec, run.errors, 11, run.fixes, run.bottom_m);
  NavigationFilter filter(FilterOptionsFor(run.spec, 1.0), 0, 0);
  double err = 0, mid = 0;
  Fly({{10 * kDeg, 1500}, {190 * kDeg, 1500}}, &filter, &sensors,
      [&](double t, const Eigen::Vector2d& ne, const NavigationFilter& f, double) {
        err = std::hypot(f.north_m() - ne(0), f.east_m() - ne(1));
        if (std::abs(t - 1500) < 1e-9) mid = err;
      });
  EXPECT_GT(mid, 25.0);  // about (k, b) x 3 km = 30.5 m at the far end
  EXPECT_LT(err, 1.0);
}

// A beacon fix 2 km along (error 20 m from a 1 % scale error) brings the error to the fix's
// accuracy (2 m per axis: within 3 sigma of the 2-D error), and fixes every 500 m let the
// filter learn the scale factor so that the drift afterwards is a fraction of k x distance.
TEST(NavigationFilter, FixesPullTheErrorDownAndTeachTheScaleFactor) {
  Track run;
  run.spec = Noisy();
  run.spec.dvl_scale_error = 0.02;  // the filter's prior on k
  run.errors.dvl_scale_error = 0.01;
  run.fixes.beacon = true;
  run.fixes.beacon_ned_m = Eigen::Vector3d(2000, 0, 0);
  run.fixes.beacon_range_m = 60;  // the first tick within 60 m slant range of the beacon
  SensorSuite sensors(run.spec, run.errors, 5, run.fixes, run.bottom_m);
  NavigationFilter filter(FilterOptionsFor(run.spec, 1.0), 0, 0);
  double before = 0, after = 0;
  bool fixed = false;
  Eigen::Vector2d last_ne(0, 0);
  Fly({{0.0, 1000}}, &filter, &sensors,
      [&](double, const Eigen::Vector2d& ne, const NavigationFilter& f, double) {
        const double err = std::hypot(f.north_m() - ne(0), f.east_m() - ne(1));
        const double fix_jump = (Eigen::Vector2d(f.north_m(), f.east_m()) - last_ne).norm();
        if (!fixed && fix_jump > 5.0) {  // the tick the fix came in
          fixed = true;
          after = err;
        } else if (!fixed) {
          before = err;
        }
        last_ne = Eigen::Vector2d(f.north_m(), f.east_m());
      });
  ASSERT_TRUE(fixed);
  EXPECT_NEAR(before, 0.01 * 1940, 1.5);
  EXPECT_LT(after, 3 * 2.0 * std::sqrt(2.0));

  // Fixes every 500 m (beacon always in range, fixes every 250 s).
  Track every = run;
  every.spec.beacon_fix_interval_s = 250;
  every.fixes.beacon_ned_m = Eigen::Vector3d(0, 0, 0);
  every.fixes.beacon_range_m = 1e6;
  SensorSuite s2(every.spec, every.errors, 9, every.fixes, every.bottom_m);
  NavigationFilter f2(FilterOptionsFor(every.spec, 1.0), 0, 0);
  Fly({{0.0, 2000}}, &f2, &s2, [](double, const Eigen::Vector2d&, const NavigationFilter&, double) {});
  EXPECT_NEAR(f2.scale_error(), 0.01, 0.003);
  EXPECT_LT(std::sqrt(f2.covariance()(NavigationFilter::kScale, NavigationFilter::kScale)), 0.003);
}

// Out of bottom-lock range the DVL tracks the water: in a 0.2 m/s cross current the dead
// reckoning misses the set, 0.2 m/s x t; in range it sees the ground and does not.
TEST(NavigationFilter, WaterTrackMissesTheCurrentBottomTrackDoesNot) {
  for (const bool lock : {true, false}) {
    SensorSpec spec = Noisy();
    spec.dvl_max_altitude_m = lock ? 200 : 10;
    SensorSuite sensors(spec, SensorErrors{}, 1, FixSources{}, 100);
    NavigationFilter filter(FilterOptionsFor(spec, 1.0), 0, 0);
    Environment env;
    env.current_N_mps = Vec3(0, 0.2, 0);
    Eigen::Vector2d ne(0, 0);
    const double dt = 0.5;
    for (int k = 1; k <= 2000; ++k) {
      ne += dt * Eigen::Vector2d(2.0, 0.2);  // 2 m/s north through the water, set east
      const SensorReadings r = sensors.Read(k * dt, Straight(ne(0), ne(1), 0, 2.0), env);
      EXPECT_EQ(r.bottom_lock, lock);
      filter.Predict(dt, r.dvl_B, r.roll_rad, r.pitch_rad, r.heading_rad);
    }
    const double miss = std::hypot(filter.north_m() - ne(0), filter.east_m() - ne(1));
    if (lock) EXPECT_LT(miss, 0.5);
    else EXPECT_NEAR(miss, 0.2 * 1000, 1.0);
  }
}

// The prediction's Jacobian against central differences of the prediction itself.
TEST(NavigationFilter, PredictionJacobianMatchesFiniteDifferences) {
  NavigationFilterOptions o;
  o.initial_heading_bias_rad = 0.01;
  o.initial_scale_error = 0.01;
  o.heading_drift_radps = 1e-5;
  const Eigen::Vector3d v(1.9, 0.1, -0.05);
  const double dt = 0.5, roll = 0.02, pitch = -0.05, psi = 1.1;
  // The model of the header comment, written out again: one Euler step of z.
  auto step = [&](const NavigationFilter::Vec& z) {
    const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
    const double vy = cr * v(1) - sr * v(2), vz = sr * v(1) + cr * v(2);
    const double a = cp * v(0) + sp * vz, c = vy;
    const double ps = psi - z(2);
    NavigationFilter::Vec out = z;
    out(0) += dt * (std::cos(ps) * a - std::sin(ps) * c) / (1 + z(3));
    out(1) += dt * (std::sin(ps) * a + std::cos(ps) * c) / (1 + z(3));
    out(2) += dt * z(4);
    return out;
  };
  // The filter's own step from z = (10, 20, 0, 0, 0) against the model above.
  NavigationFilter f(o, 10, 20);
  f.Predict(dt, v, roll, pitch, psi);
  NavigationFilter::Vec zz = NavigationFilter::Vec::Zero();
  zz(0) = 10;
  zz(1) = 20;
  EXPECT_NEAR((f.state() - step(zz)).norm(), 0, 1e-12);
  // F from differences about z = 0 bias/scale/drift, against P1 - Q = F P0 F^T.
  NavigationFilter::Mat F;
  for (int j = 0; j < NavigationFilter::kSize; ++j) {
    NavigationFilter::Vec h = NavigationFilter::Vec::Zero();
    h(j) = 1e-6;
    F.col(j) = (step(zz + h) - step(zz - h)) / 2e-6;
  }
  NavigationFilter::Mat P0 = NavigationFilter::Mat::Zero();
  P0(0, 0) = P0(1, 1) = 1.0;
  P0(2, 2) = 1e-4;
  P0(3, 3) = 1e-4;
  P0(4, 4) = 1e-10;
  NavigationFilter::Mat Q = NavigationFilter::Mat::Zero();
  Q(0, 0) = Q(1, 1) = std::pow(o.velocity_noise_mps * dt, 2);
  const NavigationFilter::Mat expected = F * P0 * F.transpose() + Q;
  EXPECT_NEAR((f.covariance() - expected).norm(), 0, 1e-7 * expected.norm());
}

// The noise generator: mean 0, variance 1, and the same draw for the same (seed, stream, index).
TEST(SeededNormal, IsStandardNormalAndRepeatable) {
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = SeededNormal(42, 3, static_cast<std::uint64_t>(i));
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 4.0 * std::sqrt(2.0 / n));
  EXPECT_EQ(SeededNormal(1, 2, 3), SeededNormal(1, 2, 3));
  EXPECT_NE(SeededNormal(1, 2, 3), SeededNormal(2, 2, 3));
  EXPECT_NE(SeededNormal(1, 2, 3), SeededNormal(1, 3, 3));
}

}  // namespace
}  // namespace simauv
