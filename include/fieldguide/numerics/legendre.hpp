// Gauss-type quadrature nodes and weights on [−1, 1] and barycentric Lagrange
// differentiation, for pseudospectral collocation (docs/methods.md §3).
#pragma once

#include <Eigen/Core>
#include <span>
#include <utility>
#include <vector>

namespace fieldguide {

struct Quadrature {
  std::vector<double> nodes;    ///< ascending
  std::vector<double> weights;  ///< Σ w = 2
};

/// P_n(x) and P_n'(x) by the three-term recurrence.
std::pair<double, double> legendre(int n, double x);

/// Legendre–Gauss: the n roots of P_n, exact for polynomials of degree 2n − 1.
Quadrature legendre_gauss(int n);
/// Legendre–Gauss–Radau: n points including −1 (roots of P_{n−1} + P_n), degree 2n − 2.
Quadrature legendre_gauss_radau(int n);
/// Legendre–Gauss–Lobatto: n points including ±1 (±1 and the roots of P'_{n−1}), degree 2n − 3.
Quadrature legendre_gauss_lobatto(int n);

/// Barycentric weights w_j = 1 / Π_{k≠j}(x_j − x_k), scaled to max |w| = 1.
std::vector<double> barycentric_weights(std::span<const double> nodes);

/// Square differentiation matrix D_ij = L_j'(x_i) of the Lagrange basis on `nodes`.
Eigen::MatrixXd differentiation_matrix(std::span<const double> nodes);

/// The Gauss pseudospectral matrix of Eq. (2.31): η × (η + 1), rows at the η
/// LG points, columns for the Lagrange basis on {−1, τ_1, ..., τ_η}.
Eigen::MatrixXd gauss_differentiation_matrix(int eta);

/// Value at x of the polynomial interpolating `values` at `nodes`.
double lagrange_interpolate(std::span<const double> nodes, std::span<const double> weights,
                            std::span<const double> values, double x);

}  // namespace fieldguide
