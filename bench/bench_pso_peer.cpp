// Our particle swarm against pagmo2's pso_gen on the same unconstrained
// fitness, in one run: Ackley D = 13 (cheap fitness: engine overhead shows)
// and the §3.2 direct-shooting fitness (integration dominates). Equal
// evaluation budgets; both single-threaded so time per evaluation compares.
//
// Engines: ours at the seed's settings (global best, inertia, velocity clamp =
// box width), ours with the clamp at 0.2 of the width, then ours and pagmo's
// pso_gen pairwise with the same topology (global best, ring of 2 + 2
// neighbours = pagmo's lbest with neighb_param 4, von Neumann) and the same
// update (Clerc–Kennedy constriction, c1 = c2 = 2.05, clamp 0.5 = pagmo's
// defaults).
//
// Usage: bench_pso_peer [--runs R] [--json out.json]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <string>
#include <vector>

#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// pagmo wants a value type with fitness() and get_bounds().
struct PagmoAdapter {
  const fieldguide::Problem* problem = nullptr;
  fieldguide::ShootingOptions shooting;
  std::vector<double> lower, upper;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const double f = fieldguide::shooting_fitness(*problem, x, 1, shooting);
    return {std::isfinite(f) ? f : 1e20};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
};

struct Outcome {
  double best, seconds;
  long evaluations;
};

struct Engine {
  const char* name;
  bool pagmo = false;
  double velocity_limit = 1.0;
  fieldguide::PsoTopology topology = fieldguide::PsoTopology::Global;
  fieldguide::PsoUpdate update = fieldguide::PsoUpdate::Inertia;
  unsigned pagmo_neighbourhood = 1;  // 1 gbest, 2 lbest, 3 von Neumann
};

// `setup` is the problem's own swarm (its parameterization, penalty and inertia law).
Outcome run_ours(const fieldguide::Problem& p, const fieldguide::SwarmSolveOptions& setup, int N,
                 int iters, unsigned seed, const Engine& e) {
  fieldguide::SwarmSolveOptions o = setup;
  o.swarm.velocity_limit = e.velocity_limit;
  o.swarm.topology = e.topology;
  o.swarm.ring_neighbours = 2;
  o.swarm.update = e.update;
  if (e.update == fieldguide::PsoUpdate::Constriction) o.swarm.c1 = o.swarm.c2 = 2.05;
  o.swarm.swarm_size = N;
  o.swarm.iterations = iters;
  o.swarm.seed = seed;
  o.swarm.threads = 1;
  const auto bounds = fieldguide::shooting_bounds(p, o.shooting.parameterization);
  const auto t0 = Clock::now();
  const auto s = fieldguide::minimize_pso(
      [&](std::span<const double> d, int j) {
        return fieldguide::shooting_fitness(p, d, j, o.shooting);
      },
      bounds, o.swarm);
  return {s.best_cost, std::chrono::duration<double>(Clock::now() - t0).count(), s.evaluations};
}

Outcome run_pagmo(const fieldguide::Problem& p, const fieldguide::SwarmSolveOptions& setup, int N,
                  int iters, unsigned seed, unsigned neighbourhood) {
  PagmoAdapter a;
  a.problem = &p;
  a.shooting = setup.shooting;
  for (const auto& b : fieldguide::shooting_bounds(p, a.shooting.parameterization)) {
    a.lower.push_back(b.lower);
    a.upper.push_back(b.upper);
  }
  const auto t0 = Clock::now();
  pagmo::problem prob{a};
  pagmo::population pop{prob, static_cast<pagmo::population::size_type>(N), seed};
  // The given topology; the rest are pagmo's defaults (constriction variant
  // 5, ω = 0.7298, η1 = η2 = 2.05, max_vel 0.5, neighb_param 4).
  pagmo::pso_gen algo{static_cast<unsigned>(iters - 1),
                      0.7298,
                      2.05,
                      2.05,
                      0.5,
                      5u,
                      neighbourhood,
                      4u,
                      false,
                      seed};
  pop = algo.evolve(pop);
  return {pop.champion_f()[0], std::chrono::duration<double>(Clock::now() - t0).count(),
          static_cast<long>(pop.get_problem().get_fevals())};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 10;
  std::string json_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_pso_peer [--runs R] [--json out.json]\n");
      return 2;
    }
  }
  struct Case {
    const char* name;
    fieldguide::Problem problem;
    fieldguide::SwarmSolveOptions swarm;  // the seed's (its shooting; N and n_iter are below)
    int N, iters;
  };
  std::vector<Case> cases = {
      {"ackley D=13", fieldguide::seed::make_seed_problem("ackley", {{"dimension", "13"}}),
       fieldguide::seed::swarm_options("ackley").value(), 50, 200},
      {"3.2 max-energy-orbit", fieldguide::seed::make_seed_problem("max-energy-orbit"),
       fieldguide::seed::swarm_options("max-energy-orbit").value(), 200, 50}};
  using fieldguide::PsoTopology, fieldguide::PsoUpdate;
  const PsoUpdate constriction = PsoUpdate::Constriction;
  const std::vector<Engine> engines = {
      {"fieldguide"},
      {"fg-v0.2", false, 0.2},
      {"fg-gbest-cc", false, 0.5, PsoTopology::Global, constriction},
      {"pagmo-gbest", true, 0.5, PsoTopology::Global, constriction, 1},
      {"fg-ring-cc", false, 0.5, PsoTopology::Ring, constriction},
      {"pagmo-lbest", true, 0.5, PsoTopology::Ring, constriction, 2},
      {"fg-vn-cc", false, 0.5, PsoTopology::VonNeumann, constriction},
      {"pagmo-vn", true, 0.5, PsoTopology::VonNeumann, constriction, 3}};
  nlohmann::json out = nlohmann::json::array();
  std::printf("%-22s %-12s %5s %12s %12s %12s %12s %10s\n", "fitness", "engine", "runs", "best J",
              "median J", "worst J", "us/eval", "evals");
  for (const Case& c : cases) {
    for (const Engine& e : engines) {
      std::vector<double> J;
      double seconds = 0;
      long evals = 0;
      for (int r = 1; r <= runs; ++r) {
        const Outcome o =
            e.pagmo ? run_pagmo(c.problem, c.swarm, c.N, c.iters, r, e.pagmo_neighbourhood)
                    : run_ours(c.problem, c.swarm, c.N, c.iters, r, e);
        J.push_back(o.best);
        seconds += o.seconds;
        evals += o.evaluations;
      }
      std::sort(J.begin(), J.end());
      const double us = 1e6 * seconds / static_cast<double>(evals);
      const char* name = e.name;
      std::printf("%-22s %-12s %5d %12.6g %12.6g %12.6g %12.3f %10ld\n", c.name, name, runs,
                  J.front(), J[J.size() / 2], J.back(), us, evals / runs);
      out.push_back({{"fitness", c.name},
                     {"engine", name},
                     {"runs", runs},
                     {"swarm", c.N},
                     {"iterations", c.iters},
                     {"best", J.front()},
                     {"median", J[J.size() / 2]},
                     {"worst", J.back()},
                     {"microseconds_per_evaluation", us},
                     {"evaluations_per_run", evals / runs}});
    }
  }
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << "\n";
  return 0;
}
