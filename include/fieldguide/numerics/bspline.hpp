// B-spline bases on clamped knot vectors (docs/methods.md §2, Eqs. 2.39–2.43).
//
// Splines are evaluated in normalized time s ∈ [knots.front(), knots.back()]
// (Ghosh (2013) uses s = (t − t_start)/(t_end − t_start) ∈ [0, 1]). Basis
// functions follow the Cox–de Boor recursion with half-open intervals, 0/0 = 0
// for repeated knots, and the right end point included in the last
// non-degenerate interval, so that a clamped spline ends exactly at its last
// coefficient.
#pragma once

#include <span>
#include <vector>

namespace fieldguide {

/// Breakpoints 0, 1/L, ..., 1 (L equal intervals).
std::vector<double> uniform_breakpoints(int intervals);

/// Clamped knot vector: each end breakpoint repeated degree + 1 times.
/// Example: {0, 0.25, 0.5, 1}, degree 2 → {0, 0, 0, 0.25, 0.5, 1, 1, 1}.
std::vector<double> clamped_knots(std::span<const double> breakpoints, int degree);

class BSplineBasis {
 public:
  /// Validates the knots (non-decreasing, at least 2·degree + 2 of them,
  /// non-empty domain); throws fieldguide::Error otherwise.
  BSplineBasis(int degree, std::vector<double> knots);
  /// Degree p with P coefficients over equally spaced breakpoints on [0, 1]
  /// (L = P − p intervals): Ghosh's (2013) default when only P is fixed.
  static BSplineBasis clamped_uniform(int degree, int coefficients);

  int degree() const { return p_; }
  /// Number of basis functions (coefficients) P = knots − degree − 1.
  int size() const { return static_cast<int>(knots_.size()) - p_ - 1; }
  const std::vector<double>& knots() const { return knots_; }
  double domain_begin() const { return knots_[p_]; }
  double domain_end() const { return knots_[knots_.size() - p_ - 1]; }

  /// Index of the knot span containing s (s is clamped to the domain).
  int span(double s) const;
  /// All P basis values B_{i,p}(s).
  void values(double s, std::span<double> out) const;
  /// All P first derivatives dB_{i,p}/ds.
  void derivatives(double s, std::span<double> out) const;

  /// Σ α_i B_{i,p}(s); T may be double or a dual number.
  template <typename T>
  T evaluate(std::span<const T> coefficients, double s) const {
    double n[kMaxDegree + 1];
    const int k = nonzero(s, n);
    T sum = T(0.0);
    for (int j = 0; j <= p_; ++j) sum += coefficients[k - p_ + j] * n[j];
    return sum;
  }
  /// d/ds Σ α_i B_{i,p}(s).
  template <typename T>
  T derivative(std::span<const T> coefficients, double s) const {
    double dn[kMaxDegree + 1];
    const int k = nonzero_derivative(s, dn);
    T sum = T(0.0);
    for (int j = 0; j <= p_; ++j) sum += coefficients[k - p_ + j] * dn[j];
    return sum;
  }

  static constexpr int kMaxDegree = 7;

 private:
  int nonzero(double s, double* n) const;              // the p+1 non-zero values; returns span
  int nonzero_derivative(double s, double* dn) const;  // their derivatives; returns span

  int p_;
  std::vector<double> knots_;
};

}  // namespace fieldguide
