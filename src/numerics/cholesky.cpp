#include "fieldguide/numerics/cholesky.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace fieldguide {

bool cholesky_in_place(Eigen::MatrixXd& A, int threads, int block) {
  const Eigen::Index m = A.rows();
  if (m != A.cols()) return false;
  threads = std::max(1, threads);
  for (Eigen::Index k = 0; k < m; k += block) {
    const Eigen::Index b = std::min<Eigen::Index>(block, m - k), rest = m - k - b;
    // 1. Diagonal block.
    auto Akk = A.block(k, k, b, b);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(Akk);
    if (llt.info() != Eigen::Success) return false;
    if (rest == 0) break;
    // 2. Panel below it: L_ik = A_ik L_kk⁻ᵀ.
    auto panel = A.block(k + b, k, rest, b);
    Akk.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(panel);
    // 3. Trailing update of the lower triangle, A_22 −= P Pᵀ, one product per
    //    column block of fixed width. The shapes do not depend on the thread
    //    count, so the result is bit-identical for any number of threads.
    const Eigen::Index slabs = (rest + block - 1) / block;
    auto slab = [&](Eigen::Index s) {
      const Eigen::Index c = s * block, w = std::min<Eigen::Index>(block, rest - c);
      A.block(k + b + c, k + b + c, rest - c, w).noalias() -=
          panel.bottomRows(rest - c) * panel.middleRows(c, w).transpose();
    };
    if (threads == 1 || slabs < 2) {
      for (Eigen::Index s2 = 0; s2 < slabs; ++s2) slab(s2);
    } else {
      std::atomic<Eigen::Index> next{0};
      auto worker = [&] {
        for (Eigen::Index s2; (s2 = next.fetch_add(1)) < slabs;) slab(s2);
      };
      std::vector<std::jthread> pool;
      for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
      worker();
    }
  }
  return true;
}

}  // namespace fieldguide
