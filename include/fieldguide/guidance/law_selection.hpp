// Choosing a feedback law's kriging model by flying it: a law per candidate
// model (correlation × trend degree, and the source's published model) is
// fitted on the whole field and flown in closed loop from starts nobody
// solved for; the best-scoring one is kept, and the result says whether it
// met the guidance target. There is no variant that returns the law alone,
// because that is how a failed law passes silently.
#pragma once

#include <optional>
#include <vector>

#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/feedback_law.hpp"
#include "fieldguide/guidance/law_recipe.hpp"
#include "fieldguide/transcribe/collocation_mesh.hpp"
#include "fieldguide/transcribe/indirect_guess.hpp"

namespace fieldguide {

/// What select_validated_law tries and how it flies the candidates. The
/// defaults are a complete choice for any problem; selection_options(recipe)
/// gives a problem's recommended one.
struct LawSelectionOptions {
  /// What every candidate shares (inputs, responses, switching layer, the
  /// kriging settings); its kriging's correlation and degree come first.
  FeedbackLawOptions law;
  /// Correlations tried; empty: law.kriging's, then Gaussian, exponential,
  /// spline and linear.
  std::vector<Correlation> correlations;
  /// Trend degrees tried; empty: law.kriging's, then 0 and 1. A later degree
  /// is tried only when no model of the first one met the target, so the
  /// recommended degree stands wherever it flies.
  std::vector<int> regressions;
  /// With `correlations` empty: the source's own model (law.kriging's
  /// correlation and degree, θ fixed at these values, no search) is the first
  /// candidate. Empty: none. A θ̂ of the wrong size fails its fit and scores ∞.
  std::vector<double> published_theta;
  /// Relative jump of every state at half of each second validation flight
  /// (LawRecipe::validation_jump); 0: undisturbed flights only.
  double validation_jump = 0.03;
  /// Where shooting starts the validation starts' nominal when the field was
  /// solved by shooting (FieldRecipe::shooting_guess; starting_guess says
  /// where it starts without one).
  std::optional<IndirectGuess> shooting_guess;
  /// The collocation mesh the validation starts' optima are re-solved from
  /// (FieldRecipe::collocation_start); empty: collocation's own defaults.
  std::optional<MeshStart> collocation_start;

  /// Throws Error naming the field: a jump outside [0, 1), a degree outside
  /// 0–2, a published θ̂ that is not positive and finite.
  void validate() const;
};

/// The recipe's law (law_options(recipe, nugget)), its published θ̂ and its
/// validation jump; every correlation and degree left to the flights.
LawSelectionOptions selection_options(const LawRecipe& recipe, double nugget = -1.0);

/// How a candidate model flew the validation starts.
struct LawValidation {
  Correlation correlation;
  int regression = 0;  ///< trend degree d
  double score;  ///< mean of max|Ψ| + |J_fb − J*|/(1 + |J*|) over the starts; ∞ if any failed
  bool published_theta = false;  ///< θ fixed at the source's θ̂ (no likelihood search)
};

/// Whether the law chosen in closed loop flew its validation starts well enough.
enum class LawSelectionStatus {
  Met,     ///< the chosen candidate's score is at most the target
  NotMet,  ///< every candidate was flown and none scored at most the target
  /// No flights were made (one candidate, fewer than 5 extremals, or no
  /// validation start could be solved open loop): nothing is known either way.
  NotValidated,
};

/// "met", "not-met", "not-validated".
const char* to_string(LawSelectionStatus status);

/// The chosen law and the evidence for it.
struct LawSelection {
  FeedbackLaw law;  ///< the best-scoring candidate, fitted on the whole field
  LawSelectionStatus status = LawSelectionStatus::NotValidated;
  std::vector<LawValidation> candidates;  ///< every candidate flown, in the order tried
  double target = kGuidanceTarget;        ///< the score a candidate had to reach
  double best_score = kInf;               ///< the chosen candidate's (∞: none flew)
  int validation_starts = 0;              ///< starts each candidate was flown from
  KrigingFitSummary summary;              ///< of the chosen law's fit
  bool met() const { return status == LawSelectionStatus::Met; }
};

/// The verdict (target met or not, the score against the target over the
/// validation starts, or that no validation ran) and the chosen model.
std::string brief_report(const LawSelection& selection);
/// The brief report with θ, the model's size and memory, the fit's time,
/// the arcs of a switch-time law, every candidate's score and the fit's warnings.
std::string full_report(const LawSelection& selection);

/// Fits the law with the model chosen in closed loop. The validation starts
/// are a second maximin design of the field's box (5 starts), their open-loop
/// optima re-solved once (OpenLoopReference); each candidate is fitted on the
/// whole field and flown from each start as is and through a mid-flight jump
/// (options.validation_jump); the smallest mean max|Ψ| + |J_fb − J*|/(1 + |J*|)
/// wins. (Holding extremals out instead punishes the holes it makes rather
/// than the law: docs/benchmarks.md.)
///
/// Why the trend degree is a candidate too: the sites of a field lie on a
/// low-dimensional manifold (n_box + 1 dimensions in the n-dimensional input
/// space), so a quadratic trend is poorly determined across it and the law
/// can swing wildly a hair off the manifold — exactly where a closed-loop
/// flight goes.
///
/// With one candidate (or fewer than 5 extremals) no validation runs and the
/// status says so. Cost: one open-loop solve per start plus, per candidate,
/// one kriging fit and 10 flights. Throws Error for invalid options and as
/// FeedbackLaw::fit for the chosen law; KrigingFitStopped when
/// law.kriging.stop_requested asks to stop.
LawSelection select_validated_law(const Problem& problem, const ExtremalField& field,
                                  const LawSelectionOptions& options = {});

}  // namespace fieldguide
