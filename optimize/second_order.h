// A forward-mode second-order number (value, gradient, Hessian) for exact Lagrangian Hessians.
//
// Why not nested ceres::Jet<Jet<double, K>, K>: the core's templated physics writes T(1.0),
// and a nested Jet's constructor from its inner type is explicit, so it cannot instantiate
// core/powering.h.  SecondOrder<K> is implicitly constructible from double, has a double
// member `a` (which core/motor.h ValueOf and core/propeller.h ToDouble read) and the few
// functions the core and the defect functors use.  The Hessian is stored in full (symmetric).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace simauv::optimize {

template <int K>
struct SecondOrder {
  using Vec = Eigen::Matrix<double, K, 1>;
  using Mat = Eigen::Matrix<double, K, K>;
  double a = 0;         ///< value
  Vec g = Vec::Zero();  ///< gradient
  Mat h = Mat::Zero();  ///< Hessian

  SecondOrder() = default;
  SecondOrder(double value) : a(value) {}  // NOLINT: implicit, as the core needs T(double)

  /// The i-th independent variable at `value`.
  static SecondOrder Variable(double value, int i) {
    SecondOrder x(value);
    x.g(i) = 1.0;
    return x;
  }

  SecondOrder& operator+=(const SecondOrder& y) {
    a += y.a;
    g += y.g;
    h += y.h;
    return *this;
  }
  SecondOrder& operator-=(const SecondOrder& y) {
    a -= y.a;
    g -= y.g;
    h -= y.h;
    return *this;
  }
  SecondOrder& operator*=(const SecondOrder& y) { return *this = *this * y; }
  SecondOrder& operator/=(const SecondOrder& y) { return *this = *this / y; }
  SecondOrder& operator+=(double y) {
    a += y;
    return *this;
  }
  SecondOrder& operator-=(double y) {
    a -= y;
    return *this;
  }
  SecondOrder& operator*=(double y) {
    a *= y;
    g *= y;
    h *= y;
    return *this;
  }
  SecondOrder& operator/=(double y) { return *this *= 1.0 / y; }

  friend SecondOrder operator-(const SecondOrder& x) {
    SecondOrder r;
    r.a = -x.a;
    r.g = -x.g;
    r.h = -x.h;
    return r;
  }
  friend SecondOrder operator+(SecondOrder x, const SecondOrder& y) { return x += y; }
  friend SecondOrder operator-(SecondOrder x, const SecondOrder& y) { return x -= y; }
  friend SecondOrder operator+(SecondOrder x, double y) { return x += y; }
  friend SecondOrder operator+(double y, SecondOrder x) { return x += y; }
  friend SecondOrder operator-(SecondOrder x, double y) { return x -= y; }
  friend SecondOrder operator-(double y, const SecondOrder& x) { return -x + y; }
  friend SecondOrder operator*(const SecondOrder& x, const SecondOrder& y) {
    SecondOrder r;
    r.a = x.a * y.a;
    r.g = x.g * y.a + y.g * x.a;
    const Mat outer = x.g * y.g.transpose();
    r.h = x.h * y.a + y.h * x.a + outer + outer.transpose();
    return r;
  }
  friend SecondOrder operator*(SecondOrder x, double y) { return x *= y; }
  friend SecondOrder operator*(double y, SecondOrder x) { return x *= y; }
  friend SecondOrder operator/(const SecondOrder& x, const SecondOrder& y) { return x * Reciprocal(y); }
  friend SecondOrder operator/(SecondOrder x, double y) { return x *= 1.0 / y; }
  friend SecondOrder operator/(double x, const SecondOrder& y) { return x * Reciprocal(y); }

  /// phi(x) from phi, phi', phi'' at x.a (the chain rule to second order).
  static SecondOrder Chain(const SecondOrder& x, double f, double df, double d2f) {
    SecondOrder r;
    r.a = f;
    r.g = df * x.g;
    r.h = df * x.h + d2f * (x.g * x.g.transpose());
    return r;
  }
  static SecondOrder Reciprocal(const SecondOrder& x) {
    const double inv = 1.0 / x.a;
    return Chain(x, inv, -inv * inv, 2.0 * inv * inv * inv);
  }

#define SIMAUV_SO_COMPARE(op)                                                                \
  friend bool operator op(const SecondOrder& x, const SecondOrder& y) { return x.a op y.a; } \
  friend bool operator op(const SecondOrder& x, double y) { return x.a op y; }               \
  friend bool operator op(double x, const SecondOrder& y) { return x op y.a; }
  SIMAUV_SO_COMPARE(<)
  SIMAUV_SO_COMPARE(<=)
  SIMAUV_SO_COMPARE(>)
  SIMAUV_SO_COMPARE(>=)
  SIMAUV_SO_COMPARE(==)
  SIMAUV_SO_COMPARE(!=)
#undef SIMAUV_SO_COMPARE

  friend SecondOrder sqrt(const SecondOrder& x) {
    const double s = std::sqrt(x.a);
    return Chain(x, s, 0.5 / s, -0.25 / (s * x.a));
  }
  friend SecondOrder abs(const SecondOrder& x) { return x.a < 0 ? -x : x; }
  friend SecondOrder fabs(const SecondOrder& x) { return abs(x); }
  friend SecondOrder exp(const SecondOrder& x) {
    const double e = std::exp(x.a);
    return Chain(x, e, e, e);
  }
  friend SecondOrder log(const SecondOrder& x) {
    return Chain(x, std::log(x.a), 1.0 / x.a, -1.0 / (x.a * x.a));
  }
  friend SecondOrder tanh(const SecondOrder& x) {
    const double t = std::tanh(x.a);
    return Chain(x, t, 1.0 - t * t, -2.0 * t * (1.0 - t * t));
  }
  friend SecondOrder sin(const SecondOrder& x) {
    return Chain(x, std::sin(x.a), std::cos(x.a), -std::sin(x.a));
  }
  friend SecondOrder cos(const SecondOrder& x) {
    return Chain(x, std::cos(x.a), -std::sin(x.a), -std::cos(x.a));
  }
  friend SecondOrder asin(const SecondOrder& x) {
    const double q = 1.0 - x.a * x.a;
    return Chain(x, std::asin(x.a), 1.0 / std::sqrt(q), x.a / (q * std::sqrt(q)));
  }
  friend SecondOrder pow(const SecondOrder& x, double p) {
    const double f = std::pow(x.a, p);
    return Chain(x, f, p * std::pow(x.a, p - 1.0), p * (p - 1.0) * std::pow(x.a, p - 2.0));
  }
  /// atan2(y, x) with its partial derivatives to second order.
  friend SecondOrder atan2(const SecondOrder& y, const SecondOrder& x) {
    const double r2 = x.a * x.a + y.a * y.a;
    const double fy = x.a / r2, fx = -y.a / r2;
    const double r4 = r2 * r2;
    const double fyy = -2.0 * x.a * y.a / r4, fxx = 2.0 * x.a * y.a / r4;
    const double fxy = (y.a * y.a - x.a * x.a) / r4;
    SecondOrder r;
    r.a = std::atan2(y.a, x.a);
    r.g = fy * y.g + fx * x.g;
    const Mat yx = y.g * x.g.transpose();
    r.h = fy * y.h + fx * x.h + fyy * (y.g * y.g.transpose()) + fxx * (x.g * x.g.transpose()) +
          fxy * (yx + yx.transpose());
    return r;
  }
};

}  // namespace simauv::optimize

namespace Eigen {
template <int K>
struct NumTraits<simauv::optimize::SecondOrder<K>> : NumTraits<double> {
  using Real = simauv::optimize::SecondOrder<K>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + K + K * K,
    AddCost = 1 + K + K * K,
    MulCost = 3 * (1 + K + K * K)
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen
