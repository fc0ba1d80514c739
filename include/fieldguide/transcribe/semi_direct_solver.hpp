// A game's open-loop saddle point by collocation of its semi-direct form
// (semi_direct.hpp), guess-free: the start is the implicit player's best
// response, by collocation, to the direct player's controls held at the
// middle of their bounds, whose costate estimates start the form's costates.
// The answer is then checked by both players' best responses
// (check_saddle_point), and reads as a saddle point only when it passes.
#pragma once

#include <string>

#include "fieldguide/transcribe/saddle_point_check.hpp"
#include "fieldguide/transcribe/semi_direct.hpp"

namespace fieldguide {

enum class SemiDirectStatus {
  Saddle,             ///< the form's collocation is accurate and the check passed
  NotASaddle,         ///< accurate, but a player gains by leaving it (check.detail)
  CollocationFailed,  ///< the form's collocation is not accurate (collocation says why)
  StartFailed         ///< the starting best response was not solved (detail)
};
const char* to_string(SemiDirectStatus status);

struct SemiDirectSolveOptions {
  SemiDirectOptions form;
  /// The starting best response's and the form's collocation.
  CollocationOptions collocation;
  SaddlePointCheckOptions check;
  void validate() const;  ///< throws Error naming the option
};

struct SemiDirectSolution {
  SemiDirectStatus status = SemiDirectStatus::StartFailed;
  std::string detail;               ///< why the start failed; empty otherwise
  double start_value = NAN;         ///< the game's J of the starting best response
  CollocationSolution collocation;  ///< of the semi-direct form
  /// The game's trajectory: its states, every player's controls (the other
  /// player's from its optimal_control at the collocated costates), costates λ.
  Trajectory trajectory;
  double value = NAN;  ///< the game's J (player 0 minimizes) of the answer
  SaddlePointCheck check;
  double wall_seconds = 0.0;  ///< everything, the check included

  bool ok() const { return status == SemiDirectStatus::Saddle; }
  /// The verdict, the value, the form's mesh and residuals, the check.
  std::string brief_report() const;
};

/// Solves `game` by `form`, which must be semi_direct_form(the game's struct,
/// options.form) (a problems library exposes both as Problems); throws Error
/// when it is not.
SemiDirectSolution solve_semi_direct(const Problem& game, const Problem& form,
                                     const SemiDirectSolveOptions& options);

/// Solves `game` (the struct, as for semi_direct_form) by its semi-direct form
/// and checks the answer. Throws Error for a game the form refuses or bad
/// options; a failed solve is a status, not a throw. Cost: three to four
/// mesh-refined collocation solves (start, form, two best responses).
template <class Game>
requires(!std::is_same_v<std::remove_cvref_t<Game>, Problem>) SemiDirectSolution
    solve_semi_direct(Game game, const SemiDirectSolveOptions& options = {}) {
  options.validate();
  const Problem problem{game};
  const Problem form = semi_direct_form(std::move(game), options.form);
  return solve_semi_direct(problem, form, options);
}

}  // namespace fieldguide
