// The range in words.
#include "core/interval.h"

#include <charconv>
#include <cmath>

namespace simauv {
namespace {

// Shortest round-trip text of x (as fmt's "{}").
std::string Shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string Interval::Describe(std::string_view noun) const {
  const std::string n(noun);
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max)
    return n + " in " + (min_open ? "(" : "[") + Shortest(min) + ", " + Shortest(max) +
           (max_open ? ")" : "]");
  if (has_min) return n + (min_open ? " > " : " >= ") + Shortest(min);
  if (has_max) return n + (max_open ? " < " : " <= ") + Shortest(max);
  return n;
}

}  // namespace simauv
