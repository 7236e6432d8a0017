// Tests of the hull's frictional drag (core/hull_forces.h): the ITTC-57 line and the
// speed-dependent axial drag built on it.
#include "core/hull_forces.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

namespace simauv {
namespace {

// C_F = 0.075 / (log10 Re - 2)^2 worked by hand at three decades:
//   Re 1e6: 0.075 / 4^2 = 0.075 / 16 = 0.0046875
//   Re 1e7: 0.075 / 5^2 = 0.075 / 25 = 0.003
//   Re 1e9: 0.075 / 7^2 = 0.075 / 49 = 0.00153061 (to 6 figures)
TEST(Ittc57, FrictionLineMatchesItsFormulaAtThreeReynoldsNumbers) {
  EXPECT_NEAR(Ittc57FrictionCoefficient(1e6), 0.0046875, 1e-12);
  EXPECT_NEAR(Ittc57FrictionCoefficient(1e7), 0.003, 1e-12);
  EXPECT_NEAR(Ittc57FrictionCoefficient(1e9), 0.00153061, 5e-9);
}

HullT<double> FrictionHull() {
  HullT<double> h;
  h.length_m = 10.0;
  h.friction_area_m2 = 10.0;
  h.friction_roughness = 0.0;
  return h;
}

Vec6T<double> Surge(double u) {
  Vec6T<double> nu = Vec6T<double>::Zero();
  nu(0) = u;
  return nu;
}

// L 10 m, nu 1e-6 m^2/s: u = 1 m/s is Re 1e7 (C_F 0.003), u = 10 m/s Re 1e8 (0.075 / 36 =
// 0.00208333).  X = -1/2 rho A C_F u|u|: with rho 1000, A 10 m^2,
//   1 m/s: -0.5 x 1000 x 10 x 0.003 x 1 = -15 N;  10 m/s: -5000 x 0.00208333 x 100 = -1041.67 N.
TEST(FrictionDrag, AxialForceIsTheIttcLineTimesTheAreaAtEachSpeed) {
  const HullT<double> h = FrictionHull();
  EXPECT_NEAR(FrictionDragWrench<double>(h, 1000, 1e-6, Surge(1.0))(0), -15.0, 1e-3);
  EXPECT_NEAR(FrictionDragWrench<double>(h, 1000, 1e-6, Surge(10.0))(0), -1041.667, 1e-2);
  // Astern the force reverses; only X is nonzero.
  const Vec6T<double> astern = FrictionDragWrench<double>(h, 1000, 1e-6, Surge(-1.0));
  EXPECT_NEAR(astern(0), 15.0, 1e-3);
  EXPECT_EQ(astern.tail<5>().norm(), 0.0);
  // The roughness allowance adds to C_F: 0.0004 more is 2 N at 1 m/s.
  HullT<double> rough = h;
  rough.friction_roughness = 0.0004;
  EXPECT_NEAR(FrictionDragWrench<double>(rough, 1000, 1e-6, Surge(1.0))(0), -17.0, 1e-3);
  // Off (area 0): no force.
  HullT<double> off = h;
  off.friction_area_m2 = 0;
  EXPECT_EQ(FrictionDragWrench<double>(off, 1000, 1e-6, Surge(2.0)).norm(), 0.0);
  // Smooth and finite through u = 0 (the Reynolds floor).
  EXPECT_EQ(FrictionDragWrench<double>(h, 1000, 1e-6, Surge(0.0))(0), 0.0);
}

// The Jet derivative (identify's path) against a central difference of the double model.
TEST(FrictionDrag, JetDerivativeMatchesFiniteDifferences) {
  using J = ceres::Jet<double, 2>;
  const HullT<double> h = FrictionHull();
  HullT<J> hj;
  hj.length_m = h.length_m;
  hj.friction_area_m2 = J(h.friction_area_m2, 1);
  for (double u : {0.05, 1.3, 2.2}) {
    Vec6T<J> nu = Vec6T<J>::Zero();
    nu(0) = J(u, 0);
    const J x = FrictionDragWrench<J>(hj, 1025, 1.19e-6, nu)(0);
    constexpr double kStep = 1e-6;
    const double fd = (FrictionDragWrench<double>(h, 1025, 1.19e-6, Surge(u + kStep))(0) -
                          FrictionDragWrench<double>(h, 1025, 1.19e-6, Surge(u - kStep))(0)) /
                      (2 * kStep);
    EXPECT_NEAR(x.v[0], fd, 1e-6 * std::abs(fd) + 1e-9) << u;
    EXPECT_NEAR(x.v[1], x.a / h.friction_area_m2, 1e-12 * std::abs(x.a)) << u;  // linear in A
  }
}

}  // namespace
}  // namespace simauv
