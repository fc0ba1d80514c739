#include "fieldguide/numerics/legendre.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "fieldguide/core/error.hpp"

namespace fieldguide {
namespace {

// P_n, P_n' in long double: Newton on them then gives nodes to ~1e-16.
std::pair<long double, long double> legendre_ld(int n, long double x) {
  if (n == 0) return {1.0L, 0.0L};
  long double p0 = 1.0L, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  // P_n' from P_n and P_{n-1}; at x = ±1 use the closed form n(n+1)/2 (±1)^{n+1}.
  long double dp;
  if (std::abs(1.0L - x * x) < 1e-300L) {
    dp = (x > 0 ? 1.0L : ((n % 2) ? 1.0L : -1.0L)) * n * (n + 1) / 2.0L;
  } else {
    dp = n * (x * p1 - p0) / (x * x - 1.0L);
  }
  return {p1, dp};
}

void check_count(int n, int min, const char* what) {
  if (n < min)
    throw Error(std::string(what) + " needs at least " + std::to_string(min) + " points, got " +
                std::to_string(n));
}

constexpr long double kPi = std::numbers::pi_v<long double>;

}  // namespace

std::pair<double, double> legendre(int n, double x) {
  auto [p, dp] = legendre_ld(n, x);
  return {static_cast<double>(p), static_cast<double>(dp)};
}

Quadrature legendre_gauss(int n) {
  check_count(n, 1, "Legendre-Gauss quadrature");
  Quadrature q;
  q.nodes.resize(n);
  q.weights.resize(n);
  for (int k = 0; k < n; ++k) {
    long double x = -std::cos(kPi * (k + 0.75L) / (n + 0.5L));
    for (int it = 0; it < 100; ++it) {
      auto [p, dp] = legendre_ld(n, x);
      const long double dx = p / dp;
      x -= dx;
      if (std::abs(dx) < 1e-19L) break;
    }
    auto [p, dp] = legendre_ld(n, x);
    (void)p;
    q.nodes[k] = static_cast<double>(x);
    q.weights[k] = static_cast<double>(2.0L / ((1.0L - x * x) * dp * dp));
  }
  return q;
}

Quadrature legendre_gauss_radau(int n) {
  check_count(n, 1, "Legendre-Gauss-Radau quadrature");
  Quadrature q;
  q.nodes.resize(n);
  q.weights.resize(n);
  q.nodes[0] = -1.0;
  q.weights[0] = 2.0 / (static_cast<double>(n) * n);
  for (int k = 1; k < n; ++k) {
    long double x = -std::cos(2.0L * kPi * k / (2 * n - 1));
    for (int it = 0; it < 100; ++it) {
      auto [pa, dpa] = legendre_ld(n - 1, x);
      auto [pb, dpb] = legendre_ld(n, x);
      const long double dx = (pa + pb) / (dpa + dpb);
      x -= dx;
      if (std::abs(dx) < 1e-19L) break;
    }
    auto [pa, dpa] = legendre_ld(n - 1, x);
    (void)dpa;
    q.nodes[k] = static_cast<double>(x);
    q.weights[k] = static_cast<double>((1.0L - x) / (static_cast<long double>(n) * n * pa * pa));
  }
  return q;
}

Quadrature legendre_gauss_lobatto(int n) {
  check_count(n, 2, "Legendre-Gauss-Lobatto quadrature");
  const int N = n - 1;
  Quadrature q;
  q.nodes.resize(n);
  q.weights.resize(n);
  for (int k = 0; k < n; ++k) {
    long double x = -std::cos(kPi * k / N);
    if (k > 0 && k < N) {
      // Newton on P_N'; (1 − x²) P_N'' = 2x P_N' − N(N+1) P_N.
      for (int it = 0; it < 100; ++it) {
        auto [p, dp] = legendre_ld(N, x);
        const long double ddp = (2.0L * x * dp - N * (N + 1.0L) * p) / (1.0L - x * x);
        const long double dx = dp / ddp;
        x -= dx;
        if (std::abs(dx) < 1e-19L) break;
      }
    }
    auto [p, dp] = legendre_ld(N, x);
    (void)dp;
    q.nodes[k] = static_cast<double>(x);
    q.weights[k] = static_cast<double>(2.0L / (N * (N + 1.0L) * p * p));
  }
  return q;
}

std::vector<double> barycentric_weights(std::span<const double> nodes) {
  const std::size_t n = nodes.size();
  std::vector<long double> w(n, 1.0L);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < n; ++k)
      if (k != j) w[j] /= (static_cast<long double>(nodes[j]) - nodes[k]);
  long double m = 0;
  for (auto v : w) m = std::max(m, std::abs(v));
  std::vector<double> out(n);
  for (std::size_t j = 0; j < n; ++j) out[j] = static_cast<double>(w[j] / m);
  return out;
}

Eigen::MatrixXd differentiation_matrix(std::span<const double> nodes) {
  const int n = static_cast<int>(nodes.size());
  const auto w = barycentric_weights(nodes);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    long double diag = 0;
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const long double dij =
          (static_cast<long double>(w[j]) / w[i]) / (static_cast<long double>(nodes[i]) - nodes[j]);
      D(i, j) = static_cast<double>(dij);
      diag -= dij;  // rows sum to zero: derivative of a constant
    }
    D(i, i) = static_cast<double>(diag);
  }
  return D;
}

Eigen::MatrixXd gauss_differentiation_matrix(int eta) {
  const Quadrature lg = legendre_gauss(eta);
  std::vector<double> support{-1.0};
  support.insert(support.end(), lg.nodes.begin(), lg.nodes.end());
  const Eigen::MatrixXd D = differentiation_matrix(support);
  return D.bottomRows(eta);
}

double lagrange_interpolate(std::span<const double> nodes, std::span<const double> weights,
                            std::span<const double> values, double x) {
  double num = 0, den = 0;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const double d = x - nodes[j];
    if (d == 0.0) return values[j];
    const double c = weights[j] / d;
    num += c * values[j];
    den += c;
  }
  return num / den;
}

}  // namespace fieldguide
