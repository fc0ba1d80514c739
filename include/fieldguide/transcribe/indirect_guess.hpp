// Where indirect shooting starts: the unknowns of the minimum principle's
// boundary-value problem (transcribe/indirect_shooting.hpp). Its own header so
// that recipes and options can carry a guess without the solver.
#pragma once

#include <optional>
#include <vector>

#include "fieldguide/core/trajectory.hpp"

namespace fieldguide {

/// Starting values for the shooting unknowns.
struct IndirectGuess {
  std::vector<double> costate;      ///< λ(t0), one per state (empty: zeros)
  std::vector<double> multipliers;  ///< ν, one per terminal constraint (empty: zeros)
  double final_time = 0.0;          ///< free t_f (≤ t0: the middle of its bounds)
  /// For multiple shooting: states and costates at the interior nodes are read
  /// from this trajectory when it has costates; otherwise they are integrated
  /// from the guess.
  std::optional<Trajectory> trajectory;
  /// Several phases: each phase's end time (the last is t_f; with one
  /// phase, final_time is read instead). Empty: the
  /// free durations start at the middle of their bounds, stretched so that
  /// the last end is `final_time` when that is given.
  std::vector<double> phase_end;
  /// Several phases: ν_j of each junction's equalities, junction after
  /// junction (empty: zeros).
  std::vector<double> junction_multipliers;
};

}  // namespace fieldguide
