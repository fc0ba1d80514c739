#include "fieldguide/optimize/difference_nlp.hpp"

#include <algorithm>
#include <cmath>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

DifferenceNlp::DifferenceNlp(Values values, DifferenceNlpSetup setup)
    : values_(std::move(values)), setup_(std::move(setup)) {
  const std::size_t n = setup_.start.size(), m = setup_.constraint_lower.size();
  if (setup_.lower.size() != n || setup_.upper.size() != n || setup_.step.size() != n ||
      setup_.constraint_upper.size() != m)
    throw Error(
        "difference NLP: the bounds, steps and start must have one value per variable, "
        "and the constraint bounds one per constraint");
  for (double h : setup_.step)
    if (!(h > 0.0)) throw Error("difference NLP: every difference step must be positive");
}

std::vector<double> DifferenceNlp::evaluate(const std::vector<double>& x) {
  ++evaluations_;
  return values_(x);
}

void DifferenceNlp::bounds(std::vector<double>& xl, std::vector<double>& xu,
                           std::vector<double>& gl, std::vector<double>& gu) const {
  xl = setup_.lower;
  xu = setup_.upper;
  gl = setup_.constraint_lower;
  gu = setup_.constraint_upper;
}

bool DifferenceNlp::objective(const double* x, double& f) {
  f = values_at(x)[0];
  return std::isfinite(f);
}

bool DifferenceNlp::constraints(const double* x, double* g) {
  const std::vector<double>& v = values_at(x);
  std::copy(v.begin() + 1, v.end(), g);
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

bool DifferenceNlp::gradient(const double* x, double* grad) {
  const Derivatives& d = derivatives_at(x);
  for (int k = 0; k < num_variables(); ++k) grad[k] = d.columns[k][0];
  return d.finite;
}

void DifferenceNlp::jacobian_pattern(std::vector<int>& rows, std::vector<int>& cols) const {
  for (int i = 0; i < num_constraints(); ++i)
    for (int k = 0; k < num_variables(); ++k) rows.push_back(i), cols.push_back(k);
}

bool DifferenceNlp::jacobian(const double* x, double* values) {
  const Derivatives& d = derivatives_at(x);
  for (int i = 0; i < num_constraints(); ++i)
    for (int k = 0; k < num_variables(); ++k) *values++ = d.columns[k][i + 1];
  return d.finite;
}

const std::vector<double>& DifferenceNlp::values_at(const double* x) {
  std::vector<double> key(x, x + num_variables());
  auto it = cache_.find(key);
  if (it == cache_.end()) it = cache_.emplace(key, evaluate(key)).first;
  return it->second;
}

const DifferenceNlp::Derivatives& DifferenceNlp::derivatives_at(const double* x) {
  std::vector<double> key(x, x + num_variables());
  if (key == derivatives_point_) return derivatives_;
  derivatives_ = {};
  for (int k = 0; k < num_variables(); ++k) {
    const double h = setup_.step[k];
    const double up = std::min(h, setup_.upper[k] - key[k]);
    const double down = std::min(h, key[k] - setup_.lower[k]);
    std::vector<double> plus = key, minus = key;
    plus[k] += up;
    minus[k] -= down;
    const std::vector<double> a = evaluate(plus), b = evaluate(minus);
    std::vector<double> col(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      // A variable fixed by its bounds moves nothing.
      col[i] = up + down > 0.0 ? (a[i] - b[i]) / (up + down) : 0.0;
      derivatives_.finite = derivatives_.finite && std::isfinite(col[i]);
    }
    derivatives_.columns.push_back(std::move(col));
  }
  derivatives_point_ = key;
  if (cache_.size() > 64) cache_.clear();  // only the latest few points are asked again
  return derivatives_;
}

}  // namespace fieldguide
