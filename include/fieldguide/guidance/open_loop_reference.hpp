// The open-loop optimum from a given start, re-solved by the method the
// problem's field uses: what a feedback flight is compared with (Ghosh's (2013)
// J*, and for games the open-loop saddle point).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"

namespace fieldguide {

/// How far an open-loop optimum can be trusted as a yardstick.
enum class OpenLoopStatus {
  Accurate,   ///< shooting converged, or collocation met its mesh tolerance and re-flight
  Converged,  ///< collocation converged, but its mesh or re-flight target was not met
  Failed      ///< no method converged: objective and trajectory mean nothing
};
/// "accurate", "converged", "failed".
const char* to_string(OpenLoopStatus status);

struct OpenLoopOptimum {
  OpenLoopStatus status = OpenLoopStatus::Failed;
  std::string detail;  ///< each solver's status in order, e.g. "indirect converged"
  double objective = 0.0;
  double final_time = 0.0;
  Trajectory trajectory;
  bool ok() const { return status != OpenLoopStatus::Failed; }
  /// The status and the detail in one line, e.g. "accurate (gpm converged)".
  std::string describe() const;
};

class OpenLoopReference {
 public:
  /// method: empty for extremal_method(problem). Indirect (only when the
  /// problem states optimal_control; collocation otherwise) solves the
  /// nominal once here, and its unknowns start every later solve; when that
  /// nominal fails, a problem that is not a game falls back to collocation.
  /// shooting_guess starts that nominal (FieldRecipe::shooting_guess);
  /// empty: as starting_guess (collocation's costates, or a game's max–min
  /// swarm).
  OpenLoopReference(const Problem& problem, CollocationOptions collocation,
                    std::optional<ExtremalMethod> method = std::nullopt,
                    const std::optional<IndirectGuess>& shooting_guess = std::nullopt);
  /// Solves from x0; `warm` (e.g. the feedback flight) starts collocation,
  /// and so does the extremal of the field (if given) whose initial state is
  /// nearest x0; the better converged answer wins. With neither, the naive
  /// start (which can land in a worse local optimum: §5.4's loops).
  /// Indirect falls back to collocation when shooting fails.
  OpenLoopOptimum solve(std::span<const double> x0, const std::optional<Trajectory>& warm) const;
  /// The field's successful extremals warm-start later solves.
  void use_field(const ExtremalField& field);
  /// The method in use (after any fallback).
  ExtremalMethod method() const { return method_; }
  /// What decides its answers beside the problem, as text: the method, the
  /// collocation nodes and segments or the refinement tolerance (an explicit
  /// mesh only as such), and the field's warm starts (a count and a digest
  /// of them). These are what the guide command varies; the other
  /// CollocationOptions (NLP limits, verification, presolve) are not included,
  /// so a journal kept across a change of them is not refused.
  std::string settings() const;

 private:
  Problem problem_;
  CollocationOptions collocation_;
  ExtremalMethod method_;
  std::optional<IndirectGuess> nominal_;
  std::vector<std::pair<std::vector<double>, Trajectory>> field_;
};

}  // namespace fieldguide
