// Tests of the empirical derivative estimate (core/derivative_estimate.cc): Lamb's
// coefficients, strip theory, drag, lift, crossflow stations, lift slopes and the errors.
#include "core/derivative_estimate.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/hull_coefficients.h"
#include "core/hull_forces.h"
#include "core/hydroplanes.h"

namespace simauv {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;

// ---------------------------------------------------------------- geometry helpers

// Cylinder of overall length L and diameter D with hemispherical ends, centred on x = 0,
// stations nose first (decreasing x).
HullGeometry CapsuleGeometry(double L, double D) {
  HullGeometry g;
  g.length_m = L;
  const double R = 0.5 * D;
  const int n_cap = 20;
  for (int k = 0; k <= n_cap; ++k) {  // nose cap
    const double phi = 0.5 * kPi * k / n_cap;
    g.x_m.push_back(0.5 * L - R + R * std::cos(phi));
    g.diameter_m.push_back(D * std::sin(phi));
  }
  for (int k = 1; k < 50; ++k) {  // mid-body
    g.x_m.push_back(0.5 * L - R - k * (L - 2 * R) / 50);
    g.diameter_m.push_back(D);
  }
  for (int k = 0; k <= n_cap; ++k) {  // tail cap
    const double phi = 0.5 * kPi * k / n_cap;
    g.x_m.push_back(-(0.5 * L - R) - R * std::sin(phi));
    g.diameter_m.push_back(D * std::cos(phi));
  }
  return g;
}

// Prestero's (2001) Myring REMUS 100 profile (hydrodynamics.md s2): a = 0.191, a_offset
// 0.0165, b = 0.654, c = 0.541, c_offset 0.0368, n = 2, theta = 0.436 rad, d = 0.191 m;
// nose at body x = +0.610 m (Prestero's origin at the centre of buoyancy); 1 cm stations.
HullGeometry MyringRemusGeometry() {
  const double a = 0.191, a_off = 0.0165, b = 0.654, c = 0.541, c_off = 0.0368, n = 2.0, theta = 0.436,
               d = 0.191, x_nose = 0.610;
  const double length = (a - a_off) + b + (c - c_off);
  auto radius = [&](double xi) {
    if (xi < a - a_off) {
      const double s = (xi + a_off - a) / a;
      return 0.5 * d * std::pow(std::max(0.0, 1 - s * s), 1 / n);
    }
    if (xi < a - a_off + b) return 0.5 * d;
    const double t = xi - (a - a_off + b);
    return 0.5 * d - (3 * d / (2 * c * c) - std::tan(theta) / c) * t * t +
           (d / (c * c * c) - std::tan(theta) / (c * c)) * t * t * t;
  };
  HullGeometry g;
  g.length_m = 1.3327;
  g.crossflow_cd = 1.1;
  for (int k = 0; k * 0.01 < length - 1e-9; ++k) {
    g.x_m.push_back(x_nose - k * 0.01);
    g.diameter_m.push_back(2 * radius(k * 0.01));
  }
  g.x_m.push_back(x_nose - length);
  g.diameter_m.push_back(2 * radius(length));
  return g;
}

// REMUS cruciform: Prestero's S_fin = 0.00665 m^2, geometric AR 1.105, x_fin = -0.638 m.
std::vector<PlaneT<double>> RemusFins() {
  std::vector<PlaneT<double>> fins;
  for (double dihedral_deg : {270.0, 90.0, 0.0, 180.0}) {
    PlaneT<double> p;
    p.name = "fin" + std::to_string(static_cast<int>(dihedral_deg));
    p.dihedral_rad = dihedral_deg * kPi / 180;
    p.position_m = Vec3(-0.638, 0.085 * std::cos(p.dihedral_rad), 0.085 * std::sin(p.dihedral_rad));
    p.area_m2 = 0.00665;
    p.aspect_ratio = 1.105;
    fins.push_back(p);
  }
  return fins;
}

double Dimensional(const HullT<double>& hull, const char* name, double rho) {
  const int i = *HullTermIndex(name);
  return hull.prime[i] * PrimeScale(rho, hull.length_m, kHullTerms[i].lpow);
}

void ExpectThrowsWith(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
    }
  }
}

void ExpectSymmetricPositiveDefinite(const Mat6T<double>& M) {
  EXPECT_LE((M - M.transpose()).norm(), 1e-9 * M.norm());
  const Eigen::SelfAdjointEigenSolver<Mat6T<double>> eig(0.5 * (M + M.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

// Theseus as reconstructed in data/vehicles/theseus (see the geometry.yaml and planes.yaml
// headers): 10.5 m x 1.3 m; 1.6 m ellipsoidal nose; 3.0 m cubic tail, zero slope at the
// shoulder, to a 0.3 m hub at a 22.5 deg end angle; two bow planes of 0.32 m^2 (AR 0.34) at
// the shoulder and four X-tail planes of 0.48 m^2 (AR 1.2) 9.45 m aft of the nose.
// Body x here is measured forward from the nose tip minus `origin_from_nose_m`.
struct TheseusLike {
  double origin_from_nose_m = 0.0;

  static double Radius(double xi) {
    const double L = 10.5, R0 = 0.65, a = 1.6, c = 3.0, Rh = 0.15;
    if (xi <= a) {
      const double s = 1 - xi / a;
      return R0 * std::sqrt(std::max(0.0, 1 - s * s));
    }
    if (xi <= L - c) return R0;
    // R = R0 - A s^2 + B s^3 with R(c) = Rh and R'(c) = -tan(22.5 deg).
    const double t = std::tan(22.5 * kPi / 180);
    const double B = (2 * (R0 - Rh) - t * c) / (c * c * c);
    const double A = (R0 - Rh + B * c * c * c) / (c * c);
    const double s = xi - (L - c);
    return R0 - A * s * s + B * s * s * s;
  }
  HullGeometry Geometry() const {
    HullGeometry g;
    g.length_m = 10.5;
    for (int k = 0; k <= 10; ++k) {
      const double xi = 1.6 * (1 - std::cos(k * kPi / 20));
      g.x_m.push_back(origin_from_nose_m - xi);
      g.diameter_m.push_back(2 * Radius(xi));
    }
    for (int k = 1; k <= 15; ++k) {
      const double xi = 1.6 + k * 5.9 / 15;
      g.x_m.push_back(origin_from_nose_m - xi);
      g.diameter_m.push_back(2 * Radius(xi));
    }
    for (int k = 1; k <= 12; ++k) {
      const double xi = 7.5 + k * 0.25;
      g.x_m.push_back(origin_from_nose_m - xi);
      g.diameter_m.push_back(2 * Radius(xi));
    }
    return g;
  }
  std::vector<PlaneT<double>> Planes() const {
    std::vector<PlaneT<double>> planes;
    auto add = [&](double xi, double dihedral_deg, double area, double ar) {
      PlaneT<double> p;
      p.name = "plane" + std::to_string(planes.size());
      p.dihedral_rad = dihedral_deg * kPi / 180;
      const double r = Radius(xi) + 0.45 * std::sqrt(ar * area);
      p.position_m =
          Vec3(origin_from_nose_m - xi, r * std::cos(p.dihedral_rad), r * std::sin(p.dihedral_rad));
      p.area_m2 = area;
      p.aspect_ratio = ar;
      planes.push_back(p);
    };
    add(1.6, 0, 0.32, 0.33 * 0.33 / 0.32);
    add(1.6, 180, 0.32, 0.33 * 0.33 / 0.32);
    for (double dihedral_deg : {45.0, 135.0, 225.0, 315.0}) add(9.45, dihedral_deg, 0.48, 1.2);
    return planes;
  }
};

// ---------------------------------------------------------------- Lamb

// hydrodynamics.md s2 tabulates k1, k2, k' to 4 decimals.
constexpr double kLambTableTolerance = 1e-3;

TEST(LambCoefficients, MatchTheReferenceTable) {
  const LambAddedMass theseus = LambCoefficients(11.0, 1.3);  // L/D 8.46
  EXPECT_NEAR(theseus.k1, 0.0268, kLambTableTolerance);
  EXPECT_NEAR(theseus.k2, 0.9491, kLambTableTolerance);
  EXPECT_NEAR(theseus.k_prime, 0.8517, kLambTableTolerance);
  const LambAddedMass remus_like = LambCoefficients(1.6, 0.19);
  EXPECT_NEAR(remus_like.k1, 0.0270, kLambTableTolerance);
  EXPECT_NEAR(remus_like.k2, 0.9487, kLambTableTolerance);
  EXPECT_NEAR(remus_like.k_prime, 0.8506, kLambTableTolerance);
  const LambAddedMass alternative = LambCoefficients(10.5, 1.27);
  EXPECT_NEAR(alternative.k1, 0.0278, kLambTableTolerance);
  EXPECT_NEAR(alternative.k2, 0.9473, kLambTableTolerance);
  EXPECT_NEAR(alternative.k_prime, 0.8467, kLambTableTolerance);
}

TEST(LambCoefficients, K2StaysBelowOneAndK1TendsToZeroForSlenderBodies) {
  for (double ratio : {2.0, 5.0, 10.0, 50.0}) {
    const LambAddedMass k = LambCoefficients(ratio, 1.0);
    EXPECT_LT(k.k2, 1.0);
    EXPECT_GT(k.k1, 0.0);
  }
  EXPECT_LT(LambCoefficients(50.0, 1.0).k1, 0.002);
}

TEST(LambCoefficients, RejectsANonProlateShape) {
  ExpectThrowsWith([] { LambCoefficients(1.0, 1.0); }, {"length_m = 1", "diameter_m = 1"});
  ExpectThrowsWith([] { LambCoefficients(1.0, 0.0); }, {"diameter_m = 0"});
}

// ---------------------------------------------------------------- added mass

// A capsule of L/D 50 differs from the cylinder rho pi R^2 L by its caps, 2/3 R/L = 0.7 %.
constexpr double kLongCylinderTolerance = 0.02;

TEST(EstimateDerivatives, StripTheoryHeaveAddedMassOfALongCylinderIsRhoPiR2L) {
  const double L = 50.0, D = 1.0, R = 0.5;
  const DerivativeEstimate e = EstimateDerivatives(CapsuleGeometry(L, D), {}, EstimateOptions{});
  const double cylinder = kRho * kPi * R * R * L;
  EXPECT_NEAR(-Dimensional(e.hull, "Zwdot", kRho), cylinder, kLongCylinderTolerance * cylinder);
  EXPECT_NEAR(-Dimensional(e.hull, "Yvdot", kRho), cylinder, kLongCylinderTolerance * cylinder);
  EXPECT_NEAR(-Dimensional(e.hull, "Mqdot", kRho), cylinder * L * L / 12,
      kLongCylinderTolerance * cylinder * L * L / 12);
  // Symmetric fore and aft: no heave-pitch coupling.
  EXPECT_NEAR(Dimensional(e.hull, "Zqdot", kRho), 0.0, 1e-9 * cylinder * L);
}

TEST(EstimateDerivatives, AftFinsGiveTheCrossTermSignsOfFirstPrinciples) {
  // Section at x: dZ = -m (wdot - x qdot), M = -int x dZ  =>  Zqdot = Mwdot = +int x m;
  // dY = -m (vdot + x rdot), N = int x dY  =>  Yrdot = Nvdot = -int x m.  Fins aft make
  // int x m < 0: Prestero's REMUS has Zqdot = Mwdot = -1.93, Yrdot = Nvdot = +1.93.
  const DerivativeEstimate e = EstimateDerivatives(MyringRemusGeometry(), RemusFins(), [] {
    EstimateOptions o;
    o.rho_kgpm3 = 1030;
    return o;
  }());
  EXPECT_LT(e.hull.prime[HullIdx("Zqdot")], 0.0);
  EXPECT_EQ(e.hull.prime[HullIdx("Zqdot")], e.hull.prime[HullIdx("Mwdot")]);
  EXPECT_GT(e.hull.prime[HullIdx("Yrdot")], 0.0);
  EXPECT_EQ(e.hull.prime[HullIdx("Yrdot")], e.hull.prime[HullIdx("Nvdot")]);
  // Strip theory with the fin-span correction against Prestero's own numbers.
  EXPECT_NEAR(Dimensional(e.hull, "Yvdot", 1030), -35.5, 0.05 * 35.5);
  EXPECT_NEAR(Dimensional(e.hull, "Zwdot", 1030), -35.5, 0.05 * 35.5);
  EXPECT_NEAR(Dimensional(e.hull, "Mqdot", 1030), -4.88, 0.10 * 4.88);
  EXPECT_LT(Dimensional(e.hull, "Kpdot", 1030), 0.0);
  ExpectSymmetricPositiveDefinite(AddedMassMatrix<double>(e.hull, 1030));
}

TEST(EstimateDerivatives, HorizontalPlanesAddHeaveButNotSwayAddedMass) {
  HullGeometry g = CapsuleGeometry(10.0, 1.0);
  PlaneT<double> starboard, port;
  starboard.position_m = Vec3(3.0, 0.8, 0.0);
  port.position_m = Vec3(3.0, -0.8, 0.0);
  port.dihedral_rad = kPi;
  for (PlaneT<double>* p : {&starboard, &port}) {
    p->area_m2 = 0.3;
    p->aspect_ratio = 1.0;
  }
  const DerivativeEstimate bare = EstimateDerivatives(g, {}, EstimateOptions{});
  const DerivativeEstimate with = EstimateDerivatives(g, {starboard, port}, EstimateOptions{});
  EXPECT_LT(with.hull.prime[HullIdx("Zwdot")], bare.hull.prime[HullIdx("Zwdot")]);
  EXPECT_NEAR(with.hull.prime[HullIdx("Yvdot")], bare.hull.prime[HullIdx("Yvdot")], 1e-15);
  // Forward planes: int x m_h grows positive.
  EXPECT_GT(with.hull.prime[HullIdx("Zqdot")], bare.hull.prime[HullIdx("Zqdot")]);
}

TEST(EstimateDerivatives, SurgeAddedMassIsLambK1OfTheDisplacedMass) {
  const DerivativeEstimate e = EstimateDerivatives(CapsuleGeometry(10.0, 1.0), {}, EstimateOptions{});
  const double k1 = LambCoefficients(10.0, 1.0).k1;
  EXPECT_NEAR(-Dimensional(e.hull, "Xudot", kRho), k1 * kRho * e.diagnostics.volume_m3, 1e-9);
}

TEST(EstimateDerivatives, RollAddedMassFallsBackToFossenWithoutPlanes) {
  EstimateOptions o;
  EXPECT_EQ(EstimateDerivatives(CapsuleGeometry(10.0, 1.0), {}, o).hull.prime[HullIdx("Kpdot")], 0.0);
  o.ixx_kgm2 = 100.0;
  const DerivativeEstimate e = EstimateDerivatives(CapsuleGeometry(10.0, 1.0), {}, o);
  EXPECT_NEAR(Dimensional(e.hull, "Kpdot", kRho), -30.0, 1e-9);
}

// ---------------------------------------------------------------- drag, lift, stations

TEST(EstimateDerivatives, AxialDragIsIttcWithHoernerFormFactorOrTheGivenCd) {
  // Plain cylinder (flat ends): wetted area pi D l exactly.
  HullGeometry g;
  g.length_m = 10.0;
  g.x_m = {5.0, -5.0};
  g.diameter_m = {1.0, 1.0};
  g.roughness_allowance = 0.0004;
  EstimateOptions o;
  o.stw_mps = 2.0;
  o.nu_m2ps = 1.19e-6;
  const DerivativeEstimate e = EstimateDerivatives(g, {}, o);
  const double re = 2.0 * 10.0 / 1.19e-6;
  const double cf = 0.075 / std::pow(std::log10(re) - 2, 2) + 0.0004;
  const double form = 1 + 60 * std::pow(0.1, 3) + 0.0025 * 10;
  const double drag = 0.5 * kRho * cf * form * kPi * 1.0 * 10.0;  // N per (m/s)^2
  // The friction model carries it: area = form factor x wetted area, Xuu zero.
  EXPECT_NEAR(e.hull.friction_area_m2, form * kPi * 1.0 * 10.0, 1e-9);
  EXPECT_EQ(e.hull.friction_roughness, 0.0004);
  EXPECT_EQ(e.hull.prime[HullIdx("Xuu")], 0.0);
  Vec6T<double> nu = Vec6T<double>::Zero();
  nu(0) = 2.0;
  // 1e-5: the Reynolds floor's (1e5 / 1.7e7)^2 in Re^2 moves C_F by 3e-6.
  EXPECT_NEAR(FrictionDragWrench<double>(e.hull, kRho, 1.19e-6, nu)(0), -drag * 4.0, 1e-5 * drag * 4.0);
  g.axial_cd = 0.2;
  const DerivativeEstimate given = EstimateDerivatives(g, {}, o);
  EXPECT_NEAR(Dimensional(given.hull, "Xuu", kRho), -0.5 * kRho * 0.2 * kPi / 4, 1e-9);
  EXPECT_EQ(given.hull.friction_area_m2, 0.0);
}

TEST(EstimateDerivatives, BodyLiftIsHoernerAtSixtyFivePercentWithAxisymmetricSigns) {
  const HullGeometry g = CapsuleGeometry(10.0, 1.0);
  const DerivativeEstimate e = EstimateDerivatives(g, {}, EstimateOptions{});
  const double c_ydbeta = 0.003 * 10.0 * 180 / kPi;  // per rad, on d^2
  EXPECT_NEAR(Dimensional(e.hull, "Zw", kRho), -0.5 * kRho * c_ydbeta, 1e-9);
  EXPECT_EQ(e.hull.prime[HullIdx("Yv")], e.hull.prime[HullIdx("Zw")]);
  const double x_cp = 5.0 - 0.65 * 10.0;  // 1.5 m aft
  EXPECT_NEAR(e.diagnostics.body_lift_cp_x_m, x_cp, 1e-12);
  // M = -x Z: lift aft of the origin is a stabilising (negative) Mw; N = +x Y gives Nv = -Mw.
  EXPECT_NEAR(Dimensional(e.hull, "Mw", kRho), -x_cp * Dimensional(e.hull, "Zw", kRho), 1e-9);
  EXPECT_LT(e.hull.prime[HullIdx("Mw")], 0.0);
  EXPECT_EQ(e.hull.prime[HullIdx("Nv")], -e.hull.prime[HullIdx("Mw")]);
  // Rate terms: the lift at the local crossflow w - x_cp q, v + x_cp r of its centre.
  const double Zuw = Dimensional(e.hull, "Zw", kRho);
  EXPECT_NEAR(Dimensional(e.hull, "Zq", kRho), -x_cp * Zuw, 1e-9);
  EXPECT_NEAR(Dimensional(e.hull, "Mq", kRho), x_cp * x_cp * Zuw, 1e-9);
  EXPECT_NEAR(Dimensional(e.hull, "Yr", kRho), x_cp * Zuw, 1e-9);
  EXPECT_NEAR(Dimensional(e.hull, "Nr", kRho), x_cp * x_cp * Zuw, 1e-9);
  EXPECT_LT(e.hull.prime[HullIdx("Mq")], 0.0);  // damping
  EXPECT_LT(e.hull.prime[HullIdx("Nr")], 0.0);
}

TEST(EstimateDerivatives, CrossflowStationsAreTheProfileInIncreasingX) {
  HullGeometry g = CapsuleGeometry(10.0, 1.0);  // nose first
  g.crossflow_cd = 1.2;
  const DerivativeEstimate e = EstimateDerivatives(g, {}, EstimateOptions{});
  ASSERT_EQ(e.hull.station_x_m.size(), g.x_m.size());
  for (std::size_t k = 0; k < g.x_m.size(); ++k) {
    EXPECT_EQ(e.hull.station_x_m[k], g.x_m[g.x_m.size() - 1 - k]);
    EXPECT_EQ(e.hull.station_diameter_m[k], g.diameter_m[g.x_m.size() - 1 - k]);
    EXPECT_EQ(e.hull.station_cd[k], 1.2);
  }
  for (const char* name : {"Yvabsv", "Zwabsw", "Mwabsw", "Nvabsv", "Yrabsr", "Zqabsq"}) {
    EXPECT_EQ(e.hull.prime[*HullTermIndex(name)], 0.0) << name;
  }
}

TEST(EstimateDerivatives, EveryNonzeroCoefficientHasAMethodNote) {
  const DerivativeEstimate e =
      EstimateDerivatives(MyringRemusGeometry(), RemusFins(), EstimateOptions{});
  for (int i = 0; i < kNumHullTerms; ++i) {
    if (e.hull.prime[i] == 0.0) continue;
    const auto it = e.method.find(std::string(kHullTerms[i].name));
    ASSERT_NE(it, e.method.end()) << kHullTerms[i].name;
    EXPECT_FALSE(it->second.empty());
  }
  EXPECT_NE(e.method.find("crossflow"), e.method.end());
  for (const PlaneT<double>& p : RemusFins()) {
    EXPECT_NE(e.method.find("lift_slope:" + p.name), e.method.end());
  }
}

// Prestero's Y_vv = -131 kg/m includes a fin term of about -3.8; the brief's tolerance.
constexpr double kRemusCrossflowTolerance = 0.10;

TEST(EstimateDerivatives, RemusMyringCrossflowIntegralGivesPresteroYvv) {
  const HullGeometry g = MyringRemusGeometry();
  const DerivativeEstimate e = EstimateDerivatives(g, {}, [] {
    EstimateOptions o;
    o.rho_kgpm3 = 1030;
    return o;
  }());
  EXPECT_NEAR(e.diagnostics.profile_length_m, 1.3327, 1e-9);
  EXPECT_NEAR(e.diagnostics.centroid_x_m, 0.0, 0.01);  // Prestero's origin is the CB
  const CrossflowIntegrals c = IntegrateCrossflow(e.hull, 1030);
  EXPECT_NEAR(c.Yvv_kgpm, -131.0, kRemusCrossflowTolerance * 131.0);
  // The same number from the dynamics' own integral, in pure sway at 1 m/s.
  Vec6T<double> nu = Vec6T<double>::Zero();
  nu(1) = 1.0;
  EXPECT_NEAR(CrossflowDragWrench<double>(e.hull, 1030, nu)(1), c.Yvv_kgpm, 1e-3 * 131.0);
}

// ---------------------------------------------------------------- plane lift slope

TEST(PlaneLiftSlope, MatchesTheClosedFormForRemusFins) {
  const double ar = 1.105;  // Prestero: AR_e = 2.21
  const double closed_form = 1.0 / (1.0 / (2 * kPi * 0.9) + 1.0 / (kPi * 2 * ar));
  EXPECT_NEAR(PlaneLiftSlope(ar), closed_form, 1e-12);
  EXPECT_NEAR(PlaneLiftSlope(ar), 3.12, 0.005 * 3.12);  // Prestero's value
  const DerivativeEstimate e =
      EstimateDerivatives(MyringRemusGeometry(), RemusFins(), EstimateOptions{});
  ASSERT_EQ(e.plane_lift_slope_per_rad.size(), 4u);
  for (double cla : e.plane_lift_slope_per_rad) EXPECT_NEAR(cla, closed_form, 1e-12);
  ExpectThrowsWith([] { PlaneLiftSlope(0.0); }, {"aspect_ratio = 0"});
}

// ---------------------------------------------------------------- errors

TEST(EstimateDerivativesError, BadGeometryNamesTheFieldAndValue) {
  const EstimateOptions o;
  HullGeometry g = CapsuleGeometry(10.0, 1.0);

  HullGeometry unequal = g;
  unequal.diameter_m.pop_back();
  ExpectThrowsWith([&] { EstimateDerivatives(unequal, {}, o); },
      {"geometry.x_m has 91", "geometry.diameter_m has 90"});

  HullGeometry one;
  one.length_m = 1.0;
  one.x_m = {0.0};
  one.diameter_m = {0.1};
  ExpectThrowsWith(
      [&] { EstimateDerivatives(one, {}, o); }, {"geometry.x_m has 1 station", "at least 2"});

  HullGeometry negative = g;
  negative.diameter_m[5] = -0.2;
  ExpectThrowsWith([&] { EstimateDerivatives(negative, {}, o); }, {"geometry.diameter_m[5] = -0.2"});

  HullGeometry zigzag = g;
  std::swap(zigzag.x_m[10], zigzag.x_m[11]);
  ExpectThrowsWith([&] { EstimateDerivatives(zigzag, {}, o); },
      {"geometry.x_m is not strictly monotonic at index 11"});

  HullGeometry repeated = g;
  repeated.x_m[11] = repeated.x_m[10];
  ExpectThrowsWith(
      [&] { EstimateDerivatives(repeated, {}, o); }, {"not strictly monotonic at index 11"});

  HullGeometry no_length = g;
  no_length.length_m = 0.0;
  ExpectThrowsWith([&] { EstimateDerivatives(no_length, {}, o); }, {"geometry.length_m = 0"});
  no_length.length_m = -3.0;
  ExpectThrowsWith([&] { EstimateDerivatives(no_length, {}, o); }, {"geometry.length_m = -3"});
}

TEST(EstimateDerivativesError, BadPlaneOrOptionNamesTheFieldAndValue) {
  const HullGeometry g = CapsuleGeometry(10.0, 1.0);
  std::vector<PlaneT<double>> planes(1);
  planes[0].name = "rudder";
  planes[0].area_m2 = 0.0;
  ExpectThrowsWith(
      [&] { EstimateDerivatives(g, planes, EstimateOptions{}); }, {"planes[0] (rudder).area_m2 = 0"});
  planes[0].area_m2 = 0.1;
  planes[0].aspect_ratio = -1.0;
  ExpectThrowsWith([&] { EstimateDerivatives(g, planes, EstimateOptions{}); },
      {"planes[0] (rudder).aspect_ratio = -1"});
  EstimateOptions o;
  o.rho_kgpm3 = 0.0;
  ExpectThrowsWith([&] { EstimateDerivatives(g, {}, o); }, {"options.rho_kgpm3 = 0"});
}

// ---------------------------------------------------------------- Theseus

TEST(EstimateDerivatives, TheseusAddedMassMatrixIsSymmetricPositiveDefinite) {
  TheseusLike theseus;
  const EstimateOptions o;
  // Put the origin at the profile's centre of buoyancy, as the vehicle folder does.
  theseus.origin_from_nose_m = -EstimateDerivatives(theseus.Geometry(), {}, o).diagnostics.centroid_x_m;
  const DerivativeEstimate e = EstimateDerivatives(theseus.Geometry(), theseus.Planes(), o);
  EXPECT_NEAR(e.diagnostics.centroid_x_m, 0.0, 1e-9);
  // The envelope displaces the paper's 119 kN (geometry.yaml: the tail angle was chosen so).
  EXPECT_NEAR(e.diagnostics.volume_m3 * o.rho_kgpm3 * 9.81, 119e3, 0.005 * 119e3);
  const Mat6T<double> MA = AddedMassMatrix<double>(e.hull, o.rho_kgpm3);
  ExpectSymmetricPositiveDefinite(MA);
  EXPECT_EQ(MA(1, 5), MA(5, 1));  // -Yrdot 1/2 rho L^4 = -Nvdot 1/2 rho L^4
  EXPECT_EQ(MA(2, 4), MA(4, 2));
  // The horizontal bow planes add heave, not sway, added mass.
  EXPECT_GT(MA(2, 2), MA(1, 1));
  // Strip theory has no end correction: the sway added mass exceeds k2 times the
  // displaced mass, but the hull part is close to it.
  EXPECT_GT(MA(1, 1), e.diagnostics.lamb.k2 * o.rho_kgpm3 * e.diagnostics.volume_m3);
  // Lift slopes: bow planes (AR 0.34) and X tail (AR 1.2).
  ASSERT_EQ(e.plane_lift_slope_per_rad.size(), 6u);
  EXPECT_NEAR(e.plane_lift_slope_per_rad[0], PlaneLiftSlope(0.33 * 0.33 / 0.32), 1e-12);
  EXPECT_NEAR(e.plane_lift_slope_per_rad[2], PlaneLiftSlope(1.2), 1e-12);
}

// ---------------------------------------------------------------- REMUS 100 against Prestero

// Prestero's (2001) crossflow formulas (hydrodynamics.md s2) evaluated on his Myring profile
// independently of the estimator: Simpson's rule with 20,000 intervals on the analytic radius
// (not the 1 cm stations and trapezoid of the dynamics), moments with the rigid-body sign
// M = -int x dZ, N = int x dY, and his fin crossflow 2 (1/2 rho S_fin C_df) per pair of fins
// normal to the motion (C_df = 0.56) at x_fin; roll: the same drag on strips of the four
// fins' spans, K = -4 (1/2 rho C_df c) int_R^a r^3 dr.
struct PresteroCrossflow {
  double Yvv, Mww, Yrr, Mqq, Kpp;
};
PresteroCrossflow PresteroCrossflowFormulas(double rho) {
  const double a = 0.191, a_off = 0.0165, b = 0.654, c = 0.541, c_off = 0.0368, theta = 0.436, d = 0.191,
               x_nose = 0.610, cdc = 1.1, cdf = 0.56, s_fin = 0.00665, x_fin = -0.638;
  const double length = (a - a_off) + b + (c - c_off);
  auto radius = [&](double xi) {
    if (xi < a - a_off) {
      const double s = (xi + a_off - a) / a;
      return 0.5 * d * std::sqrt(std::max(0.0, 1 - s * s));
    }
    if (xi < a - a_off + b) return 0.5 * d;
    const double t = xi - (a - a_off + b);
    return 0.5 * d - (3 * d / (2 * c * c) - std::tan(theta) / c) * t * t +
           (d / (c * c * c) - std::tan(theta) / (c * c)) * t * t * t;
  };
  const int n = 20000;
  const double h = length / n;
  double i0 = 0, i1 = 0, i2 = 0, i3 = 0;
  for (int k = 0; k <= n; ++k) {
    const double xi = k * h, x = x_nose - xi;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double f = w * h / 3 * 2 * radius(xi);
    i0 += f;
    i1 += f * x;
    i2 += f * x * std::abs(x);
    i3 += f * std::abs(x) * x * x;
  }
  const double hull = 0.5 * rho * cdc, fin = 2 * 0.5 * rho * s_fin * cdf;
  const double span = std::sqrt(1.105 * s_fin), chord = s_fin / span;
  const double r_root = radius(x_nose - x_fin), r_tip = r_root + span;
  PresteroCrossflow out;
  out.Yvv = -hull * i0 - fin;
  out.Mww = hull * i1 + x_fin * fin;
  out.Yrr = -hull * i2 - x_fin * std::abs(x_fin) * fin;
  out.Mqq = -hull * i3 - std::pow(std::abs(x_fin), 3) * fin;
  out.Kpp = -4 * 0.5 * rho * cdf * chord * (std::pow(r_tip, 4) - std::pow(r_root, 4)) / 4;
  return out;
}

// One row of the comparison: Prestero's published value, the value the estimator is held to
// (the published one unless it is disputed) and the band on estimate / reference.
struct PresteroRow {
  const char* name;
  double published;
  double reference;
  double lo, hi;
  const char* reason;  // for references other than the published value or bands beyond 20 %
};

// Prestero's REMUS 100 (hydrodynamics.md s3, resolved values) against the totals of the
// estimate on his geometry, flown as the dynamics fly it (TotalDerivatives at 1.54 m/s).
// References other than the published figure, and why (the report of issue 13 has the table):
//  * fins: Prestero's Y_uudr = 1/2 rho c_La S_fin counts one fin of each pair; his c_La (3.12,
//    AR_e = 2 AR: the hull as a reflection plane) presupposes that the pair acts as one wing
//    of area 2 S_fin, so each fin lifts 1/2 rho c_La S_fin and the pair twice his figure
//    (PythonVehicleSimulator issue 7 doubled the rudder area for the same reason).  The
//    reference counts the second fin: his fin part once more in every term it enters
//    (Y_uv -9.64, M_uw -6.15, Y_ur +6.15, M_uq -3.92).  The 11 % left is his 9.64 against
//    his own formula's 10.7.
//  * Y_ur, Z_uq, M_uq, N_ur: Prestero has no hull part; the estimator takes the hull's body
//    lift at the local crossflow of its centre of pressure (as he takes the fins').  The
//    reference adds the hull part his own Y_uv and M_uw imply (Z_uw,hull = -18.96 kg/m with
//    its centre 0.233 m aft: Y_ur +4.42, M_uq -1.03; tests/vehicles/vehicle_data_test.cc).
//  * K_pdot: -0.0704 in most copies, but Prestero's own M_rp = 4.86 = -N_rdot + K_pdot and
//    N_pq = -4.86 = M_qdot - K_pdot need K_pdot = -0.02 +- 0.005 (3-digit rounding), as
//    SCRIMMAGE's -0.0141 and Blevins' cruciform 2 rho a^4 / pi over the fin chord do; -0.0704
//    gives 4.81.  Reference -0.0141.
//  * quadratic terms: Prestero's formulas on his profile (PresteroCrossflowFormulas).  The
//    published M_ww = +3.18 / N_vv = -3.18 have the sign of a moment written +int x dZ (the
//    sign error hydrodynamics.md s6 describes in a widely copied source): the profile's
//    planform centroid lies aft of the centre of buoyancy, so heave crossflow drag pitches
//    the nose down, M_ww < 0.  The published M_qq = -188 / N_rr = -94.0 are 22 and 11 times
//    the formula (-8.45) and SCRIMMAGE's -9.40 for both (the factor-10 slip of Y_vv -1310);
//    the published Y_rr = 0.632 is a fifth of its own formula on this profile (3.15).
//    Band 0.9 - 1.6 where the fins weigh: the per-plane model's crossflow on a fin is its
//    stalled lift, c_La alpha_s tanh(pi / (2 alpha_s)) = 1.09 against Prestero's C_df 0.56.
//  * X_udot: Lamb's k1 (0.0360) on the profile's displaced mass (32.6 kg, parallel midbody)
//    where Prestero applies it to the spheroid's 26.2 kg (0.945 kg): 1.24 of the 1.26; band 30 %.
//  * X_uu: ITTC-57 C_F 0.0042 + 0.0004 roughness at Re 1.7e6 with Hoerner's form factor, where
//    Prestero takes Hoerner's C_sf = 0.0034: 1.35 on the friction; band 30 % (between his
//    -1.62 and the -2.94 of the measured C_d 0.2).
TEST(EstimateDerivatives, RemusTotalsAgainstPresteroTermByTerm) {
  constexpr double kRho = 1030, kU = 1.54;
  EstimateOptions o;
  o.rho_kgpm3 = kRho;
  o.stw_mps = kU;
  const DerivativeEstimate e = EstimateDerivatives(MyringRemusGeometry(), RemusFins(), o);
  std::vector<PlaneT<double>> fins = RemusFins();
  for (std::size_t i = 0; i < fins.size(); ++i)
    fins[i].lift_slope_per_rad = e.plane_lift_slope_per_rad[i];
  fins[0].stall_rad = fins[1].stall_rad = fins[2].stall_rad = fins[3].stall_rad = 20 * kPi / 180;
  // Dihedral 270, 90, 0, 180: upper and lower rudder, starboard and port stern plane.
  const std::vector<double> rudder = {1, -1, 0, 0}, sternplane = {0, 0, -1, 1};
  std::map<std::string, double> est;
  for (const TotalDerivative& t : TotalDerivatives(e.hull, fins, rudder, sternplane, kRho, kU)) {
    est[t.name] = t.value;
  }
  const PresteroCrossflow f = PresteroCrossflowFormulas(kRho);
  const char* fin2 = "both fins of each pair (Prestero counts one)";
  const char* hull_rate = "both fins, plus the hull rate term Prestero's hull lift implies";
  const char* quad = "Prestero's formula on his profile; fins' crossflow 1.09 vs his C_df 0.56";
  const std::vector<PresteroRow> rows = {
      {"X_udot", -0.930, -0.930, 0.7, 1.3,
          "Lamb k1 on the profile's displaced mass, not the spheroid's"},
      {"Y_vdot", -35.5, -35.5, 0.8, 1.2, ""},
      {"Z_wdot", -35.5, -35.5, 0.8, 1.2, ""},
      {"Y_rdot", 1.93, 1.93, 0.8, 1.2, ""},
      {"N_vdot", 1.93, 1.93, 0.8, 1.2, ""},
      {"Z_qdot", -1.93, -1.93, 0.8, 1.2, ""},
      {"M_wdot", -1.93, -1.93, 0.8, 1.2, ""},
      {"M_qdot", -4.88, -4.88, 0.8, 1.2, ""},
      {"N_rdot", -4.88, -4.88, 0.8, 1.2, ""},
      {"K_pdot", -0.0704, -0.0141, 0.8, 1.2, "Prestero's own M_rp, N_pq imply -0.02 +- 0.005"},
      {"X_uu", -1.62, -1.62, 0.7, 1.3, "ITTC-57 + roughness against Hoerner's C_sf 0.0034"},
      {"Y_uv", -28.6, -28.6 - 9.64, 0.8, 1.2, fin2},
      {"Z_uw", -28.6, -28.6 - 9.64, 0.8, 1.2, fin2},
      {"M_uw", 24.0, 24.0 - 6.15, 0.8, 1.2, fin2},
      {"N_uv", -24.0, -24.0 + 6.15, 0.8, 1.2, fin2},
      {"Y_ur", 5.22, 5.22 + 6.15 + 4.42, 0.8, 1.2, hull_rate},
      {"Z_uq", -5.22, -5.22 - 6.15 - 4.42, 0.8, 1.2, hull_rate},
      {"M_uq", -2.00, -2.00 - 3.92 - 1.03, 0.8, 1.2, hull_rate},
      {"N_ur", -2.00, -2.00 - 3.92 - 1.03, 0.8, 1.2, hull_rate},
      {"Y_uudr", 9.64, 2 * 9.64, 0.8, 1.2, fin2},
      {"Z_uuds", -9.64, -2 * 9.64, 0.8, 1.2, fin2},
      {"M_uuds", -6.15, -2 * 6.15, 0.8, 1.2, fin2},
      {"N_uudr", -6.15, -2 * 6.15, 0.8, 1.2, fin2},
      {"Y_vv", -131.0, f.Yvv, 0.8, 1.2, "Prestero's formula on his profile (published -131)"},
      {"Z_ww", -131.0, f.Yvv, 0.8, 1.2, "Prestero's formula on his profile (published -131)"},
      {"M_ww", 3.18, f.Mww, 0.9, 1.6, quad},
      {"N_vv", -3.18, -f.Mww, 0.9, 1.6, quad},
      {"Y_rr", 0.632, f.Yrr, 0.9, 1.6, quad},
      {"Z_qq", -0.632, -f.Yrr, 0.9, 1.6, quad},
      {"M_qq", -188.0, f.Mqq, 0.9, 1.6, quad},
      {"N_rr", -94.0, f.Mqq, 0.9, 1.6, quad},
      {"K_pp", -0.130, f.Kpp, 0.9, 1.6, quad},
      {"X_wq", -35.5, -35.5, 0.8, 1.2, ""},
      {"X_qq", -1.93, -1.93, 0.8, 1.2, ""},
      {"X_vr", 35.5, 35.5, 0.8, 1.2, ""},
      {"X_rr", -1.93, -1.93, 0.8, 1.2, ""},
      {"Y_wp", 35.5, 35.5, 0.8, 1.2, ""},
      {"Y_pq", 1.93, 1.93, 0.8, 1.2, ""},
      {"Z_vp", -35.5, -35.5, 0.8, 1.2, ""},
      {"Z_rp", 1.93, 1.93, 0.8, 1.2, ""},
      {"M_vp", -1.93, -1.93, 0.8, 1.2, ""},
      {"M_rp", 4.86, 4.86, 0.8, 1.2, ""},
      {"N_wp", -1.93, -1.93, 0.8, 1.2, ""},
      {"N_pq", -4.86, -4.86, 0.8, 1.2, ""},
  };
  std::printf("%-7s %10s %10s %10s %6s %6s  %s\n", "term", "estimate", "Prestero", "reference", "e/P",
      "e/ref", "reference and band");
  for (const PresteroRow& row : rows) {
    ASSERT_EQ(est.count(row.name), 1u) << row.name;
    const double ratio = est[row.name] / row.reference;
    std::printf("%-7s %10.4g %10.4g %10.4g %6.2f %6.2f  [%.1f, %.1f] %s\n", row.name, est[row.name],
        row.published, row.reference, est[row.name] / row.published, ratio, row.lo, row.hi, row.reason);
    EXPECT_GE(ratio, row.lo) << row.name << " " << row.reason;
    EXPECT_LE(ratio, row.hi) << row.name << " " << row.reason;
  }
  // The disputed signs and figures the estimate does not follow, asserted as such.
  EXPECT_LT(est["M_ww"], 0.0);                         // published +3.18
  EXPECT_GT(est["N_vv"], 0.0);                         // published -3.18
  EXPECT_NEAR(est["M_qq"], -9.40, 0.2 * 9.40);         // SCRIMMAGE's -9.40, not -188
  EXPECT_NEAR(est["N_rr"], est["M_qq"], 1e-9 * 9.40);  // axisymmetric: M_qq = N_rr
  // Prestero's K_pdot cross-check: his M_rp = -N_rdot + K_pdot holds in the estimate's ideal fluid.
  EXPECT_NEAR(est["M_rp"], -est["N_rdot"] + est["K_pdot"], 1e-6);
  // Independent of the fin count: the per-fin lift is Prestero's own formula 1/2 rho c_La S_fin.
  EXPECT_NEAR(est["Y_uudr"] / 2, 0.5 * kRho * 3.12 * 0.00665, 0.005 * 10.7);
  // The crossflow stations reproduce the formula's hull part (trapezoid on 1 cm stations
  // against Simpson on the analytic profile).
  const CrossflowIntegrals c = IntegrateCrossflow(e.hull, kRho);
  const double fin = 2 * 0.5 * kRho * 0.00665 * 0.56;
  EXPECT_NEAR(c.Yvv_kgpm, f.Yvv + fin, 0.01 * 131);
  EXPECT_NEAR(c.Mww_kg, f.Mww + 0.638 * fin, 0.05);
  EXPECT_NEAR(c.Mqq_kgm2, f.Mqq + std::pow(0.638, 3) * fin, 0.02 * 7.45);
}

// The ideal-fluid part of the u x terms against Prestero's (2001) closed forms for them (his
// "added-mass cross terms"): Z_uq = -X_udot, Y_ur = X_udot, M_uw = -(Z_wdot - X_udot),
// N_uv = -(X_udot - Y_vdot), M_uq = -Z_qdot, N_ur = Y_rdot; and a lone fin pair's terms
// against the lift of its two fins at x_fin: Y_uudr = rho c_La S, N_uudr = x_fin Y_uudr,
// Y_ur = x_fin Y_uv = -x_fin rho (c_La + C_D0) S (local crossflow v + x_fin r), N_ur =
// -x_fin^2 rho (c_La + C_D0) S.
TEST(TotalDerivatives, IdealFluidAndFinPartsHaveTheirClosedForms) {
  constexpr double kRho = 1030, kU = 1.5;
  DerivativeEstimate e = EstimateDerivatives(MyringRemusGeometry(), RemusFins(), EstimateOptions{});
  HullT<double> ideal = e.hull;  // keep the added mass only
  for (int i = 0; i < kNumHullTerms; ++i) {
    if (kHullTerms[i].monomial != Monomial::kAccel) ideal.prime[i] = 0.0;
  }
  ideal.station_x_m.clear();
  ideal.station_diameter_m.clear();
  ideal.station_cd.clear();
  ideal.friction_area_m2 = 0.0;
  std::map<std::string, double> t;
  for (const TotalDerivative& d : TotalDerivatives(ideal, {}, {}, {}, kRho, kU)) t[d.name] = d.value;
  const double tol = 1e-6;
  EXPECT_NEAR(t["Z_uq"], -t["X_udot"], tol);
  EXPECT_NEAR(t["Y_ur"], t["X_udot"], tol);
  EXPECT_NEAR(t["M_uw"], -(t["Z_wdot"] - t["X_udot"]), tol);
  EXPECT_NEAR(t["N_uv"], -(t["X_udot"] - t["Y_vdot"]), tol);
  EXPECT_NEAR(t["M_uq"], -t["Z_qdot"], tol);
  EXPECT_NEAR(t["N_ur"], t["Y_rdot"], tol);
  EXPECT_EQ(t["Y_uudr"], 0.0);

  HullT<double> none = ideal;
  none.prime.fill(0.0);
  std::vector<PlaneT<double>> rudders = {RemusFins()[0], RemusFins()[1]};
  for (PlaneT<double>& p : rudders) p.lift_slope_per_rad = 3.0;
  t.clear();
  for (const TotalDerivative& d : TotalDerivatives(none, rudders, {1, -1}, {0, 0}, kRho, kU)) {
    t[d.name] = d.value;
  }
  const double pair = kRho * 3.0 * 0.00665, x_fin = -0.638;
  EXPECT_NEAR(t["Y_uudr"], pair, 1e-6 * pair);
  EXPECT_NEAR(t["N_uudr"], x_fin * pair, 1e-6 * pair);
  // A crossflow tilts the flow, and with it the profile drag, by the flow angle: the force
  // normal to the fin grows as C_N = C_L cos a + C_D sin a, dC_N/da = c_La + C_D0 at a = 0.
  const double cross = kRho * (3.0 + rudders[0].cd0) * 0.00665;
  EXPECT_NEAR(t["Y_uv"], -cross, 1e-4 * pair);          // atan2 and tanh are linear to 1e-10 here
  EXPECT_NEAR(t["Y_ur"], x_fin * -cross, 1e-4 * pair);  // Y = Y_uv u (v + x_fin r)
  EXPECT_NEAR(t["N_ur"], -x_fin * x_fin * cross, 1e-4 * pair);
  EXPECT_EQ(t["Z_uuds"], 0.0);
}

TEST(TotalDerivatives, RejectsAMixingColumnOfTheWrongLength) {
  const DerivativeEstimate e =
      EstimateDerivatives(MyringRemusGeometry(), RemusFins(), EstimateOptions{});
  ExpectThrowsWith(
      [&] {
        TotalDerivatives(e.hull, RemusFins(), {1, -1}, {0, 0, -1, 1}, 1030, 1.5);
      },
      {"mixing columns of 2 and 4 entries for 4 planes"});
  ExpectThrowsWith(
      [&] {
        TotalDerivatives(e.hull, RemusFins(), {1, -1, 0, 0}, {0, 0, -1, 1}, 1030, 0.0);
      },
      {"u_mps = 0"});
}

}  // namespace
}  // namespace simauv
