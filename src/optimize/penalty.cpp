#include "fieldguide/optimize/penalty.hpp"

#include <cmath>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

void PenaltyOptions::validate() const {
  for (int i = 0; i < 4; ++i)
    if (!(stages[i] > 0) || (i > 0 && !(stages[i] > stages[i - 1])))
      throw Error("penalty stages must be positive and strictly increasing (υ1 < υ2 < υ3 < υ4)");
}

double multistage_penalty(std::span<const double> violations, int iteration,
                          const PenaltyOptions& options) {
  double sum = 0.0;
  for (double q : violations) {
    if (std::isnan(q)) q = 1e3;  // an undefined constraint value counts as badly violated
    if (!(q > 0.0)) continue;    // satisfied constraints contribute nothing
    double theta;
    if (q < 0.001)
      theta = options.stages[0];
    else if (q <= 0.1)
      theta = options.stages[1];
    else if (q <= 1.0)
      theta = options.stages[2];
    else
      theta = options.stages[3];
    sum += theta * (q < 1.0 ? q : q * q);
  }
  return std::sqrt(static_cast<double>(iteration < 1 ? 1 : iteration)) * sum;
}

void constraint_violations(std::span<const double> inequalities, std::span<const double> equalities,
                           std::span<double> out) {
  std::size_t k = 0;
  // NaN passes through (as for the equalities), so multistage_penalty counts
  // it as badly violated; `g > 0` alone would call it met.
  for (double g : inequalities) out[k++] = std::isnan(g) || g > 0.0 ? g : 0.0;
  for (double h : equalities) out[k++] = std::abs(h);
}

}  // namespace fieldguide
