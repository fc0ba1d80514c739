#include "fieldguide/numerics/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

std::vector<double> uniform_breakpoints(int intervals) {
  if (intervals < 1) throw Error("uniform_breakpoints: need at least one interval");
  std::vector<double> b(intervals + 1);
  for (int i = 0; i <= intervals; ++i) b[i] = static_cast<double>(i) / intervals;
  b.back() = 1.0;
  return b;
}

std::vector<double> clamped_knots(std::span<const double> breakpoints, int degree) {
  if (breakpoints.size() < 2) throw Error("clamped_knots: need at least two breakpoints");
  if (degree < 0) throw Error("clamped_knots: negative degree");
  std::vector<double> k;
  for (int i = 0; i < degree; ++i) k.push_back(breakpoints.front());
  k.insert(k.end(), breakpoints.begin(), breakpoints.end());
  for (int i = 0; i < degree; ++i) k.push_back(breakpoints.back());
  return k;
}

BSplineBasis::BSplineBasis(int degree, std::vector<double> knots)
    : p_(degree), knots_(std::move(knots)) {
  if (p_ < 0 || p_ > kMaxDegree)
    throw Error("B-spline degree " + std::to_string(p_) + " outside 0.." +
                std::to_string(kMaxDegree));
  if (static_cast<int>(knots_.size()) < 2 * p_ + 2)
    throw Error("B-spline of degree " + std::to_string(p_) + " needs at least " +
                std::to_string(2 * p_ + 2) + " knots, got " + std::to_string(knots_.size()));
  for (std::size_t i = 1; i < knots_.size(); ++i)
    if (!(knots_[i] >= knots_[i - 1])) throw Error("B-spline knots must be non-decreasing");
  if (!(domain_end() > domain_begin())) throw Error("B-spline knot vector has an empty domain");
}

BSplineBasis BSplineBasis::clamped_uniform(int degree, int coefficients) {
  const int intervals = coefficients - degree;
  if (intervals < 1)
    throw Error("a degree-" + std::to_string(degree) + " B-spline needs more than " +
                std::to_string(degree) + " coefficients, got " + std::to_string(coefficients));
  const auto b = uniform_breakpoints(intervals);
  return BSplineBasis(degree, clamped_knots(b, degree));
}

int BSplineBasis::span(double s) const {
  const int n = size();  // basis functions; valid spans are p .. n-1
  s = std::clamp(s, domain_begin(), domain_end());
  if (s >= knots_[n]) {
    // Right end point: the last non-degenerate interval.
    int k = n - 1;
    while (k > p_ && knots_[k] == knots_[k + 1]) --k;
    return k;
  }
  // Largest k with knots_[k] <= s < knots_[k+1].
  auto it = std::upper_bound(knots_.begin() + p_, knots_.begin() + n + 1, s);
  return static_cast<int>(it - knots_.begin()) - 1;
}

int BSplineBasis::nonzero(double s, double* n) const {
  // Triangular Cox–de Boor evaluation of the p+1 functions non-zero on the span
  // (Piegl & Tiller, algorithm A2.2): same values as the recursion (2.40).
  s = std::clamp(s, domain_begin(), domain_end());
  const int k = span(s);
  double left[kMaxDegree + 1], right[kMaxDegree + 1];
  n[0] = 1.0;
  for (int j = 1; j <= p_; ++j) {
    left[j] = s - knots_[k + 1 - j];
    right[j] = knots_[k + j] - s;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double denom = right[r + 1] + left[j - r];
      const double tmp = denom == 0.0 ? 0.0 : n[r] / denom;
      n[r] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    n[j] = saved;
  }
  return k;
}

int BSplineBasis::nonzero_derivative(double s, double* dn) const {
  // dB_{i,p}/ds = p [B_{i,p-1}/(t_{i+p} − t_i) − B_{i+1,p-1}/(t_{i+p+1} − t_{i+1})].
  if (p_ == 0) {
    const int k = span(s);
    dn[0] = 0.0;
    return k;
  }
  const BSplineBasis lower(p_ - 1, std::vector<double>(knots_.begin() + 1, knots_.end() - 1));
  double nl[kMaxDegree + 1];
  const int k = span(s);
  const int kl = lower.nonzero(s, nl);  // covers functions kl-(p-1) .. kl of the lower basis
  // Lower-basis function j (full index j+1 in the original knots) → value.
  auto lower_value = [&](int j) {
    const int off = j - (kl - (p_ - 1));
    return (off >= 0 && off <= p_ - 1) ? nl[off] : 0.0;
  };
  for (int r = 0; r <= p_; ++r) {
    const int i = k - p_ + r;  // original basis index
    double d = 0.0;
    const double a = knots_[i + p_] - knots_[i];
    const double b = knots_[i + p_ + 1] - knots_[i + 1];
    // B_{i,p-1} on the original knots equals lower-basis function i-1.
    if (a > 0.0) d += lower_value(i - 1) / a;
    if (b > 0.0) d -= lower_value(i) / b;
    dn[r] = p_ * d;
  }
  return k;
}

void BSplineBasis::values(double s, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
  double n[kMaxDegree + 1];
  const int k = nonzero(s, n);
  for (int j = 0; j <= p_; ++j) out[k - p_ + j] = n[j];
}

void BSplineBasis::derivatives(double s, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
  double dn[kMaxDegree + 1];
  const int k = nonzero_derivative(s, dn);
  for (int j = 0; j <= p_; ++j) out[k - p_ + j] = dn[j];
}

}  // namespace fieldguide
