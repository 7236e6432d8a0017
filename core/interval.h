// An admissible range of numbers (the vehicle files' ranges; core/quantity_table.h).
#pragma once

#include <limits>
#include <string>
#include <string_view>

namespace simauv {

/// An admissible range of numbers; an open side excludes its bound.
struct Interval {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  /// Any finite number.
  static constexpr Interval Any() { return {}; }
  /// [lo, hi].
  static constexpr Interval Closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi], e.g. an efficiency (0, 1].
  static constexpr Interval OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
  /// [lo, hi), e.g. a wake fraction [0, 1).
  static constexpr Interval ClosedOpen(double lo, double hi) { return {lo, hi, false, true}; }
  /// (0, inf).
  static constexpr Interval Positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  /// [0, inf).
  static constexpr Interval NonNegative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  /// [lo, inf).
  static constexpr Interval AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
  /// (-inf, hi].
  static constexpr Interval AtMost(double hi) { return {-std::numeric_limits<double>::infinity(), hi}; }

  bool Contains(double x) const {
    const bool above = min_open ? x > min : x >= min;
    const bool below = max_open ? x < max : x <= max;
    return above && below;
  }
  /// The range in words after `noun`: `a number in [0.5, 1.4]`, `a number > 0`, `a number`.
  std::string Describe(std::string_view noun = "a number") const;
};

}  // namespace simauv
