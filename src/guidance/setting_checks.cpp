#include "setting_checks.hpp"

#include <cmath>

#include "fieldguide/core/error.hpp"

namespace fieldguide::detail {

void check_trend_degree(int degree, const std::string& what) {
  if (degree < 0 || degree > 2)
    throw Error(what + " must be 0, 1 or 2, not " + std::to_string(degree));
}

void check_published_theta(const std::vector<double>& theta, const std::string& what) {
  for (double t : theta)
    if (!(std::isfinite(t) && t > 0.0))
      throw Error(what + " value must be positive and finite, not " + std::to_string(t));
}

void check_validation_jump(double jump, const std::string& what) {
  if (!(jump >= 0.0 && jump < 1.0))
    throw Error(what + " must be in [0, 1), not " + std::to_string(jump));
}

void check_form_responses(LawForm form, const std::vector<std::string>& responses,
                          const std::string& what) {
  if (form != LawForm::SwitchTimes) return;
  if (!(responses.empty() || (responses.size() == 1 && responses[0] == "t_go")))
    throw Error(what + ": a switch-time law predicts the time to each switch and t_go, not '" +
                    responses.front() + "'",
                "leave the responses empty, or use the kriging form");
}

}  // namespace fieldguide::detail
