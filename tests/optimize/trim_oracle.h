// The test oracle for steady power: `simauv trim`'s model (SolveTrim in the vehicle's first
// mode at 50 m), independent of the optimiser's table, and a golden-section minimiser.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/trim.h"

namespace simauv::testing {

/// Battery power (W) at through-water speed V with hotel load hotel_W, by a direct trim; the
/// vehicle's own hotel load is swapped for hotel_W (battery power is linear in it).
inline double TrimmedBatteryPower(const Vehicle& v, double V, double hotel_W) {
  TrimOptions o;
  o.stw_mps = V;
  const TrimResult t = SolveTrim(v, Environment{}, o);
  EXPECT_TRUE(t.converged) << V << ": " << t.message;
  return t.electrical_power_W + (hotel_W - v.power.hotel_W) / v.power.distribution_efficiency;
}

/// The minimum of a unimodal f on [a, b] by golden-section search, to 1e-10 in the argument:
/// the 1-D search the optimiser's optima are checked against.
inline double GoldenSectionMinimum(const std::function<double(double)>& f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  while (b - a > 1e-10) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace simauv::testing
