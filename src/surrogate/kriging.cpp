#include "fieldguide/surrogate/kriging.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <thread>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/interval.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/numerics/cholesky.hpp"

namespace fieldguide {

std::string to_string(Correlation c) {
  switch (c) {
    case Correlation::Exponential: return "exponential";
    case Correlation::GeneralExponential: return "general-exponential";
    case Correlation::Gaussian: return "gaussian";
    case Correlation::Linear: return "linear";
    case Correlation::Spline: return "spline";
    case Correlation::Cubic: return "cubic";
  }
  return "gaussian";
}

Correlation correlation_from_string(const std::string& n) {
  if (n == "exponential" || n == "correxp" || n == "exp") return Correlation::Exponential;
  if (n == "general-exponential" || n == "correxpg" || n == "expg")
    return Correlation::GeneralExponential;
  if (n == "gaussian" || n == "corrgauss" || n == "gauss") return Correlation::Gaussian;
  if (n == "linear" || n == "corrlin" || n == "lin") return Correlation::Linear;
  if (n == "spline" || n == "corrspline") return Correlation::Spline;
  if (n == "cubic" || n == "corrcubic") return Correlation::Cubic;
  throw Error("unknown correlation model '" + n + "'",
              "use exponential, general-exponential, gaussian, linear, spline or cubic");
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

int theta_count(Correlation c, int dims) {
  return c == Correlation::GeneralExponential ? dims + 1 : dims;
}

std::vector<double> expand(const std::vector<double>& v, int count, const char* what) {
  if (v.size() == 1) return std::vector<double>(count, v[0]);
  if (static_cast<int>(v.size()) != count)
    throw Error(std::string("kriging: ") + what + " has " + std::to_string(v.size()) +
                " values, expected 1 or " + std::to_string(count));
  return v;
}

// One factor φ(θ, d) of the product correlation and its derivative in d.
inline double factor(Correlation c, double theta, double power, double d, double* dphi) {
  const double a = std::abs(d), sg = d > 0 ? 1.0 : d < 0 ? -1.0 : 0.0;
  switch (c) {
    case Correlation::Exponential: {
      const double v = std::exp(-theta * a);
      if (dphi) *dphi = -theta * sg * v;
      return v;
    }
    case Correlation::GeneralExponential: {
      const double v = std::exp(-theta * std::pow(a, power));
      if (dphi) *dphi = a > 0 ? -theta * power * std::pow(a, power - 1) * sg * v : 0.0;
      return v;
    }
    case Correlation::Gaussian: {
      const double v = std::exp(-theta * d * d);
      if (dphi) *dphi = -2.0 * theta * d * v;
      return v;
    }
    case Correlation::Linear: {
      const double v = std::max(0.0, 1.0 - theta * a);
      if (dphi) *dphi = v > 0 ? -theta * sg : 0.0;
      return v;
    }
    case Correlation::Spline: {
      const double x = theta * a;
      if (x <= 0.2) {
        if (dphi) *dphi = (-30.0 * x + 90.0 * x * x) * theta * sg;
        return 1.0 - 15.0 * x * x + 30.0 * x * x * x;
      }
      if (x < 1.0) {
        if (dphi) *dphi = -3.75 * (1 - x) * (1 - x) * theta * sg;
        return 1.25 * (1 - x) * (1 - x) * (1 - x);
      }
      if (dphi) *dphi = 0.0;
      return 0.0;
    }
    case Correlation::Cubic: {
      const double x = std::min(1.0, theta * a);
      if (dphi) *dphi = x < 1.0 ? (-6.0 * x + 6.0 * x * x) * theta * sg : 0.0;
      return 1.0 - 3.0 * x * x + 2.0 * x * x * x;
    }
  }
  return 0.0;
}

// Correlation between normalized points a and b (n values each, stride 1 / stride_b).
inline double correlation_value(Correlation c, std::span<const double> theta, const double* a,
                                const double* b, int n, int stride_b) {
  if (c == Correlation::Exponential || c == Correlation::Gaussian ||
      c == Correlation::GeneralExponential) {
    double s = 0.0;
    const double power = c == Correlation::GeneralExponential ? theta[n] : 1.0;
    for (int k = 0; k < n; ++k) {
      const double d = a[k] - b[k * stride_b];
      s += theta[k] * (c == Correlation::Gaussian      ? d * d
                       : c == Correlation::Exponential ? std::abs(d)
                                                       : std::pow(std::abs(d), power));
    }
    return std::exp(-s);
  }
  double v = 1.0;
  for (int k = 0; k < n && v != 0.0; ++k)
    v *= factor(c, theta[k], 1.0, a[k] - b[k * stride_b], nullptr);
  return v;
}

Eigen::MatrixXd regression_matrix(int degree, const Eigen::MatrixXd& s) {
  const int m = static_cast<int>(s.rows()), n = static_cast<int>(s.cols());
  const int p = regression_terms(degree, n);
  Eigen::MatrixXd F(m, p);
  std::vector<double> x(n), f(p);
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < n; ++k) x[k] = s(i, k);
    regression_row(degree, x, f);
    for (int j = 0; j < p; ++j) F(i, j) = f[j];
  }
  return F;
}

// ∂f/∂x (p × n) of the regression row.
Eigen::MatrixXd regression_jacobian(int degree, std::span<const double> x) {
  const int n = static_cast<int>(x.size()), p = regression_terms(degree, n);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p, n);
  if (degree >= 1)
    for (int k = 0; k < n; ++k) J(1 + k, k) = 1.0;
  if (degree == 2) {
    int j = n + 1;
    for (int k = 0; k < n; ++k)
      for (int l = k; l < n; ++l, ++j) {
        J(j, k) += x[l];
        J(j, l) += x[k];
      }
  }
  return J;
}

// Everything objfunc computes at one θ.
struct FitAt {
  double psi = kInf;
  double condition = kInf;  // (max L_ii / min L_ii)², a lower bound on κ₂(R)
  Eigen::MatrixXd L, Ft, G, beta, gamma;
  Eigen::VectorXd sigma2;  // normalized
  bool pos_def = false;
};

// The lower triangle of R + μI over the sites S (m × n), columns in
// parallel over `threads` (rows of S contiguous in Sᵀ).
Eigen::MatrixXd correlation_lower(const Eigen::MatrixXd& S, Correlation corr,
                                  std::span<const double> theta, double mu, int threads) {
  const int m = static_cast<int>(S.rows()), n = static_cast<int>(S.cols());
  const Eigen::MatrixXd St = S.transpose();
  Eigen::MatrixXd R(m, m);
  const bool exp_family = corr == Correlation::Exponential || corr == Correlation::Gaussian ||
                          corr == Correlation::GeneralExponential;
  auto fill = [&](int j0, int stride) {
    Eigen::ArrayXd acc(m);
    for (int j = j0; j < m; j += stride) {
      R(j, j) = 1.0 + mu;
      const int len = m - j - 1;
      if (len == 0) continue;
      if (exp_family) {  // vectorized down the column: r = exp(−Σ θ_k g(d_k))
        auto a = acc.head(len);
        a.setZero();
        for (int k = 0; k < n; ++k) {
          const auto d = S.col(k).segment(j + 1, len).array() - S(j, k);
          if (corr == Correlation::Gaussian)
            a += theta[k] * d.square();
          else if (corr == Correlation::Exponential)
            a += theta[k] * d.abs();
          else
            a += theta[k] * d.abs().pow(theta[n]);
        }
        R.col(j).segment(j + 1, len) = (-a).exp().matrix();
      } else {
        const double* aj = St.col(j).data();
        for (int i = j + 1; i < m; ++i)
          R(i, j) = correlation_value(corr, theta, aj, St.col(i).data(), n, 1);
      }
    }
  };
  if (threads <= 1) {
    fill(0, 1);
  } else {
    std::vector<std::jthread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(fill, t, threads);
    fill(0, threads);
  }
  return R;
}

FitAt fit_at(const Eigen::MatrixXd& S, const Eigen::MatrixXd& Y, const Eigen::MatrixXd& F,
             Correlation corr, std::span<const double> theta, double nugget, bool keep,
             int threads = 1) {
  FitAt out;
  const int m = static_cast<int>(S.rows());
  const int p = static_cast<int>(F.cols());
  const double mu = nugget >= 0 ? nugget : (10.0 + m) * kEps;
  Eigen::MatrixXd R = correlation_lower(S, corr, theta, mu, threads);
  if (!cholesky_in_place(R, threads)) return out;
  out.pos_def = true;
  const Eigen::MatrixXd& Lm = R;
  const auto L = Lm.triangularView<Eigen::Lower>();
  Eigen::MatrixXd Ft = L.solve(F);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Ft);
  Eigen::MatrixXd G = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  // rcond(G) by the 1-norm of G and of its inverse (p is small).
  const Eigen::MatrixXd Ginv =
      G.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const double rc =
      1.0 / (G.cwiseAbs().colwise().sum().maxCoeff() * Ginv.cwiseAbs().colwise().sum().maxCoeff());
  if (!(rc >= 1e-10)) return out;
  const Eigen::MatrixXd Yt = L.solve(Y);
  const Eigen::MatrixXd QtY = (qr.householderQ().transpose() * Yt).topRows(p);
  Eigen::MatrixXd beta = G.triangularView<Eigen::Upper>().solve(QtY);
  const Eigen::MatrixXd rho = Yt - Ft * beta;
  Eigen::VectorXd sigma2 = rho.colwise().squaredNorm().transpose() / m;
  double detR = 1.0, dmin = kInf, dmax = 0.0;
  for (int i = 0; i < m; ++i) {
    detR *= std::pow(Lm(i, i), 2.0 / m);
    dmin = std::min(dmin, Lm(i, i));
    dmax = std::max(dmax, Lm(i, i));
  }
  out.condition = (dmax / dmin) * (dmax / dmin);
  out.psi = sigma2.sum() * detR;
  if (keep) {
    out.L = Lm.triangularView<Eigen::Lower>();
    out.Ft = std::move(Ft);
    out.G = std::move(G);
    out.beta = std::move(beta);
    out.gamma = L.transpose().solve(rho).transpose();  // ν × m
    out.sigma2 = std::move(sigma2);
  }
  return out;
}

// DACE's boxmin (Hooke–Jeeves with multiplicative steps), step by step.
struct BoxMin {
  const std::function<std::pair<double, double>(const std::vector<double>&)>& psi;
  std::vector<double> lo, up, D;
  std::vector<int> ne;
  std::vector<ThetaTrial> trace;
  double eval(const std::vector<double>& t, int kind) {
    const auto [f, cond] = psi(t);
    trace.push_back({t, f, kind, cond});
    return f;
  }
  void reject() { trace.back().kind = -std::abs(trace.back().kind); }

  std::pair<std::vector<double>, double> run(std::vector<double> t) {
    const int p = static_cast<int>(t.size());
    D.resize(p);
    for (int j = 0; j < p; ++j) D[j] = std::pow(2.0, (j + 1.0) / (p + 2.0));
    for (int j = 0; j < p; ++j)
      if (up[j] == lo[j]) D[j] = 1.0, t[j] = up[j];
    std::vector<int> ng;
    for (int j = 0; j < p; ++j)
      if (t[j] < lo[j] || up[j] < t[j]) {
        t[j] = std::pow(lo[j] * std::pow(up[j], 7.0), 1.0 / 8.0);
        ng.push_back(j);
      }
    for (int j = 0; j < p; ++j)
      if (D[j] != 1.0) ne.push_back(j);
    double f = eval(t, 1);
    if (!std::isfinite(f)) return {t, f};
    if (ng.size() > 1) {  // try to improve the starting guess
      const double d0 = 16, d1 = 2;
      const std::vector<double> th = t;
      const double fh = f;
      int jdom = ng[0];
      for (int j : ng) {
        double fk = fh;
        std::vector<double> tk = th, DD(p, 1.0);
        for (int g : ng) DD[g] = 1.0 / d1;
        DD[j] = 1.0 / d0;
        double alpha = kInf;
        for (int g : ng) alpha = std::min(alpha, std::log(lo[g] / th[g]) / std::log(DD[g]));
        alpha /= 5.0;
        std::vector<double> v(p);
        for (int g = 0; g < p; ++g) v[g] = std::pow(DD[g], alpha);
        for (int rept = 0; rept < 4; ++rept) {
          std::vector<double> tt(p);
          for (int g = 0; g < p; ++g) tt[g] = tk[g] * v[g];
          const double ff = eval(tt, 1);
          if (ff <= fk) {
            tk = tt;
            fk = ff;
            if (ff <= f) t = tt, f = ff, jdom = j;
          } else {
            trace.back().kind = -1;
            break;
          }
        }
      }
      if (jdom > 0) std::swap(D[0], D[jdom]);
    }
    const int kmax = p <= 2 ? 2 : std::min(p, 4);
    for (int k = 0; k < kmax; ++k) {
      const std::vector<double> th = t;
      explore(t, f);
      move(th, t, f);
    }
    return {t, f};
  }

  void explore(std::vector<double>& t, double& f) {
    for (int j : ne) {
      std::vector<double> tt = t;
      const double DD = D[j];
      bool atbd;
      if (t[j] == up[j]) {
        atbd = true;
        tt[j] = t[j] / std::sqrt(DD);
      } else if (t[j] == lo[j]) {
        atbd = true;
        tt[j] = t[j] * std::sqrt(DD);
      } else {
        atbd = false;
        tt[j] = std::min(up[j], t[j] * DD);
      }
      double ff = eval(tt, 2);
      if (ff < f) {
        t = tt, f = ff;
      } else {
        reject();
        if (!atbd) {
          tt[j] = std::max(lo[j], t[j] / DD);
          ff = eval(tt, 2);
          if (ff < f)
            t = tt, f = ff;
          else
            reject();
        }
      }
    }
  }

  void rotate(double power) {
    std::rotate(D.begin(), D.begin() + 1, D.end());
    for (double& d : D) d = std::pow(d, power);
  }

  void move(const std::vector<double>& th, std::vector<double>& t, double& f) {
    const int p = static_cast<int>(t.size());
    std::vector<double> v(p);
    bool all_one = true;
    for (int j = 0; j < p; ++j) {
      v[j] = t[j] / th[j];
      if (v[j] != 1.0) all_one = false;
    }
    if (all_one) {
      rotate(0.2);
      return;
    }
    bool rept = true;
    while (rept) {
      std::vector<double> tt(p);
      bool at_bound = false;
      for (int j = 0; j < p; ++j) {
        tt[j] = std::min(up[j], std::max(lo[j], t[j] * v[j]));
        if (tt[j] == lo[j] || tt[j] == up[j]) at_bound = true;
      }
      const double ff = eval(tt, 3);
      if (ff < f) {
        t = tt, f = ff;
        for (double& x : v) x = x * x;
      } else {
        reject();
        rept = false;
      }
      if (at_bound) rept = false;
    }
    rotate(0.25);
  }
};

}  // namespace

int regression_terms(int degree, int n) {
  switch (degree) {
    case 0: return 1;
    case 1: return n + 1;
    case 2: return (n + 1) * (n + 2) / 2;
  }
  throw Error("kriging: regression degree must be 0, 1 or 2, not " + std::to_string(degree));
}

void regression_row(int degree, std::span<const double> x, std::span<double> f) {
  const int n = static_cast<int>(x.size());
  f[0] = 1.0;
  if (degree == 0) return;
  for (int k = 0; k < n; ++k) f[1 + k] = x[k];
  if (degree == 1) return;
  int j = n + 1;  // DACE regpoly2 order: x_k x_l for l ≥ k, k ascending
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l) f[j++] = x[k] * x[l];
}

void normalization(const Eigen::MatrixXd& data, Eigen::VectorXd& mean, Eigen::VectorXd& stdev) {
  const int m = static_cast<int>(data.rows());
  mean = data.colwise().mean().transpose();
  stdev.resize(data.cols());
  for (int k = 0; k < data.cols(); ++k) {
    const double s =
        m > 1 ? std::sqrt((data.col(k).array() - mean[k]).square().sum() / (m - 1)) : 0.0;
    stdev[k] = s == 0.0 ? 1.0 : s;
  }
}

double kriging_psi(const Eigen::MatrixXd& S, const Eigen::MatrixXd& Y, int regression,
                   Correlation correlation, std::span<const double> theta, double nugget) {
  const Eigen::MatrixXd F = regression_matrix(regression, S);
  return fit_at(S, Y, F, correlation, theta, nugget, false).psi;
}

void KrigingOptions::validate(int dims) const {
  regression_terms(regression, dims);
  const int q = theta_count(correlation, dims);
  const auto t0 = expand(theta0, q, "theta0"), lo = expand(lower, q, "lower"),
             up = expand(upper, q, "upper");
  for (int k = 0; k < q; ++k) {
    if (!(t0[k] > 0) || !std::isfinite(t0[k]))
      throw Error("kriging: theta0 must be positive and finite");
    if (search != ThetaSearch::Fixed && !(lo[k] > 0 && lo[k] <= up[k] && std::isfinite(up[k])))
      throw Error("kriging: the theta bounds need 0 < lower <= upper < inf");
  }
  if (multistart_points < 1) throw Error("kriging: multistart_points must be at least 1");
  if (threads < 1) throw Error("kriging: threads must be at least 1");
  if (!(merge_tolerance >= 0)) throw Error("kriging: merge_tolerance must be non-negative");
}

struct KrigingModel::MseFactors {
  std::once_flag once;
  Eigen::MatrixXd L, Ft, G;
};

namespace {

void check_fit_inputs(const Eigen::MatrixXd& sites, const Eigen::MatrixXd& y) {
  if (sites.rows() != y.rows())
    throw Error("kriging: " + std::to_string(sites.rows()) + " sites but " +
                std::to_string(y.rows()) + " response rows");
  if (sites.rows() < 2 || sites.cols() < 1 || y.cols() < 1)
    throw Error("kriging: need at least 2 sites, 1 input and 1 response");
  if (!sites.allFinite() || !y.allFinite())
    throw Error("kriging: the data contain NaN or Inf", "remove or repair those rows first");
}

// Coincident sites make R singular: DACE rejects them; Merge averages their
// responses into one site. Sorting by the first coordinate keeps the search
// near-linear. Returns the number of sites merged away.
int merge_duplicates(Eigen::MatrixXd& S, Eigen::MatrixXd& Y, const KrigingOptions& opt) {
  const int m = static_cast<int>(S.rows()), n = static_cast<int>(S.cols());
  const double tol = opt.duplicates == DuplicatePolicy::Merge ? opt.merge_tolerance : 0.0;
  std::vector<int> order(m), group(m, -1);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return S(a, 0) < S(b, 0); });
  for (int oi = 0; oi < m; ++oi) {
    const int i = order[oi];
    if (group[i] >= 0) continue;
    group[i] = i;
    for (int oj = oi + 1; oj < m && S(order[oj], 0) - S(i, 0) <= tol; ++oj) {
      const int j = order[oj];
      if (group[j] >= 0) continue;
      double d = 0.0;
      for (int k = 0; k < n && d <= tol; ++k) d = std::max(d, std::abs(S(i, k) - S(j, k)));
      if (d > tol) continue;
      if (opt.duplicates == DuplicatePolicy::Reject)
        throw Error("kriging: sites " + std::to_string(std::min(i, j) + 1) + " and " +
                        std::to_string(std::max(i, j) + 1) +
                        " coincide (DACE: multiple design sites are not allowed)",
                    "remove duplicates, or merge them (duplicates = merge)");
      group[j] = i;
    }
  }
  if (opt.duplicates != DuplicatePolicy::Merge) return 0;
  std::vector<int> keep;
  Eigen::MatrixXd Ysum = Eigen::MatrixXd::Zero(m, Y.cols());
  std::vector<int> count(m, 0);
  for (int i = 0; i < m; ++i) {
    Ysum.row(group[i]) += Y.row(i);
    ++count[group[i]];
    if (group[i] == i) keep.push_back(i);
  }
  const int merged = m - static_cast<int>(keep.size());
  if (merged == 0) return 0;
  Eigen::MatrixXd S2(keep.size(), n), Y2(keep.size(), Y.cols());
  for (std::size_t r = 0; r < keep.size(); ++r) {
    S2.row(r) = S.row(keep[r]);
    Y2.row(r) = Ysum.row(keep[r]) / count[keep[r]];
  }
  S = std::move(S2);
  Y = std::move(Y2);
  return merged;
}

// More sites than trend terms, and cond(F) from the eigenvalues of FᵀF
// (p × p) within DACE's 1e15.
void check_trend(const Eigen::MatrixXd& F) {
  if (F.rows() <= F.cols())
    throw Error("kriging: " + std::to_string(F.cols()) + " trend terms need more than " +
                    std::to_string(F.cols()) + " sites, there are " + std::to_string(F.rows()),
                "lower the regression degree or add sites");
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(F.transpose() * F);
  const auto ev = eig.eigenvalues();
  if (!(ev(0) > 0) || std::sqrt(ev(ev.size() - 1) / ev(0)) > 1e15)
    throw Error("kriging: the trend matrix F is too ill conditioned",
                "poor combination of regression model and design sites (DACE's check)");
}

// The maximum-likelihood θ (or θ0 when fixed): the θ found, ψ there and every trial.
std::pair<std::vector<double>, double> search_theta(const Eigen::MatrixXd& S,
                                                    const Eigen::MatrixXd& Y,
                                                    const Eigen::MatrixXd& F,
                                                    const KrigingOptions& opt,
                                                    std::vector<ThetaTrial>& trace) {
  const int q = theta_count(opt.correlation, static_cast<int>(S.cols()));
  std::vector<double> t0 = expand(opt.theta0, q, "theta0");
  const std::vector<double> lo = expand(opt.lower, q, "lower"), up = expand(opt.upper, q, "upper");
  std::function<std::pair<double, double>(const std::vector<double>&)> psi =
      [&](const std::vector<double>& t) {
        if (opt.stop_requested && opt.stop_requested()) throw KrigingFitStopped();
        const FitAt f = fit_at(S, Y, F, opt.correlation, t, opt.nugget, false, opt.threads);
        return std::make_pair(f.psi, f.condition);
      };
  if (opt.search == ThetaSearch::Fixed) {
    const auto [best, cond] = psi(t0);
    trace.push_back({t0, best, 1, cond});
    return {t0, best};
  }
  BoxMin bm{psi, lo, up, {}, {}, {}};
  auto [theta, best] = bm.run(t0);
  trace = bm.trace;
  if (opt.search != ThetaSearch::MultiStart) return {theta, best};
  // Further starts on a log-uniform lattice between the bounds.
  for (int s = 1; s <= opt.multistart_points; ++s) {
    std::vector<double> ts(q);
    for (int k = 0; k < q; ++k) {
      const double u = std::fmod((s * (0.6180339887498949 + 0.1 * k)) + 0.5 / q, 1.0);
      ts[k] = std::exp(std::log(lo[k]) + u * (std::log(up[k]) - std::log(lo[k])));
    }
    BoxMin more{psi, lo, up, {}, {}, {}};
    auto [tm, fm] = more.run(ts);
    trace.insert(trace.end(), more.trace.begin(), more.trace.end());
    if (fm < best) theta = tm, best = fm;
  }
  return {theta, best};
}

// R at θ is not positive definite: how close to singular it is (ratio of
// LDLᵀ pivots), and what to try.
[[noreturn]] void throw_not_positive_definite(const Eigen::MatrixXd& S, const KrigingOptions& opt,
                                              const std::vector<double>& theta) {
  const int m = static_cast<int>(S.rows()), n = static_cast<int>(S.cols());
  const Eigen::MatrixXd St = S.transpose();
  Eigen::MatrixXd R(m, m);
  const double mu = opt.nugget >= 0 ? opt.nugget : (10.0 + m) * kEps;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
      R(i, j) = i == j ? 1.0 + mu
                       : correlation_value(opt.correlation, theta, St.col(j).data(),
                                           St.col(i).data(), n, 1);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(R);
  const auto d = ldlt.vectorD().cwiseAbs();
  const double cond = d.maxCoeff() / std::max(d.minCoeff(), 1e-300);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", cond);
  throw Error(std::string("kriging: the correlation matrix is not positive definite for any "
                          "theta tried (condition estimate ") +
                  buf + ")",
              "near-duplicate sites are the usual cause: merge them (duplicates = merge with a "
              "larger merge tolerance) or add a nugget such as 1e-10; with a compactly "
              "supported correlation (linear, spline, cubic) try a larger theta0");
}

}  // namespace

KrigingModel KrigingModel::fit(const Eigen::MatrixXd& sites_in, const Eigen::MatrixXd& y_in,
                               const KrigingOptions& opt, KrigingFitSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  check_fit_inputs(sites_in, y_in);
  opt.validate(static_cast<int>(sites_in.cols()));
  KrigingModel M;
  M.regression_ = opt.regression;
  M.correlation_ = opt.correlation;
  M.nugget_ = opt.nugget;
  normalization(sites_in, M.site_mean_, M.site_std_);
  normalization(y_in, M.response_mean_, M.response_std_);
  Eigen::MatrixXd S = (sites_in.rowwise() - M.site_mean_.transpose()).array().rowwise() /
                      M.site_std_.transpose().array();
  Eigen::MatrixXd Y = (y_in.rowwise() - M.response_mean_.transpose()).array().rowwise() /
                      M.response_std_.transpose().array();
  const int merged = merge_duplicates(S, Y, opt);
  const Eigen::MatrixXd F = regression_matrix(opt.regression, S);
  check_trend(F);
  std::vector<ThetaTrial> trace;
  const std::vector<double> theta = search_theta(S, Y, F, opt, trace).first;
  FitAt fit = fit_at(S, Y, F, opt.correlation, theta, opt.nugget, true, opt.threads);
  if (!std::isfinite(fit.psi)) throw_not_positive_definite(S, opt, theta);
  M.theta_ = theta;
  M.sites_ = S;  // m × n, column per dimension (contiguous for prediction)
  M.beta_ = fit.beta;
  M.gamma_ = fit.gamma.transpose();
  M.sigma2_ = (M.response_std_.array().square() * fit.sigma2.array()).matrix();
  M.mse_ = std::make_shared<MseFactors>();
  std::call_once(M.mse_->once, [&] {
    M.mse_->L = std::move(fit.L);
    M.mse_->Ft = std::move(fit.Ft);
    M.mse_->G = std::move(fit.G);
  });
  if (summary) {
    summary->theta = theta;
    summary->psi = fit.psi;
    summary->evaluations = static_cast<int>(trace.size());
    summary->trace = std::move(trace);
    summary->merged_sites = merged;
    summary->condition = fit.condition;
    if (fit.condition > 1e12)
      summary->warnings.push_back(
          "the correlation matrix is nearly singular (condition estimate > 1e12): sites "
          "nearly coincide; predictions near them follow whichever response rounding "
          "favours. Merge them (duplicates = merge, merge_tolerance) or add a nugget");
    summary->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return M;
}

const KrigingModel::MseFactors& KrigingModel::mse_factors() const {
  std::call_once(mse_->once, [this] {
    const Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(sites(), 1);
    FitAt f = fit_at(sites_, Y, regression_matrix(regression_, sites_), correlation_, theta_,
                     nugget_, true);
    mse_->L = std::move(f.L);
    mse_->Ft = std::move(f.Ft);
    mse_->G = std::move(f.G);
  });
  return *mse_;
}

KrigingModel::Workspace KrigingModel::workspace() const {
  Workspace w;
  w.acc.resize(sites());
  w.r.resize(sites());
  w.f.resize(trend_terms());
  w.u.resize(responses());
  return w;
}

std::vector<double> KrigingModel::predict(std::span<const double> x) const {
  Workspace ws = workspace();
  std::vector<double> y(responses());
  predict(x, y, ws);
  return y;
}

std::vector<double> KrigingModel::mse(std::span<const double> x) const {
  const int n = dims(), m = sites();
  std::vector<double> xn(n), f(trend_terms());
  for (int k = 0; k < n; ++k) xn[k] = (x[k] - site_mean_[k]) / site_std_[k];
  regression_row(regression_, xn, f);
  const Eigen::MatrixXd St = sites_.transpose();
  Eigen::VectorXd r(m);
  for (int i = 0; i < m; ++i)
    r[i] = correlation_value(correlation_, theta_, xn.data(), St.col(i).data(), n, 1);
  const MseFactors& mf = mse_factors();
  const Eigen::VectorXd rt = mf.L.triangularView<Eigen::Lower>().solve(r);
  const Eigen::VectorXd u =
      mf.Ft.transpose() * rt - Eigen::Map<Eigen::VectorXd>(f.data(), f.size());
  const Eigen::VectorXd v = mf.G.transpose().triangularView<Eigen::Lower>().solve(u);
  const double common = 1.0 + v.squaredNorm() - rt.squaredNorm();
  std::vector<double> out(responses());
  for (int j = 0; j < responses(); ++j) out[j] = sigma2_[j] * common;
  return out;
}

std::vector<double> KrigingModel::gradient(std::span<const double> x) const {
  const int n = dims(), m = sites(), nu = responses();
  std::vector<double> xn(n);
  for (int k = 0; k < n; ++k) xn[k] = (x[k] - site_mean_[k]) / site_std_[k];
  Eigen::MatrixXd dr(m, n);  // ∂r_i/∂xn_k
  std::vector<double> phi(n), dphi(n);
  const double power = correlation_ == Correlation::GeneralExponential ? theta_[n] : 1.0;
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < n; ++k)
      phi[k] = factor(correlation_, theta_[k], power, xn[k] - sites_(i, k), &dphi[k]);
    for (int k = 0; k < n; ++k) {
      double prod = dphi[k];
      for (int l = 0; l < n; ++l)
        if (l != k) prod *= phi[l];
      dr(i, k) = prod;
    }
  }
  const Eigen::MatrixXd df = regression_jacobian(regression_, xn);              // p × n
  const Eigen::MatrixXd dy = beta_.transpose() * df + gamma_.transpose() * dr;  // ν × n, normalized
  std::vector<double> out(static_cast<std::size_t>(nu) * n);
  for (int j = 0; j < nu; ++j)
    for (int k = 0; k < n; ++k) out[j * n + k] = dy(j, k) * response_std_[j] / site_std_[k];
  return out;
}

std::size_t KrigingModel::prediction_memory_bytes() const {
  return sizeof(double) * (sites_.size() + gamma_.size() + beta_.size() + site_mean_.size() * 2 +
                           response_mean_.size() * 2 + theta_.size());
}

namespace {
constexpr const char* kFormat = "fieldguide-kriging";
constexpr int kVersion = 1;

std::vector<double> flat(const Eigen::MatrixXd& a) {  // row-major
  std::vector<double> v;
  v.reserve(a.size());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) v.push_back(a(i, j));
  return v;
}
}  // namespace

std::string KrigingModel::to_json() const {
  auto vec = [](const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  nlohmann::json j = {{"format", kFormat},
                      {"version", kVersion},
                      {"sites", sites()},
                      {"dims", dims()},
                      {"responses", responses()},
                      {"regression", regression_},
                      {"correlation", to_string(correlation_)},
                      {"nugget", nugget_},
                      {"theta", theta_},
                      {"site_mean", vec(site_mean_)},
                      {"site_std", vec(site_std_)},
                      {"response_mean", vec(response_mean_)},
                      {"response_std", vec(response_std_)},
                      {"sigma2", vec(sigma2_)},
                      {"normalized_sites", flat(sites_)},
                      {"beta", flat(beta_)},
                      {"gamma", flat(gamma_.transpose())},
                      {"input_names", input_names},
                      {"response_names", response_names}};
  return j.dump();
}

KrigingModel KrigingModel::from_json(const std::string& text, const std::string& source) {
  auto bad = [&](const std::string& what) -> Error {
    return Error(source + ": not a valid kriging model: " + what,
                 "the file may be truncated or corrupted; fit the model again");
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // syntax, or a number out of range
    throw bad(std::string("JSON error: ") + e.what());
  }
  try {
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw bad("format is not '" + std::string(kFormat) + "'");
    const int version = json_integer(j, "version", 0, 1 << 30);
    if (version != kVersion)
      throw bad("version " + std::to_string(version) + " (this build reads " +
                std::to_string(kVersion) + ")");
    KrigingModel M;
    const int m = json_integer(j, "sites", 2, 1 << 24), n = json_integer(j, "dims", 1, 64),
              nu = json_integer(j, "responses", 1, 1 << 16);
    M.regression_ = json_integer(j, "regression", 0, 2);
    if (M.regression_ < 0 || M.regression_ > 2) throw bad("regression degree");
    M.correlation_ = correlation_from_string(j.at("correlation").get<std::string>());
    M.nugget_ = j.at("nugget").get<double>();
    M.theta_ = j.at("theta").get<std::vector<double>>();
    if (static_cast<int>(M.theta_.size()) != theta_count(M.correlation_, n))
      throw bad("theta size");
    for (double t : M.theta_)
      if (!(t > 0) || !std::isfinite(t)) throw bad("theta must be positive and finite");
    const int p = regression_terms(M.regression_, n);
    auto vec = [&](const char* key, int size) {
      const auto v = j.at(key).get<std::vector<double>>();
      if (static_cast<int>(v.size()) != size) throw bad(std::string(key) + " has the wrong size");
      for (double x : v)
        if (!std::isfinite(x)) throw bad(std::string(key) + " has a non-finite value");
      return v;
    };
    auto mat = [&](const char* key, int rows, int cols) {
      const auto v = vec(key, rows * cols);
      Eigen::MatrixXd a(rows, cols);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) a(r, c) = v[r * cols + c];
      return a;
    };
    auto evec = [&](const char* key, int size) {
      const auto v = vec(key, size);
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), size));
    };
    M.site_mean_ = evec("site_mean", n);
    M.site_std_ = evec("site_std", n);
    M.response_mean_ = evec("response_mean", nu);
    M.response_std_ = evec("response_std", nu);
    M.sigma2_ = evec("sigma2", nu);
    if ((M.site_std_.array() <= 0).any() || (M.response_std_.array() <= 0).any())
      throw bad("standard deviations must be positive");
    M.sites_ = mat("normalized_sites", m, n);
    M.beta_ = mat("beta", p, nu);
    M.gamma_ = mat("gamma", nu, m).transpose();
    M.mse_ = std::make_shared<MseFactors>();
    if (j.contains("input_names")) {
      M.input_names = j.at("input_names").get<std::vector<std::string>>();
      M.response_names = j.at("response_names").get<std::vector<std::string>>();
      if ((!M.input_names.empty() && static_cast<int>(M.input_names.size()) != n) ||
          (!M.response_names.empty() && static_cast<int>(M.response_names.size()) != nu))
        throw bad("name lists have the wrong size");
    }
    return M;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw bad(e.what());
  }
}

}  // namespace fieldguide
