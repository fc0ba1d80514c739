// A sparse nonlinear program in the form interior-point solvers take:
//   min f(x)  s.t.  g_l ≤ g(x) ≤ g_u,  x_l ≤ x ≤ x_u,
// with a fixed sparsity pattern for the constraint Jacobian and for the lower
// triangle of the Hessian of the Lagrangian σ f + Σ λ_i g_i.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace fieldguide {

/// The interface a transcription implements for solve_with_ipopt. Pointers
/// have num_variables() / num_constraints() / pattern-length entries.
class SparseNlp {
 public:
  virtual ~SparseNlp() = default;
  virtual int num_variables() const = 0;    ///< n = length of x
  virtual int num_constraints() const = 0;  ///< m = length of g
  /// Variable and constraint bounds (±1e19 or ±∞ for none; equal for an equality).
  virtual void bounds(std::vector<double>& x_l, std::vector<double>& x_u, std::vector<double>& g_l,
                      std::vector<double>& g_u) const = 0;
  virtual std::vector<double> starting_point() const = 0;  ///< x0, n values
  /// Optional scaling (1 = none); the solver uses them when asked for user
  /// scaling, and the variables' also under automatic scaling.
  virtual std::vector<double> variable_scaling() const { return {}; }
  virtual std::vector<double> constraint_scaling() const { return {}; }
  /// Row factors automatic scaling takes instead of its largest-derivative
  /// rule, one per row; 0 (or an empty vector) leaves a row to the rule.
  virtual std::vector<double> automatic_row_scaling() const { return {}; }

  /// Return false when the value is not finite (the solver then backtracks).
  virtual bool objective(const double* x, double& f) = 0;
  virtual bool gradient(const double* x, double* grad) = 0;  ///< ∇f, n values
  virtual bool constraints(const double* x, double* g) = 0;  ///< g(x), m values
  /// Structural nonzeros (row, column) of ∂g/∂x, fixed for the whole solve.
  virtual void jacobian_pattern(std::vector<int>& rows, std::vector<int>& cols) const = 0;
  /// ∂g/∂x at x, in jacobian_pattern's order.
  virtual bool jacobian(const double* x, double* values) = 0;
  /// Lower triangle (row ≥ col).
  virtual void hessian_pattern(std::vector<int>& rows, std::vector<int>& cols) const = 0;
  /// ∇²(σ f + Σ λ_i g_i) at x, in hessian_pattern's order.
  virtual bool hessian(const double* x, double sigma, const double* lambda, double* values) = 0;
};

/// IPOPT's outcome in five classes (Acceptable: the looser acceptable_tol met).
enum class NlpStatus { Converged, Acceptable, Infeasible, IterationLimit, Failed };
/// "converged", "acceptable", "infeasible", "iteration limit", "failed".
std::string to_string(NlpStatus s);

/// How the NLP is scaled before IPOPT iterates.
enum class NlpScaling {
  GradientBased,  ///< IPOPT's own: rows and objective by their gradients at the start
  User,           ///< the NLP's variable_scaling() and constraint_scaling()
  /// IPOPT's gradient-based scaling when the NLP is already of order one
  /// (NlpOptions::order_one_width and order_one_derivative); otherwise it is
  /// rescaled: variables by variable_scaling(), rows by automatic_row_scaling()
  /// where given, every other row and the objective divided by its largest
  /// derivative with respect to the scaled variables at the start, when
  /// above 1. The rescaled problem is what IPOPT solves, so
  /// constraint_tolerance applies to its rows: a problem in SI units then
  /// converges like its nondimensional form. NlpSummary::scaling says which
  /// was done. The default.
  Automatic,
  None,  ///< no scaling
};
/// "gradient-based", "user", "automatic", "none".
const char* to_string(NlpScaling scaling);
/// Inverse of to_string; throws Error naming the choices.
NlpScaling nlp_scaling_from_string(const std::string& text);

/// IPOPT settings, passed as the IPOPT options of the same names.
struct NlpOptions {
  double tolerance = 1e-8;             ///< IPOPT tol
  double acceptable_tolerance = 1e-6;  ///< IPOPT acceptable_tol
  double constraint_tolerance = 1e-8;  ///< IPOPT constr_viol_tol
  int max_iterations = 1000;
  bool exact_hessian = true;  ///< false: IPOPT's limited-memory quasi-Newton
  NlpScaling scaling = NlpScaling::Automatic;
  /// Automatic scaling leaves an NLP to IPOPT's gradient-based scaling when
  /// every variable's scale (variable_scaling(): collocation gives 1/width
  /// of its finite bounds, 1 where unbounded) is within [1/w, w] for this w, and every
  /// derivative of the objective and of the rows the NLP does not scale
  /// itself, with respect to the variables scaled by their widths, is at
  /// most order_one_derivative at the start. Why not rescale every problem:
  /// on problems already in units of order one (Ghosh's (2013) problems, the
  /// classic suite) rescaling changed which local optimum some solves
  /// reach (docs/benchmarks.md); a problem in SI units has positions of 1e5
  /// and more. The derivative limit is wider than the width's because a row
  /// such as a dynamic pressure grows with the square of its variables.
  double order_one_width = 1e3;
  double order_one_derivative = 1e4;
  std::string linear_solver = "mumps";
  int print_level = 0;  ///< IPOPT's 0..12
  double max_cpu_seconds = 1e6;
  /// Polled once per IPOPT iteration on the solving thread; returning true
  /// stops the solve there (status Failed, "stopped by the caller"). How an
  /// interactive host honours Ctrl-C (the Python module); empty: never.
  std::function<bool()> stop_requested;
  /// Throws Error naming the bad option.
  void validate() const;
};

/// What IPOPT did (Ceres' Summary in spirit).
struct NlpSummary {
  NlpStatus status = NlpStatus::Failed;
  std::string message;  ///< IPOPT's return status in words
  int iterations = 0;
  double objective = 0.0;
  double constraint_violation = 0.0;  ///< unscaled, max norm
  double dual_infeasibility = 0.0;    ///< unscaled, max norm
  /// The scaling IPOPT ran with: as asked, except that Automatic on an NLP
  /// already of order one runs as GradientBased (as it does when the start
  /// cannot be evaluated: IPOPT then reports the failure).
  NlpScaling scaling = NlpScaling::GradientBased;
  std::vector<double> x, lambda;  ///< primal solution, constraint multipliers
  bool ok() const { return status == NlpStatus::Converged || status == NlpStatus::Acceptable; }
};

/// Solves with IPOPT. A numerical outcome (infeasible, iteration limit, a
/// failure inside IPOPT) is returned in the summary, never thrown; bad options throw Error.
NlpSummary solve_with_ipopt(SparseNlp& nlp, const NlpOptions& options);

}  // namespace fieldguide
