// Guess-free swarm solutions on reduced swarms: the structure chosen and J
// within a stated tolerance of an independent truth (collocation or the
// calculus of variations).
#include <gtest/gtest.h>

#include "fieldguide/transcribe/swarm_solver.hpp"
#include "problems/seed_problems.hpp"

using namespace fieldguide;

TEST(SwarmSolve, MaxEnergyOrbitNearCalculusOfVariations) {
  // J_COV = −0.09512 (seed §3.2). The seed's N × n_iter = 200 × 50 with a
  // tighter velocity clamp reaches it within 0.5 % (10 seeds: 0.05–0.25 %).
  const Problem p = seed::make_max_energy_orbit();
  SwarmSolveOptions o = swarm_solve_defaults(p);
  o.swarm.velocity_limit = 0.2;
  o.swarm.threads = 2;
  const SwarmSolution s = solve_by_swarm(p, o);
  EXPECT_EQ(s.status, "converged");
  EXPECT_NEAR(-s.objective, -0.09512, 0.005 * 0.09512);
  ASSERT_EQ(s.program.chosen.kind, ControlKind::BSpline);
  EXPECT_EQ(s.swarm.history_best_cost.size(), 50u);
  // The history is monotone: gbest never gets worse.
  for (std::size_t j = 1; j < s.swarm.history_best_cost.size(); ++j)
    EXPECT_LE(s.swarm.history_best_cost[j], s.swarm.history_best_cost[j - 1]);
}

TEST(SwarmSolve, SameSeedSameAnswerForAnyThreadCount) {
  const Problem p = seed::make_solar_sail();
  SwarmSolveOptions o = swarm_solve_defaults(p);
  o.swarm.swarm_size = 40;
  o.swarm.iterations = 10;
  o.swarm.threads = 1;
  const SwarmSolution a = solve_by_swarm(p, o);
  o.swarm.threads = 2;
  const SwarmSolution b = solve_by_swarm(p, o);
  EXPECT_EQ(a.swarm.best_decision, b.swarm.best_decision);
  EXPECT_EQ(a.objective, b.objective);
}

TEST(SwarmSolve, StaticProblemHasNoFlight) {
  const Problem p = seed::make_ackley_constrained();
  SwarmSolveOptions o = swarm_solve_defaults(p);
  o.swarm.swarm_size = 50;
  o.swarm.iterations = 100;
  const SwarmSolution s = solve_by_swarm(p, o);
  EXPECT_NEAR(s.objective, 6.55965, 1e-3);
  EXPECT_EQ(s.status, "converged");
}

TEST(SwarmSolve, FailedIntegrationsAreCountedAndFinite) {
  // The B-727 box contains controls that stall the aircraft (V → 0): those
  // evaluations fail, are scored finite, and are counted.
  const Problem p = seed::make_b727_climb();
  SwarmSolveOptions o = swarm_solve_defaults(p);
  o.swarm.swarm_size = 40;
  o.swarm.iterations = 3;
  const SwarmSolution s = solve_by_swarm(p, o);
  EXPECT_GT(s.swarm.failed_evaluations, 0);
  EXPECT_TRUE(std::isfinite(s.swarm.best_cost));
}

TEST(SwarmSolve, GeneHistoryNamesEveryCategoricalGene) {
  const std::vector<GeneSlot> g = categorical_genes(seed::make_multiburn_transfer());
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].name, "burn count");
  EXPECT_EQ(g[0].index, 12);
  const std::vector<GeneSlot> arm = categorical_genes(seed::make_two_link_arm());
  ASSERT_EQ(arm.size(), 4u);
  EXPECT_EQ(arm[3].name, "switches u2");
}
