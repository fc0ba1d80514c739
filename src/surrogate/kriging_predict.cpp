// The kriging predictor, in its own file because it is compiled without
// fused multiply-add contraction (CMakeLists.txt): the exported C law
// (guidance/c_export.cpp) repeats these operations in this order, and when R
// is ill conditioned Σ γᵢ rᵢ amplifies any one-ulp difference in rᵢ by up to
// κ(R). With the same operations the two agree bit for bit.
#include <Eigen/Core>
#include <cmath>

#include "fieldguide/numerics/portable_exp.hpp"
#include "fieldguide/surrogate/kriging.hpp"

namespace fieldguide {

void KrigingModel::predict(std::span<const double> x, std::span<double> y, Workspace& ws) const {
  const int n = dims(), m = sites(), nu = responses(), p = trend_terms();
  double xn[64];
  for (int k = 0; k < n; ++k) xn[k] = (x[k] - site_mean_[k]) / site_std_[k];
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(xn[k])) {  // no prediction from a non-finite point
      for (int j = 0; j < nu; ++j) y[j] = std::nan("");
      return;
    }
  double* f = ws.f.data();
  regression_row(regression_, std::span<const double>(xn, n), std::span<double>(f, p));
  // r_i, each site's dimensions in ascending order; the loops over sites are
  // element-wise, so they vectorize without changing any r_i.
  double* r = ws.r.data();
  switch (correlation_) {
    case Correlation::Exponential:
    case Correlation::Gaussian:
    case Correlation::GeneralExponential: {
      double* s = ws.acc.data();
      for (int i = 0; i < m; ++i) s[i] = 0.0;
      for (int k = 0; k < n; ++k) {
        const double* col = sites_.col(k).data();
        const double th = theta_[k], xk = xn[k];
        if (correlation_ == Correlation::Gaussian) {
          for (int i = 0; i < m; ++i) {
            const double d = col[i] - xk;
            s[i] += th * (d * d);
          }
        } else if (correlation_ == Correlation::Exponential) {
          for (int i = 0; i < m; ++i) s[i] += th * std::fabs(col[i] - xk);
        } else {
          const double power = theta_[n];
          for (int i = 0; i < m; ++i) s[i] += th * std::pow(std::fabs(col[i] - xk), power);
        }
      }
      // s ≥ 0 and not NaN (finite inputs, checked above): clamp with Eigen's
      // vector max, then the branch-free core, so this loop vectorizes and
      // gives portable_exp's bits.
      ws.acc = ws.acc.min(-portable_exp_detail::kLowest);
      for (int i = 0; i < m; ++i) r[i] = portable_exp_core(-s[i]);
      break;
    }
    default: {
      // The product models as Eigen array expressions (vectorized selects),
      // each element computed exactly as the fit's factor() (kriging.cpp) and the
      // exported C compute it.
      Eigen::Map<Eigen::ArrayXd> R(r, m);
      Eigen::ArrayXd &x = ws.tmp, &v = ws.acc;
      R.setOnes();
      for (int k = 0; k < n; ++k) {
        const Eigen::Map<const Eigen::ArrayXd> col(sites_.col(k).data(), m);
        x = theta_[k] * (xn[k] - col).abs();
        switch (correlation_) {
          case Correlation::Linear: v = (1.0 - x).max(0.0); break;
          case Correlation::Spline:
            v = (x <= 0.2).select(1.0 - 15.0 * x * x + 30.0 * x * x * x,
                                  (x < 1.0).select(1.25 * (1.0 - x) * (1.0 - x) * (1.0 - x),
                                                   Eigen::ArrayXd::Zero(m)));
            break;
          default:  // cubic
            x = x.min(1.0);
            v = 1.0 - 3.0 * x * x + 2.0 * x * x * x;
        }
        R *= v;
      }
    }
  }
  // βᵀf + γ r. The sum over sites runs in eight lanes (site i in lane i mod
  // 8, each lane in ascending i) added pairwise at the end: a fixed order the
  // exported C repeats, and one that vectorizes, where a single running sum
  // would wait on every addition.
  double* u = ws.u.data();
  const double* g = gamma_.data();  // ν × m, column-major: γ(j, i) at j + i ν
  auto finish = [&](int j, const double* lane) {
    double a = 0.0;
    for (int i = 0; i < p; ++i) a += beta_(i, j) * f[i];
    u[j] = a + (((lane[0] + lane[1]) + (lane[2] + lane[3])) +
                ((lane[4] + lane[5]) + (lane[6] + lane[7])));
  };
  if (nu == 1) {
    double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int i = 0;
    for (; i + 8 <= m; i += 8)
      for (int l = 0; l < 8; ++l) lane[l] += g[i + l] * r[i + l];
    for (int l = 0; i + l < m; ++l) lane[l] += g[i + l] * r[i + l];
    finish(0, lane);
  } else {
    for (int j = 0; j < nu; ++j) {
      double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      int i = 0;
      for (; i + 8 <= m; i += 8)
        for (int l = 0; l < 8; ++l) lane[l] += g[j + (i + l) * nu] * r[i + l];
      for (int l = 0; i + l < m; ++l) lane[l] += g[j + (i + l) * nu] * r[i + l];
      finish(j, lane);
    }
  }
  for (int j = 0; j < nu; ++j) y[j] = response_mean_[j] + response_std_[j] * u[j];
}

}  // namespace fieldguide
