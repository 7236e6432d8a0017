// The chi-square distribution's upper tail, for the p-values the pages show (Ljung-Box).
#pragma once

namespace simauv::report {

/// P(X > q) for X chi-square with `dof` degrees of freedom: the regularized upper incomplete
/// gamma function Q(dof/2, q/2) (power series below a + 1, Lentz's continued fraction above).
/// NaN for dof < 1 or a non-finite q; 1 for q <= 0.
double ChiSquareSurvival(double q, int dof);

}  // namespace simauv::report
