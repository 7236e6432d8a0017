// The chi-square distribution's upper tail.
#include "report/chi_square.h"

#include <cmath>
#include <limits>

namespace simauv::report {

double ChiSquareSurvival(double q, int dof) {
  if (dof < 1 || !std::isfinite(q)) return std::numeric_limits<double>::quiet_NaN();
  if (q <= 0) return 1;
  const double a = 0.5 * dof, x = 0.5 * q;
  constexpr double kEps = 1e-15, kTiny = 1e-300;
  constexpr int kMaxTerms = 10000;
  const double log_prefactor = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1) {
    // P(a, x) = e^-x x^a / Gamma(a) * sum_n x^n / (a (a+1) ... (a+n)).
    double term = 1 / a, sum = term;
    for (int n = 1; n < kMaxTerms; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * kEps) break;
    }
    return std::max(0.0, 1 - std::exp(log_prefactor) * sum);
  }
  // Q(a, x) = e^-x x^a / Gamma(a) * 1 / (x + 1 - a - 1 (1 - a) / (x + 3 - a - ...)).
  double b = x + 1 - a, c = 1 / kTiny, d = 1 / b, h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < kEps) break;
  }
  return std::exp(log_prefactor) * h;
}

}  // namespace simauv::report
