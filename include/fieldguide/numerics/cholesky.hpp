// Dense Cholesky factorization A = L Lᵀ, blocked, with the trailing update
// (where almost all of the m³/3 flops are) split over several threads. Used
// for the kriging correlation matrix, which is refactored at every θ the
// likelihood search tries.
#pragma once

#include <Eigen/Core>

namespace fieldguide {

/// Overwrites the lower triangle of the symmetric matrix A (only the lower
/// triangle is read) with L. Returns false, leaving A partly overwritten,
/// when A is not numerically positive definite.
bool cholesky_in_place(Eigen::MatrixXd& A, int threads = 1, int block = 128);

}  // namespace fieldguide
