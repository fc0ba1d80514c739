#include "fieldguide/guidance/open_loop_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fieldguide/core/digest.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/interval.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"

namespace fieldguide {

const char* to_string(OpenLoopStatus status) {
  switch (status) {
    case OpenLoopStatus::Accurate: return "accurate";
    case OpenLoopStatus::Converged: return "converged";
    case OpenLoopStatus::Failed: return "failed";
  }
  return "unknown";
}

std::string OpenLoopOptimum::describe() const {
  return std::string(to_string(status)) + (detail.empty() ? "" : " (" + detail + ")");
}

OpenLoopReference::OpenLoopReference(const Problem& problem, CollocationOptions collocation,
                                     std::optional<ExtremalMethod> method,
                                     const std::optional<IndirectGuess>& shooting_guess)
    : problem_(problem),
      collocation_(std::move(collocation)),
      method_(problem.has_optimal_control() ? method.value_or(extremal_method(problem))
                                            : ExtremalMethod::Collocation) {
  if (problem.info().is_game() && method_ != ExtremalMethod::Indirect)
    throw Error("open-loop reference: '" + problem.id() +
                    "' is a game, whose saddle point collocation cannot find directly",
                "define optimal_control(t, x, λ) for both players (indirect shooting)");
  if (method_ == ExtremalMethod::Indirect) {
    const IndirectSolution s =
        solve_indirect(problem, starting_guess(problem, shooting_guess, collocation_));
    if (s.ok()) {
      nominal_ = s.as_guess();
    } else if (problem.info().is_game()) {
      throw Error("open-loop reference: the nominal saddle point of '" + problem.id() +
                  "' was not found by shooting (" + s.failure() + ")");
    } else {
      method_ = ExtremalMethod::Collocation;
    }
  }
}

void OpenLoopReference::use_field(const ExtremalField& field) {
  field_.clear();
  // The extremals warm-start collocation, which reads columns by position:
  // a field file whose names differ from the problem's is refused here, one
  // whose columns are in another order is reordered.
  const ProblemInfo& info = problem_.info();
  for (const Extremal& e : field.extremals) {
    if (!e.ok()) continue;
    Trajectory t = match_names(e.trajectory, info.state_names, info.control_names);
    // The start, in the same (the problem's) order as the trajectory.
    const auto& names = e.trajectory.state_names();
    std::vector<double> x0 = e.initial_state;
    if (x0.size() == names.size())
      for (std::size_t k = 0; k < x0.size(); ++k)
        x0[k] = e.initial_state[std::find(names.begin(), names.end(), info.state_names[k]) -
                                names.begin()];
    field_.emplace_back(std::move(x0), std::move(t));
  }
}

std::string OpenLoopReference::settings() const {
  std::string s = std::string("method ") + to_string(method_) + "; nodes ";
  char tolerance[32];
  std::snprintf(tolerance, sizeof tolerance, "%.17g", collocation_.refinement.tolerance);
  if (collocation_.mesh) {
    s += "an explicit mesh";
  } else if (collocation_.refines_mesh()) {
    s += std::string("refined to ") + tolerance;
  } else {
    for (int n : collocation_.nodes) s += std::to_string(n) + " ";
    s += "in segments";
    for (int k : collocation_.segments) s += " " + std::to_string(k);
  }
  Digest d;
  for (const auto& [x0, tr] : field_) {
    d.add(x0).add(tr.times());
    for (std::size_t i = 0; i < tr.size(); ++i) d.add(tr.state(i)).add(tr.control(i));
  }
  return s + "; field " + std::to_string(field_.size()) + " starts " + d.hex();
}

OpenLoopOptimum OpenLoopReference::solve(std::span<const double> x0,
                                         const std::optional<Trajectory>& warm) const {
  OpenLoopOptimum r;
  if (method_ == ExtremalMethod::Indirect) {
    IndirectOptions o;
    o.initial_state.assign(x0.begin(), x0.end());
    const IndirectSolution s = solve_indirect(problem_, *nominal_, o);
    r.detail = s.ok() ? std::string("indirect converged") : "indirect: " + s.failure();
    if (s.ok() || problem_.info().is_game()) {
      r.status = s.ok() ? OpenLoopStatus::Accurate : OpenLoopStatus::Failed;
      r.objective = s.objective;
      r.final_time = s.final_time;
      r.trajectory = s.trajectory;
      return r;
    }
  }
  CollocationOptions o = collocation_;
  o.initial_state.assign(x0.begin(), x0.end());
  // The field's extremal nearest x0 (relative state differences).
  const Trajectory* nearest = nullptr;
  double best = kInf;
  for (const auto& [xe, tr] : field_) {
    double d = 0.0;
    for (std::size_t k = 0; k < xe.size() && k < x0.size(); ++k)
      d += std::pow((x0[k] - xe[k]) / (1.0 + std::abs(xe[k])), 2);
    if (d < best) best = d, nearest = &tr;
  }
  // The naive start only when there is nothing better.
  std::vector<const std::optional<Trajectory>*> starts;
  const std::optional<Trajectory> from_field =
      nearest ? std::optional<Trajectory>(*nearest) : std::nullopt;
  if (warm) starts.push_back(&warm);
  if (from_field) starts.push_back(&from_field);
  if (starts.empty()) starts.push_back(&from_field);
  CollocationSolution s = solve_gauss_collocation(problem_, *starts[0], o);
  for (std::size_t k = 1; k < starts.size(); ++k) {
    CollocationSolution c = solve_gauss_collocation(problem_, *starts[k], o);
    if (preferred(c, s)) s = std::move(c);
  }
  r.detail = (r.detail.empty() ? "" : r.detail + ", then ") + "gpm " + to_string(s.nlp.status);
  r.status = s.accurate() ? OpenLoopStatus::Accurate
             : s.ok()     ? OpenLoopStatus::Converged
                          : OpenLoopStatus::Failed;
  r.objective = s.objective;
  r.final_time = s.phase_end.back();
  r.trajectory = s.trajectory;
  return r;
}

}  // namespace fieldguide
