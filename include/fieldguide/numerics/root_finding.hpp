// Nonlinear equations F(z) = 0 (square or overdetermined, least squares) by
// Levenberg–Marquardt with Marquardt's diagonal scaling and Nielsen's damping
// update (Madsen, Nielsen & Tingleff, "Methods for non-linear least squares
// problems", 2004, §3.2).
//
// Why LM and not plain Newton: shooting residuals are violently nonlinear in
// the unknown costates, and a residual that cannot be evaluated at all (the
// trajectory blew up) must shrink the step instead of ending the solve. LM
// treats such a trial point as an infinitely bad step and raises the damping.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace fieldguide {

/// Residual callback: fills r (length m) at z; returns false when the
/// residual cannot be evaluated at z (integration failure, NaN).
using ResidualFunction = std::function<bool(std::span<const double> z, std::span<double> r)>;
/// Optional Jacobian callback: fills the m × n matrix J row-major; false = failure.
using JacobianFunction = std::function<bool(std::span<const double> z, std::span<double> J)>;

/// Settings of the Levenberg–Marquardt root finder (defaults documented per field).
struct RootOptions {
  double tolerance = 1e-10;       ///< stop when max |F_i| ≤ tolerance
  double step_tolerance = 1e-15;  ///< stop when ‖Δz‖ ≤ step_tolerance (‖z‖ + step_tolerance)
  int max_iterations = 200;       ///< Jacobian evaluations
  double initial_damping = 1e-3;  ///< τ: μ₀ = τ · max diag(JᵀJ)
  /// Finite-difference step relative to max(1, |z_j|) when no Jacobian is
  /// given; central differences (2n evaluations per Jacobian).
  double difference_step = 1e-6;
  /// Called after each accepted step with (iteration, max |F|).
  std::function<void(int, double)> on_iteration;
  void validate() const;  ///< throws Error naming the bad field
};

/// How a root search ended.
enum class RootStatus {
  Converged,        ///< max |F| ≤ tolerance
  StepTooSmall,     ///< no progress possible: a local minimum of ‖F‖ that is not a root
  IterationLimit,   ///< max_iterations reached
  EvaluationFailed  ///< F could not be evaluated at the starting point
};
/// The status in words, for messages and JSON.
const char* to_string(RootStatus s);

/// The root found (or the best point), the residual norm, iterations and status.
struct RootSummary {
  RootStatus status = RootStatus::IterationLimit;
  std::vector<double> z;         ///< best point found
  std::vector<double> residual;  ///< F at z
  double residual_norm = 0.0;    ///< max |F_i| at z
  int iterations = 0;
  long evaluations = 0;  ///< residual evaluations, including finite differences
  std::string message;   ///< what happened and, on failure, what to try
  bool ok() const { return status == RootStatus::Converged; }
};

/// Solves F(z) = 0 for F with m ≥ n components, from z0. Throws Error only for
/// bad options or sizes; numerical outcomes are in the summary.
RootSummary solve_nonlinear(const ResidualFunction& f, std::vector<double> z0, int m,
                            const RootOptions& options = {}, const JacobianFunction& jacobian = {});

}  // namespace fieldguide
