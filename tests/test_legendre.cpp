// Gauss-type nodes, weights and differentiation matrices against tabulated values.
#include <gtest/gtest.h>

#include <cmath>

#include "fieldguide/numerics/legendre.hpp"

using namespace fieldguide;

TEST(Legendre, GaussNodesAndWeightsMatchTables) {
  // Abramowitz & Stegun 25.4.29 / closed forms.
  auto q3 = legendre_gauss(3);
  EXPECT_NEAR(q3.nodes[0], -std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(q3.nodes[1], 0.0, 1e-15);
  EXPECT_NEAR(q3.weights[0], 5.0 / 9.0, 1e-15);
  EXPECT_NEAR(q3.weights[1], 8.0 / 9.0, 1e-15);
  auto q4 = legendre_gauss(4);
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  EXPECT_NEAR(q4.nodes[0], -b, 1e-15);
  EXPECT_NEAR(q4.nodes[1], -a, 1e-15);
  EXPECT_NEAR(q4.weights[1], (18.0 + std::sqrt(30.0)) / 36.0, 1e-15);
  EXPECT_NEAR(q4.weights[0], (18.0 - std::sqrt(30.0)) / 36.0, 1e-15);
  auto q5 = legendre_gauss(5);
  EXPECT_NEAR(q5.nodes[4], 0.906179845938663992797627, 1e-15);
  EXPECT_NEAR(q5.nodes[3], 0.538469310105683091036314, 1e-15);
  EXPECT_NEAR(q5.weights[4], 0.236926885056189087514264, 1e-15);
  EXPECT_NEAR(q5.weights[2], 128.0 / 225.0, 1e-15);
}

TEST(Legendre, RadauAndLobattoMatchTables) {
  auto r3 = legendre_gauss_radau(3);
  EXPECT_DOUBLE_EQ(r3.nodes[0], -1.0);
  EXPECT_NEAR(r3.nodes[1], (1.0 - std::sqrt(6.0)) / 5.0, 1e-15);
  EXPECT_NEAR(r3.nodes[2], (1.0 + std::sqrt(6.0)) / 5.0, 1e-15);
  EXPECT_NEAR(r3.weights[0], 2.0 / 9.0, 1e-15);
  EXPECT_NEAR(r3.weights[1], (16.0 + std::sqrt(6.0)) / 18.0, 1e-15);
  EXPECT_NEAR(r3.weights[2], (16.0 - std::sqrt(6.0)) / 18.0, 1e-15);
  auto l5 = legendre_gauss_lobatto(5);
  EXPECT_NEAR(l5.nodes[3], std::sqrt(3.0 / 7.0), 1e-15);
  EXPECT_NEAR(l5.weights[0], 0.1, 1e-15);
  EXPECT_NEAR(l5.weights[1], 49.0 / 90.0, 1e-15);
  EXPECT_NEAR(l5.weights[2], 32.0 / 45.0, 1e-15);
  auto l4 = legendre_gauss_lobatto(4);
  EXPECT_NEAR(l4.nodes[2], 1.0 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(l4.weights[1], 5.0 / 6.0, 1e-15);
}

TEST(Legendre, QuadratureIsExactToItsDegree) {
  // ∫_{-1}^{1} x^k dx = 2/(k+1) for even k, 0 for odd.
  auto exact = [](int k) { return k % 2 ? 0.0 : 2.0 / (k + 1); };
  for (int n : {5, 20, 50}) {
    struct Family {
      Quadrature q;
      int degree;
    };
    const Family fams[] = {{legendre_gauss(n), 2 * n - 1},
                           {legendre_gauss_radau(n), 2 * n - 2},
                           {legendre_gauss_lobatto(n), 2 * n - 3}};
    for (const auto& f : fams) {
      for (int k = 0; k <= std::min(f.degree, 40); ++k) {
        double s = 0;
        for (std::size_t i = 0; i < f.q.nodes.size(); ++i)
          s += f.q.weights[i] * std::pow(f.q.nodes[i], k);
        EXPECT_NEAR(s, exact(k), 1e-13) << "n=" << n << " k=" << k;
      }
    }
  }
}

TEST(Legendre, DifferentiationMatrixIsExactForPolynomials) {
  for (int n : {4, 10, 30}) {
    auto q = legendre_gauss_lobatto(n);
    const Eigen::MatrixXd D = differentiation_matrix(q.nodes);
    for (int k = 0; k < n; ++k) {  // degree k ≤ n − 1
      Eigen::VectorXd f(n), df(n);
      for (int i = 0; i < n; ++i) {
        f(i) = std::pow(q.nodes[i], k);
        df(i) = k == 0 ? 0.0 : k * std::pow(q.nodes[i], k - 1);
      }
      EXPECT_LT((D * f - df).cwiseAbs().maxCoeff(), 1e-10 * std::max(1, k * k))
          << "n=" << n << " k=" << k;
    }
  }
}

TEST(Legendre, GaussPseudospectralMatrixShapeAndExactness) {
  const int eta = 12;
  const Eigen::MatrixXd D = gauss_differentiation_matrix(eta);
  ASSERT_EQ(D.rows(), eta);
  ASSERT_EQ(D.cols(), eta + 1);
  auto lg = legendre_gauss(eta);
  std::vector<double> support{-1.0};
  support.insert(support.end(), lg.nodes.begin(), lg.nodes.end());
  for (int k = 0; k <= eta; ++k) {
    Eigen::VectorXd f(eta + 1);
    for (int i = 0; i <= eta; ++i) f(i) = std::pow(support[i], k);
    const Eigen::VectorXd d = D * f;
    for (int r = 0; r < eta; ++r)
      EXPECT_NEAR(d(r), k == 0 ? 0.0 : k * std::pow(lg.nodes[r], k - 1), 1e-11);
  }
  // Rows sum to zero (derivative of a constant).
  EXPECT_LT(D.rowwise().sum().cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Legendre, BarycentricInterpolationReproducesPolynomials) {
  auto q = legendre_gauss(8);
  const auto w = barycentric_weights(q.nodes);
  std::vector<double> v(8);
  for (int i = 0; i < 8; ++i) v[i] = 3 * std::pow(q.nodes[i], 7) - q.nodes[i];
  for (double x : {-0.93, 0.1, 0.77})
    EXPECT_NEAR(lagrange_interpolate(q.nodes, w, v, x), 3 * std::pow(x, 7) - x, 1e-13);
}
