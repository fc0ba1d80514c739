// Checks shared by the settings of feedback laws (LawRecipe and
// LawSelectionOptions), so both refuse the same values with the same words.
// Each throws Error beginning with `what`, e.g. "law recipe: regression".
#pragma once

#include <string>
#include <vector>

#include "fieldguide/guidance/law_recipe.hpp"

namespace fieldguide::detail {

/// A kriging trend degree: 0, 1 or 2.
void check_trend_degree(int degree, const std::string& what);
/// A published θ̂: every value positive and finite.
void check_published_theta(const std::vector<double>& theta, const std::string& what);
/// A validation flight's relative state jump: in [0, 1).
void check_validation_jump(double jump, const std::string& what);
/// A switch-time law's responses: none (then t_go) or "t_go" alone; the
/// controls come from its arcs.
void check_form_responses(LawForm form, const std::vector<std::string>& responses,
                          const std::string& what);

}  // namespace fieldguide::detail
