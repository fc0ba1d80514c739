// Closed interval [lower, upper]; the unit of every bound in a problem.
#pragma once

#include <cmath>
#include <limits>

namespace fieldguide {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// A bound in the problem's own units; ±kInf for an open side.
struct Interval {
  double lower = -kInf;
  double upper = kInf;

  /// [v, v]: a fixed value (a fixed phase duration, a pinned state).
  static constexpr Interval fixed(double v) { return {v, v}; }
  /// (−∞, ∞): no bound.
  static constexpr Interval free() { return {}; }
  constexpr bool is_fixed() const { return lower == upper; }
  /// Both sides finite (a swarm can only search a bounded interval).
  constexpr bool is_bounded() const { return std::isfinite(lower) && std::isfinite(upper); }
  /// lower ≤ x ≤ upper (false for NaN).
  constexpr bool contains(double x) const { return x >= lower && x <= upper; }
  constexpr double width() const { return upper - lower; }
  /// x moved to the nearest end when outside (NaN stays NaN).
  constexpr double clamp(double x) const { return x < lower ? lower : (x > upper ? upper : x); }
};

}  // namespace fieldguide
