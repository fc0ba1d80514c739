// A bang-bang trajectory as what it is: a sequence of arcs on which every
// control sits at one of its bounds, and the times at which one of them
// switches. Read from any solver's trajectory (collocation smears a switch
// over a node or two; the arcs do not), then its switch times solved so that
// the arcs flown exactly meet the terminal constraints: that is the optimum
// of the structure, free of the mesh's error, and the data a switch-time
// feedback law (guidance/feedback_law.hpp, LawForm::SwitchTimes) is fitted to.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "fieldguide/optimize/nlp.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace fieldguide {

/// Arcs of constant, saturated controls flown one after another from
/// (start_time, initial_state).
struct BangBangArcs {
  double start_time = 0.0;
  std::vector<double> initial_state;
  /// Per arc, every control's value (each at its lower or upper bound).
  std::vector<std::vector<double>> controls;
  /// Per arc, its length (≥ 0).
  std::vector<double> durations;
  /// Per boundary between arc k and k + 1, the control that switches there.
  std::vector<int> switched;
  double final_time() const;
  /// The structure in words, e.g. "u1 +, u2 + | u2, u1, u2" (the starting
  /// levels, upper + or lower −, a control that never switches by its value;
  /// then which control switches at each boundary, in order).
  std::string structure(const std::vector<std::string>& control_names) const;
  /// True when both start at the same levels and switch the same controls in
  /// the same order (their durations may differ).
  bool same_structure(const BangBangArcs& other) const;
};

/// The arcs of a trajectory whose controls are bang-bang. A sample within
/// `saturation` (relative to the bounds' width) of a bound is on that bound;
/// each control's switch is placed where it crosses the middle of its
/// bounds, interpolated between the samples on either side. A few samples
/// off the bounds are accepted around a switch and at either end (a direct
/// transcription's smearing); more, or a control whose bounds are not finite,
/// is an Error: that control is not bang-bang (a singular or interior arc).
/// Single-phase problems only.
BangBangArcs bang_bang_arcs(const Problem& problem, const Trajectory& trajectory,
                            double saturation = 0.02);

/// Flies the arcs (each arc one integration of constant controls, so no step
/// straddles a switch). With `record`, the result's trajectory has every
/// accepted step; without, it is empty (the end point, cost and residuals
/// alone: what the switch-time solvers need, flight after flight).
SimulationResult fly_arcs(const Problem& problem, const BangBangArcs& arcs,
                          const OdeOptions& ode = {1e-12, 1e-12}, bool record = true);

/// How solve_switch_times went.
struct SwitchTimeSolve {
  bool converged = false;
  int iterations = 0;
  /// max |Ψ_i| of the arcs as finally flown (and max(g_j, 0), and the
  /// distance from the fixed final time where the final time is fixed).
  double residual = 0.0;
  std::string message;  ///< why it did not converge (empty when it did)
};

struct SwitchTimeOptions {
  double tolerance = 1e-10;  ///< on the residual, in the terminal functions' units
  int max_iterations = 30;
  double step = 1e-6;  ///< central-difference step on the durations
  OdeOptions ode = {1e-12, 1e-12};
};

/// Moves the switch times (the arcs' durations) until the arcs flown exactly
/// meet the terminal equalities, by Gauss–Newton with the least-norm step
/// (finite differences of the flight): with as many arcs as equalities
/// (plus one where the final time is fixed) the root is the structure's
/// optimum; with more, the nearest root to the given times. A duration that
/// would turn negative means the structure is wrong there: not converged.
SwitchTimeSolve solve_switch_times(const Problem& problem, BangBangArcs& arcs,
                                   const SwitchTimeOptions& options = {});

/// A swarm's decoded bang-bang structure (start levels and switch times per
/// control, decode_decision) as arcs from the problem's initial state, over
/// [t0, t_f]; switches at or past t_f are dropped.
BangBangArcs arcs_from_structure(const Problem& problem, const ControlStructure& structure,
                                 double final_time);

/// The arcs as an open-loop program in the swarm's terms (start level and
/// switch times per control, its structure in words). Arcs shorter than
/// `negligible` are removed first: a control switching twice at one instant
/// does not switch, one switching at t0 starts at the other level, and one
/// switching at t_f does not switch.
OpenLoopProgram program_from_arcs(const Problem& problem, const BangBangArcs& arcs,
                                  double negligible = 1e-7);

/// The same arcs with the negligible ones removed and the controls' switches
/// normalized as program_from_arcs does.
BangBangArcs without_negligible_arcs(const Problem& problem, const BangBangArcs& arcs,
                                     double negligible = 1e-7);

/// How optimize_switch_times went.
struct ArcOptimization {
  NlpSummary nlp;
  double objective_before = 0.0, objective = 0.0;  ///< J of the arcs as given and as optimized
  long flights = 0;                                ///< integrations of the arcs
};

struct ArcOptimizationOptions {
  NlpOptions nlp = [] {
    NlpOptions o;
    o.exact_hessian = false;  // finite differences give first derivatives only
    o.max_iterations = 200;
    o.tolerance = 1e-9;
    o.constraint_tolerance = 1e-10;
    return o;
  }();
  double step = 1e-6;  ///< central-difference step on the durations
  OdeOptions ode = {1e-12, 1e-12};
};

/// Minimizes J over the arcs' durations (each ≥ 0, their sum within the
/// phase's duration bounds) subject to the terminal equalities and
/// inequalities, by IPOPT with finite-difference derivatives of the exact
/// arc flights and a quasi-Newton Hessian: a local optimum of the bang-bang
/// parameterization itself. An arc the optimum does not need shrinks to
/// zero length (remove it with without_negligible_arcs). `arcs` is updated
/// when IPOPT ends with a usable point (nlp.ok()).
ArcOptimization optimize_switch_times(const Problem& problem, BangBangArcs& arcs,
                                      const ArcOptimizationOptions& options = {});

}  // namespace fieldguide
