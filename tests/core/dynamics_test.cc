// Invariants and analytic oracles of the 6-DOF equations.
#include "core/dynamics.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <random>

#include "core/hull_coefficients.h"
#include "core/simulator.h"
#include "tests/core/test_vehicle.h"

namespace simauv {
namespace {

using I = StateIndex;

TEST(Dynamics, AddedMassMatrixIsSymmetricPositiveDefinite) {
  const Vehicle v = testing::MakeTestTorpedo();
  const Mat6T<double> MA = AddedMassMatrix<double>(v.hull, 1025.0);
  EXPECT_LT((MA - MA.transpose()).norm(), 1e-9 * MA.norm());
  Eigen::SelfAdjointEigenSolver<Mat6T<double>> es(MA);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

// With every damping and applied force removed (no hull derivatives except added mass, no
// planes, no crossflow, screw stopped, W = B with cg at cb), the Kirchhoff equations
// conserve kinetic energy.  Over 600 s of tumbling the drift stays at integrator level.
TEST(Dynamics, KirchhoffKineticEnergyConservedWithoutDamping) {
  Vehicle v = testing::MakeTestTorpedo(0.0, /*with_damping=*/false);
  Environment env;
  StateVector<double> x = InitialState(v, 100.0, 0.0, 0.0);
  x.segment<6>(I::kU) << 1.5, 0.3, -0.2, 0.05, 0.08, -0.06;
  const double e0 = KineticEnergy<double>(v, env, x);
  IntegratorOptions opt;
  opt.relative_tolerance = 1e-10;
  opt.abs_tol_velocity = 1e-12;
  opt.abs_tol_quaternion = 1e-12;
  Integrator integ(v, env, opt);
  integ.Reset(0, x);
  double max_rel = 0;
  for (int k = 1; k <= 60; ++k) {
    ASSERT_TRUE(integ.AdvanceTo(10.0 * k).ok);
    const double e = KineticEnergy<double>(v, env, integ.state());
    max_rel = std::max(max_rel, std::abs(e - e0) / e0);
  }
  EXPECT_LT(max_rel, 1e-6);
  const double qn = integ.state().segment<4>(I::kQw).norm();
  EXPECT_NEAR(qn, 1.0, 1e-8);
}

// A neutrally buoyant, bottom-heavy vehicle at rest, pitched by a small angle, oscillates
// with T = 2 pi sqrt(I_eff / (W BG)), I_eff = I_yy,O + M_qdot' - (m zg)^2 / (m + X_udot')
// (the surge-pitch coupling of an offset cg in M_RB).
TEST(Dynamics, HydrostaticPitchPeriodMatchesAnalytic) {
  const double bg = 0.05;
  Vehicle v = testing::MakeTestTorpedo(bg, /*with_damping=*/false);
  Environment env;
  const MassProperties<double> mp = CombinedMass<double>(v, 0.0, 0.0, 0.0);
  const Mat6T<double> M =
      RigidBodyMassMatrix<double>(mp) + AddedMassMatrix<double>(v.hull, env.rho_kgpm3);
  const double I_eff = M(4, 4) - M(0, 4) * M(4, 0) / M(0, 0);
  const double W = mp.mass_kg * env.gravity_mps2;
  const double T_analytic = 2 * M_PI * std::sqrt(I_eff / (W * bg));

  StateVector<double> x = InitialState(v, 100.0, 0.0, 0.0);
  const double theta0 = 0.5 * M_PI / 180;
  x.segment<4>(I::kQw) = QuaternionFromEuler(0, theta0, 0);
  IntegratorOptions opt;
  opt.relative_tolerance = 1e-9;
  opt.abs_tol_velocity = 1e-11;
  opt.abs_tol_quaternion = 1e-12;
  Integrator integ(v, env, opt);
  integ.Reset(0, x);
  // Find upward zero crossings of pitch rate q (maxima of -theta... any same-phase crossing).
  std::vector<double> crossings;
  double prev_q = 0, prev_t = 0;
  const double dt = 0.01;
  for (double t = dt; t < 4.5 * T_analytic; t += dt) {
    ASSERT_TRUE(integ.AdvanceTo(t).ok);
    const double q = integ.state()(I::kQ);
    if (prev_q < 0 && q >= 0) crossings.push_back(prev_t + (t - prev_t) * (-prev_q) / (q - prev_q));
    prev_q = q;
    prev_t = t;
  }
  ASSERT_GE(crossings.size(), 3u);
  const double T_sim = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  // Small-angle analytic period; at 0.5 deg the amplitude correction is ~5e-6 relative.
  EXPECT_NEAR(T_sim / T_analytic, 1.0, 1e-4) << "T_sim " << T_sim << " T_analytic " << T_analytic;
}

TEST(Dynamics, QuaternionNormStaysUnitInManoeuvre) {
  const Vehicle v = testing::MakeTestTorpedo();
  Environment env;
  StateVector<double> x = InitialState(v, 50.0, 2.0, 600.0);
  x.segment<6>(I::kU) << 2.0, 0.2, 0.1, 0.3, 0.2, 0.25;
  Integrator integ(v, env);
  integ.Reset(0, x);
  ActuatorCommand cmd;
  cmd.rpm = 600;
  cmd.plane_rad = {0.2, -0.2, 0.1, 0.15};
  integ.SetCommand(cmd);
  const AdvanceResult r = integ.AdvanceTo(200.0);
  ASSERT_TRUE(r.ok) << r.message;
  // The norm correction holds |q| at the integrator's relative tolerance (1e-6), not
  // drifting with time: within 10 tolerances after 200 s of tumbling manoeuvre.
  EXPECT_NEAR(integ.state().segment<4>(I::kQw).norm(), 1.0, 1e-5);
}

// Hydrodynamics see the water, navigation the ground: at rest in the water, the vehicle
// drifts with the current and feels no hydrodynamic force.
TEST(Dynamics, VehicleAtRestInWaterDriftsWithCurrent) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  env.current_N_mps = Vec3(0.3, -0.2, 0.0);
  StateVector<double> x = InitialState(v, 20.0, 0.0, 0.0);
  const StateVector<double> xd = StateDerivative<double>(v, env, x, ActuatorCommand{});
  EXPECT_NEAR(xd(I::kNorth), 0.3, 1e-12);
  EXPECT_NEAR(xd(I::kEast), -0.2, 1e-12);
  EXPECT_LT(xd.segment<6>(I::kU).norm(), 1e-9);
}

// The propeller torque reaction rolls the hull opposite to a right-handed screw.
TEST(Dynamics, PropellerTorqueReactionRollsToPort) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  StateVector<double> x = InitialState(v, 20.0, 2.0, 600.0);
  DynamicsOutputs<double> out;
  StateDerivative<double>(v, env, x, ActuatorCommand{}, &out);
  EXPECT_GT(out.propeller_torque_Nm, 0.0);
  EXPECT_NEAR(out.tau_prop(3), -out.propeller_torque_Nm, 1e-12);
}

// Fouling factors (issue 11): thrust and torque scale by their factors at one rpm and
// advance speed; the default 1 leaves the screw as it was, bit for bit.
TEST(Dynamics, ThrustAndTorqueFactorsScaleTheScrewLoad) {
  Vehicle v = testing::MakeTestTorpedo(0.02);
  const Environment env;
  const StateVector<double> x = InitialState(v, 20.0, 2.0, 600.0);
  DynamicsOutputs<double> clean, fouled;
  StateDerivative<double>(v, env, x, ActuatorCommand{}, &clean);
  v.propulsion.thrust_factor = 0.9;
  v.propulsion.torque_factor = 1.1;
  StateDerivative<double>(v, env, x, ActuatorCommand{}, &fouled);
  EXPECT_NEAR(fouled.thrust_N, 0.9 * clean.thrust_N, 1e-9 * clean.thrust_N);
  EXPECT_NEAR(
      fouled.propeller_torque_Nm, 1.1 * clean.propeller_torque_Nm, 1e-9 * clean.propeller_torque_Nm);
  EXPECT_NEAR(fouled.tau_prop(0), 0.9 * clean.tau_prop(0), 1e-9 * std::abs(clean.tau_prop(0)));
}

// Hull compression: level at depth d the buoyancy falls by rho g kappa d, along +z (down),
// and its moment is that of a force at cb (here at the origin: none about y).
TEST(Dynamics, HullCompressionLowersBuoyancyLinearlyWithDepth) {
  Vehicle v = testing::MakeTestTorpedo(0.02);
  const Environment env;
  const double kappa = 2e-5, depth = 80.0;
  const StateVector<double> x = InitialState(v, depth, 0.0, 0.0);
  DynamicsOutputs<double> rigid, compressed;
  StateDerivative<double>(v, env, x, ActuatorCommand{}, &rigid);
  v.mass.volume_loss_m3_per_m = kappa;
  StateDerivative<double>(v, env, x, ActuatorCommand{}, &compressed);
  const Vec6T<double> d = compressed.tau_hydrostatic - rigid.tau_hydrostatic;
  const double expected = env.rho_kgpm3 * env.gravity_mps2 * kappa * depth;
  EXPECT_NEAR(d(2), expected, 1e-9 * expected);
  EXPECT_NEAR(d(0), 0.0, 1e-9);
  EXPECT_NEAR(d(4), -v.mass.cb_m(0) * expected, 1e-9 * expected);
}

// Virtual commands through the cruciform mixing give the SNAME force senses.
TEST(Dynamics, MixedCommandsGiveSnameSigns) {
  const Vehicle v = testing::MakeTestTorpedo(0.0);
  StateVector<double> x = InitialState(v, 20.0, 2.0, 0.0);
  auto wrench = [&](int virt) {
    Vec6T<double> tau = Vec6T<double>::Zero();
    Eigen::Vector4d c = Eigen::Vector4d::Zero();
    c(virt) = 0.1;
    for (std::size_t i = 0; i < v.planes.size(); ++i)
      tau += PlaneWrench<double>(v.planes[i], v.mixing[0].row(i).dot(c), x.segment<6>(0), 1025);
    return tau;
  };
  const Vec6T<double> ds = wrench(kSternplane), dr = wrench(kRudder), dk = wrench(kRollCommand);
  EXPECT_LT(ds(2), 0.0);
  EXPECT_LT(ds(4), 0.0);
  EXPECT_NEAR(ds(1), 0.0, 1e-9);
  EXPECT_GT(dr(1), 0.0);
  EXPECT_LT(dr(5), 0.0);
  EXPECT_GT(dk(3), 0.0);
  EXPECT_NEAR(dk(1), 0.0, 1e-9);
  EXPECT_NEAR(dk(2), 0.0, 1e-9);
}

// The templated right-hand side with Jets agrees with central finite differences.
TEST(Dynamics, JetDerivativeMatchesFiniteDifferences) {
  const Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  env.current_N_mps = Vec3(0.1, 0.05, 0);
  StateVector<double> x = InitialState(v, 30.0, 1.8, 500.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  x.segment<6>(I::kU) +=
      Vec6T<double>(0.0, 0.1 * U(rng), 0.1 * U(rng), 0.05 * U(rng), 0.03 * U(rng), 0.03 * U(rng));
  x.segment<4>(I::kQw) = QuaternionFromEuler(0.1, -0.05, 0.7);
  for (int i = 0; i < 4; ++i) x(I::kDelta + i) = 0.1 * U(rng);
  x(I::kFore) = 3.5;
  x(I::kAft) = 4.5;
  ActuatorCommand cmd;
  cmd.rpm = 520;
  cmd.plane_rad = {0.1, -0.05, 0.02, 0.0};
  cmd.fore_fill_kg = 4;
  cmd.aft_fill_kg = 4;

  using J = ceres::Jet<double, I::kSize>;
  const VehicleT<J> vj = v.Cast<J>();
  StateVector<J> xj;
  for (int i = 0; i < I::kSize; ++i) xj(i) = J(x(i), i);
  const StateVector<J> fj = StateDerivative<J>(vj, env.Cast<J>(), xj, cmd);
  double worst = 0;
  for (int j = 0; j < I::kSize; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x(j)));
    StateVector<double> xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    const StateVector<double> fd =
        (StateDerivative<double>(v, env, xp, cmd) - StateDerivative<double>(v, env, xm, cmd)) / (2 * h);
    for (int i = 0; i < I::kSize; ++i) {
      const double err = std::abs(fj(i).v(j) - fd(i)) / (1.0 + std::abs(fd(i)));
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-5) << "d xdot[" << i << "] / d x[" << j << "]: jet " << fj(i).v(j) << " fd "
                           << fd(i);
    }
  }
  EXPECT_LT(worst, 1e-5);
}

// The same code differentiates with respect to a refittable parameter (P/D).
TEST(Dynamics, JetParameterDerivativeMatchesFiniteDifferences) {
  Vehicle v = testing::MakeTestTorpedo(0.02);
  Environment env;
  StateVector<double> x = InitialState(v, 30.0, 1.8, 500.0);
  using J = ceres::Jet<double, 1>;
  VehicleT<J> vj = v.Cast<J>();
  vj.propulsion.pitch_ratio = J(v.propulsion.pitch_ratio, 0);
  StateVector<J> xj = x.cast<J>();
  const double dudot = StateDerivative<J>(vj, env.Cast<J>(), xj, ActuatorCommand{})(I::kU).v(0);
  const double h = 1e-6;
  Vehicle vp = v, vm = v;
  vp.propulsion.pitch_ratio += h;
  vm.propulsion.pitch_ratio -= h;
  const double fd = (StateDerivative<double>(vp, env, x, ActuatorCommand{})(I::kU) -
                        StateDerivative<double>(vm, env, x, ActuatorCommand{})(I::kU)) /
                    (2 * h);
  EXPECT_NEAR(dudot, fd, 1e-6 * (1 + std::abs(fd)));
  EXPECT_GT(dudot, 0.0);  // more pitch, more thrust
}

// A coefficient whose value is zero still has a derivative: the refit of Mq = 0 (Theseus's
// estimate gives no rate derivative) must see dM/dMq = 0.5 rho L^4 u q, not 0.
TEST(Dynamics, JetDerivativeOfAZeroCoefficientMatchesFiniteDifferences) {
  Vehicle v = testing::MakeTestTorpedo(0.02);
  const int mq = *HullTermIndex("Mq");
  v.hull.prime[mq] = 0.0;
  Environment env;
  StateVector<double> x = InitialState(v, 30.0, 1.8, 500.0);
  x(I::kQ) = 0.05;  // pitching
  using J = ceres::Jet<double, 1>;
  VehicleT<J> vj = v.Cast<J>();
  vj.hull.prime[mq] = J(0.0, 0);
  StateVector<J> xj = x.cast<J>();
  const double dqdot = StateDerivative<J>(vj, env.Cast<J>(), xj, ActuatorCommand{})(I::kQ).v(0);
  const double h = 1e-6;
  Vehicle vp = v, vm = v;
  vp.hull.prime[mq] += h;
  vm.hull.prime[mq] -= h;
  const double fd = (StateDerivative<double>(vp, env, x, ActuatorCommand{})(I::kQ) -
                        StateDerivative<double>(vm, env, x, ActuatorCommand{})(I::kQ)) /
                    (2 * h);
  EXPECT_NEAR(dqdot, fd, 1e-6 * (1 + std::abs(fd)));
  EXPECT_GT(std::abs(fd), 1e-3) << "Mq acts on a pitching vehicle";
}

}  // namespace
}  // namespace simauv
