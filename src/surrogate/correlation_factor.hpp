// Internal: one factor φ(θ, d) of the product correlation models, shared by
// the fit (kriging.cpp) and the predictor (kriging_predict.cpp), whose
// arithmetic the exported C law repeats operation for operation.
#pragma once

#include <algorithm>
#include <cmath>

#include "fieldguide/surrogate/kriging.hpp"

namespace fieldguide::detail {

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

}  // namespace fieldguide::detail
