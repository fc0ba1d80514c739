// How the swarm's direct shooting parameterizes a problem's controls
// (docs/methods.md §2): the control structure, the search box of its
// coefficients and times, the spline knots, and where the dynamics mean
// something. It is the shooting's setting, not the problem's: a problem can
// be shot in several parameterizations, and the problems library keeps the
// one of Ghosh (2013) for each of its problems beside it (seed::swarm_options).
#pragma once

#include <map>
#include <vector>

#include "fieldguide/core/interval.hpp"
#include "fieldguide/core/problem.hpp"

namespace fieldguide {

/// How the swarm parameterizes the controls (docs/methods.md §2).
enum class ControlKind {
  None,      ///< no control parameterization: static problems only (the decision is the parameters)
  BSpline,   ///< B-spline per control and phase, degree chosen by a categorical gene
  BangBang,  ///< start level and switch count genes plus switching times
  BurnCoast  ///< multi-phase burn/coast structure with a burn-count gene
};

/// The decision vector's layout and search box (docs/cli.md lists the
/// layout). A static problem needs none (the decision is its parameters,
/// searched over their bounds); a dynamic problem needs `control` and the
/// bounds its kind reads, or shooting_bounds refuses it naming the field.
struct ShootingParameterization {
  ControlKind control = ControlKind::None;
  /// P: coefficients per control (BSpline) or per control and burn (BurnCoast).
  int coefficients_per_control = 0;
  std::vector<Interval> coefficient_bounds;  ///< search range, one per control
  Interval degree_gene = {-2.0, 1.0};        ///< range of the degree gene m (Eq. 2.44)
  /// Full clamped knot vectors by spline degree; a degree without an entry
  /// uses equally spaced breakpoints with L = P − p.
  std::map<int, std::vector<double>> knots;
  int fixed_degree = 0;  ///< > 0: the degree is fixed (no degree gene)
  /// One phase: the search range of a free final time (and of the switching
  /// times). Several phases: unused for durations, which the swarm searches
  /// over each free phase's own duration bounds.
  Interval time_search = Interval::free();
  /// Bang-bang only: search range of the switching times, when it differs
  /// from t_f's (a switch may come before the earliest final time worth
  /// searching); free = time_search, or else the whole horizon when every
  /// phase's duration is bounded.
  Interval switch_search = Interval::free();
  int max_switches = 0;  ///< bang-bang: most switches per control
  /// Where the dynamics mean something (one interval per state; empty = the
  /// whole space). A swarm flight that leaves it is abandoned at the crossing
  /// and scored as a failed integration, rather than integrated on into a
  /// singularity (e.g. an aircraft's speed through zero) until the step size
  /// underflows. Collocation does not use it: state bounds belong in phases.
  std::vector<Interval> state_domain;

  /// Throws Error naming the field when it does not fit `problem`: a
  /// state_domain of another length, or one that excludes the initial state;
  /// a bang-bang control without finite bounds in some phase. (What a kind
  /// needs to build its search box is checked by shooting_bounds.)
  void validate(const Problem& problem) const;
};

/// A decision vector with the parameterization it is laid out in (for
/// example a problem's published best swarm answer): enough to decode and
/// fly it (decode_decision, transcribe/structure.hpp).
struct ShootingDecision {
  ShootingParameterization parameterization;
  std::vector<double> decision;
};

}  // namespace fieldguide
