// B-spline bases against the textbook recursion and hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/numerics/bspline.hpp"

using namespace fieldguide;

namespace {
// Literal Cox–de Boor recursion (Eq. 2.40), with 0/0 = 0 and the right end
// point in the last non-degenerate interval: an independent implementation.
double cox_de_boor(const std::vector<double>& t, int i, int p, double s) {
  if (p == 0) {
    const double end = t.back();
    if (s == end) {
      int last = static_cast<int>(t.size()) - 2;
      while (t[last] == t[last + 1]) --last;
      return i == last ? 1.0 : 0.0;
    }
    return (t[i] <= s && s < t[i + 1]) ? 1.0 : 0.0;
  }
  double a = 0, b = 0;
  if (t[i + p] != t[i]) a = (s - t[i]) / (t[i + p] - t[i]) * cox_de_boor(t, i, p - 1, s);
  if (t[i + p + 1] != t[i + 1])
    b = (t[i + p + 1] - s) / (t[i + p + 1] - t[i + 1]) * cox_de_boor(t, i + 1, p - 1, s);
  return a + b;
}
}  // namespace

TEST(BSpline, ClampedKnotsAsInTheSpecExample) {
  const std::vector<double> bp{0, 0.25, 0.5, 1};
  const std::vector<double> k = clamped_knots(bp, 2);
  EXPECT_EQ(k, (std::vector<double>{0, 0, 0, 0.25, 0.5, 1, 1, 1}));
  EXPECT_EQ(BSplineBasis(2, k).size(), 5);
}

TEST(BSpline, HandCheckedValues) {
  // Knots {0,0,0,0.5,1,1,1}, p = 2, at s = 0.25:
  // B0 = (1 − s/0.5)² = 0.25; B1 = 0.625; B2 = s²/0.5 = 0.125; B3 = 0.
  BSplineBasis b(2, {0, 0, 0, 0.5, 1, 1, 1});
  std::vector<double> v(4);
  b.values(0.25, v);
  EXPECT_NEAR(v[0], 0.25, 1e-15);
  EXPECT_NEAR(v[1], 0.625, 1e-15);
  EXPECT_NEAR(v[2], 0.125, 1e-15);
  EXPECT_NEAR(v[3], 0.0, 1e-15);
  // Linear on {0,0,0.25,0.5,1,1} at s = 0.75: halfway between the last two coefficients.
  BSplineBasis lin(1, {0, 0, 0.25, 0.5, 1, 1});
  const std::vector<double> a{1, 2, 3, 5};
  EXPECT_NEAR(lin.evaluate<double>(a, 0.75), 4.0, 1e-15);
}

TEST(BSpline, MatchesTheRecursionPartitionOfUnityAndEndValues) {
  const std::vector<std::vector<double>> knots = {
      {0, 0, 0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1, 1},
      {0, 0, 0, 0.1, 0.2, 0.3, 0.6, 1, 1, 1},
      {0, 0, 0, 0, 0.25, 0.5, 1, 1, 1, 1},
      {0, 0, 0, 0, 1, 1, 1, 1}};
  const int degrees[] = {2, 2, 3, 3};
  for (std::size_t c = 0; c < knots.size(); ++c) {
    BSplineBasis b(degrees[c], knots[c]);
    std::vector<double> v(b.size()), coeffs(b.size());
    for (int i = 0; i < b.size(); ++i) coeffs[i] = std::sin(1.0 + i);
    for (double s = 0.0; s <= 1.0 + 1e-12; s += 0.0125) {
      const double ss = std::min(s, 1.0);
      b.values(ss, v);
      double sum = 0;
      for (int i = 0; i < b.size(); ++i) {
        EXPECT_NEAR(v[i], cox_de_boor(knots[c], i, degrees[c], ss), 1e-14);
        EXPECT_GE(v[i], -1e-15);
        sum += v[i];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
    }
    EXPECT_NEAR(b.evaluate<double>(coeffs, 0.0), coeffs.front(), 1e-15);
    EXPECT_NEAR(b.evaluate<double>(coeffs, 1.0), coeffs.back(), 1e-15);
  }
}

TEST(BSpline, DerivativeMatchesCentralDifferences) {
  for (int p = 1; p <= 3; ++p) {
    BSplineBasis b = BSplineBasis::clamped_uniform(p, 7);
    std::vector<double> a(7);
    for (int i = 0; i < 7; ++i) a[i] = std::cos(0.7 * i);
    for (double s : {0.05, 0.31, 0.5 + 1e-3, 0.77, 0.95}) {
      const double h = 1e-6;
      const double fd = (b.evaluate<double>(a, s + h) - b.evaluate<double>(a, s - h)) / (2 * h);
      EXPECT_NEAR(b.derivative<double>(a, s), fd, 1e-7) << "p=" << p << " s=" << s;
    }
  }
}

TEST(BSpline, RejectsBadKnotVectors) {
  EXPECT_THROW(BSplineBasis(2, {0, 0, 1, 1}), Error);
  EXPECT_THROW(BSplineBasis(1, {0, 0.5, 0.2, 1}), Error);
  EXPECT_THROW(BSplineBasis::clamped_uniform(3, 3), Error);
}
