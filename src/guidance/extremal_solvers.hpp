// How a field of extremals solves each extremal: one strategy per method
// (collocation warm-started along the field, indirect shooting continued
// from neighbours' unknowns), behind one interface, so the field's loop,
// resume and parallel execution know nothing of either. Internal to the
// library.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/guidance/extremal_field.hpp"

namespace fieldguide::detail {

/// The protocol the field runs: every pending extremal from the nominal's
/// start (independent of each other, so in any order and in parallel), then
/// in design order accepted() for each success and retry() for each failure
/// (which may depend on the extremals solved before it). The field is then
/// the same for any number of workers.
class ExtremalSolver {
 public:
  virtual ~ExtremalSolver() = default;
  /// Solves `e` (index, sample and initial state set) from the nominal's
  /// start; true when it is Solved. Concurrent calls for distinct extremals
  /// are safe when thread_safe(), else only in separate processes.
  virtual bool from_nominal(Extremal& e) = 0;
  /// `e` was solved from the nominal (design order).
  virtual void accepted(const Extremal& e) { (void)e; }
  /// `e` failed from the nominal: its other starts, given the field so far
  /// (every extremal before it in design order is final).
  virtual void retry(Extremal& e, const std::vector<Extremal>& field) = 0;
  virtual bool thread_safe() const = 0;
  /// What accepted() needs of an extremal that another process solved from
  /// the nominal, beyond the Extremal itself (shooting: its converged
  /// unknowns, to continue from); null when nothing. Exact through JSON.
  virtual nlohmann::json carried(int index) const {
    (void)index;
    return nullptr;
  }
  /// Takes what carried() gave in the process that solved extremal `index`.
  virtual void carry(int index, const nlohmann::json& state) {
    (void)index;
    (void)state;
  }
};

/// The strategy for `method`; solves the nominal here. Throws Error when the
/// nominal cannot be solved, with what to try. `extremals`: the design's size.
std::unique_ptr<ExtremalSolver> make_extremal_solver(const Problem& problem,
                                                     const FieldOptions& options,
                                                     ExtremalMethod method, SiteSpacing sites,
                                                     int extremals);

/// `n` samples of a densely sampled extremal, evenly spaced in arc length of
/// (t / duration, u_k / range_k), always keeping both ends.
Trajectory resample_by_control_arc_length(const Trajectory& dense, int n);

}  // namespace fieldguide::detail
