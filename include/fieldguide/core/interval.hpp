// Closed interval [lower, upper]; the unit of every bound in a problem.
#pragma once

#include <cmath>
#include <limits>

namespace fieldguide {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lower = -kInf;
  double upper = kInf;

  static constexpr Interval fixed(double v) { return {v, v}; }
  static constexpr Interval free() { return {}; }
  constexpr bool is_fixed() const { return lower == upper; }
  constexpr bool is_bounded() const { return std::isfinite(lower) && std::isfinite(upper); }
  constexpr bool contains(double x) const { return x >= lower && x <= upper; }
  constexpr double width() const { return upper - lower; }
  constexpr double clamp(double x) const { return x < lower ? lower : (x > upper ? upper : x); }
};

}  // namespace fieldguide
