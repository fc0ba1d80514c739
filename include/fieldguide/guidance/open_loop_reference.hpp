// The open-loop optimum from a given start, re-solved by the method the
// problem's field uses: what a feedback flight is compared with (the seed's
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

struct OpenLoopOptimum {
  bool ok = false;
  std::string status;  ///< the solver's status (and which start won)
  double objective = 0.0;
  double final_time = 0.0;
  Trajectory trajectory;
};

class OpenLoopReference {
 public:
  /// method: "gpm", "indirect" or empty (the problem's info().field.method;
  /// "semi-direct" is solved by indirect shooting). Indirect solves the
  /// nominal once here; its unknowns start every later solve.
  OpenLoopReference(const Problem& problem, CollocationOptions collocation,
                    std::string method = {});
  /// Solves from x0; `warm` (e.g. the feedback flight) starts collocation,
  /// and so does the extremal of the field (if given) whose initial state is
  /// nearest x0; the better converged answer wins. With neither, the naive
  /// start (which can land in a worse local optimum: §5.4's loops).
  /// Indirect falls back to collocation when shooting fails.
  OpenLoopOptimum solve(std::span<const double> x0, const std::optional<Trajectory>& warm) const;
  /// The field's successful extremals warm-start later solves.
  void use_field(const ExtremalField& field);
  const std::string& method() const { return method_; }

 private:
  Problem problem_;
  CollocationOptions collocation_;
  std::string method_;
  std::optional<IndirectGuess> nominal_;
  std::vector<std::pair<std::vector<double>, Trajectory>> field_;
};

}  // namespace fieldguide
