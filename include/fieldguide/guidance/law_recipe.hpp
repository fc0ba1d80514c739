// The feedback law a problem's source recommends for it: what the law reads
// and predicts, the kriging model's correlation and trend degree, the θ̂ the
// source published, and how hard its validation flights are disturbed.
//
// A recipe is typed data kept beside a problem, not inside it: ProblemInfo
// holds the problem only, and the law's settings belong to the layer that
// uses them. The problems library gives Ghosh's (2013) recipes
// (`seed::law_recipe`), a registry entry carries one for every command
// (`app::RegisteredProblem::law`), and a user passes one to
// `law_options` / `selection_options`. A default-constructed recipe is a
// complete one: every state in, every control (and t_go) out, a Gaussian
// model of degree 0, θ by maximum likelihood.
#pragma once

#include <string>
#include <vector>

#include "fieldguide/surrogate/kriging.hpp"

namespace fieldguide {

/// What a feedback law predicts and how it sets the controls.
enum class LawForm {
  /// Kriging of the responses themselves (controls, switching functions,
  /// t_go), one model over the whole field: Ghosh's (2013) law.
  Kriging,
  /// For bang-bang controls: the field's extremals are read as arcs of
  /// saturated controls (transcribe/bang_bang_arcs.hpp), their switch times
  /// solved exactly, and a kriging model per arc predicts the time left to
  /// that arc's end; the flight holds the arc's controls until it reaches
  /// zero, then moves to the next arc. Every extremal must switch the same
  /// controls in the same order. Beyond Ghosh 2013.
  SwitchTimes,
};
/// "kriging", "switch-times"; law_form_from_string throws Error naming both.
const char* to_string(LawForm form);
LawForm law_form_from_string(const std::string& text);

/// A problem's recommended feedback law (see the file comment).
struct LawRecipe {
  /// State names (and "t") the law reads; empty: every state, and "t" when
  /// the problem is not autonomous.
  std::vector<std::string> inputs;
  /// Control names, "switching_<control>" and "t_go"; empty: every control,
  /// and "t_go" when the final time is free.
  std::vector<std::string> responses;
  LawForm form = LawForm::Kriging;
  Correlation correlation = Correlation::Gaussian;
  int regression = 0;  ///< the trend's polynomial degree d (0, 1 or 2)
  /// θ̂ as the source published it, one value per kriging dimension; empty:
  /// none (θ is always fitted by maximum likelihood).
  std::vector<double> published_theta;
  /// Relative jump of every state, at half the flight, of the disturbed
  /// validation flights that choose a law's model in closed loop; 0:
  /// undisturbed flights only. A few per cent is a plausible navigation
  /// error for some problems and an absurd one for others (240 m/s of an
  /// entry's speed), hence a per-problem setting.
  double validation_jump = 0.03;

  /// Throws Error naming the field: a degree outside 0–2, a jump outside
  /// [0, 1), a published θ̂ that is not positive and finite, or responses
  /// other than "t_go" for a switch-time law.
  void validate() const;
};

}  // namespace fieldguide
