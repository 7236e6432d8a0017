// Checks of the committed vehicle folders against the estimate and Prestero (2001): the
// Theseus hydrodynamics.yaml is the estimate of its geometry.yaml and planes; every Theseus
// control mode has the documented sign senses; the REMUS conversion reproduces Prestero.
#include <gtest/gtest.h>

#include <cstdio>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <optional>
#include <random>
#include <string>

#include "core/derivative_estimate.h"
#include "core/hull_coefficients.h"
#include "core/hull_forces.h"
#include "core/hydroplanes.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
constexpr double kRho = 1025.0;

void ExpectSymmetricPositiveDefinite(const Mat6T<double>& M) {
  EXPECT_LE((M - M.transpose()).norm(), 1e-9 * M.norm());
  const Eigen::SelfAdjointEigenSolver<Mat6T<double>> eig(0.5 * (M + M.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

// ---------------------------------------------------------------- committed folders

fs::path VehicleFolder(const std::string& name) { return fs::path(SIMAUV_DATA_DIR) / "vehicles" / name; }

// The committed hydrodynamics.yaml and planes.yaml of `name`, read through ReadVehicle
// (missions/vehicle_reader.h) together with the other four files of the reader's minimal
// fixture, so that this test depends only on the two files the estimate feeds.
class CommittedHullAndPlanes {
 public:
  explicit CommittedHullAndPlanes(const std::string& name) {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("simauv_estimate_" + name + "_" + std::to_string(random()));
    fs::create_directories(dir_);
    const fs::path fixture = fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal";
    for (const char* file : {"vehicle.yaml", "propulsion.yaml", "mass.yaml", "power.yaml"}) {
      fs::copy_file(fixture / file, dir_ / file);
    }
    for (const char* file : {"hydrodynamics.yaml", "planes.yaml"}) {
      fs::copy_file(VehicleFolder(name) / file, dir_ / file);
    }
    vehicle_ = ReadVehicle(dir_);
  }
  ~CommittedHullAndPlanes() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  CommittedHullAndPlanes(const CommittedHullAndPlanes&) = delete;
  CommittedHullAndPlanes& operator=(const CommittedHullAndPlanes&) = delete;
  const Vehicle& vehicle() const { return vehicle_; }

 private:
  fs::path dir_;
  Vehicle vehicle_;
};

// Wrench of the hull derivative sum, the planes at zero deflection and the Kirchhoff
// coupling (no rigid body, no crossflow stations: their slope at zero crossflow is zero).
Vec6T<double> LinearHydrodynamicWrench(const Vehicle& v, double rho, const Vec6T<double>& nu) {
  const Mat6T<double> MA = AddedMassMatrix<double>(v.hull, rho);
  Vec6T<double> f = HullDerivativeWrench<double>(v.hull, rho, nu) - AddedMassCoriolis<double>(MA, nu);
  for (const PlaneT<double>& p : v.planes) f += PlaneWrench<double>(p, 0.0, nu, rho);
  return f;
}

// d wrench / d nu_j at surge speed u (central difference; the terms are smooth there).
Mat6T<double> LinearisedAt(const Vehicle& v, double rho, double u) {
  Vec6T<double> nu0 = Vec6T<double>::Zero();
  nu0(0) = u;
  Mat6T<double> J;
  const double h = 1e-6;
  for (int j = 0; j < 6; ++j) {
    Vec6T<double> d = Vec6T<double>::Zero();
    d(j) = h;
    J.col(j) = (LinearHydrodynamicWrench(v, rho, nu0 + d) - LinearHydrodynamicWrench(v, rho, nu0 - d)) /
               (2 * h);
  }
  return J;
}

// Wrench per rad of virtual command `cmd` in `mode` at surge speed u.
Vec6T<double> CommandWrench(const Vehicle& v, int mode, int cmd, double u, double rho) {
  Vec6T<double> nu = Vec6T<double>::Zero();
  nu(0) = u;
  Vec6T<double> f = Vec6T<double>::Zero();
  const double h = 1e-5;
  for (std::size_t i = 0; i < v.planes.size(); ++i) {
    const double d = v.mixing[mode](static_cast<int>(i), cmd);
    f += (PlaneWrench<double>(v.planes[i], d * h, nu, rho) -
             PlaneWrench<double>(v.planes[i], -d * h, nu, rho)) /
         (2 * h);
  }
  return f;
}

// ---------------------------------------------------------------- Theseus data

// hydrodynamics.yaml holds 5 significant digits.
constexpr double kFileRounding = 1e-4;

TEST(TheseusData, HydrodynamicsFileIsTheEstimateOfItsGeometryAndPlanes) {
  const std::optional<HullGeometry> g = ReadHullGeometry(VehicleFolder("theseus"));
  ASSERT_TRUE(g.has_value());
  const CommittedHullAndPlanes committed("theseus");
  const Vehicle& v = committed.vehicle();
  EstimateOptions o;  // as the header of hydrodynamics.yaml states
  o.rho_kgpm3 = 1025;
  o.stw_mps = 2.0;
  const DerivativeEstimate e = EstimateDerivatives(*g, v.planes, o);
  EXPECT_EQ(v.hull.length_m, 10.5);
  // The friction area is calibrated to Table 1 (within 10 % of the empirical form factor x
  // wetted area); the roughness and every derivative are the estimate.
  EXPECT_NEAR(v.hull.friction_area_m2, e.hull.friction_area_m2, 0.10 * e.hull.friction_area_m2);
  EXPECT_EQ(v.hull.friction_roughness, e.hull.friction_roughness);
  for (int i = 0; i < kNumHullTerms; ++i) {
    EXPECT_NEAR(v.hull.prime[i], e.hull.prime[i], kFileRounding * std::abs(e.hull.prime[i]))
        << kHullTerms[i].name;
  }
  ASSERT_EQ(v.planes.size(), 6u);
  for (std::size_t i = 0; i < v.planes.size(); ++i) {
    EXPECT_NEAR(v.planes[i].lift_slope_per_rad, e.plane_lift_slope_per_rad[i], 1e-3) << v.planes[i].name;
  }
  EXPECT_EQ(v.hull.station_x_m, e.hull.station_x_m);
  EXPECT_EQ(v.hull.station_diameter_m, e.hull.station_diameter_m);
  // The body origin is the centre of buoyancy of the profile.
  EXPECT_NEAR(e.diagnostics.centroid_x_m, 0.0, 1e-3);
  ExpectSymmetricPositiveDefinite(AddedMassMatrix<double>(v.hull, 1025));
  ExpectSymmetricPositiveDefinite(AddedMassMatrix<double>(e.hull, 1025));
}

TEST(TheseusData, EveryModeGivesTheDocumentedSignSenses) {
  const CommittedHullAndPlanes committed("theseus");
  const Vehicle& v = committed.vehicle();
  const double u = 2.0;
  for (int mode = 0; mode < kNumControlModes; ++mode) {
    SCOPED_TRACE(v.mode_names[mode]);
    EXPECT_LE(v.mixing[mode].cwiseAbs().maxCoeff(), 1.0);
    const Vec6T<double> rudder = CommandWrench(v, mode, kRudder, u, kRho);
    const Vec6T<double> stern = CommandWrench(v, mode, kSternplane, u, kRho);
    const Vec6T<double> bow = CommandWrench(v, mode, kBowplane, u, kRho);
    const Vec6T<double> roll = CommandWrench(v, mode, kRollCommand, u, kRho);
    const double tiny = 1e-6 * stern.norm();
    // rudder: +Y at the tail, N < 0, nothing else
    EXPECT_GT(rudder(1), 0.0);
    EXPECT_LT(rudder(5), 0.0);
    EXPECT_NEAR(rudder(2), 0.0, tiny);
    EXPECT_NEAR(rudder(3), 0.0, tiny);
    EXPECT_NEAR(rudder(4), 0.0, tiny);
    // sternplane: -Z, nose down, no Y, no K
    EXPECT_LT(stern(2), 0.0);
    EXPECT_LT(stern(4), 0.0);
    EXPECT_NEAR(stern(1), 0.0, tiny);
    EXPECT_NEAR(stern(3), 0.0, tiny);
    EXPECT_NEAR(stern(5), 0.0, tiny);
    // bowplane: -Z at the bow, nose up
    EXPECT_LT(bow(2), 0.0);
    EXPECT_GT(bow(4), 0.0);
    EXPECT_NEAR(bow(1), 0.0, tiny);
    EXPECT_NEAR(bow(3), 0.0, tiny);
    // roll: +K only
    EXPECT_GT(roll(3), 0.0);
    EXPECT_NEAR(roll(1), 0.0, tiny);
    EXPECT_NEAR(roll(2), 0.0, tiny);
  }
  // Trials mode: the sternplane uses only the aft planes, the bowplane only the bow planes.
  for (std::size_t i = 0; i < v.planes.size(); ++i) {
    const bool aft = v.planes[i].position_m.x() < 0;
    EXPECT_EQ(v.mixing[0](static_cast<int>(i), kSternplane) != 0, aft) << v.planes[i].name;
    EXPECT_EQ(v.mixing[0](static_cast<int>(i), kBowplane) != 0, !aft) << v.planes[i].name;
    EXPECT_EQ(v.mixing[0](static_cast<int>(i), kRollCommand) != 0, !aft) << v.planes[i].name;
  }
}

// ---------------------------------------------------------------- REMUS data

// Prestero's table has three significant figures; rounding of the subtracted parts adds
// about 0.01 in absolute terms.
constexpr double kPresteroRelTolerance = 0.01;
constexpr double kPresteroAbsTolerance = 0.02;

void ExpectPrestero(double simauv, double published, const char* what) {
  EXPECT_NEAR(simauv, published, kPresteroAbsTolerance + kPresteroRelTolerance * std::abs(published))
      << what;
}

TEST(RemusData, ConvertedSetReproducesPresteroLinearAndControlDerivatives) {
  const CommittedHullAndPlanes committed("remus100");
  const Vehicle& v = committed.vehicle();
  const double rho = 1030, u = 1.5;
  const Mat6T<double> J = LinearisedAt(v, rho, u);
  // Whole-vehicle linear derivatives = simauv hull + Kirchhoff from M_A + planes.
  ExpectPrestero(J(1, 1) / u, -28.6, "Y_uv");
  ExpectPrestero(J(2, 2) / u, -28.6, "Z_uw");
  ExpectPrestero(J(4, 2) / u, 24.0, "M_uw");
  ExpectPrestero(J(5, 1) / u, -24.0, "N_uv");
  ExpectPrestero(J(1, 5) / u, 5.22, "Y_ur");
  ExpectPrestero(J(2, 4) / u, -5.22, "Z_uq");
  ExpectPrestero(J(4, 4) / u, -2.00, "M_uq");
  ExpectPrestero(J(5, 5) / u, -2.00, "N_ur");
  // Control derivatives of the standard mode, per rad at u^2.
  const Vec6T<double> rudder = CommandWrench(v, 0, kRudder, u, rho) / (u * u);
  const Vec6T<double> stern = CommandWrench(v, 0, kSternplane, u, rho) / (u * u);
  ExpectPrestero(rudder(1), 9.64, "Y_uudr");
  ExpectPrestero(rudder(5), -6.15, "N_uudr");
  ExpectPrestero(stern(2), -9.64, "Z_uuds");
  ExpectPrestero(stern(4), -6.15, "M_uuds");
  for (int mode = 1; mode < kNumControlModes; ++mode) EXPECT_EQ(v.mixing[mode], v.mixing[0]);
  ExpectSymmetricPositiveDefinite(AddedMassMatrix<double>(v.hull, rho));
}

// The hull rate derivatives of `simauv derive` (body lift at the local crossflow of its
// centre of pressure) on Prestero's REMUS 100 profile, against the hull terms implied by
// Prestero's (2001) own whole-vehicle set (hydrodynamics.md s3).  His method has no hull rate
// term (his Z_uq, M_uq are Kirchhoff + fins: the converted set's Zq = Mq = 0 reproduces
// them, test above), but his set implies a hull body lift: Z_uw,hull = Z_uw - fins = -28.6 +
// 9.64 = -18.96 kg/m with M_uw,hull = -4.42 kg, i.e. a centre 0.233 m aft of the CB; taken at
// the local crossflow it gives Z_uq = -x_cp Z_uw = -4.42 kg and M_uq = x_cp^2 Z_uw = -1.03 kg m
// (Y_ur = +4.42, N_ur = -1.03).  Bands wider than 20 %, and why: the estimate's body lift is
// Hoerner's c_ydbeta = 0.003 l/d per deg on d^2 (-22.5 kg/m: 19 % above Prestero's implied
// -18.96, the remainder of his fin-slope inconsistency, hydrodynamics.md s3 "gives 10.7, not
// 9.64") at Hoerner's 0.65 l (0.256 m aft: 10 % farther than his 0.233 m).  Hence 40 % on
// the force terms (1.19 x 1.10 = 1.31) and 60 % on the moment terms (1.19 x 1.10^2 = 1.44).
TEST(RemusData, HullRateDerivativesOfTheEstimateAgainstPresteroHullLift) {
  constexpr double kRho = 1030, kU = 1.54;
  constexpr double kForceBand = 0.40, kMomentBand = 0.60;
  const std::optional<HullGeometry> g = ReadHullGeometry(VehicleFolder("remus100"));
  ASSERT_TRUE(g.has_value());
  const CommittedHullAndPlanes committed("remus100");
  const Vehicle& prestero = committed.vehicle();
  EstimateOptions o;
  o.rho_kgpm3 = kRho;
  o.stw_mps = kU;
  const DerivativeEstimate e = EstimateDerivatives(*g, prestero.planes, o);
  const auto dimensional = [&](const char* name) {
    const int i = *HullTermIndex(name);
    return e.hull.prime[i] * PrimeScale(kRho, e.hull.length_m, kHullTerms[i].lpow);
  };
  EXPECT_NEAR(dimensional("Zq"), -4.42, kForceBand * 4.42);
  EXPECT_NEAR(dimensional("Yr"), 4.42, kForceBand * 4.42);
  EXPECT_NEAR(dimensional("Mq"), -1.03, kMomentBand * 1.03);
  EXPECT_NEAR(dimensional("Nr"), -1.03, kMomentBand * 1.03);
  // Added to Prestero's vehicle, they add exactly their own value to the whole-vehicle rate
  // derivatives (the linearisation sees them and nothing else changes), and damp.
  Vehicle with = prestero;
  for (const char* name : {"Zq", "Mq", "Yr", "Nr"}) {
    const int i = *HullTermIndex(name);
    with.hull.prime[i] = e.hull.prime[i] * PrimeScale(kRho, e.hull.length_m, kHullTerms[i].lpow) /
                         PrimeScale(kRho, with.hull.length_m, kHullTerms[i].lpow);
  }
  const Mat6T<double> J0 = LinearisedAt(prestero, kRho, kU), J1 = LinearisedAt(with, kRho, kU);
  EXPECT_NEAR((J1(2, 4) - J0(2, 4)) / kU, dimensional("Zq"), 1e-6);
  EXPECT_NEAR((J1(4, 4) - J0(4, 4)) / kU, dimensional("Mq"), 1e-6);
  EXPECT_NEAR((J1(1, 5) - J0(1, 5)) / kU, dimensional("Yr"), 1e-6);
  EXPECT_NEAR((J1(5, 5) - J0(5, 5)) / kU, dimensional("Nr"), 1e-6);
  std::printf(
      "REMUS hull rate terms: Z_uq %.3f kg, M_uq %.3f kg m (Prestero-implied -4.42, -1.03); "
      "whole vehicle Z_uq %.2f -> %.2f, M_uq %.2f -> %.2f (Prestero -5.22, -2.00)\n",
      dimensional("Zq"), dimensional("Mq"), J0(2, 4) / kU, J1(2, 4) / kU, J0(4, 4) / kU, J1(4, 4) / kU);
}

TEST(RemusData, CrossflowTotalsArePresteroResolvedValues) {
  const CommittedHullAndPlanes committed("remus100");
  const Vehicle& v = committed.vehicle();
  const double rho = 1030;
  auto hull_quadratic = [&](int j) {
    Vec6T<double> nu = Vec6T<double>::Zero();
    nu(j) = 1.0;
    return Vec6T<double>(
        HullDerivativeWrench<double>(v.hull, rho, nu) + CrossflowDragWrench<double>(v.hull, rho, nu));
  };
  const Vec6T<double> sway = hull_quadratic(1), heave = hull_quadratic(2);
  const Vec6T<double> pitch = hull_quadratic(4), yaw = hull_quadratic(5);
  ExpectPrestero(sway(1), -131.0, "Y_vv");
  ExpectPrestero(heave(2), -131.0, "Z_ww");
  ExpectPrestero(heave(4), 3.18, "M_ww");
  ExpectPrestero(sway(5), -3.18, "N_vv");
  ExpectPrestero(yaw(1), 0.632, "Y_rr");
  ExpectPrestero(pitch(2), -0.632, "Z_qq");
  ExpectPrestero(pitch(4), -188.0, "M_qq (published, flagged)");
  ExpectPrestero(yaw(5), -94.0, "N_rr (published, flagged)");
}

}  // namespace
}  // namespace simauv
