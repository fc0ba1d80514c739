// An NLP whose objective and constraints all come from one black-box
// function of the variables, v(x) = [f, g_1, ..., g_m] (typically a flight
// of a trajectory), with first derivatives by central differences and a
// quasi-Newton Hessian: for small parameterizations (a swarm's decision, a
// bang-bang program's arc durations) where every value costs one
// integration and exact derivatives are not at hand.
#pragma once

#include <functional>
#include <map>
#include <vector>

#include "fieldguide/optimize/nlp.hpp"

namespace fieldguide {

/// The variables' bounds and start, the constraints' bounds and the
/// difference steps of a DifferenceNlp.
struct DifferenceNlpSetup {
  std::vector<double> start;                               ///< x0, n values
  std::vector<double> lower, upper;                        ///< bounds on x (±1e19: none)
  std::vector<double> constraint_lower, constraint_upper;  ///< on g, m values each
  /// Central-difference step per variable; shortened to one side where x is
  /// closer than a step to a bound, so no difference is taken outside them.
  std::vector<double> step;
};

/// v(x) evaluated once per distinct x (the latest few are kept: IPOPT asks
/// the objective and the constraints at the same point), and its dense
/// Jacobian from 2n more evaluations per point. A non-finite value reports
/// the point as not evaluable, which IPOPT answers with a shorter step.
/// Use with NlpOptions::exact_hessian = false. Not thread-safe (one solve at
/// a time).
class DifferenceNlp final : public SparseNlp {
 public:
  using Values = std::function<std::vector<double>(const std::vector<double>&)>;
  DifferenceNlp(Values values, DifferenceNlpSetup setup);
  long evaluations() const { return evaluations_; }  ///< calls of v so far
  /// v(x), counted but not cached.
  std::vector<double> evaluate(const std::vector<double>& x);

  int num_variables() const override { return static_cast<int>(setup_.start.size()); }
  int num_constraints() const override { return static_cast<int>(setup_.constraint_lower.size()); }
  void bounds(std::vector<double>& xl, std::vector<double>& xu, std::vector<double>& gl,
              std::vector<double>& gu) const override;
  std::vector<double> starting_point() const override { return setup_.start; }
  bool objective(const double* x, double& f) override;
  bool constraints(const double* x, double* g) override;
  bool gradient(const double* x, double* grad) override;
  void jacobian_pattern(std::vector<int>& rows, std::vector<int>& cols) const override;
  bool jacobian(const double* x, double* values) override;
  void hessian_pattern(std::vector<int>&, std::vector<int>&) const override {}
  bool hessian(const double*, double, const double*, double*) override { return false; }

 private:
  struct Derivatives {
    std::vector<std::vector<double>> columns;  // per variable, ∂v/∂x_k
    bool finite = true;
  };
  const std::vector<double>& values_at(const double* x);
  const Derivatives& derivatives_at(const double* x);

  Values values_;
  DifferenceNlpSetup setup_;
  long evaluations_ = 0;
  std::map<std::vector<double>, std::vector<double>> cache_;
  std::vector<double> derivatives_point_;
  Derivatives derivatives_;
};

}  // namespace fieldguide
