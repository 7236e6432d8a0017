// Wageningen B-series screw: open-water KT and KQ, thrust and torque in the first quadrant.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "core/bseries_table.h"

namespace simauv {

/// The polynomial sum over `terms` at advance ratio J and pitch ratio P/D (scalar T),
/// blade area ratio and blade count fixed.  Oosterveld & van Oossanen (1975).
template <typename T, std::size_t N>
T BSeriesPolynomial(
    const std::array<bseries::Term, N>& terms, const T& J, const T& pd, double area_ratio, int blades) {
  std::array<T, 4> jp{T(1.0), J, J * J, J * J * J};
  T pd2 = pd * pd, pd3 = pd2 * pd;
  std::array<T, 7> pp{T(1.0), pd, pd2, pd3, pd3 * pd, pd3 * pd2, pd3 * pd3};
  std::array<double, 3> ap{1.0, area_ratio, area_ratio * area_ratio};
  std::array<double, 3> zp{1.0, double(blades), double(blades) * blades};
  T sum(0.0);
  for (const bseries::Term& term : terms) {
    sum += term.c * ap[term.u] * zp[term.v] * jp[term.s] * pp[term.t];
  }
  return sum;
}

/// The polynomial as a cubic in J for a fixed screw: c[k] sums the terms with J^k (each
/// term's constant times its powers of area ratio, blade count and P/D).  The same sum as
/// BSeriesPolynomial, regrouped, so equal to it to rounding (tests/core/propeller_test.cc).
template <typename T, std::size_t N>
std::array<T, 4> BSeriesCubic(
    const std::array<bseries::Term, N>& terms, const T& pd, double area_ratio, int blades) {
  T pd2 = pd * pd, pd3 = pd2 * pd;
  std::array<T, 7> pp{T(1.0), pd, pd2, pd3, pd3 * pd, pd3 * pd2, pd3 * pd3};
  std::array<double, 3> ap{1.0, area_ratio, area_ratio * area_ratio};
  std::array<double, 3> zp{1.0, double(blades), double(blades) * blades};
  std::array<T, 4> c{T(0.0), T(0.0), T(0.0), T(0.0)};
  for (const bseries::Term& term : terms) c[term.s] += term.c * ap[term.u] * zp[term.v] * pp[term.t];
  return c;
}

/// KT's and KQ's cubics in J of one screw.
template <typename T>
struct BSeriesCubics {
  std::array<T, 4> kt, kq;
};

/// Open-water characteristics of one B-series screw (the four geometric numbers).
template <typename T>
struct BSeriesScrew {
  T pitch_ratio;
  double area_ratio;
  int blades;

  /// The cubics of this screw.  A double screw is asked again and again by the integrator
  /// with the same numbers: the last one's are remembered (per thread); a Jet's pitch ratio
  /// carries derivatives, so its cubics are formed at each call.
  BSeriesCubics<T> Cubics() const {
    if constexpr (std::is_same_v<T, double>) {
      thread_local double last_pd = -1, last_ae = -1;
      thread_local int last_z = -1;
      thread_local BSeriesCubics<double> last;
      if (!(pitch_ratio == last_pd && area_ratio == last_ae && blades == last_z)) {
        last = {BSeriesCubic(bseries::kKT, pitch_ratio, area_ratio, blades),
            BSeriesCubic(bseries::kKQ, pitch_ratio, area_ratio, blades)};
        last_pd = pitch_ratio;
        last_ae = area_ratio;
        last_z = blades;
      }
      return last;
    } else {
      return {BSeriesCubic(bseries::kKT, pitch_ratio, area_ratio, blades),
          BSeriesCubic(bseries::kKQ, pitch_ratio, area_ratio, blades)};
    }
  }
  static T Horner(const std::array<T, 4>& c, const T& J) {
    return ((c[3] * J + c[2]) * J + c[1]) * J + c[0];
  }

  T KT(const T& J) const { return Horner(Cubics().kt, J); }
  T KQ(const T& J) const { return Horner(Cubics().kq, J); }

  /// dKT/dJ and dKQ/dJ by the polynomial's own derivative (a central difference of a cubic in
  /// J with step 1e-4 is exact to rounding; the polynomial is cubic in J).
  T dKTdJ(const T& J) const { return (KT(J + 1e-4) - KT(J - 1e-4)) / 2e-4; }
  T dKQdJ(const T& J) const { return (KQ(J + 1e-4) - KQ(J - 1e-4)) / 2e-4; }

  /// Advance ratio at which KT = 0 (the end of the polynomial's first-quadrant range), by
  /// Newton's method from J = P/D.  Value only (double) since it sets a branch point.
  double ZeroThrustJ() const {
    BSeriesScrew<double> d{ToDouble(pitch_ratio), area_ratio, blades};
    // The same screw is asked again and again by the integrator: remember the last answer.
    thread_local double last_pd = -1, last_ae = -1, last_j0 = 0;
    thread_local int last_z = -1;
    if (d.pitch_ratio == last_pd && area_ratio == last_ae && blades == last_z) return last_j0;
    double J = d.pitch_ratio;
    for (int i = 0; i < 50; ++i) {
      double f = d.KT(J), g = d.dKTdJ(J);
      double step = f / g;
      J -= step;
      if (std::abs(step) < 1e-12) break;
    }
    last_pd = d.pitch_ratio;
    last_ae = area_ratio;
    last_z = blades;
    last_j0 = J;
    return J;
  }

  static double ToDouble(double x) { return x; }
  template <typename J>
  static double ToDouble(const J& x) {
    return ToDouble(x.a);
  }
};

/// Thrust and torque of the screw, both continuous in J, n and V_a.
template <typename T>
struct PropellerLoad {
  T thrust_N;
  T torque_Nm;
  T advance_ratio;  ///< J, with 0 for a stopped screw
  T KT;
  T KQ;
};

/// T = rho n^2 D^4 KT(J), Q = rho n^2 D^5 KQ(J), J = V_a/(n D), n in rev/s.
/// Over 0 <= J <= J0 (KT(J0) = 0) the B-series polynomial is used; beyond J0 (windmilling
/// side, including n -> 0 with V_a > 0) KT and KQ continue linearly from J0, written without
/// dividing by n so thrust and torque go smoothly to 0 as n -> 0.  For V_a < 0 the values at
/// J = 0 are used (bollard), and for n < 0 the quadratic T = rho D^4 KT(0) n|n| fallback of
/// propulsion.md §1.5 (four-quadrant data are not sourced).
template <typename T>
PropellerLoad<T> PropellerThrustTorque(const BSeriesScrew<T>& screw, const T& diameter_m, const T& n_rps,
    const T& va_mps, double rho_kgpm3) {
  using std::abs;
  const T D = diameter_m;
  const T D4 = D * D * D * D;
  const double J0 = screw.ZeroThrustJ();
  PropellerLoad<T> out;
  if (n_rps <= 0.0) {
    const T kt0 = screw.KT(T(0.0)), kq0 = screw.KQ(T(0.0));
    out.thrust_N = rho_kgpm3 * D4 * kt0 * n_rps * abs(n_rps);
    out.torque_Nm = rho_kgpm3 * D4 * D * kq0 * n_rps * abs(n_rps);
    out.advance_ratio = T(0.0);
    out.KT = kt0;
    out.KQ = kq0;
    return out;
  }
  const T va = va_mps > 0.0 ? va_mps : T(0.0);
  if (va < J0 * n_rps * D) {
    const T J = va / (n_rps * D);
    out.advance_ratio = J;
    out.KT = screw.KT(J);
    out.KQ = screw.KQ(J);
    out.thrust_N = rho_kgpm3 * n_rps * n_rps * D4 * out.KT;
    out.torque_Nm = rho_kgpm3 * n_rps * n_rps * D4 * D * out.KQ;
    return out;
  }
  // Linear continuation K(J) = K0 + K1 (J - J0), multiplied by n^2 without dividing by n.
  const T j0(J0);
  const T kt0 = screw.KT(j0), kt1 = screw.dKTdJ(j0);
  const T kq0 = screw.KQ(j0), kq1 = screw.dKQdJ(j0);
  const T n2 = n_rps * n_rps, nva_d = n_rps * va / D;
  out.thrust_N = rho_kgpm3 * D4 * ((kt0 - kt1 * J0) * n2 + kt1 * nva_d);
  out.torque_Nm = rho_kgpm3 * D4 * D * ((kq0 - kq1 * J0) * n2 + kq1 * nva_d);
  out.advance_ratio = va / (n_rps * D);
  out.KT = kt0 + kt1 * (out.advance_ratio - J0);
  out.KQ = kq0 + kq1 * (out.advance_ratio - J0);
  return out;
}

}  // namespace simauv
