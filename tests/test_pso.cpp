// The swarm on the seed's Ackley tests (Table 2.1, Eq. 2.52) and its contract.
#include <gtest/gtest.h>

#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/optimize/penalty.hpp"
#include "fieldguide/optimize/pso.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "tests/test_support.hpp"

using namespace fieldguide;

namespace {
PsoFitness ackley_fitness(const Problem& p) {
  return [p](std::span<const double> r, int) { return p.mayer<double>(0.0, {}, r); };
}
PsoFitness penalized_constrained_ackley(const Problem& p, PenaltyOptions pen = {}) {
  return [p, pen](std::span<const double> r, int j) {
    double g[1], q[1];
    p.terminal_inequality<double>(0.0, {}, r, g);
    constraint_violations(g, {}, q);
    return p.mayer<double>(0.0, {}, r) + multistage_penalty(q, j, pen);
  };
}
}  // namespace

TEST(Penalty, StagesAndPowersFollowEq251) {
  const PenaltyOptions o;  // {10, 20, 100, 300}
  const double q[] = {0.0005, 0.05, 0.5, 2.0, 0.0, -1.0};
  // √4 · (10·0.0005 + 20·0.05 + 100·0.5 + 300·2²)
  EXPECT_NEAR(multistage_penalty(q, 4, o), 2.0 * (0.005 + 1.0 + 50.0 + 1200.0), 1e-12);
  double out[3];
  const double g[] = {-0.2, 0.3}, h[] = {-0.4};
  constraint_violations(g, h, out);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], 0.3);
  EXPECT_EQ(out[2], 0.4);
  // An undefined inequality is not a met one: it is penalized like a gross violation.
  const double undefined[] = {NAN};
  double q_nan[1];
  constraint_violations(undefined, {}, q_nan);
  EXPECT_GT(multistage_penalty(q_nan, 1, o), 0.0);
  PenaltyOptions bad;
  bad.stages = {10, 5, 100, 300};
  EXPECT_THROW(bad.validate(), Error);
}

TEST(Pso, AckleyTable21BothInertiaLaws) {
  const Problem p = seed::make_ackley();
  const PsoOptions s = seed::ackley_swarm().swarm;
  for (InertiaKind inertia : {InertiaKind::Random, InertiaKind::Linear}) {
    PsoOptions o;
    o.swarm_size = s.swarm_size;  // 50
    o.iterations = s.iterations;  // 200
    o.inertia = inertia;
    o.w_up = s.w_up;    // 0.8
    o.w_low = s.w_low;  // 0.1
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      o.seed = seed;
      const PsoSummary r = minimize_pso(ackley_fitness(p), p.info().parameter_bounds, o);
      EXPECT_LT(r.best_cost, 1e-6) << "seed " << seed;
      EXPECT_NEAR(r.best_decision[0], 0.0, 1e-6);
      EXPECT_NEAR(r.best_decision[1], 0.0, 1e-6);
      EXPECT_EQ(r.evaluations, 50L * 200);
      EXPECT_EQ(r.history_best_cost.size(), 200u);
      for (std::size_t k = 1; k < r.history_best_cost.size(); ++k)
        EXPECT_LE(r.history_best_cost[k], r.history_best_cost[k - 1]);
    }
  }
}

TEST(Pso, ConstrainedAckleyEq252) {
  const Problem p = seed::make_ackley_constrained();
  PsoOptions o;  // settings not given by the seed: Table 2.1's
  o.swarm_size = 50;
  o.iterations = 200;
  int hits = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    o.seed = seed;
    const PsoSummary r =
        minimize_pso(penalized_constrained_ackley(p), p.info().parameter_bounds, o);
    double g[1];
    p.terminal_inequality<double>(0.0, {}, r.best_decision, g);
    EXPECT_LE(g[0], 0.0);  // feasible
    if (std::abs(r.best_cost - 6.55965) < 1e-4 && std::abs(r.best_decision[0] - 1.97445) < 1e-3 &&
        std::abs(r.best_decision[1] - 1.97445) < 1e-3)
      ++hits;
  }
  // The seed reports its best of 10–15 runs; this swarm finds it from almost every seed.
  EXPECT_GE(hits, 9);  // 10 of 10 seeds on the development machine
}

TEST(Pso, ConstrainedAckleyByTheEpsilonLevelRule) {
  // The same problem with objective and violation kept apart: the ε-level
  // swarm reaches the seed's optimum 6.55965 at (1.97445, 1.97445), exactly
  // feasible, with no penalty weights to choose.
  const Problem p = seed::make_ackley_constrained();
  const PsoConstrainedFitness scored = [&p](std::span<const double> r, int) {
    double g[1];
    p.terminal_inequality<double>(0.0, {}, r, g);
    return PsoScore{p.mayer<double>(0.0, {}, r), std::max(0.0, g[0])};
  };
  PsoOptions o;
  o.swarm_size = 50;
  o.iterations = 200;
  int hits = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    o.seed = seed;
    const PsoSummary r = minimize_pso(scored, p.info().parameter_bounds, o);
    EXPECT_EQ(r.best_violation, 0.0);
    EXPECT_EQ(r.final_epsilon, 0.0);
    if (std::abs(r.best_cost - 6.55965) < 1e-4 && std::abs(r.best_decision[0] - 1.97445) < 1e-3)
      ++hits;
  }
  EXPECT_GE(hits, 9);
}

TEST(Pso, TheEpsilonLevelFallsToItsFinalLevelByItsControlFraction) {
  EpsilonLevel e;
  e.final_level = 1e-3;
  e.control_fraction = 0.5;
  e.exponent = 2.0;
  EXPECT_DOUBLE_EQ(e.at(25, 100, 4.0), 4.0 * 0.25);  // (1 − 25/50)² of the initial level
  EXPECT_NEAR(e.at(49, 100, 4.0), 4.0 * 0.02 * 0.02, 1e-15);
  EXPECT_EQ(e.at(50, 100, 4.0), 1e-3);
  EXPECT_EQ(e.at(10, 100, 0.0), 1e-3);  // never below the final level
  PsoOptions o;
  o.epsilon.control_fraction = 0.0;
  EXPECT_THROW(o.validate(), Error);
}

TEST(Pso, SameSeedSameResultForAnyThreadCount) {
  const Problem p = seed::make_ackley_constrained();
  PsoOptions o;
  o.swarm_size = 40;
  o.iterations = 60;
  o.seed = 7;
  const PsoSummary a = minimize_pso(penalized_constrained_ackley(p), p.info().parameter_bounds, o);
  o.threads = 2;
  const PsoSummary b = minimize_pso(penalized_constrained_ackley(p), p.info().parameter_bounds, o);
  EXPECT_EQ(a.best_decision, b.best_decision);
  EXPECT_EQ(a.history_best_cost, b.history_best_cost);
  o.seed = 8;
  const PsoSummary c = minimize_pso(penalized_constrained_ackley(p), p.info().parameter_bounds, o);
  EXPECT_NE(a.history_best_cost, c.history_best_cost);
}

TEST(Pso, NeighbourhoodsAreRingsAndTori) {
  using V = std::vector<int>;
  EXPECT_TRUE(pso_neighbourhoods(6, PsoTopology::Global)[3].empty());
  EXPECT_EQ(pso_neighbourhoods(10, PsoTopology::Ring)[0], (V{0, 1, 9}));
  EXPECT_EQ(pso_neighbourhoods(10, PsoTopology::Ring, 2)[9], (V{9, 0, 8, 1, 7}));
  // 12 particles on a 3 × 4 torus: 0 sees down 4, up 8, right 1, left 3.
  const auto torus = pso_neighbourhoods(12, PsoTopology::VonNeumann);
  EXPECT_EQ(torus[0], (V{0, 4, 8, 1, 3}));
  EXPECT_EQ(torus[5], (V{5, 9, 1, 6, 4}));
  // A prime count is one row: up and down are the particle itself.
  EXPECT_EQ(pso_neighbourhoods(7, PsoTopology::VonNeumann)[0], (V{0, 1, 6}));
}

TEST(Pso, ConstrictionIsClercAndKennedys) {
  EXPECT_NEAR(constriction_factor(2.05, 2.05), 0.7298437881, 1e-9);
  PsoOptions o;
  o.update = PsoUpdate::Constriction;  // c1 = c2 = 1.49445: phi < 4
  EXPECT_THROW(o.validate(), Error);
  o.c1 = o.c2 = 2.05;
  EXPECT_NO_THROW(o.validate());
  o.topology = PsoTopology::Ring;
  o.ring_neighbours = 25;  // the whole swarm of 50 and more
  EXPECT_THROW(o.validate(), Error);
}

TEST(Pso, EveryTopologyAndUpdateFindsAckleysMinimum) {
  // Ackley D = 13 (the bench's harder case), five seeds each: every variant
  // must end near the global minimum 0 at x = 0, and the local topologies
  // must not depend on the thread count either. 50 × 600, because local
  // topologies spread the best slowly: at the bench's 50 × 200 the ring's
  // worst seed is still at 1.9 (docs/benchmarks.md).
  const Problem p = seed::make_seed_problem("ackley", {{"dimension", "13"}});
  std::vector<std::vector<double>> histories;  // seed 1's, per topology and update
  for (PsoTopology topology : {PsoTopology::Global, PsoTopology::Ring, PsoTopology::VonNeumann})
    for (PsoUpdate update : {PsoUpdate::Inertia, PsoUpdate::Constriction}) {
      PsoOptions o;
      o.topology = topology;
      o.update = update;
      if (update == PsoUpdate::Constriction) o.c1 = o.c2 = 2.05;
      o.velocity_limit = 0.5;
      o.iterations = 600;
      double worst = 0;
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        o.seed = seed;
        worst = std::max(worst,
                         minimize_pso(ackley_fitness(p), p.info().parameter_bounds, o).best_cost);
      }
      EXPECT_LT(worst, 0.05) << to_string(topology) << ", " << to_string(update) << ": " << worst;
      o.threads = 2;
      const PsoSummary two = minimize_pso(ackley_fitness(p), p.info().parameter_bounds, o);
      o.threads = 1;
      const PsoSummary one = minimize_pso(ackley_fitness(p), p.info().parameter_bounds, o);
      EXPECT_EQ(one.history_best_cost, two.history_best_cost) << to_string(topology);
      o.seed = 1;
      histories.push_back(
          minimize_pso(ackley_fitness(p), p.info().parameter_bounds, o).history_best_cost);
    }
  // Each topology steers its swarm differently: no two of the six runs agree.
  for (std::size_t a = 0; a < histories.size(); ++a)
    for (std::size_t b = a + 1; b < histories.size(); ++b)
      EXPECT_NE(histories[a], histories[b]) << a << " and " << b;
}

TEST(Pso, NichesKeepALeaderInEveryBasin) {
  // Two basins, x < 0 a little worse: f = (x − 1)² for x ≥ 0, (x + 1)² + 0.1
  // for x < 0 (with a second, idle coordinate). Following the global best,
  // every particle drains into x = 1; with the basin as niche, the particles
  // whose personal bests lie left of 0 keep their own leader and refine
  // x = −1 to the same accuracy.
  auto f = [](std::span<const double> x, int) {
    return x[0] >= 0 ? (x[0] - 1) * (x[0] - 1) + x[1] * x[1]
                     : (x[0] + 1) * (x[0] + 1) + 0.1 + x[1] * x[1];
  };
  const std::vector<Interval> box{{-2.0, 2.0}, {-1.0, 1.0}};
  PsoOptions o;
  o.swarm_size = 30;
  o.iterations = 150;
  o.velocity_limit = 0.5;
  auto left_best = [&](const PsoSummary& s) {
    double best = kInf;
    for (std::size_t i = 0; i < s.personal_best_decisions.size(); ++i)
      if (s.personal_best_decisions[i][0] < 0) best = std::min(best, s.personal_best_costs[i]);
    return best;
  };
  const PsoSummary global = minimize_pso(f, box, o);
  o.topology = PsoTopology::Niches;
  EXPECT_THROW_MSG(minimize_pso(f, box, o), "needs a niche function");
  o.niche = [](std::span<const double> x) { return std::string(x[0] < 0 ? "left" : "right"); };
  const PsoSummary niches = minimize_pso(f, box, o);
  EXPECT_NEAR(global.best_cost, 0.0, 1e-8);
  EXPECT_NEAR(niches.best_cost, 0.0, 1e-8);
  EXPECT_NEAR(left_best(niches), 0.1, 1e-8);  // the left basin's own minimum
  EXPECT_GT(left_best(global), left_best(niches) + 1e-4);
}

TEST(Pso, StallStopAndFailedEvaluationsAreReported) {
  PsoOptions o;
  o.swarm_size = 10;
  o.iterations = 500;
  o.stall_tolerance = 1e-12;
  o.stall_iterations = 20;
  const std::vector<Interval> box{{-1, 1}, {-1, 1}};
  auto f = [](std::span<const double> r, int) {
    return r[0] > 0.9 ? std::nan("") : r[0] * r[0] + r[1] * r[1];
  };
  const PsoSummary s = minimize_pso(f, box, o);
  EXPECT_LT(s.iterations, 500);
  EXPECT_EQ(s.termination.rfind("stalled", 0), 0u);
  EXPECT_GT(s.failed_evaluations, 0);
  EXPECT_TRUE(std::isfinite(s.best_cost));
  o.swarm_size = 1;
  EXPECT_THROW(minimize_pso(f, box, o), Error);
  o.swarm_size = 10;
  EXPECT_THROW(minimize_pso(f, {{-1, kInf}}, o), Error);
}

// ---- direct shooting: the swarm on seed problems from bounds alone (reduced swarms)

#include "fieldguide/transcribe/shooting.hpp"
#include "fieldguide/transcribe/structure.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"

namespace {
// The problem's own shooting (parameterization, penalty) and inertia law on
// a swarm of the given size.
PsoSummary shoot(const Problem& p, const SwarmSolveOptions& setup, int swarm, int iterations,
                 std::uint64_t seed) {
  const ShootingOptions& so = setup.shooting;
  PsoOptions o;
  o.swarm_size = swarm;
  o.iterations = iterations;
  o.inertia = setup.swarm.inertia;
  o.w_up = setup.swarm.w_up;
  o.w_low = setup.swarm.w_low;
  o.seed = seed;
  o.threads = 2;
  return minimize_pso(
      [&](std::span<const double> r, int j) { return shooting_fitness(p, r, j, so); },
      shooting_bounds(p, so.parameterization), o);
}

// The size of a seed problem's search box in the dissertation's parameterization.
std::size_t dimension(const Problem& p, const SwarmSolveOptions& setup) {
  return shooting_bounds(p, setup.shooting.parameterization).size();
}
}  // namespace

TEST(DirectShooting, BoundsFollowTheSeedsLayout) {
  // D as the dissertation gives it; the two-link arm's 11 is its most, 2 × (s_val, n_s,
  // three switching times) + t_f (the dissertation reports 8 used).
  EXPECT_EQ(dimension(seed::make_max_energy_orbit(), seed::max_energy_orbit_swarm()), 13u);
  EXPECT_EQ(dimension(seed::make_solar_sail(), seed::solar_sail_swarm()), 8u);
  EXPECT_EQ(dimension(seed::make_b727_climb(), seed::b727_climb_swarm()), 14u);
  EXPECT_EQ(dimension(seed::make_multiburn_transfer(), seed::multiburn_transfer_swarm()), 21u);
  EXPECT_EQ(dimension(seed::make_two_link_arm(), seed::two_link_arm_swarm()), 11u);
  EXPECT_EQ(dimension(seed::make_aotv(), seed::aotv_swarm()), 15u);
}

TEST(DirectShooting, SwarmFindsTheMaxEnergyTransferFromBoundsAlone) {
  // The seed's settings (N = 200, n_iter = 50) and its protocol (best of
  // several runs; it used 10). J¹_COV = −0.09512 (Table 3.2). On the
  // development machine seed 1 gives −0.09569 and seeds 2–3 stall near −0.116.
  const Problem p = seed::make_max_energy_orbit();
  const SwarmSolveOptions setup = seed::max_energy_orbit_swarm();
  double best = kInf;
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    best = std::min(best, shoot(p, setup, 200, 50, seed).best_cost);
  const double energy = -best;
  EXPECT_LT(std::abs(energy - (-0.09512)) / 0.09512, 0.01) << "J1 = " << energy;
}
