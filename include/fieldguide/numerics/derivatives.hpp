// Exact first and second derivatives of any function written generically over
// the scalar type, by forward-mode dual numbers taken kDualChunk directions at
// a time (so arguments of any runtime length work without heap duals).
//
// A "generic function" here is a callable f(std::span<const S> z, std::span<S> out)
// that works for S = double, Dual1 and Dual2 — a C++20 template lambda, or
// one of the Problem's functions through the helpers at the bottom.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <span>
#include <vector>

#include "fieldguide/core/dual.hpp"
#include "fieldguide/core/problem.hpp"

namespace fieldguide {

/// m × n Jacobian ∂f/∂z at z.
template <typename F>
Eigen::MatrixXd jacobian(F&& f, std::span<const double> z, int m) {
  const int n = static_cast<int>(z.size());
  Eigen::MatrixXd J(m, n);
  std::vector<Dual1> zd(n), out(m);
  for (int c0 = 0; c0 < n; c0 += kDualChunk) {
    const int c1 = std::min(n, c0 + kDualChunk);
    for (int i = 0; i < n; ++i)
      zd[i] = (i >= c0 && i < c1) ? Dual1::variable(z[i], i - c0) : Dual1(z[i]);
    f(std::span<const Dual1>(zd), std::span<Dual1>(out));
    for (int r = 0; r < m; ++r)
      for (int i = c0; i < c1; ++i) J(r, i) = out[r].d[i - c0];
  }
  return J;
}

/// n × n Hessian of Σ_r w_r f_r(z) at z (the Lagrangian-Hessian building block).
template <typename F>
Eigen::MatrixXd hessian(F&& f, std::span<const double> z, std::span<const double> weights) {
  const int n = static_cast<int>(z.size());
  const int m = static_cast<int>(weights.size());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  std::vector<Dual2> zd(n), out(m);
  // Inner directions seed chunk A, outer directions chunk B; blocks with
  // A ≤ B suffice by symmetry.
  for (int a0 = 0; a0 < n; a0 += kDualChunk) {
    const int a1 = std::min(n, a0 + kDualChunk);
    for (int b0 = a0; b0 < n; b0 += kDualChunk) {
      const int b1 = std::min(n, b0 + kDualChunk);
      for (int i = 0; i < n; ++i) {
        Dual1 inner = (i >= a0 && i < a1) ? Dual1::variable(z[i], i - a0) : Dual1(z[i]);
        Dual2 v(inner);
        if (i >= b0 && i < b1) v.d[i - b0] = Dual1(1.0);
        zd[i] = v;
      }
      f(std::span<const Dual2>(zd), std::span<Dual2>(out));
      for (int j = b0; j < b1; ++j)
        for (int i = a0; i < a1; ++i) {
          double s = 0.0;
          for (int r = 0; r < m; ++r) s += weights[r] * out[r].d[j - b0].d[i - a0];
          H(i, j) = s;
          H(j, i) = s;
        }
    }
  }
  return H;
}

/// Jacobian of a node function at z = [t, x, u, p] (rows: outputs).
inline Eigen::MatrixXd node_jacobian(const Problem& problem, NodeFunction fn, int phase,
                                     std::span<const double> z) {
  auto f = [&]<typename S>(std::span<const S> zz, std::span<S> out) {
    problem.evaluate<S>(fn, phase, zz, out);
  };
  return jacobian(f, z, problem.outputs(fn));
}

/// Hessian of weightsᵀ · (node function) at z = [t, x, u, p].
inline Eigen::MatrixXd node_hessian(const Problem& problem, NodeFunction fn, int phase,
                                    std::span<const double> z, std::span<const double> weights) {
  auto f = [&]<typename S>(std::span<const S> zz, std::span<S> out) {
    problem.evaluate<S>(fn, phase, zz, out);
  };
  return hessian(f, z, weights);
}

/// Jacobian of an end-point function at z = [t_f, x_f, p].
inline Eigen::MatrixXd endpoint_jacobian(const Problem& problem, EndpointFunction fn,
                                         std::span<const double> z) {
  auto f = [&]<typename S>(std::span<const S> zz, std::span<S> out) {
    problem.evaluate<S>(fn, zz, out);
  };
  return jacobian(f, z, problem.outputs(fn));
}

/// Hessian of weightsᵀ · (end-point function) at z = [t_f, x_f, p].
inline Eigen::MatrixXd endpoint_hessian(const Problem& problem, EndpointFunction fn,
                                        std::span<const double> z,
                                        std::span<const double> weights) {
  auto f = [&]<typename S>(std::span<const S> zz, std::span<S> out) {
    problem.evaluate<S>(fn, zz, out);
  };
  return hessian(f, z, weights);
}

}  // namespace fieldguide
