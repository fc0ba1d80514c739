// A near-optimal feedback law synthesized from a field of extremals by
// kriging (Ghosh 2013, chapters 4–6): the observation sites are the samples of every
// successful extremal (p = n_extremals × samples per extremal), the inputs the
// states the law reads (and t for non-autonomous problems), the responses the
// controls and, for free-final-time problems, the time-to-go t_f − t. A
// bang-bang control is better predicted through its switching function
// (response "switching_<control>"): kriging smooths a jumping control across
// its switches, but ∂H/∂u is continuous there, and its sign gives the control.
// Better still where every extremal switches the same way: a switch-time law
// (LawForm::SwitchTimes) predicts, arc by arc, the time left to the next
// switch, and holds the controls at their bounds in between.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/guidance/law_recipe.hpp"
#include "fieldguide/surrogate/kriging.hpp"
#include "fieldguide/transcribe/bang_bang_arcs.hpp"

namespace fieldguide {

/// Kriging settings for a feedback law: the recipe's trend degree and
/// correlation, θ0 = 0.02 in every dimension (Ghosh's (2013) DACE start) in
/// [1e-4, 1], coincident sites merged (every extremal ends on the same
/// terminal manifold), and a nugget of `nugget` on R's diagonal (−1: DACE's
/// (10 + p) ε): the clustered nodes make R nearly singular, and without it the
/// law's values off the field depend on rounding.
KrigingOptions law_kriging_defaults(const LawRecipe& recipe = {}, double nugget = -1.0);

/// The source's model exactly: law_kriging_defaults with θ fixed at the
/// recipe's published θ̂ (no likelihood search). Throws Error when the recipe
/// publishes none.
KrigingOptions published_kriging(const LawRecipe& recipe, double nugget = -1.0);

/// A response named this prefix and a control's name predicts that control's
/// switching function ∂H/∂u (transcribe/switching_function.hpp), computed at
/// every site from the extremal's costates, and sets the control from its
/// sign: the lower bound where it is positive, the upper where negative. A
/// game's evader (who maximizes H) is refused: nothing tests that case yet.
inline constexpr const char* kSwitchingPrefix = "switching_";

/// What a law's response sets.
enum class LawResponse {
  Control,    ///< the control itself, saturated at its bounds
  Switching,  ///< the control's switching function; the control follows its sign
  TimeToGo,   ///< t_f − t
};

/// What a law is fitted to and how (FeedbackLaw::fit). The defaults are a
/// complete choice for any problem; law_options(recipe) gives a problem's
/// recommended one.
struct FeedbackLawOptions {
  /// What the law predicts (see LawForm).
  LawForm form = LawForm::Kriging;
  /// Inputs: state names and optionally "t"; responses: control names,
  /// "switching_<control>" and optionally "t_go". Empty: every state (and
  /// "t" when the problem is not autonomous) → every control (and "t_go"
  /// when the final time is free). A switch-time law's only response is
  /// "t_go" (its controls come from its arcs).
  std::vector<std::string> inputs, responses;
  /// Switch-time laws: sites per arc and extremal, equally spaced in time
  /// from the arc's start to its end (both included, so every arc model
  /// knows where its time-to-switch is zero). At least 2.
  int sites_per_arc = 10;
  /// Switch-time laws: how each extremal's switch times are solved before
  /// its arcs are sampled. An extremal whose solve does not converge is left
  /// out of the law and named in the fit summary's warnings.
  SwitchTimeOptions switch_times;
  /// Width of the switch of a switching-function response, relative to the
  /// largest |∂H/∂u| among the sites: within ±width the control moves
  /// linearly between its bounds. A pure sign makes the closed loop's
  /// right-hand side discontinuous, so an adaptive integrator crawls across
  /// every switch and chatters along a sliding surface; 1e-3 keeps the
  /// integration a smooth ODE while the control is bang-bang everywhere but
  /// in a thin layer around the switching surface. 0: the pure sign.
  double switching_layer = 1e-3;
  /// The kriging model's settings, used as given.
  KrigingOptions kriging = law_kriging_defaults();
  /// Fit on the extremals (by field index) this accepts only (validation splits).
  std::function<bool(int)> only_extremal;
};

/// The options of the law a recipe describes: its inputs and responses, and
/// law_kriging_defaults(recipe, nugget).
FeedbackLawOptions law_options(const LawRecipe& recipe, double nugget = -1.0);

/// u = K(t, x): kriging models of the controls (and time-to-go) over a field
/// of extremals. Cheap to copy and immutable once fitted: evaluate() writes
/// only into the caller's Workspace, so threads share one law, each with its
/// own workspace.
class FeedbackLaw {
 public:
  /// Scratch memory for evaluate(), sized for one law (workspace()).
  struct Workspace {
    KrigingModel::Workspace kriging;
    std::vector<double> inputs, outputs;
    /// Switch-time laws: the arc the flight is on (fly_closed_loop moves it
    /// on at each predicted switch), and a kriging workspace per arc.
    int arc = 0;
    std::vector<KrigingModel::Workspace> arcs;
  };
  /// One arc of a switch-time law: the controls held on it and the kriging
  /// model of the time left to its end (one response, "t_switch").
  struct Arc {
    std::vector<double> control;
    KrigingModel time_to_switch;
  };
  /// Fits the law (the long step: the θ search over p sites). Throws Error for
  /// a field of another problem, unknown input or response names, or no
  /// successful extremal; kriging errors as KrigingModel::fit.
  static FeedbackLaw fit(const Problem& problem, const ExtremalField& field,
                         const FeedbackLawOptions& options, KrigingFitSummary* summary = nullptr);

  /// A workspace for this law's evaluate().
  Workspace workspace() const;
  /// u (the problem's controls, saturated at the phase-0 bounds, or set
  /// from their switching function's sign) and the
  /// predicted time-to-go (NaN when the law has none) at (t, x). O(p) for p
  /// sites; allocates nothing. Concurrent calls need distinct workspaces.
  void evaluate(double t, std::span<const double> x, std::span<double> u, double& t_go,
                Workspace& ws) const;
  /// True when the law predicts the time-to-go (free final time).
  bool has_time_to_go() const { return t_go_index_ >= 0; }

  /// What the law predicts (LawForm::Kriging unless fitted otherwise).
  LawForm form() const { return form_; }
  /// Switch-time laws: the arcs in flight order (empty for a kriging law).
  /// evaluate() gives the controls of `ws.arc` and the time-to-go.
  const std::vector<Arc>& arcs() const { return arcs_; }
  /// Switch-time laws: the predicted time left on arc `ws.arc` at (t, x);
  /// the arc ends where it falls to zero. Requires a switch-time law.
  double time_to_switch(double t, std::span<const double> x, Workspace& ws) const;

  /// The fitted kriging model (p, d, k, ν, θ for reports); of a switch-time
  /// law, its time-to-go over every arc's sites.
  const KrigingModel& model() const { return model_; }
  /// Names of what the law reads (states, "t") and predicts (controls, "t_go").
  const std::vector<std::string>& inputs() const { return model_.input_names; }
  const std::vector<std::string>& responses() const { return model_.response_names; }

  /// The problem this law was bound to and its sizes.
  const std::string& problem_id() const { return problem_id_; }
  /// The problem's info().variant when fitted (empty: the problem as stated).
  const std::string& problem_variant() const { return problem_variant_; }
  int state_count() const { return state_count_; }
  int control_count() const { return control_count_; }
  /// Per input, the state index it reads (−1: time t).
  const std::vector<int>& input_states() const { return input_state_; }
  /// Per response, the control index it sets (−1: time-to-go).
  const std::vector<int>& response_controls() const { return response_ctrl_; }
  /// Per response, what it predicts.
  const std::vector<LawResponse>& response_kinds() const { return response_kind_; }
  /// Per response, the absolute width of its switch (0 for other kinds, and
  /// for a pure sign): see FeedbackLawOptions::switching_layer.
  const std::vector<double>& switching_layers() const { return switching_layer_; }
  /// True when some response is a switching function.
  bool has_switching() const;
  /// Saturation applied to each predicted control (the phase-0 bounds).
  const std::vector<Interval>& control_bounds() const { return bounds_; }

  std::string to_json() const;  ///< the model plus the problem id and the input/response map
  static FeedbackLaw from_json(const Problem& problem, const std::string& text,
                               const std::string& source);

 private:
  void bind(const Problem& problem);  // resolves names to indices, checks them
  // The law's inputs at (t, x) into ws.inputs.
  void read_inputs(double t, std::span<const double> x, Workspace& ws) const;
  // The switch-time form of fit() (switch_time_law.cpp).
  static FeedbackLaw fit_switch_times(const Problem& problem, const ExtremalField& field,
                                      const FeedbackLawOptions& options,
                                      KrigingFitSummary* summary);
  KrigingModel model_;
  LawForm form_ = LawForm::Kriging;
  std::vector<Arc> arcs_;
  std::string problem_id_;
  std::string problem_variant_;
  std::vector<int> input_state_;    // state index per input, −1 for t
  std::vector<int> response_ctrl_;  // control index per response, −1 for t_go
  std::vector<LawResponse> response_kind_;
  std::vector<double> switching_layer_;  // per response; fitted, then stored in the law file
  int t_go_index_ = -1;
  int state_count_ = 0, control_count_ = 0;
  std::vector<Interval> bounds_;
};

}  // namespace fieldguide
