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
namespace {

// r_i of the exponential family, exp(−Σ_k θ_k |d_k|^q) with q = 1, 2 or
// θ_{n}: each site's dimensions in ascending order; the loops over sites are
// element-wise, so they vectorize without changing any r_i.
void exponential_correlations(Correlation model, const Eigen::MatrixXd& sites,
                              const std::vector<double>& theta, const double* xn,
                              Eigen::ArrayXd& acc, double* r) {
  const int n = static_cast<int>(sites.cols()), m = static_cast<int>(sites.rows());
  double* s = acc.data();
  for (int i = 0; i < m; ++i) s[i] = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* col = sites.col(k).data();
    const double th = theta[k], xk = xn[k];
    if (model == Correlation::Gaussian) {
      for (int i = 0; i < m; ++i) {
        const double d = col[i] - xk;
        s[i] += th * (d * d);
      }
    } else if (model == Correlation::Exponential) {
      for (int i = 0; i < m; ++i) s[i] += th * std::fabs(col[i] - xk);
    } else {
      const double power = theta[n];
      for (int i = 0; i < m; ++i) s[i] += th * std::pow(std::fabs(col[i] - xk), power);
    }
  }
  // s ≥ 0 and not NaN (finite inputs, checked by the caller): clamp with
  // Eigen's vector max, then the branch-free core, so this loop vectorizes
  // and gives portable_exp's bits.
  acc = acc.min(-portable_exp_detail::kLowest);
  for (int i = 0; i < m; ++i) r[i] = portable_exp_core(-s[i]);
}

// r_i of the product models, one pass per dimension; each element computed
// exactly as the fit's factor() (kriging.cpp) and the exported C compute it.
// Plain loops with both branches evaluated and a select: GCC vectorizes them
// (the Eigen select expressions they replace cost about twice as much).
void product_correlations(Correlation model, const Eigen::MatrixXd& sites,
                          const std::vector<double>& theta, const double* xn, double* r) {
  const int n = static_cast<int>(sites.cols()), m = static_cast<int>(sites.rows());
  for (int i = 0; i < m; ++i) r[i] = 1.0;
  for (int k = 0; k < n; ++k) {
    const double* col = sites.col(k).data();
    const double th = theta[k], xk = xn[k];
    switch (model) {
      case Correlation::Linear:
        for (int i = 0; i < m; ++i) {
          const double v = 1.0 - th * std::fabs(xk - col[i]);
          r[i] *= v > 0.0 ? v : 0.0;
        }
        break;
      case Correlation::Spline:
        for (int i = 0; i < m; ++i) {
          const double x = th * std::fabs(xk - col[i]);
          const double near = 1.0 - 15.0 * x * x + 30.0 * x * x * x;
          const double far = 1.25 * (1.0 - x) * (1.0 - x) * (1.0 - x);
          const double outer = x < 1.0 ? far : 0.0;
          r[i] *= x <= 0.2 ? near : outer;
        }
        break;
      default:  // cubic
        for (int i = 0; i < m; ++i) {
          double x = th * std::fabs(xk - col[i]);
          x = x < 1.0 ? x : 1.0;
          r[i] *= 1.0 - 3.0 * x * x + 2.0 * x * x * x;
        }
    }
  }
}

// γ(j, ·) r over m sites in eight lanes (site i in lane i mod 8, each lane in
// ascending i) added pairwise at the end: a fixed order the exported C
// repeats, and one that vectorizes, where a single running sum would wait on
// every addition.
double lane_sum(const double* g, const double* r, int m) {
  double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int i = 0;
  for (; i + 8 <= m; i += 8)
    for (int l = 0; l < 8; ++l) lane[l] += g[i + l] * r[i + l];
  for (int l = 0; i + l < m; ++l) lane[l] += g[i + l] * r[i + l];
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

}  // namespace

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
  double* r = ws.r.data();
  switch (correlation_) {
    case Correlation::Exponential:
    case Correlation::Gaussian:
    case Correlation::GeneralExponential:
      exponential_correlations(correlation_, sites_, theta_, xn, ws.acc, r);
      break;
    default: product_correlations(correlation_, sites_, theta_, xn, r);
  }
  // βᵀf + γ r.
  double* u = ws.u.data();
  for (int j = 0; j < nu; ++j) {
    double a = 0.0;
    for (int t = 0; t < p; ++t) a += beta_(t, j) * f[t];
    u[j] = a + lane_sum(gamma_.col(j).data(), r, m);  // γ(j, ·), contiguous
  }
  for (int j = 0; j < nu; ++j) y[j] = response_mean_[j] + response_std_[j] * u[j];
}

}  // namespace fieldguide
