// Dual numbers against closed-form derivatives.
#include <gtest/gtest.h>

#include <cmath>

#include "fieldguide/core/dual.hpp"
#include "fieldguide/numerics/derivatives.hpp"

using fieldguide::Dual1;
using fieldguide::Dual2;

namespace {
Dual1 var(double v) {
  return Dual1::variable(v, 0);
}
}  // namespace

TEST(Dual, ElementaryFunctionsMatchClosedFormDerivatives) {
  using namespace fieldguide::math;
  const double x = 0.37;
  EXPECT_NEAR(sin(var(x)).d[0], std::cos(x), 1e-15);
  EXPECT_NEAR(cos(var(x)).d[0], -std::sin(x), 1e-15);
  EXPECT_NEAR(tan(var(x)).d[0], 1.0 / (std::cos(x) * std::cos(x)), 1e-14);
  EXPECT_NEAR(exp(var(x)).d[0], std::exp(x), 1e-15);
  EXPECT_NEAR(log(var(x)).d[0], 1.0 / x, 1e-14);
  EXPECT_NEAR(sqrt(var(x)).d[0], 0.5 / std::sqrt(x), 1e-14);
  EXPECT_NEAR(atan(var(x)).d[0], 1.0 / (1.0 + x * x), 1e-15);
  EXPECT_NEAR(asin(var(x)).d[0], 1.0 / std::sqrt(1.0 - x * x), 1e-14);
  EXPECT_NEAR(acos(var(x)).d[0], -1.0 / std::sqrt(1.0 - x * x), 1e-14);
  EXPECT_NEAR(tanh(var(x)).d[0], 1.0 - std::tanh(x) * std::tanh(x), 1e-15);
  EXPECT_NEAR(pow(var(x), 3.15).d[0], 3.15 * std::pow(x, 2.15), 1e-14);
  EXPECT_NEAR(cbrt(var(x)).d[0], 1.0 / (3.0 * std::cbrt(x * x)), 1e-14);
  EXPECT_NEAR(abs(var(-x)).d[0], -1.0, 0.0);
  // atan2(y, x): ∂/∂y = x/(x²+y²)
  const Dual1 y = var(0.8);
  EXPECT_NEAR(atan2(y, Dual1(0.3)).d[0], 0.3 / (0.09 + 0.64), 1e-15);
  // quotient and product rules
  const Dual1 q = (var(x) * var(x) + 1.0) / (2.0 - var(x));
  EXPECT_NEAR(q.d[0], (2 * x * (2 - x) + (x * x + 1)) / ((2 - x) * (2 - x)), 1e-14);
}

TEST(Dual, NestedDualsGiveSecondDerivatives) {
  using namespace fieldguide::math;
  const double x = 0.6;
  Dual2 z(Dual1::variable(x, 0));
  z.d[0] = Dual1(1.0);
  const Dual2 f = sin(z) * exp(z);  // f'' = 2 e^x cos x
  EXPECT_NEAR(f.v.v, std::sin(x) * std::exp(x), 1e-15);
  EXPECT_NEAR(f.d[0].d[0], 2.0 * std::exp(x) * std::cos(x), 1e-14);
  const Dual2 g = pow(z, 3.15);  // g'' = 3.15·2.15 x^1.15
  EXPECT_NEAR(g.d[0].d[0], 3.15 * 2.15 * std::pow(x, 1.15), 1e-13);
}

TEST(Dual, ChunkedJacobianAndHessianOfAWideFunctionMatchClosedForm) {
  // f(z) = Σ_i z_i² z_{i+1} over 19 arguments: more than two chunks of directions.
  const int n = 19;
  std::vector<double> z(n);
  for (int i = 0; i < n; ++i) z[i] = 0.1 * (i + 1);
  auto f = [&]<typename S>(std::span<const S> zz, std::span<S> out) {
    S s = S(0.0);
    for (int i = 0; i + 1 < n; ++i) s += zz[i] * zz[i] * zz[i + 1];
    out[0] = s;
  };
  const Eigen::MatrixXd J = fieldguide::jacobian(f, z, 1);
  std::vector<double> w{1.0};
  const Eigen::MatrixXd H = fieldguide::hessian(f, z, w);
  for (int i = 0; i < n; ++i) {
    double g = 0;
    if (i + 1 < n) g += 2 * z[i] * z[i + 1];
    if (i > 0) g += z[i - 1] * z[i - 1];
    EXPECT_NEAR(J(0, i), g, 1e-14);
    for (int j = 0; j < n; ++j) {
      double h = 0;
      if (i == j && i + 1 < n) h = 2 * z[i + 1];
      if (j == i + 1) h = 2 * z[i];
      if (i == j + 1) h = 2 * z[j];
      EXPECT_NEAR(H(i, j), h, 1e-14) << i << "," << j;
    }
  }
}
