#include "fieldguide/guidance/law_recipe.hpp"

#include "fieldguide/core/error.hpp"
#include "setting_checks.hpp"

namespace fieldguide {

void LawRecipe::validate() const {
  detail::check_trend_degree(regression, "law recipe: regression");
  detail::check_validation_jump(validation_jump, "law recipe: validation_jump");
  detail::check_published_theta(published_theta, "law recipe: every published_theta");
  detail::check_form_responses(form, responses, "law recipe: responses");
}

const char* to_string(LawForm form) {
  switch (form) {
    case LawForm::Kriging: return "kriging";
    case LawForm::SwitchTimes: return "switch-times";
  }
  return "?";
}

LawForm law_form_from_string(const std::string& text) {
  for (LawForm f : {LawForm::Kriging, LawForm::SwitchTimes})
    if (text == to_string(f)) return f;
  throw Error("unknown law form '" + text + "'", "use kriging or switch-times");
}

}  // namespace fieldguide
