#include "solve_args.hpp"

#include <algorithm>
#include <cstdio>

#include "commands.hpp"
#include "config.hpp"
#include "fieldguide/core/error.hpp"

namespace fieldguide::app {

SwarmSolveOptions registered_swarm(const ProblemRegistry& problems, const std::string& id) {
  const RegisteredProblem* entry = problems.find(id);
  return entry && entry->swarm ? *entry->swarm : SwarmSolveOptions{};
}

SwarmSolveOptions swarm_options(const SolveArgs& a, SwarmSolveOptions opt,
                                const std::shared_ptr<ProgressSlot>& bar) {
  if (a.swarm) opt.swarm.swarm_size = a.swarm;
  if (a.iterations) opt.swarm.iterations = a.iterations;
  if (!a.inertia.empty()) {
    if (a.inertia != "random" && a.inertia != "linear")
      throw Error("--inertia must be 'random' or 'linear', not '" + a.inertia + "'");
    opt.swarm.inertia = a.inertia == "random" ? InertiaKind::Random : InertiaKind::Linear;
  }
  opt.swarm.topology = a.topology == "ring"          ? PsoTopology::Ring
                       : a.topology == "von-neumann" ? PsoTopology::VonNeumann
                       : a.topology == "niches"      ? PsoTopology::Niches
                                                     : PsoTopology::Global;
  if (a.update == "constriction") {
    // Clerc–Kennedy's usual constants; the problem's c1, c2 suit the inertia update.
    opt.swarm.update = PsoUpdate::Constriction;
    opt.swarm.c1 = opt.swarm.c2 = 2.05;
  }
  if (a.w_up) opt.swarm.w_up = a.w_up;
  if (a.w_low) opt.swarm.w_low = a.w_low;
  opt.swarm.seed = a.seed;
  opt.swarm.threads = a.threads;
  opt.swarm.velocity_limit = a.velocity_limit;
  opt.swarm.draw = a.draw == "per-particle" ? PsoDraw::PerParticle : PsoDraw::PerComponent;
  if (a.clamp) opt.shooting.clamp_controls = true;
  opt.shooting.constraints = swarm_constraints_from_string(a.constraints);
  opt.polish = swarm_polish_from_string(a.polish);
  if (!a.penalty_stages.empty()) {
    if (a.penalty_stages.size() != 4)
      throw Error("--penalty-stages takes 4 values (upsilon 1..4), got " +
                  std::to_string(a.penalty_stages.size()));
    std::copy(a.penalty_stages.begin(), a.penalty_stages.end(),
              opt.shooting.penalty.stages.begin());
    opt.shooting.penalty.validate();
  }
  if (a.reevaluate) opt.swarm.reevaluate_bests = true;
  if (bar)
    opt.swarm.on_iteration = [bar, n = opt.swarm.iterations](int j, double best) {
      char text[48];
      std::snprintf(text, sizeof text, "best F %.8g", best);
      bar->update(j, n, text);
    };
  return opt;
}

CollocationOptions collocation_options(const SolveArgs& a, const ProblemRegistry& problems) {
  CollocationOptions o;
  o.start = problems.find(a.id)->collocation_start;
  o.nodes = a.nodes;
  o.segments = a.segments;
  o.presolve_nodes = a.presolve_nodes;
  o.naive_start = a.naive_start;
  o.refinement = a.mesh;
  o.nlp.exact_hessian = a.hessian == "exact";
  o.nlp.scaling = nlp_scaling_from_string(a.scaling);
  o.nlp.max_iterations = a.max_nlp_iterations;
  o.nlp.tolerance = a.nlp_tolerance;
  return o;
}

GuessFreeOptions guess_free_options(const SolveArgs& a, const ProblemRegistry& problems,
                                    const std::shared_ptr<ProgressSlot>& bar) {
  GuessFreeOptions g;
  g.swarm = swarm_options(a, registered_swarm(problems, a.id), bar);
  g.swarm.swarm.seed = a.seed;
  g.collocation = collocation_options(a, problems);
  g.restarts = a.restarts;
  g.max_restarts = a.max_restarts;
  g.structures = a.structures;
  return g;
}

void add_solve_flags(CLI::App& cmd, SolveArgs& a, const ProblemRegistry& problems) {
  cmd.add_option("id", a.id, "Problem id (see 'fieldguide list').")->required();
  cmd.add_option("--method", a.method,
                 "pso: particle swarm on direct shooting, no guess needed.\n"
                 "gpm: Gauss pseudospectral collocation solved by IPOPT (from --guess, or a\n"
                 "naive start). pso+gpm: the swarm, then collocation started from its answer.\n"
                 "indirect: shooting on the minimum principle's boundary-value problem (costates\n"
                 "from collocation, or the problem's guess for games). semi-direct: a game's\n"
                 "semi-direct form (one player's necessary conditions) on collocation, derived\n"
                 "from the game where its registry entry can, guess-free and checked by both\n"
                 "players' best responses. pso on a game: a max-min swarm over one player's\n"
                 "program (--searched-player), each particle scored by the other's best\n"
                 "response, then indirect shooting from its costates, checked likewise.\n"
                 "Default: pso when the problem's registry entry asks for its swarm first (the\n"
                 "dissertation's swarm problems) and it fits the problem as built, else gpm.")
      ->check(CLI::IsMember({"pso", "gpm", "pso+gpm", "indirect", "semi-direct"}));
  cmd.add_option("--nodes", a.nodes,
                 "LG nodes per segment for gpm (one value for all phases, or one per phase).\n"
                 "Fixes the mesh: no refinement. Default: the mesh is refined (see\n"
                 "--mesh-tolerance), starting from the problem's declared mesh, else 10\n"
                 "segments of 4 nodes per phase.")
      ->expected(1, 16);
  cmd.add_option("--segments", a.segments,
                 "Equal mesh segments per phase (one value for all phases, or one per phase;\n"
                 "default: the problem's, else 1 with --nodes and 10 when refining).")
      ->expected(1, 16);
  cmd.add_option("--mesh-tolerance", a.mesh.tolerance,
                 "Mesh refinement stops when every segment's relative error estimate is\n"
                 "at most this.")
      ->capture_default_str();
  cmd.add_option("--max-mesh-iterations", a.mesh.max_iterations,
                 "Most NLP solves of mesh refinement (the first mesh included).")
      ->capture_default_str();
  cmd.add_option("--min-segment-nodes", a.mesh.min_nodes,
                 "LG nodes of a segment that refinement creates by splitting.")
      ->capture_default_str();
  cmd.add_option("--max-segment-nodes", a.mesh.max_nodes,
                 "Most LG nodes in a segment before refinement splits it.")
      ->capture_default_str();
  cmd.add_option("--max-segments", a.mesh.max_segments,
                 "Refinement stops (status 'segment limit') before a mesh with more segments.")
      ->capture_default_str();
  cmd.add_option("--lower-margin", a.mesh.lower_margin,
                 "Lower the degree of a segment whose error is below this multiple of the\n"
                 "mesh tolerance while refinement goes on elsewhere (0: never; it can make\n"
                 "refinement cycle on bang-bang problems).")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999999));
  cmd.add_option("--merge-margin", a.mesh.merge_margin,
                 "Merge two neighbouring segments whose errors are below this multiple of the\n"
                 "mesh tolerance into one when a single polynomial already reproduces both\n"
                 "to it, while refinement goes on elsewhere (0: never; larger margins can make\n"
                 "refinement cycle).")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.999999));
  cmd.add_flag(
      "--no-refine", [&a](std::int64_t) { a.mesh.enabled = false; },
      "Solve once on the starting mesh (its error is still estimated and reported).");
  cmd.add_option("--presolve-nodes", a.presolve_nodes,
                 "Without --guess, a mesh of more than 60 nodes per segment is first solved\n"
                 "with this many from the naive start, and that solution starts it (0: off).")
      ->capture_default_str();
  add_naive_start_option(cmd, a.naive_start);
  cmd.add_option("--guess", a.guess,
                 "Trajectory CSV to start collocation from (e.g. the --csv of an earlier solve);\n"
                 "with --method indirect, the collocation whose costates start shooting.");
  cmd.add_option("--hessian", a.hessian,
                 "exact (second derivatives by dual numbers) or limited-memory (IPOPT's L-BFGS).")
      ->capture_default_str()
      ->check(CLI::IsMember({"exact", "limited-memory"}));
  cmd.add_option("--scaling", a.scaling,
                 "NLP scaling: automatic (a problem already of order one, every bound\n"
                 "width within [1e-3, 1e3], keeps IPOPT's gradient-based scaling; any other,\n"
                 "e.g. in SI units, is rescaled: variables by 1/width of finite bounds,\n"
                 "defects like their states, every other row and the objective by its\n"
                 "largest scaled derivative at the start), gradient-based (IPOPT's), user\n"
                 "(variables by 1/width only), none.")
      ->capture_default_str()
      ->check(CLI::IsMember({"gradient-based", "user", "automatic", "none"}));
  cmd.add_option("--max-nlp-iterations", a.max_nlp_iterations, "IPOPT iteration limit.")
      ->capture_default_str();
  cmd.add_option("--nlp-tolerance", a.nlp_tolerance, "IPOPT convergence tolerance (tol).")
      ->capture_default_str();
  cmd.add_option("--swarm", a.swarm, "Swarm size N (default: the problem's).");
  cmd.add_option("--iterations", a.iterations, "Swarm iterations n_iter (default: the problem's).");
  cmd.add_option("--inertia", a.inertia,
                 "Inertia law: random (Eq. 2.5) or linear (Eq. 2.6) (default: the problem's).");
  cmd.add_option("--topology", a.topology,
                 "Whose best each particle follows: global (the seed's), ring (itself and one\n"
                 "neighbour on each side), von-neumann (four neighbours on a torus) or niches\n"
                 "(the best of the particles whose personal bests select the same control\n"
                 "structure: each structure keeps its own leader). Local topologies keep\n"
                 "several basins longer and converge more slowly.")
      ->capture_default_str()
      ->check(CLI::IsMember({"global", "ring", "von-neumann", "niches"}));
  cmd.add_option("--velocity-update", a.update,
                 "inertia (the seed's, Eqs. 2.3-2.6) or constriction (Clerc-Kennedy,\n"
                 "c1 = c2 = 2.05, chi = 0.7298; --inertia is then unused).")
      ->capture_default_str()
      ->check(CLI::IsMember({"inertia", "constriction"}));
  cmd.add_option("--w-up", a.w_up, "Linear inertia start value (default: the problem's).");
  cmd.add_option("--w-low", a.w_low, "Linear inertia end value (default: the problem's).");
  cmd.add_option("--seed", a.seed, "Random seed; the same seed gives the same answer.")
      ->capture_default_str();
  cmd.add_option("--restarts", a.restarts,
                 "Independent swarms with seeds S, S+1, ...; the best answer is kept (the seed\n"
                 "reported the best of 10). With pso+gpm each swarm is refined by collocation.")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd.add_option("--max-restarts", a.max_restarts,
                 "pso+gpm: while no start has given an accurate answer (converged, mesh\n"
                 "tolerance met, re-flight agrees), run more swarms, up to this many in all.")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd.add_option("--structures", a.structures,
                 "pso+gpm: refine the swarm's best of up to this many distinct structures.")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  cmd.add_option("--threads", a.threads,
                 "Threads evaluating the swarm (the answer does not depend on it).")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd.add_option("--variant", a.variants,
                 "KEY=VALUE: the spec's alternative readings, e.g. lift=quadratic. " +
                     problems.variants_help())
      ->expected(1)
      ->take_all();
  cmd.add_option("--json", a.json, "Write the result as JSON here (keys: docs/cli.md).");
  cmd.add_option("--csv", a.csv, "Write the re-flown optimal trajectory as CSV here.");
  cmd.add_option("--velocity-limit", a.velocity_limit,
                 "Velocity clamp as a fraction of each search-box width (the seed: 1).")
      ->capture_default_str();
  cmd.add_option("--penalty-stages", a.penalty_stages,
                 "The four penalty weights upsilon1 < ... < upsilon4 of Eq. 2.51 (default: the\n"
                 "problem's, {10, 20, 100, 300} when the seed gives none).")
      ->expected(4)
      ->delimiter(',');
  cmd.add_option("--constraints", a.constraints,
                 "How the swarm weighs constraint violations: penalty (the seed's multi-stage\n"
                 "penalty of Eq. 2.50) or epsilon (objective and largest violation compared\n"
                 "apart by Takahama and Sakai's epsilon-level rule, the level falling to the\n"
                 "feasibility tolerance by half the iterations; beyond the seed).")
      ->capture_default_str()
      ->check(CLI::IsMember({"penalty", "epsilon"}));
  cmd.add_option("--polish", a.polish,
                 "What is done with the swarm's best before it is reported: none (the seed's),\n"
                 "or switch-times (bang-bang problems: its switch times optimized in that\n"
                 "parameterization by IPOPT on exact arc flights, arcs it does not need\n"
                 "removed; kept when it meets the constraints exactly), or decision (B-spline\n"
                 "and burn/coast problems: its coefficients, times and parameters optimized by\n"
                 "IPOPT with its structure genes held, on flights; kept when it meets the\n"
                 "constraints to the feasibility tolerance).")
      ->capture_default_str()
      ->check(CLI::IsMember({"none", "switch-times", "decision"}));
  cmd.add_option("--draw", a.draw,
                 "When the random factors of Eq. 2.3 are drawn: per-component (default) or\n"
                 "per-particle [A].")
      ->capture_default_str()
      ->check(CLI::IsMember({"per-component", "per-particle"}));
  cmd.add_flag("--clamp-controls", a.clamp,
               "Saturate the decoded controls at the problem's control bounds [A].");
  cmd.add_flag("--reevaluate-bests", a.reevaluate,
               "Re-score personal bests each iteration with the current penalty weight h(j)\n"
               "(the seed keeps the score from when a best was found) [A].");
  cmd.add_option("--costate", a.costate_guess,
                 "indirect: guess of the initial costates lambda(t0), one per state.")
      ->delimiter(',');
  cmd.add_option("--multipliers", a.multiplier_guess,
                 "indirect: guess of the terminal multipliers nu, one per terminal constraint.")
      ->delimiter(',');
  cmd.add_option("--final-time-guess", a.final_time_guess, "indirect: guess of a free final time.");
  cmd.add_option("--phase-end-guess", a.phase_end_guess,
                 "indirect, several phases: guess of every phase's end time (the last is t_f).")
      ->delimiter(',');
  cmd.add_option("--junction-multipliers", a.junction_multiplier_guess,
                 "indirect, several phases: guess of each junction's equality multipliers,\n"
                 "junction after junction.")
      ->delimiter(',');
  cmd.add_option("--shooting-segments", a.shooting_segments,
                 "indirect: multiple-shooting segments per phase (default 1: simple shooting).")
      ->check(CLI::Range(1, 1000));
  cmd.add_option("--max-shooting-iterations", a.max_shooting_iterations,
                 "indirect: Levenberg-Marquardt iteration limit.")
      ->capture_default_str();
  cmd.add_option("--direct-player", a.direct_player,
                 "semi-direct: whose controls the NLP chooses (1, the maximizer, as Ghosh\n"
                 "2013 5.5; 0 may land on an answer of the other player that is stationary\n"
                 "but not its best, which the saddle-point check then reports).")
      ->capture_default_str()
      ->check(CLI::Range(0, 1));
  cmd.add_option("--searched-player", a.searched_player,
                 "pso on a game: whose open-loop program the swarm searches (1, the\n"
                 "maximizer, whom a faster pursuer can always answer; the swarm's value then\n"
                 "estimates the game's from below). The other player answers each particle\n"
                 "by collocation.")
      ->capture_default_str()
      ->check(CLI::Range(0, 1));
  cmd.add_option("--shooting-tolerance", a.shooting_tolerance,
                 "indirect: stop when every boundary condition holds to this.")
      ->capture_default_str();
  cmd.add_flag("--quiet", a.quiet, "No progress lines.");
  add_config_option(cmd, a.config);
}

}  // namespace fieldguide::app
