// The best-response test of an open-loop saddle point: with one player's
// program frozen, the other's best response is an ordinary optimal control
// problem (best_response_problem) that collocation solves; at a saddle point
// neither player can do better than the game's value.
#pragma once

#include <string>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"

namespace fieldguide {

struct SaddlePointCheckOptions {
  /// Each best response's collocation, started from the program itself.
  CollocationOptions collocation;
  /// The gap that passes, relative to max(1, |value|).
  double tolerance = 1e-5;
  void validate() const;  ///< throws Error naming the option
};

/// What the two best responses gave against the program checked.
struct SaddlePointCheck {
  double value = NAN;           ///< the game's J (player 0 minimizes it) of the program
  double minimizer_best = NAN;  ///< player 0's best J against player 1's frozen program
  double maximizer_best = NAN;  ///< player 1's best J against player 0's frozen program
  /// max(value − minimizer_best, maximizer_best − value, 0) / max(1, |value|):
  /// how much either player gains by leaving the program. NaN when a best
  /// response was not solved accurately.
  double gap = NAN;
  double tolerance = 0.0;  ///< what gap was judged against
  bool passed = false;     ///< both solved accurately and gap ≤ tolerance
  std::string detail;      ///< why not passed; empty when passed

  /// One line: the verdict, the value, both best responses and the gap.
  std::string brief_report() const;
};

/// Solves both players' best responses against `program` (a trajectory of the
/// game's states and all its controls, e.g. a saddle-point estimate) and
/// compares them with `value`. Throws Error for a problem that is not a game
/// or a program that does not fit it; a best response that fails is reported
/// in `detail`, not thrown. Cost: two mesh-refined collocation solves.
SaddlePointCheck check_saddle_point(const Problem& game, const Trajectory& program, double value,
                                    const SaddlePointCheckOptions& options = {});

}  // namespace fieldguide
