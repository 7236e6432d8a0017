// Hull hydrodynamics: added mass, its Kirchhoff coupling, the derivative sum, crossflow drag.
#pragma once

#include <cmath>
#include <type_traits>

#include "core/hull_coefficients.h"
#include "core/rigid_body.h"
#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// 0.5 rho L^n (n = 2..5; by multiplication: this is on the right-hand side's hot path).
inline double PrimeScale(double rho, double L, int n) {
  double p = 0.5 * rho;
  for (int i = 0; i < n; ++i) p *= L;
  return p;
}

/// Added-mass matrix M_A = -[acceleration derivatives], dimensional, in [u v w p q r] order.
template <typename T>
Mat6T<T> AddedMassMatrix(const HullT<T>& hull, double rho) {
  Mat6T<T> M = Mat6T<T>::Zero();
  for (int i = 0; i < kNumHullTerms; ++i) {
    const HullTerm& term = kHullTerms[i];
    if (term.monomial != Monomial::kAccel) continue;
    M(static_cast<int>(term.dof), term.accel_index) =
        -hull.prime[i] * PrimeScale(rho, hull.length_m, term.lpow);
  }
  return M;
}

/// C_A(nu) nu of the ideal fluid (Fossen 2011 eq. 6.43): [w x a1 ; v x a1 + w x a2] with
/// [a1; a2] = M_A nu.  This is the Munk moment and every other inviscid coupling term.
template <typename T>
Vec6T<T> AddedMassCoriolis(const Mat6T<T>& MA, const Vec6T<T>& nu) {
  const Vec6T<T> a = MA * nu;
  const Vec3T<T> v = nu.template head<3>(), w = nu.template tail<3>();
  const Vec3T<T> a1 = a.template head<3>(), a2 = a.template tail<3>();
  Vec6T<T> out;
  out.template head<3>() = w.cross(a1);
  out.template tail<3>() = v.cross(a1) + w.cross(a2);
  return out;
}

/// Sum of the viscous and lift derivatives (every non-acceleration term of kHullTerms).
template <typename T>
Vec6T<T> HullDerivativeWrench(const HullT<T>& hull, double rho, const Vec6T<T>& nu) {
  Vec6T<T> tau = Vec6T<T>::Zero();
  for (int i = 0; i < kNumHullTerms; ++i) {
    const HullTerm& term = kHullTerms[i];
    if (term.monomial == Monomial::kAccel) continue;
    // Zero terms are skipped only in plain double arithmetic: for a Jet (or any AD type) a
    // zero-valued coefficient can still carry a derivative (identify refits Mq = 0, say), and
    // comparing an AD number with 0 looks at its value alone.
    if constexpr (std::is_same_v<T, double>) {
      if (hull.prime[i] == 0.0) continue;
    }
    tau(static_cast<int>(term.dof)) +=
        hull.prime[i] * PrimeScale(rho, hull.length_m, term.lpow) *
        EvalMonomial<T>(term.monomial, nu(0), nu(1), nu(2), nu(3), nu(4), nu(5));
  }
  return tau;
}

/// The ITTC-57 model-ship correlation line C_F = 0.075 / (log10 Re - 2)^2 (ITTC 1957), for
/// Re > 100 (the line is singular at Re = 100; it is meant for Re of 1e5 to 1e9).
template <typename T>
T Ittc57FrictionCoefficient(const T& reynolds) {
  using std::log;
  const T d = log(reynolds) / std::log(10.0) - 2.0;
  return 0.075 / (d * d);
}

/// Below this Reynolds number the friction line is held (Re_eff^2 = Re^2 + kFrictionReFloor^2):
/// keeps C_F finite and smooth through u = 0 (Theseus: 1.1 cm/s); 3e-5 of C_F at Re 1e7.
inline constexpr double kFrictionReFloor = 1e5;

/// Frictional axial drag of the hull, X = -1/2 rho A_F [C_F(Re) + dC_F] u|u| with the
/// ITTC-57 line at Re = |u| L / nu (L = hull.length_m, nu = kinematic viscosity, m^2/s),
/// A_F = hull.friction_area_m2 (form factor x wetted area), dC_F = hull.friction_roughness.
/// The resistance coefficient falls with speed as C_F does: 10.5 % from 1 to 2 m/s on
/// Theseus.  Zero wrench when friction_area_m2 is zero.
template <typename T>
Vec6T<T> FrictionDragWrench(const HullT<T>& hull, double rho, double nu_m2ps, const Vec6T<T>& nu) {
  using std::abs;
  using std::log;
  Vec6T<T> tau = Vec6T<T>::Zero();
  if constexpr (std::is_same_v<T, double>) {
    if (hull.friction_area_m2 == 0.0) return tau;
  }
  const T re = nu(0) * (hull.length_m / nu_m2ps);
  const T re2 = re * re + kFrictionReFloor * kFrictionReFloor;
  const T d = 0.5 * log(re2) / std::log(10.0) - 2.0;
  const T cf = 0.075 / (d * d) + hull.friction_roughness;
  tau(0) = -0.5 * rho * hull.friction_area_m2 * cf * nu(0) * abs(nu(0));
  return tau;
}

/// Crossflow-drag integral (Feldman 1979 hull integral terms) by the trapezoid rule over
/// the hull stations.  Local crossflow v + x r, w - x q; moments N = int x dY, M = -int x dZ.
template <typename T>
Vec6T<T> CrossflowDragWrench(const HullT<T>& hull, double rho, const Vec6T<T>& nu) {
  using std::sqrt;
  Vec6T<T> tau = Vec6T<T>::Zero();
  const std::size_t n = hull.station_x_m.size();
  if (n < 2) return tau;
  constexpr double kEps2 = 1e-6;  // (1 mm/s)^2: keeps d|U|/dv finite at zero crossflow
  T Y(0.0), Z(0.0), M(0.0), N(0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = hull.station_x_m[k];
    double w_k;  // trapezoid weight
    if (k == 0) {
      w_k = 0.5 * std::abs(hull.station_x_m[1] - x);
    } else if (k + 1 == n) {
      w_k = 0.5 * std::abs(x - hull.station_x_m[k - 1]);
    } else {
      w_k = 0.5 * std::abs(hull.station_x_m[k + 1] - hull.station_x_m[k - 1]);
    }
    const T vx = nu(1) + x * nu(5);
    const T wx = nu(2) - x * nu(4);
    const T uc = sqrt(vx * vx + wx * wx + kEps2);
    const T f = -0.5 * rho * hull.station_cd[k] * hull.station_diameter_m[k] * uc * w_k;
    const T dY = f * vx, dZ = f * wx;
    Y += dY;
    Z += dZ;
    N += x * dY;
    M -= x * dZ;
  }
  tau(1) = hull.crossflow_scale * Y;
  tau(2) = hull.crossflow_scale * Z;
  tau(4) = hull.crossflow_scale * M;
  tau(5) = hull.crossflow_scale * N;
  return tau;
}

}  // namespace simauv
