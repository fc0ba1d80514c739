// Solving the classic suite: each problem by collocation from the naive start
// with mesh refinement, and guess-free (the swarm, then collocation), judged
// against its published optimum. `fieldguide suite` prints these rows; a test
// or a bench calls solve_classic() for the same numbers.
#pragma once

#include <string>

#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"

namespace fieldguide::classic {

/// How one problem of the suite was solved by one way of starting.
struct SuiteAttempt {
  bool ran = false;    ///< false: this way was not asked for
  std::string status;  ///< mesh or NLP status, or the error that stopped it
  /// info().reported_objective_scale × J, comparable with the reference.
  double objective = NAN;
  double relative_difference = NAN;  ///< |objective − reference| / |reference|
  double mesh_error = NAN;           ///< the final mesh's largest relative error estimate
  double wall_seconds = 0.0;
  int mesh_iterations = 0;  ///< NLPs solved by mesh refinement
  int nlp_iterations = 0;   ///< IPOPT iterations over all mesh iterations
  int nodes = 0;            ///< collocation nodes of the final mesh
  bool accurate = false;    ///< CollocationSolution::accurate() of the answer
};

/// What solve_classic() runs.
struct SuiteOptions {
  /// Mesh refinement tolerance of every collocation solve.
  double mesh_tolerance = MeshRefinementOptions{}.tolerance;
  NaiveStart naive_start = CollocationOptions{}.naive_start;
  bool guess_free = true;  ///< also solve guess-free (swarm, then collocation)
  /// Guess-free: while no start is accurate, run more swarms, up to this many.
  int max_restarts = GuessFreeOptions{}.max_restarts;

  void validate() const;  ///< throws Error naming the option
};

/// One problem's row: the entry's reference, the naive start's attempt and
/// (when asked) the guess-free one.
struct SuiteRow {
  std::string id, covers, reference_source;
  double reference = 0.0;
  int reference_digits = 0;
  SuiteAttempt naive, guess_free;
};

/// Solves `entry` as SuiteOptions says. Never throws for a failed solve: an
/// attempt that threw carries "error: ..." in its status and accurate = false.
/// Throws Error for invalid options. Cost: one mesh-refined collocation solve,
/// plus up to max_restarts swarms and their collocation solves.
SuiteRow solve_classic(const ClassicEntry& entry, const SuiteOptions& options);

/// The table's column headings, one line ending in '\n'.
std::string suite_report_header();

/// The row as the table shows it: one line per attempt that ran, each ending
/// in '\n'; the guess-free status says where its answer started from.
std::string brief_report(const SuiteRow& row);

}  // namespace fieldguide::classic
