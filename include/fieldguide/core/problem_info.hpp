// Everything about an optimal control problem that is data rather than a
// function: names, bounds, phases, the initial state and its uncertainty box,
// the caveats of its reading (notes) and its starting collocation mesh. How a solver searches it is
// not the problem's: each solver's options carry that, and a problem's recommended settings are
// typed data beside it (a SwarmSolveOptions, FieldRecipe, LawRecipe; docs/architecture.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fieldguide/core/interval.hpp"

namespace fieldguide {

/// One phase of a (possibly multi-phase) problem. Phases follow each other in
/// time; states are continuous across phase boundaries (linkage x⁻ = x⁺).
struct PhaseInfo {
  std::string name;                      ///< e.g. "burn 1", "coast 1"
  Interval duration = Interval::free();  ///< bounds on t_end - t_start (fixed if lower == upper)
  std::vector<Interval> control_bounds;  ///< one per control; empty = unbounded
  std::vector<Interval> state_bounds;    ///< one per state; empty = unbounded
};

/// Where the problem's initial state is uncertain: the box a field of
/// extremals samples and a feedback law is flown in. How a field is made
/// (its size, method, sites) is not the problem's: see FieldRecipe
/// (guidance/field_recipe.hpp).
struct UncertaintyBox {
  /// The uncertainty box UH (Eq. 4.48) in absolute values of the sampled
  /// variables; empty = no box. Unless the problem defines
  /// initial_state_from(sample), the sampled variables are the states
  /// themselves (one interval per state; a degenerate interval holds a state fixed).
  std::vector<Interval> box;
  std::vector<std::string> box_names;  ///< names of the sampled variables
};

/// Where a closed-loop flight can tell it has arrived: terminal constraint
/// `constraint` crossing zero in `direction` (+1: rising), e.g. the AOTV's
/// exit altitude h − h0 = 0 on the way up. −1: the problem has no such
/// crossing (a point target), and flights end on the predicted time-to-go.
struct TerminalEvent {
  int constraint = -1;
  int direction = +1;
  /// Closed-loop flights end at this crossing unless told otherwise (Ghosh's
  /// (2013) rule, the predicted time-to-go reaching zero, otherwise).
  bool ends_flight = false;
  bool defined() const { return constraint >= 0; }
};

/// Everything about a problem that is data rather than code: names, phases
/// and bounds, initial state and its uncertainty box, notes and a starting
/// mesh. What its source published about it is kept beside it
/// (problems/published_figure.hpp). A definition's info() returns it; Problem validates it.
struct ProblemInfo {
  std::string id;      ///< CLI id, e.g. "max-energy-orbit"
  std::string title;   ///< one line for `fieldguide list`
  std::string source;  ///< where it is published, e.g. "Ghosh 2013, §3.2"
  /// The options this instance was built with, "KEY=VALUE[,KEY=VALUE]";
  /// empty for the problem as stated. Field and law files record it, so a
  /// later step rebuilds the same problem and refuses another.
  std::string variant;
  std::vector<std::string> state_names;
  std::vector<std::string> control_names;
  std::vector<std::string> parameter_names;
  std::vector<std::string> terminal_names;             ///< Ψ = 0 components
  std::vector<std::string> terminal_inequality_names;  ///< g ≤ 0 components
  std::vector<std::string> path_names;                 ///< C ≤ 0 components
  std::vector<std::string> junction_names;             ///< junction c = 0 components
  std::vector<std::string> junction_inequality_names;  ///< junction c ≤ 0 components

  std::vector<PhaseInfo> phases;  ///< at least one for dynamic problems; empty for static ones
  double initial_time = 0.0;
  std::vector<double> initial_state;       ///< nominal x(t0)
  std::vector<Interval> parameter_bounds;  ///< one per static parameter
  bool autonomous = true;                  ///< false if f depends on t explicitly

  /// Games: which player owns each control / state (0 = pursuer P, minimizes;
  /// 1 = evader E, maximizes). Empty for ordinary optimal control problems.
  std::vector<int> control_player;
  std::vector<int> state_player;

  UncertaintyBox field;  ///< the uncertain start (the box a field samples)
  TerminalEvent terminal_event;
  std::vector<std::string> notes;  ///< the spec's [A]/[R] caveats that apply
  /// The objective as the problem's source prints it = scale × (the
  /// minimized J); −1 for a problem stated as a maximization.
  double reported_objective_scale = 1.0;

  /// Total final-time bounds implied by the phase durations.
  Interval final_time() const {
    Interval t{initial_time, initial_time};
    for (const auto& ph : phases) {
      t.lower += ph.duration.lower;
      t.upper += ph.duration.upper;
    }
    return t;
  }
  /// True when some phase bounds its states (what a flight can only check
  /// along the way, like a path constraint).
  bool has_state_bounds() const {
    for (const auto& ph : phases)
      if (!ph.state_bounds.empty()) return true;
    return false;
  }
  /// True when controls belong to players (a pursuit–evasion game).
  bool is_game() const { return !control_player.empty(); }
};

}  // namespace fieldguide
