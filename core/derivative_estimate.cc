// Empirical hull derivatives and plane lift slopes from an axisymmetric profile and planes.
#include "core/derivative_estimate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/hull_coefficients.h"
#include "core/hull_forces.h"
#include "core/hydroplanes.h"
#include "core/units.h"

namespace simauv {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Hoerner's (Fluid-Dynamic Lift) body-lift slope per degree and per unit fineness ratio, and
// its centre of pressure as a fraction of the length aft of the nose, as Prestero (2001)
// applied them to REMUS.
constexpr double kBodyLiftPerDegPerFineness = 0.003;
constexpr double kBodyLiftCpFromNose = 0.65;
// DATCOM section lift-slope factor: a0 = 0.9 of the thin-aerofoil 2 pi.
constexpr double kSectionLiftFactor = 0.9;

std::string Num(double v, int digits = 4) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("EstimateDerivatives: " + what);
}

void CheckFinitePositive(double v, const std::string& name) {
  if (!std::isfinite(v) || v <= 0) Fail(name + " = " + Num(v, 6) + " (expected a finite value > 0)");
}

// Piecewise-linear radius of the profile; zero outside the stations.
struct Profile {
  std::vector<double> x, r;  // increasing x
  double Radius(double at) const {
    if (at < x.front() || at > x.back()) return 0.0;
    const auto it = std::upper_bound(x.begin(), x.end(), at);
    if (it == x.end()) return r.back();
    const std::size_t k = static_cast<std::size_t>(it - x.begin());
    const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
    return r[k - 1] + t * (r[k] - r[k - 1]);
  }
};

// A plane as a rectangular panel for the strip theory: chord [x_te, x_le], tip radius a.
struct Panel {
  double x_le, x_te, tip_radius, cos2, sin2;
};

// 5-point Gauss-Legendre on [-1, 1]: exact to degree 9, so every strip integrand below
// (polynomials of degree <= 6 on a piece where the profile is linear) is integrated exactly.
constexpr std::array<double, 5> kGaussX = {
    0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
constexpr std::array<double, 5> kGaussW = {
    0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891};

void ValidateGeometry(const HullGeometry& g) {
  CheckFinitePositive(g.length_m, "geometry.length_m");
  if (g.x_m.size() != g.diameter_m.size()) {
    Fail("geometry.x_m has " + std::to_string(g.x_m.size()) + " stations but geometry.diameter_m has " +
         std::to_string(g.diameter_m.size()) + " (expected equal lengths)");
  }
  if (g.x_m.size() < 2) {
    Fail("geometry.x_m has " + std::to_string(g.x_m.size()) + " station(s) (expected at least 2)");
  }
  for (std::size_t k = 0; k < g.x_m.size(); ++k) {
    if (!std::isfinite(g.x_m[k])) {
      Fail("geometry.x_m[" + std::to_string(k) + "] = " + Num(g.x_m[k]) + " (expected a finite value)");
    }
    if (!std::isfinite(g.diameter_m[k]) || g.diameter_m[k] < 0) {
      Fail("geometry.diameter_m[" + std::to_string(k) + "] = " + Num(g.diameter_m[k], 6) +
           " (expected a finite value >= 0)");
    }
  }
  const double dir = g.x_m[1] - g.x_m[0];
  for (std::size_t k = 1; k < g.x_m.size(); ++k) {
    const double d = g.x_m[k] - g.x_m[k - 1];
    if (d == 0 || (d > 0) != (dir > 0)) {
      Fail("geometry.x_m is not strictly monotonic at index " + std::to_string(k) + " (x_m[" +
           std::to_string(k - 1) + "] = " + Num(g.x_m[k - 1], 6) + ", x_m[" + std::to_string(k) +
           "] = " + Num(g.x_m[k], 6) + ")");
    }
  }
  if (*std::max_element(g.diameter_m.begin(), g.diameter_m.end()) <= 0) {
    Fail("geometry.diameter_m is zero everywhere (expected a body)");
  }
  if (!std::isfinite(g.crossflow_cd) || g.crossflow_cd < 0) {
    Fail("geometry.crossflow_cd = " + Num(g.crossflow_cd) + " (expected a finite value >= 0)");
  }
  if (!std::isfinite(g.roughness_allowance) || g.roughness_allowance < 0) {
    Fail("geometry.roughness_allowance = " + Num(g.roughness_allowance) +
         " (expected a finite value >= 0)");
  }
  if (!std::isfinite(g.axial_cd)) Fail("geometry.axial_cd = " + Num(g.axial_cd) + " (expected finite)");
}

void ValidatePlanes(const std::vector<PlaneT<double>>& planes) {
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const std::string id = "planes[" + std::to_string(i) + "] (" + planes[i].name + ")";
    CheckFinitePositive(planes[i].area_m2, id + ".area_m2");
    CheckFinitePositive(planes[i].aspect_ratio, id + ".aspect_ratio");
    if (!planes[i].position_m.allFinite()) Fail(id + ".position_m is not finite");
  }
}

void ValidateOptions(const EstimateOptions& o) {
  CheckFinitePositive(o.rho_kgpm3, "options.rho_kgpm3");
  CheckFinitePositive(o.stw_mps, "options.stw_mps");
  CheckFinitePositive(o.nu_m2ps, "options.nu_m2ps");
  if (!std::isfinite(o.ixx_kgm2) || o.ixx_kgm2 < 0) {
    Fail("options.ixx_kgm2 = " + Num(o.ixx_kgm2) + " (expected a finite value >= 0)");
  }
}

}  // namespace

LambAddedMass LambCoefficients(double length_m, double diameter_m) {
  if (!std::isfinite(length_m) || !std::isfinite(diameter_m) || diameter_m <= 0 ||
      length_m <= diameter_m) {
    throw std::invalid_argument("LambCoefficients: length_m = " + Num(length_m) +
                                ", diameter_m = " + Num(diameter_m) +
                                " (expected 0 < diameter_m < length_m, a prolate spheroid)");
  }
  const double ratio = diameter_m / length_m;  // b / a
  const double e = std::sqrt(1.0 - ratio * ratio);
  const double e2 = e * e, e3 = e2 * e;
  const double log_term = std::log((1.0 + e) / (1.0 - e));
  const double alpha0 = 2.0 * (1.0 - e2) / e3 * (0.5 * log_term - e);
  // The log multiplies (1 - e^2)/(2 e^3); in the denominator it gives k2 > 1 (hydrodynamics.md s6).
  const double beta0 = 1.0 / e2 - (1.0 - e2) / (2.0 * e3) * log_term;
  LambAddedMass k;
  k.k1 = alpha0 / (2.0 - alpha0);
  k.k2 = beta0 / (2.0 - beta0);
  k.k_prime = e2 * e2 * (beta0 - alpha0) / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * (beta0 - alpha0)));
  return k;
}

double PlaneLiftSlope(double aspect_ratio) {
  if (!std::isfinite(aspect_ratio) || aspect_ratio <= 0) {
    throw std::invalid_argument(
        "PlaneLiftSlope: aspect_ratio = " + Num(aspect_ratio) + " (expected a finite value > 0)");
  }
  const double ar_effective = 2.0 * aspect_ratio;  // the hull as a reflection plane
  return 1.0 / (1.0 / (2.0 * kPi * kSectionLiftFactor) + 1.0 / (kPi * ar_effective));
}

CrossflowIntegrals IntegrateCrossflow(const HullT<double>& hull, double rho_kgpm3) {
  CrossflowIntegrals out;
  const std::size_t n = hull.station_x_m.size();
  if (n < 2 || hull.station_diameter_m.size() != n || hull.station_cd.size() != n) return out;
  double i0 = 0, i1 = 0, i2 = 0, i3 = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = std::abs(hull.station_x_m[k + 1] - hull.station_x_m[k]);
    for (std::size_t j : {k, k + 1}) {
      const double x = hull.station_x_m[j];
      const double f = 0.5 * h * hull.station_cd[j] * hull.station_diameter_m[j];
      i0 += f;
      i1 += f * x;
      i2 += f * x * std::abs(x);
      i3 += f * std::abs(x) * x * x;
    }
  }
  const double s = 0.5 * rho_kgpm3 * hull.crossflow_scale;
  out.Yvv_kgpm = -s * i0;
  out.Mww_kg = s * i1;
  out.Yrr_kgm = -s * i2;
  out.Mqq_kgm2 = -s * i3;
  return out;
}

DerivativeEstimate EstimateDerivatives(const HullGeometry& geometry,
    const std::vector<PlaneT<double>>& planes, const EstimateOptions& options) {
  ValidateGeometry(geometry);
  ValidatePlanes(planes);
  ValidateOptions(options);

  const double rho = options.rho_kgpm3;
  const double L = geometry.length_m;
  const auto half_rho_L = [&](int n) { return 0.5 * rho * std::pow(L, n); };

  // Stations in increasing x (the nose is the largest x).
  Profile prof;
  {
    const bool reversed = geometry.x_m[1] < geometry.x_m[0];
    const std::size_t n = geometry.x_m.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t j = reversed ? n - 1 - k : k;
      prof.x.push_back(geometry.x_m[j]);
      prof.r.push_back(0.5 * geometry.diameter_m[j]);
    }
  }

  DerivativeEstimate est;
  EstimateDiagnostics& dg = est.diagnostics;
  dg.profile_length_m = prof.x.back() - prof.x.front();
  dg.nose_x_m = prof.x.back();
  dg.max_diameter_m = 2.0 * *std::max_element(prof.r.begin(), prof.r.end());
  dg.frontal_area_m2 = 0.25 * kPi * dg.max_diameter_m * dg.max_diameter_m;
  if (dg.profile_length_m <= dg.max_diameter_m) {
    Fail("geometry: profile length " + Num(dg.profile_length_m) +
         " m is not greater than its maximum diameter " + Num(dg.max_diameter_m) +
         " m (expected a slender body)");
  }

  // Each plane as a panel: span b = sqrt(AR S), chord S / b, root at the local hull radius.
  std::vector<Panel> panels;
  std::vector<double> breaks = prof.x;
  for (const PlaneT<double>& p : planes) {
    const double span = std::sqrt(p.aspect_ratio * p.area_m2);
    const double chord = p.area_m2 / span;
    const double x_cp = p.position_m.x();
    Panel panel;
    panel.x_le = x_cp + 0.25 * chord;
    panel.x_te = x_cp - 0.75 * chord;
    panel.tip_radius = prof.Radius(x_cp) + span;
    panel.cos2 = std::cos(p.dihedral_rad) * std::cos(p.dihedral_rad);
    panel.sin2 = std::sin(p.dihedral_rad) * std::sin(p.dihedral_rad);
    panels.push_back(panel);
    breaks.push_back(panel.x_le);
    breaks.push_back(panel.x_te);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  // Strip theory (added mass per unit length of 2-D sections; Newman 1977, Blevins 1979, as
  // Prestero 2001), integrated piece by piece where the profile is linear and the set of
  // panels constant:
  //  * bare circle, heave or sway: m = pi rho R^2;
  //  * circle with a pair of fins of tip radius a, moving normal to them:
  //    m = pi rho (a^2 - R^2 + R^4/a^2); each panel adds half the increment over the circle,
  //    pi rho (a - R^2/a)^2 / 2, weighted by the square of its normal's component along the
  //    motion (cos^2 G in heave, sin^2 G in sway), so a +/X cruciform adds the full increment
  //    in both and a horizontal pair in heave only;
  //  * roll, hull neglected as Prestero does: a flat plate of half-span a, pi rho a^4 / 8
  //    (pi/16 per panel); a cruciform 2 rho a^4 / pi (1/(2 pi) per panel, used when three or
  //    more panels share a section).
  double volume = 0, x_volume = 0, int_r3 = 0;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double x0 = breaks[k], x1 = breaks[k + 1];
    const double xm = 0.5 * (x0 + x1), half = 0.5 * (x1 - x0);
    std::vector<const Panel*> active;
    for (const Panel& p : panels) {
      if (xm > p.x_te && xm < p.x_le) active.push_back(&p);
    }
    for (std::size_t g = 0; g < kGaussX.size(); ++g) {
      const double x = xm + half * kGaussX[g];
      const double w = half * kGaussW[g];
      const double R = prof.Radius(x);
      const double m0 = kPi * rho * R * R;
      double mh = m0, ms = m0, a4 = 0;
      for (const Panel* p : active) {
        const double a = p->tip_radius;
        if (a > R) {
          const double inc = 0.5 * kPi * rho * (a - R * R / a) * (a - R * R / a);
          mh += p->cos2 * inc;
          ms += p->sin2 * inc;
        }
        a4 += a * a * a * a;
      }
      const double mp = (active.size() >= 3 ? 1.0 / (2.0 * kPi) : kPi / 16.0) * rho * a4;
      dg.int_mh += w * mh;
      dg.int_x_mh += w * x * mh;
      dg.int_x2_mh += w * x * x * mh;
      dg.int_ms += w * ms;
      dg.int_x_ms += w * x * ms;
      dg.int_x2_ms += w * x * x * ms;
      dg.int_mp += w * mp;
      volume += w * kPi * R * R;
      x_volume += w * x * kPi * R * R;
      int_r3 += w * R * R * R;
    }
  }
  dg.volume_m3 = volume;
  dg.centroid_x_m = x_volume / volume;
  for (std::size_t k = 0; k + 1 < prof.x.size(); ++k) {
    const double h = prof.x[k + 1] - prof.x[k], dr = prof.r[k + 1] - prof.r[k];
    dg.wetted_area_m2 += kPi * (prof.r[k] + prof.r[k + 1]) * std::sqrt(h * h + dr * dr);
  }
  dg.lamb = LambCoefficients(dg.profile_length_m, dg.max_diameter_m);

  HullT<double>& hull = est.hull;
  hull.length_m = L;
  hull.rho_ref_kgpm3 = rho;
  auto set = [&](int idx, double value, std::string note) {
    hull.prime[idx] = value;
    est.method[std::string(kHullTerms[idx].name)] = std::move(note);
  };

  // --- Added mass (primes of the acceleration derivatives; M_A = -[these]) ---
  // Surge: Lamb's k1 of the spheroid with the same length and maximum diameter, applied to
  // the profile's own displaced mass (a parallel midbody holds more fluid than the spheroid).
  const double displaced_kg = rho * volume;
  set(HullIdx("Xudot"), -dg.lamb.k1 * displaced_kg / half_rho_L(3),
      "Lamb k1 = " + Num(dg.lamb.k1) +
          " (spheroid l/d = " + Num(dg.profile_length_m / dg.max_diameter_m) +
          ") x profile displaced mass " + Num(displaced_kg) + " kg");
  // Sway/heave of the section at x: local acceleration vdot + x rdot, wdot - x qdot
  // (rigid-body kinematics).  dY = -m_s (vdot + x rdot) dx, dZ = -m_h (wdot - x qdot) dx,
  // N = int x dY, M = -int x dZ, hence from first principles
  //   Yvdot = -int m_s,  Yrdot = Nvdot = -int x m_s,  Nrdot = -int x^2 m_s,
  //   Zwdot = -int m_h,  Zqdot = Mwdot = +int x m_h,  Mqdot = -int x^2 m_h.
  // The signs of the cross terms differ between the planes (Prestero's REMUS: Yrdot = +1.93,
  // Zqdot = -1.93, fins aft); M_A is symmetric by construction and positive definite by
  // Cauchy-Schwarz on each (force, moment) pair.
  const std::string strip = "strip theory on the profile, 2-D circle pi rho R^2";
  const std::string fins =
      panels.empty() ? std::string() : " with the fin-span correction over the plane chords";
  set(HullIdx("Yvdot"), -dg.int_ms / half_rho_L(3), strip + fins + " (sway)");
  set(HullIdx("Zwdot"), -dg.int_mh / half_rho_L(3),
      strip + fins + " (heave; differs from Yvdot only by planes that are not a cruciform)");
  set(HullIdx("Yrdot"), -dg.int_x_ms / half_rho_L(4), "strip theory, -int x m_s dx");
  set(HullIdx("Nvdot"), -dg.int_x_ms / half_rho_L(4), "strip theory, -int x m_s dx (= Yrdot)");
  set(HullIdx("Zqdot"), dg.int_x_mh / half_rho_L(4), "strip theory, +int x m_h dx");
  set(HullIdx("Mwdot"), dg.int_x_mh / half_rho_L(4), "strip theory, +int x m_h dx (= Zqdot)");
  set(HullIdx("Nrdot"), -dg.int_x2_ms / half_rho_L(5), "strip theory, -int x^2 m_s dx");
  set(HullIdx("Mqdot"), -dg.int_x2_mh / half_rho_L(5), "strip theory, -int x^2 m_h dx");
  // Roll: a body of revolution has no roll added inertia; the planes give it.  On Prestero's
  // REMUS this gives -0.0155 kg m^2.  Most transcriptions of Prestero (2001) list -0.0704,
  // but his own M_rp = 4.86 = -N_rdot + K_pdot and N_pq = -4.86 = M_qdot - K_pdot need
  // K_pdot = -0.02 +- 0.005 (SCRIMMAGE lists -0.0141): the estimate follows the formula.
  if (dg.int_mp > 0) {
    set(HullIdx("Kpdot"), -dg.int_mp / half_rho_L(5),
        "planes: -int k rho a^4 dx over the chords, a = tip radius, k = pi/16 per panel of a "
        "pair, 1/(2 pi) per panel of a cruciform (Blevins), hull neglected (REMUS: -0.0155 kg m^2, "
        "Prestero's own M_rp and N_pq imply -0.02; the -0.0704 of most copies is not taken)");
  } else if (options.ixx_kgm2 > 0) {
    set(HullIdx("Kpdot"), -0.3 * options.ixx_kgm2 / half_rho_L(5),
        "no planes: Fossen's -0.3 Ixx, Ixx = " + Num(options.ixx_kgm2) + " kg m^2");
  }

  // --- Axial drag: ITTC-57 friction with Hoerner's form factor, on the wetted area ---
  dg.reynolds = options.stw_mps * dg.profile_length_m / options.nu_m2ps;
  const double log_re = std::log10(dg.reynolds) - 2.0;
  dg.friction_cf = 0.075 / (log_re * log_re) + geometry.roughness_allowance;
  const double d_over_l = dg.max_diameter_m / dg.profile_length_m;
  dg.form_factor = 1.0 + 60.0 * d_over_l * d_over_l * d_over_l + 0.0025 / d_over_l;
  if (geometry.axial_cd > 0) {
    dg.axial_cd = geometry.axial_cd;
    set(HullIdx("Xuu"), -dg.axial_cd * dg.frontal_area_m2 / (L * L),
        "given axial Cd = " + Num(dg.axial_cd) + " on the frontal area " + Num(dg.frontal_area_m2) +
            " m^2");
  } else {
    // The friction model carries the axial drag at every speed (core/hull_forces.h
    // FrictionDragWrench): area = form factor x wetted area; Xuu stays zero.  The Cd at
    // options.stw_mps is reported for comparison with constant-Xuu models.
    dg.axial_cd = dg.friction_cf * dg.form_factor * dg.wetted_area_m2 / dg.frontal_area_m2;
    hull.friction_area_m2 = dg.form_factor * dg.wetted_area_m2;
    hull.friction_roughness = geometry.roughness_allowance;
    est.method["friction_area_m2"] =
        "Hoerner form factor " + Num(dg.form_factor) + " x wetted area " + Num(dg.wetted_area_m2) +
        " m^2, with the ITTC-57 C_F at each speed (" +
        Num(dg.friction_cf - geometry.roughness_allowance) + " at Re " + Num(dg.reynolds, 3) + ", " +
        Num(options.stw_mps) + " m/s: Cd = " + Num(dg.axial_cd) + " on the frontal area, as Xuu " +
        Num(-dg.axial_cd * dg.frontal_area_m2 / (L * L)) + ")";
    est.method["friction_roughness"] = "roughness allowance of the geometry file";
    est.method["Xuu"] =
        "zero: the ITTC-57 friction model (friction_area_m2) carries the hull's axial drag";
  }

  // --- Viscous body lift (Hoerner): Z = -1/2 rho d^2 c_ydbeta u w at 0.65 l aft of the nose.
  // Not the Munk moment (the dynamics derive it from M_A) and not the planes.
  // Y_uv = Z_uw by axisymmetry; M = -x_cp Z and N = +x_cp Y give Nv = -Mw.
  dg.body_lift_per_rad = kBodyLiftPerDegPerFineness / d_over_l * kDegPerRad;
  dg.body_lift_cp_x_m = dg.nose_x_m - kBodyLiftCpFromNose * dg.profile_length_m;
  const double zw = -(dg.max_diameter_m / L) * (dg.max_diameter_m / L) * dg.body_lift_per_rad;
  const double mw = -(dg.body_lift_cp_x_m / L) * zw;
  const std::string lift =
      "Hoerner body lift c_ydbeta = 0.003 l/d per deg = " + Num(dg.body_lift_per_rad) + "/rad on d^2";
  set(HullIdx("Zw"), zw, lift);
  set(HullIdx("Yv"), zw, lift + " (= Zw, axisymmetric)");
  set(HullIdx("Mw"), mw,
      lift + ", centre of pressure 0.65 l aft of the nose, x = " + Num(dg.body_lift_cp_x_m) + " m");
  set(HullIdx("Nv"), -mw, lift + ", centre of pressure x = " + Num(dg.body_lift_cp_x_m) + " m (= -Mw)");
  // Rate derivatives of the hull (quasi-steady): the same body lift taken at the local
  // crossflow of its centre of pressure, w - x_cp q and v + x_cp r, as Prestero (2001)
  // derives the fins' rate terms from their lift at x_fin.  Z = Z_uw u (w - x_cp q) gives
  // Z_uq = -x_cp Z_uw and M_uq = -x_cp Z_uq = x_cp^2 Z_uw; Y = Y_uv u (v + x_cp r) gives
  // Y_ur = x_cp Y_uv and N_ur = x_cp^2 Y_uv.  In primes (Z_uq / (1/2 rho L^3 U), M_uq /
  // (1/2 rho L^4 U)) the lengths enter as x_cp / L.  Not the Kirchhoff part (Z_uq = -X_udot,
  // M_uq = -Z_qdot: the dynamics derive it from M_A) and not the planes.
  const double xi = dg.body_lift_cp_x_m / L;
  const std::string rate =
      "quasi-steady body lift at the local crossflow of its centre of pressure "
      "x_cp = " +
      Num(dg.body_lift_cp_x_m) +
      " m (as Prestero derives the fins' rate terms; his set has no hull part): ";
  set(HullIdx("Zq"), -xi * zw, rate + "Z_uq = -x_cp Z_uw");
  set(HullIdx("Mq"), xi * xi * zw, rate + "M_uq = x_cp^2 Z_uw");
  set(HullIdx("Yr"), xi * zw, rate + "Y_ur = x_cp Y_uv");
  set(HullIdx("Nr"), xi * xi * zw, rate + "N_ur = x_cp^2 Y_uv (= Mq)");

  // --- Roll damping of the hull: skin friction on the turning surface, wall stress
  // 1/2 rho C_F u (p R) on a strip of circumference 2 pi R, arm R: K = -pi rho C_F int R^3 dx u p.
  // The planes' roll damping (much larger) comes from their own inflow, not from here.
  set(HullIdx("Kp"), -2.0 * kPi * dg.friction_cf * int_r3 / std::pow(L, 4),
      "hull skin friction, -pi rho C_F int R^3 dx (C_F = " + Num(dg.friction_cf) +
          "); the planes' roll damping is in the per-plane model");

  // --- Crossflow drag: the profile stations, integrated by the dynamics. Therefore the
  // quadratic Yvabsv, Zwabsw, Mwabsw, Nvabsv, Yrabsr, Zqabsq stay zero.
  hull.station_x_m = prof.x;
  for (double r : prof.r) hull.station_diameter_m.push_back(2.0 * r);
  hull.station_cd.assign(prof.x.size(), geometry.crossflow_cd);
  // The dynamics take the moments by rigid-body kinematics (local crossflow w - x q, M = -int
  // x dZ).  On REMUS the planform centroid lies aft of the centre of buoyancy, so M_ww < 0;
  // Prestero's published M_ww = +3.18 / N_vv = -3.18 have the sign of a moment written
  // +int x dZ (hydrodynamics.md s6), which the estimate does not follow.  His M_qq = -188 /
  // N_rr = -94.0 are 22 and 11 times what his own formula gives on his profile (-8.45 kg m^2;
  // SCRIMMAGE lists -9.40 for both); the stations give M_qq = N_rr, as axisymmetry requires.
  est.method["crossflow"] = "profile stations, 2-D crossflow Cd = " + Num(geometry.crossflow_cd) +
                            " (Hoerner circular cylinder), integrated by the dynamics with "
                            "M = -int x dZ, N = int x dY (Prestero's published M_ww, N_vv have "
                            "the opposite sign; hydrodynamics.md s6)";
  for (const char* name : {"Yvabsv", "Zwabsw", "Mwabsw", "Nvabsv", "Yrabsr", "Zqabsq"}) {
    est.method[name] = "zero: the crossflow-drag stations give this term (integrated by the dynamics)";
  }

  // --- Plane lift slopes ---
  // Each plane lifts 1/2 rho c_La S on its own, c_La with AR_e = 2 AR (the hull as a
  // reflection plane: a pair acts as one wing of area 2 S), so a pair gives rho c_La S.
  // Prestero (2001) tabulates Y_uudr = 9.64 for a pair, about 1/2 rho c_La S_fin (10.7 with
  // his constants): one fin of each pair.  The estimate counts both (as PythonVehicleSimulator
  // issue 7 doubled its rudder area); on REMUS its fin terms are 2.2 times his.
  for (const PlaneT<double>& p : planes) {
    const double cla = PlaneLiftSlope(p.aspect_ratio);
    est.plane_lift_slope_per_rad.push_back(cla);
    est.method["lift_slope:" + p.name] =
        "[1/(2 pi 0.9) + 1/(pi 2 AR)]^-1, AR = " + Num(p.aspect_ratio) +
        ", hull as reflection plane; each plane lifts 1/2 rho c_La S on its own, a pair twice "
        "the fin terms Prestero (2001) tabulates (he counts one fin per pair)";
  }
  return est;
}

std::vector<TotalDerivative> TotalDerivatives(const HullT<double>& hull,
    const std::vector<PlaneT<double>>& planes, const std::vector<double>& rudder_mix,
    const std::vector<double>& sternplane_mix, double rho_kgpm3, double u_mps, double nu_m2ps) {
  if (rudder_mix.size() != planes.size() || sternplane_mix.size() != planes.size()) {
    throw std::invalid_argument("TotalDerivatives: mixing columns of " +
                                std::to_string(rudder_mix.size()) + " and " +
                                std::to_string(sternplane_mix.size()) + " entries for " +
                                std::to_string(planes.size()) + " planes (expected one per plane)");
  }
  if (!std::isfinite(u_mps) || u_mps <= 0) {
    throw std::invalid_argument("TotalDerivatives: u_mps = " + Num(u_mps) + " (expected > 0)");
  }
  const double rho = rho_kgpm3;
  const Mat6T<double> MA = AddedMassMatrix<double>(hull, rho);
  std::vector<TotalDerivative> out;
  auto add = [&](const char* name, double value, const std::string& method) {
    out.push_back({name, value, method});
  };
  enum { X = 0, Y, Z, K, M, N };
  enum { U = 0, V, W, P, Q, R };

  // Acceleration terms: -M_A.
  const std::string ma = "-M_A entry (strip theory, Lamb, planes' roll inertia)";
  add("X_udot", -MA(X, U), ma);
  add("Y_vdot", -MA(Y, V), ma);
  add("Y_rdot", -MA(Y, R), ma);
  add("Z_wdot", -MA(Z, W), ma);
  add("Z_qdot", -MA(Z, Q), ma);
  add("K_pdot", -MA(K, P), ma);
  add("M_wdot", -MA(M, W), ma);
  add("M_qdot", -MA(M, Q), ma);
  add("N_vdot", -MA(N, V), ma);
  add("N_rdot", -MA(N, R), ma);

  // Axial drag of the hull alone.
  {
    Vec6T<double> nu = Vec6T<double>::Zero();
    nu(U) = u_mps;
    const double x = (HullDerivativeWrench<double>(hull, rho, nu) +
                      FrictionDragWrench<double>(hull, rho, nu_m2ps, nu))(X);
    add("X_uu", x / (u_mps * u_mps),
        "hull axial drag (Xuu or the ITTC-57 friction model) at " + Num(u_mps) +
            " m/s over u^2; planes' drag excluded");
  }

  // Lift-type (linear) wrench: hull derivative terms, planes, ideal-fluid coupling; the
  // crossflow stations are quadratic and left out (their regularisation at zero crossflow
  // is not a derivative of the model's physics).
  auto linear = [&](const Vec6T<double>& nu, double rudder, double stern) {
    Vec6T<double> f = HullDerivativeWrench<double>(hull, rho, nu) - AddedMassCoriolis<double>(MA, nu);
    for (std::size_t i = 0; i < planes.size(); ++i) {
      f += PlaneWrench<double>(planes[i], rudder * rudder_mix[i] + stern * sternplane_mix[i], nu, rho);
    }
    return f;
  };
  constexpr double kStep = 1e-5;  // m/s, rad/s, rad: central differences
  auto d_velocity = [&](int dof, int col) {
    Vec6T<double> a = Vec6T<double>::Zero(), b = Vec6T<double>::Zero();
    a(U) = b(U) = u_mps;
    a(col) += kStep;
    b(col) -= kStep;
    return (linear(a, 0, 0)(dof) - linear(b, 0, 0)(dof)) / (2 * kStep) / u_mps;
  };
  const std::string lin = "d/d(state) of hull terms + planes - C_A(nu) nu at u = " + Num(u_mps) +
                          " m/s, over u (central difference)";
  add("Y_uv", d_velocity(Y, V), lin);
  add("Y_ur", d_velocity(Y, R), lin);
  add("Z_uw", d_velocity(Z, W), lin);
  add("Z_uq", d_velocity(Z, Q), lin);
  add("M_uw", d_velocity(M, W), lin);
  add("M_uq", d_velocity(M, Q), lin);
  add("N_uv", d_velocity(N, V), lin);
  add("N_ur", d_velocity(N, R), lin);
  auto d_command = [&](int dof, bool rudder) {
    Vec6T<double> nu = Vec6T<double>::Zero();
    nu(U) = u_mps;
    const double up = rudder ? linear(nu, kStep, 0)(dof) : linear(nu, 0, kStep)(dof);
    const double dn = rudder ? linear(nu, -kStep, 0)(dof) : linear(nu, 0, -kStep)(dof);
    return (up - dn) / (2 * kStep) / (u_mps * u_mps);
  };
  const std::string fin = "d/d(virtual command) of the planes at u = " + Num(u_mps) + " m/s, over u^2";
  add("Y_uudr", d_command(Y, true), fin);
  add("N_uudr", d_command(N, true), fin);
  add("Z_uuds", d_command(Z, false), fin);
  add("M_uuds", d_command(M, false), fin);

  // Quadratic terms: pure motion at unit speed, u = 0.
  auto pure = [&](int col) {
    Vec6T<double> nu = Vec6T<double>::Zero();
    nu(col) = 1.0;
    Vec6T<double> f =
        HullDerivativeWrench<double>(hull, rho, nu) + CrossflowDragWrench<double>(hull, rho, nu);
    Vec6T<double> fp = Vec6T<double>::Zero();
    for (const PlaneT<double>& p : planes) fp += PlaneWrench<double>(p, 0.0, nu, rho);
    return std::make_pair(f, fp);
  };
  auto quad = [&](const char* name, int dof, int col) {
    const auto [f, fp] = pure(col);
    add(name, f(dof) + fp(dof),
        "pure motion at unit speed, u = 0: crossflow stations + quadratic hull terms " + Num(f(dof)) +
            ", planes " + Num(fp(dof)));
  };
  quad("Y_vv", Y, V);
  quad("Z_ww", Z, W);
  quad("M_ww", M, W);
  quad("N_vv", N, V);
  quad("Y_rr", Y, R);
  quad("Z_qq", Z, Q);
  quad("M_qq", M, Q);
  quad("N_rr", N, R);
  quad("K_pp", K, P);

  // Ideal-fluid products: -C_A(nu) nu is a quadratic form, so a mixed central difference is
  // exact: d2F/(da db) for a != b; for a == b the coefficient of a^2 is half of d2F/da2.
  auto ideal = [&](const char* name, int dof, int a, int b) {
    auto f = [&](double sa, double sb) {
      Vec6T<double> nu = Vec6T<double>::Zero();
      nu(a) += sa;
      nu(b) += sb;
      return -AddedMassCoriolis<double>(MA, nu)(dof);
    };
    const double h = 1e-3;
    const double value = a == b ? (f(h, 0) + f(-h, 0) - 2 * f(0, 0)) / (2 * h * h)
                                : (f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4 * h * h);
    add(name, value, "ideal fluid, -C_A(nu) nu from M_A");
  };
  ideal("X_wq", X, W, Q);
  ideal("X_qq", X, Q, Q);
  ideal("X_vr", X, V, R);
  ideal("X_rr", X, R, R);
  ideal("Y_wp", Y, W, P);
  ideal("Y_pq", Y, P, Q);
  ideal("Z_vp", Z, V, P);
  ideal("Z_rp", Z, R, P);
  ideal("M_vp", M, V, P);
  ideal("M_rp", M, R, P);
  ideal("N_wp", N, W, P);
  ideal("N_pq", N, P, Q);
  return out;
}

}  // namespace simauv
