// Internal: the flags of `fieldguide solve`, and the library options they
// stand for. The command and `reproduce` both build their runs from these.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fieldguide/app/problem_registry.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"
#include "fieldguide/transcribe/semi_direct_solver.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"
#include "progress.hpp"

namespace fieldguide::app {

struct SolveArgs {
  std::string config;  // --config: a TOML run file (applied after parsing)
  std::string id, method, json, csv, inertia, draw = "per-component", topology = "global",
                                              update = "inertia";
  int swarm = 0, iterations = 0, threads = 1, restarts = 1, max_restarts = 10, structures = 3;
  std::uint64_t seed = 1;
  double w_up = 0, w_low = 0, velocity_limit = 1.0;
  std::vector<std::string> variants;
  std::vector<int> nodes, segments;
  int presolve_nodes = CollocationOptions{}.presolve_nodes;
  NaiveStart naive_start = CollocationOptions{}.naive_start;
  MeshRefinementOptions mesh;  // --mesh-tolerance and friends; --no-refine clears enabled
  std::vector<double> penalty_stages;
  std::string constraints = "penalty";  // --constraints: penalty or epsilon
  std::string polish = "none";          // --polish: none, switch-times or decision
  std::string guess, hessian = "exact", scaling = "automatic";
  int max_nlp_iterations = 1000;
  double nlp_tolerance = 1e-8;
  bool quiet = false, reevaluate = false, clamp = false;
  // indirect shooting
  std::vector<double> costate_guess, multiplier_guess;
  std::vector<double> phase_end_guess, junction_multiplier_guess;
  double final_time_guess = 0.0, shooting_tolerance = 1e-10;
  int shooting_segments = 0, max_shooting_iterations = 200;
  int direct_player = 1;    ///< semi-direct: SemiDirectOptions::direct_player
  int searched_player = 1;  ///< pso on a game: GameSwarmOptions::searched_player
};

/// Registers solve's flags on `command`, bound to `args` (the help text is
/// the manual); `solve` and `reproduce` read run configs through them.
void add_solve_flags(CLI::App& command, SolveArgs& args, const ProblemRegistry& problems);

/// The swarm the registry gives the problem; PsoOptions' defaults and no
/// parameterization (static problems only) when it gives none.
SwarmSolveOptions registered_swarm(const ProblemRegistry& problems, const std::string& id);

/// The swarm flags over `opt`; the swarm's progress goes to `bar` (closed by
/// the caller after each swarm; null: none).
SwarmSolveOptions swarm_options(const SolveArgs& a, SwarmSolveOptions opt,
                                const std::shared_ptr<ProgressSlot>& bar);

/// The collocation flags over the registered problem's recommended mesh start.
CollocationOptions collocation_options(const SolveArgs& a, const ProblemRegistry& problems);

/// The guess-free semi-direct solve of game `a.id` as `solve --method
/// semi-direct` runs it (needs RegisteredProblem::semi_direct); progress on
/// `err` unless --quiet.
SemiDirectSolution derived_semi_direct(const SolveArgs& a, const ProblemRegistry& problems,
                                       std::ostream& err);

/// `solve GAME --method semi-direct` for a game whose registry entry derives
/// its semi-direct form (RegisteredProblem::semi_direct): solved guess-free,
/// checked by both best responses, printed and written as asked. Exit code 1
/// when the answer is not a checked saddle point.
int run_derived_semi_direct(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
                            std::ostream& err);

/// `solve GAME --method pso`: the max–min swarm (game_swarm.hpp) handed to
/// indirect shooting and checked by both best responses; printed and written
/// as asked. Exit code 1 when the answer is not a checked saddle point.
int run_game_swarm(const SolveArgs& a, const ProblemRegistry& problems, std::ostream& out,
                   std::ostream& err);

/// A game's shooting start from the max–min swarm under the flags (as
/// `solve GAME --method pso` runs it); throws Error, naming the guess flags,
/// when the swarm finds no checked saddle point.
IndirectGuess game_swarm_guess(const SolveArgs& a, const ProblemRegistry& problems,
                               std::ostream& err);

/// --method pso+gpm's options: the registered swarm under the swarm flags,
/// collocation under its flags, the restarts (callbacks aside).
GuessFreeOptions guess_free_options(const SolveArgs& a, const ProblemRegistry& problems,
                                    const std::shared_ptr<ProgressSlot>& bar);

}  // namespace fieldguide::app
