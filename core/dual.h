// A forward-mode dual number with a fixed-size derivative vector: x = a + v . eps, with
// eps_i eps_j = 0.  Evaluating the templated right-hand side on it gives the value and the
// exact first derivatives with respect to the seeded inputs (the integrator's Jacobian,
// core/simulator.cc).  core includes no solver, so this is core's own small type rather
// than ceres::Jet; it has the same two members (value `a`, derivatives `v`), so the
// headers' scalar-part helpers (PlaneScalar, BSeriesScrew::ToDouble, ValueOf) read it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace simauv {

template <int N>
struct Dual {
  using Grad = Eigen::Matrix<double, N, 1>;
  double a = 0.0;
  Grad v = Grad::Zero();

  Dual() = default;
  Dual(double value) : a(value) {}  // NOLINT: a constant, implicitly (as T(0.0) in the headers)
  Dual(double value, const Grad& grad) : a(value), v(grad) {}
  /// The input number i of N: derivative 1 with respect to itself.
  static Dual Variable(double value, int i) {
    Dual d(value);
    d.v(i) = 1.0;
    return d;
  }

  Dual& operator+=(const Dual& y) {
    a += y.a;
    v += y.v;
    return *this;
  }
  Dual& operator-=(const Dual& y) {
    a -= y.a;
    v -= y.v;
    return *this;
  }
  Dual& operator*=(const Dual& y) {
    v = y.a * v + a * y.v;
    a *= y.a;
    return *this;
  }
  Dual& operator/=(const Dual& y) {
    const double q = a / y.a;
    v = (v - q * y.v) / y.a;
    a = q;
    return *this;
  }
  Dual& operator+=(double y) {
    a += y;
    return *this;
  }
  Dual& operator-=(double y) {
    a -= y;
    return *this;
  }
  Dual& operator*=(double y) {
    a *= y;
    v *= y;
    return *this;
  }
  Dual& operator/=(double y) {
    a /= y;
    v /= y;
    return *this;
  }
};

template <int N>
Dual<N> operator-(const Dual<N>& x) {
  return {-x.a, -x.v};
}
template <int N>
Dual<N> operator+(const Dual<N>& x) {
  return x;
}
template <int N>
Dual<N> operator+(const Dual<N>& x, const Dual<N>& y) {
  return {x.a + y.a, x.v + y.v};
}
template <int N>
Dual<N> operator+(const Dual<N>& x, double y) {
  return {x.a + y, x.v};
}
template <int N>
Dual<N> operator+(double x, const Dual<N>& y) {
  return {x + y.a, y.v};
}
template <int N>
Dual<N> operator-(const Dual<N>& x, const Dual<N>& y) {
  return {x.a - y.a, x.v - y.v};
}
template <int N>
Dual<N> operator-(const Dual<N>& x, double y) {
  return {x.a - y, x.v};
}
template <int N>
Dual<N> operator-(double x, const Dual<N>& y) {
  return {x - y.a, -y.v};
}
template <int N>
Dual<N> operator*(const Dual<N>& x, const Dual<N>& y) {
  return {x.a * y.a, y.a * x.v + x.a * y.v};
}
template <int N>
Dual<N> operator*(const Dual<N>& x, double y) {
  return {x.a * y, x.v * y};
}
template <int N>
Dual<N> operator*(double x, const Dual<N>& y) {
  return {x * y.a, x * y.v};
}
template <int N>
Dual<N> operator/(const Dual<N>& x, const Dual<N>& y) {
  const double q = x.a / y.a;
  return {q, (x.v - q * y.v) / y.a};
}
template <int N>
Dual<N> operator/(const Dual<N>& x, double y) {
  return {x.a / y, x.v / y};
}
template <int N>
Dual<N> operator/(double x, const Dual<N>& y) {
  const double q = x / y.a;
  return {q, (-q / y.a) * y.v};
}

// Comparisons are on the value (as ceres::Jet's).
#define SIMAUV_DUAL_COMPARE(op)                          \
  template <int N>                                       \
  bool operator op(const Dual<N>& x, const Dual<N>& y) { \
    return x.a op y.a;                                   \
  }                                                      \
  template <int N>                                       \
  bool operator op(const Dual<N>& x, double y) {         \
    return x.a op y;                                     \
  }                                                      \
  template <int N>                                       \
  bool operator op(double x, const Dual<N>& y) {         \
    return x op y.a;                                     \
  }
SIMAUV_DUAL_COMPARE(<)
SIMAUV_DUAL_COMPARE(<=)
SIMAUV_DUAL_COMPARE(>)
SIMAUV_DUAL_COMPARE(>=)
SIMAUV_DUAL_COMPARE(==)
SIMAUV_DUAL_COMPARE(!=)
#undef SIMAUV_DUAL_COMPARE

// Functions: f(a + v eps) = f(a) + f'(a) v eps.
template <int N>
Dual<N> sqrt(const Dual<N>& x) {
  const double s = std::sqrt(x.a);
  return {s, (0.5 / s) * x.v};
}
template <int N>
Dual<N> abs(const Dual<N>& x) {
  return x.a < 0.0 ? -x : x;
}
template <int N>
Dual<N> fabs(const Dual<N>& x) {
  return abs(x);
}
template <int N>
Dual<N> sin(const Dual<N>& x) {
  return {std::sin(x.a), std::cos(x.a) * x.v};
}
template <int N>
Dual<N> cos(const Dual<N>& x) {
  return {std::cos(x.a), -std::sin(x.a) * x.v};
}
template <int N>
Dual<N> tanh(const Dual<N>& x) {
  const double t = std::tanh(x.a);
  return {t, (1.0 - t * t) * x.v};
}
template <int N>
Dual<N> exp(const Dual<N>& x) {
  const double e = std::exp(x.a);
  return {e, e * x.v};
}
template <int N>
Dual<N> log(const Dual<N>& x) {
  return {std::log(x.a), x.v / x.a};
}
template <int N>
Dual<N> pow(const Dual<N>& x, double p) {
  const double y = std::pow(x.a, p);
  return {y, (p * std::pow(x.a, p - 1.0)) * x.v};
}
template <int N>
Dual<N> acos(const Dual<N>& x) {
  return {std::acos(x.a), (-1.0 / std::sqrt(1.0 - x.a * x.a)) * x.v};
}
template <int N>
Dual<N> asin(const Dual<N>& x) {
  return {std::asin(x.a), (1.0 / std::sqrt(1.0 - x.a * x.a)) * x.v};
}
template <int N>
Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  const double r2 = x.a * x.a + y.a * y.a;
  return {std::atan2(y.a, x.a), (x.a / r2) * y.v - (y.a / r2) * x.v};
}
template <int N>
bool isfinite(const Dual<N>& x) {
  return std::isfinite(x.a) && x.v.allFinite();
}
template <int N>
bool isnan(const Dual<N>& x) {
  return std::isnan(x.a) || x.v.hasNaN();
}
template <int N>
bool isinf(const Dual<N>& x) {
  return std::isinf(x.a) || !(x.v.array().abs() < std::numeric_limits<double>::infinity()).all();
}
template <int N>
Dual<N> abs2(const Dual<N>& x) {
  return x * x;
}

}  // namespace simauv

namespace Eigen {

template <int N>
struct NumTraits<simauv::Dual<N>> : GenericNumTraits<simauv::Dual<N>> {
  using Real = simauv::Dual<N>;
  using NonInteger = simauv::Dual<N>;
  using Nested = simauv::Dual<N>;
  using Literal = simauv::Dual<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = (N + 1) * NumTraits<double>::ReadCost,
    AddCost = (N + 1) * NumTraits<double>::AddCost,
    MulCost = (2 * N + 1) * NumTraits<double>::MulCost
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(-std::numeric_limits<double>::max()); }
  static int digits10() { return NumTraits<double>::digits10(); }
};

template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<simauv::Dual<N>, double, BinaryOp> {
  using ReturnType = simauv::Dual<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, simauv::Dual<N>, BinaryOp> {
  using ReturnType = simauv::Dual<N>;
};

}  // namespace Eigen
