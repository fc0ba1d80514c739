#include "fieldguide/numerics/root_finding.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

const char* to_string(RootStatus s) {
  switch (s) {
    case RootStatus::Converged: return "converged";
    case RootStatus::StepTooSmall: return "step_too_small";
    case RootStatus::IterationLimit: return "iteration_limit";
    case RootStatus::EvaluationFailed: return "evaluation_failed";
  }
  return "unknown";
}

void RootOptions::validate() const {
  if (!(tolerance > 0)) throw Error("root options: tolerance must be > 0");
  if (!(step_tolerance >= 0)) throw Error("root options: step_tolerance must be >= 0");
  if (max_iterations < 1) throw Error("root options: max_iterations must be >= 1");
  if (!(initial_damping > 0)) throw Error("root options: initial_damping must be > 0");
  if (!(difference_step > 0 && difference_step < 1))
    throw Error("root options: difference_step must be in (0, 1)");
}

namespace {

double max_abs(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

}  // namespace

namespace {

// Levenberg–Marquardt with Marquardt's diagonal scaling and Nielsen's damping
// update, on the residual F(z) (m ≥ n equations).
class LevenbergMarquardt {
 public:
  LevenbergMarquardt(const ResidualFunction& f, const std::vector<double>& z0, int m,
                     const RootOptions& opt, const JacobianFunction& jacobian)
      : f_(f),
        opt_(opt),
        jacobian_(jacobian),
        n_(static_cast<int>(z0.size())),
        m_(m),
        z_(Eigen::Map<const Eigen::VectorXd>(z0.data(), n_)),
        r_(m),
        r_trial_(m),
        r_plus_(m),
        r_minus_(m),
        J_(m, n_),
        A_(n_, n_),
        g_(n_),
        d_(n_) {}

  RootSummary solve() {
    if (!eval(z_, r_)) {
      r_.setConstant(std::numeric_limits<double>::quiet_NaN());
      return finish(RootStatus::EvaluationFailed,
                    "the residual cannot be evaluated at the starting point; start from a "
                    "better guess (e.g. costates from collocation)");
    }
    if (max_abs(r_) <= opt_.tolerance) return finish(RootStatus::Converged, "");
    double cost = 0.5 * r_.squaredNorm();
    bool need_jacobian = true;
    for (s_.iterations = 0; s_.iterations < opt_.max_iterations;) {
      if (need_jacobian) {
        if (!jacobian_at_z())
          return finish(RootStatus::StepTooSmall,
                        "the Jacobian cannot be evaluated near the current point; the residual "
                        "is undefined close by (try another guess)");
        ++s_.iterations;
        linearize();
        need_jacobian = false;
      }
      Eigen::MatrixXd M = A_;
      M.diagonal() += mu_ * d_;
      const Eigen::VectorXd h = M.ldlt().solve(-g_);
      if (!h.allFinite() || h.norm() <= opt_.step_tolerance * (z_.norm() + opt_.step_tolerance))
        return finish(RootStatus::StepTooSmall,
                      "the step became negligible at max |F| = " + std::to_string(max_abs(r_)) +
                          ": a local minimum of the residual that is not a root; try another "
                          "guess (or multiple shooting)");
      const Eigen::VectorXd z_trial = z_ + h;
      const bool ok = eval(z_trial, r_trial_);
      const double predicted = 0.5 * h.dot(mu_ * d_.cwiseProduct(h) - g_);
      const double trial_cost = ok ? 0.5 * r_trial_.squaredNorm() : 0.0;
      const double rho = ok && predicted > 0 ? (cost - trial_cost) / predicted : -1.0;
      if (rho > 0) {
        z_ = z_trial;
        r_ = r_trial_;
        cost = trial_cost;
        mu_ *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
        growth_ = 2.0;
        need_jacobian = true;
        if (opt_.on_iteration) opt_.on_iteration(s_.iterations, max_abs(r_));
        if (max_abs(r_) <= opt_.tolerance) return finish(RootStatus::Converged, "");
      } else if (!raise_damping()) {
        return finish(RootStatus::StepTooSmall,
                      "no step reduces the residual (max |F| = " + std::to_string(max_abs(r_)) +
                          "); try another guess");
      }
    }
    return finish(RootStatus::IterationLimit,
                  "iteration limit reached at max |F| = " + std::to_string(max_abs(r_)) +
                      "; raise max_iterations or start closer");
  }

 private:
  bool eval(const Eigen::VectorXd& at, Eigen::VectorXd& out) {
    ++s_.evaluations;
    if (!f_(std::span<const double>(at.data(), n_), std::span<double>(out.data(), m_)))
      return false;
    return out.allFinite();
  }
  RootSummary finish(RootStatus status, std::string message) {
    s_.status = status;
    s_.z.assign(z_.data(), z_.data() + n_);
    s_.residual.assign(r_.data(), r_.data() + m_);
    s_.residual_norm = max_abs(r_);
    s_.message = std::move(message);
    return s_;
  }
  // J at z: the caller's, else central differences (one-sided where one side
  // cannot be evaluated).
  bool jacobian_at_z() {
    if (jacobian_) {
      std::vector<double> rows(static_cast<std::size_t>(m_) * n_);
      if (!jacobian_(std::span<const double>(z_.data(), n_), rows)) return false;
      J_ = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(rows.data(), m_, n_);
      return J_.allFinite();
    }
    for (int j = 0; j < n_; ++j) {
      const double h = opt_.difference_step * std::max(1.0, std::abs(z_[j]));
      Eigen::VectorXd zp = z_, zm = z_;
      zp[j] += h;
      zm[j] -= h;
      const bool okp = eval(zp, r_plus_), okm = eval(zm, r_minus_);
      if (okp && okm)
        J_.col(j) = (r_plus_ - r_minus_) / (2 * h);
      else if (okp)
        J_.col(j) = (r_plus_ - r_) / h;
      else if (okm)
        J_.col(j) = (r_ - r_minus_) / h;
      else
        return false;
    }
    return true;
  }
  // The normal equations at z; Marquardt's scaling makes the damping
  // invariant to the units of each unknown.
  void linearize() {
    A_ = J_.transpose() * J_;
    g_ = J_.transpose() * r_;
    d_ = A_.diagonal().cwiseMax(1e-12 * std::max(1.0, A_.diagonal().maxCoeff()));
    if (mu_ < 0) mu_ = opt_.initial_damping * d_.maxCoeff();
  }
  // A rejected step: more damping, faster each time; false when it overflows.
  bool raise_damping() {
    mu_ *= growth_;
    growth_ *= 2.0;
    return std::isfinite(mu_) && mu_ <= 1e300;
  }

  const ResidualFunction& f_;
  const RootOptions& opt_;
  const JacobianFunction& jacobian_;
  int n_, m_;
  RootSummary s_;
  Eigen::VectorXd z_, r_, r_trial_, r_plus_, r_minus_;
  Eigen::MatrixXd J_, A_;
  Eigen::VectorXd g_, d_;
  double mu_ = -1.0, growth_ = 2.0;
};

}  // namespace

RootSummary solve_nonlinear(const ResidualFunction& f, std::vector<double> z0, int m,
                            const RootOptions& opt, const JacobianFunction& jacobian) {
  opt.validate();
  const int n = static_cast<int>(z0.size());
  if (n == 0) throw Error("solve_nonlinear: no unknowns");
  if (m < n)
    throw Error("solve_nonlinear: " + std::to_string(m) + " equations for " + std::to_string(n) +
                    " unknowns",
                "an underdetermined system has no isolated root; add conditions or fix unknowns");
  return LevenbergMarquardt(f, z0, m, opt, jacobian).solve();
}

}  // namespace fieldguide
