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

RootSummary solve_nonlinear(const ResidualFunction& f, std::vector<double> z0, int m,
                            const RootOptions& opt, const JacobianFunction& jacobian) {
  opt.validate();
  const int n = static_cast<int>(z0.size());
  if (n == 0) throw Error("solve_nonlinear: no unknowns");
  if (m < n)
    throw Error("solve_nonlinear: " + std::to_string(m) + " equations for " + std::to_string(n) +
                    " unknowns",
                "an underdetermined system has no isolated root; add conditions or fix unknowns");

  RootSummary s;
  Eigen::VectorXd z = Eigen::Map<const Eigen::VectorXd>(z0.data(), n);
  Eigen::VectorXd r(m), r_trial(m), r_plus(m), r_minus(m);
  auto eval = [&](const Eigen::VectorXd& at, Eigen::VectorXd& out) {
    ++s.evaluations;
    if (!f(std::span<const double>(at.data(), n), std::span<double>(out.data(), m))) return false;
    return out.allFinite();
  };
  auto finish = [&](RootStatus st, std::string msg) {
    s.status = st;
    s.z.assign(z.data(), z.data() + n);
    s.residual.assign(r.data(), r.data() + m);
    s.residual_norm = max_abs(r);
    s.message = std::move(msg);
    return s;
  };
  if (!eval(z, r)) {
    r.setConstant(std::numeric_limits<double>::quiet_NaN());
    return finish(RootStatus::EvaluationFailed,
                  "the residual cannot be evaluated at the starting point; start from a "
                  "better guess (e.g. costates from collocation)");
  }
  if (max_abs(r) <= opt.tolerance) return finish(RootStatus::Converged, "");

  Eigen::MatrixXd J(m, n);
  auto eval_jacobian = [&]() {
    if (jacobian) {
      std::vector<double> rows(static_cast<std::size_t>(m) * n);
      if (!jacobian(std::span<const double>(z.data(), n), rows)) return false;
      J = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(rows.data(), m, n);
      return J.allFinite();
    }
    for (int j = 0; j < n; ++j) {
      const double h = opt.difference_step * std::max(1.0, std::abs(z[j]));
      Eigen::VectorXd zp = z, zm = z;
      zp[j] += h;
      zm[j] -= h;
      const bool okp = eval(zp, r_plus), okm = eval(zm, r_minus);
      if (okp && okm) {
        J.col(j) = (r_plus - r_minus) / (2 * h);
      } else if (okp) {
        J.col(j) = (r_plus - r) / h;
      } else if (okm) {
        J.col(j) = (r - r_minus) / h;
      } else {
        return false;
      }
    }
    return true;
  };

  double cost = 0.5 * r.squaredNorm();
  double mu = -1.0, growth = 2.0;
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd g(n), d(n);
  bool need_jacobian = true;
  for (s.iterations = 0; s.iterations < opt.max_iterations;) {
    if (need_jacobian) {
      if (!eval_jacobian())
        return finish(RootStatus::StepTooSmall,
                      "the Jacobian cannot be evaluated near the current point; the residual is "
                      "undefined close by (try another guess)");
      ++s.iterations;
      A = J.transpose() * J;
      g = J.transpose() * r;
      // Marquardt's scaling makes the damping invariant to the units of each unknown.
      d = A.diagonal().cwiseMax(1e-12 * std::max(1.0, A.diagonal().maxCoeff()));
      if (mu < 0) mu = opt.initial_damping * d.maxCoeff();
      need_jacobian = false;
    }
    Eigen::MatrixXd M = A;
    M.diagonal() += mu * d;
    const Eigen::VectorXd h = M.ldlt().solve(-g);
    if (!h.allFinite() || h.norm() <= opt.step_tolerance * (z.norm() + opt.step_tolerance))
      return finish(RootStatus::StepTooSmall,
                    "the step became negligible at max |F| = " + std::to_string(max_abs(r)) +
                        ": a local minimum of the residual that is not a root; try another guess "
                        "(or multiple shooting)");
    const Eigen::VectorXd z_trial = z + h;
    const bool ok = eval(z_trial, r_trial);
    const double predicted = 0.5 * h.dot(mu * d.cwiseProduct(h) - g);
    const double trial_cost = ok ? 0.5 * r_trial.squaredNorm() : 0.0;
    const double rho = ok && predicted > 0 ? (cost - trial_cost) / predicted : -1.0;
    if (rho > 0) {
      z = z_trial;
      r = r_trial;
      cost = trial_cost;
      mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      growth = 2.0;
      need_jacobian = true;
      if (opt.on_iteration) opt.on_iteration(s.iterations, max_abs(r));
      if (max_abs(r) <= opt.tolerance) return finish(RootStatus::Converged, "");
    } else {
      mu *= growth;
      growth *= 2.0;
      if (!std::isfinite(mu) || mu > 1e300)
        return finish(RootStatus::StepTooSmall,
                      "no step reduces the residual (max |F| = " + std::to_string(max_abs(r)) +
                          "); try another guess");
    }
  }
  return finish(RootStatus::IterationLimit,
                "iteration limit reached at max |F| = " + std::to_string(max_abs(r)) +
                    "; raise max_iterations or start closer");
}

}  // namespace fieldguide
