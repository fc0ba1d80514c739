// Games from their bounds alone by the max–min swarm: the saddle point
// against its analytic value and against indirect shooting from the
// problem's stated guess, the swarm's value as a bound, the honest failures
// and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/game_swarm.hpp"
#include "simple_problems.hpp"

using namespace fieldguide;
using fieldguide::testing::SimpleMotionPursuit;

namespace {

// A small swarm (8 × 10) keeps the sanitizer run short; docs/benchmarks.md
// measures the default one over ten seeds.
GameSwarmOptions small_swarm() {
  GameSwarmOptions o;
  o.swarm.swarm_size = 8;
  o.swarm.iterations = 10;
  return o;
}
}  // namespace

TEST(GameSwarm, SimpleMotionPursuitFromBoundsAloneReachesTheAnalyticSaddlePoint) {
  const GameSwarmSolution s = solve_game_by_swarm(Problem{SimpleMotionPursuit{}}, small_swarm());
  ASSERT_TRUE(s.ok()) << s.brief_report();
  EXPECT_NEAR(s.value, std::sqrt(2.0), 1e-8) << s.brief_report();
  EXPECT_LE(s.check.gap, s.check.tolerance);
  // The evader's best program against the pursuer's exact answer cannot beat
  // the value; even this small swarm comes within 5 % (1.3634 with seed 1;
  // the constant heading π/4 is a spline, so more iterations close in).
  ASSERT_TRUE(s.swarm_value_accurate);
  EXPECT_LE(s.swarm_value, std::sqrt(2.0) + 1e-6);
  EXPECT_GT(s.swarm_value, 0.95 * std::sqrt(2.0));
  // Both headings along the line of sight on the shot extremal.
  for (std::size_t i = 0; i < s.shooting.trajectory.size(); i += 50) {
    EXPECT_NEAR(s.shooting.trajectory.control(i)[0], std::numbers::pi / 4, 1e-6) << i;
    EXPECT_NEAR(s.shooting.trajectory.control(i)[1], std::numbers::pi / 4, 1e-6) << i;
  }
  std::printf("%s", s.brief_report().c_str());
}

// §5.5 guess-free, against shooting from the problem's stated guess: the
// same saddle point, and the swarm's own value below it.
TEST(GameSwarm, BallisticPursuitFromBoundsAloneGivesTheIndirectSaddlePoint) {
  const Problem game = seed::make_ballistic_pursuit();
  const GameSwarmSolution s = solve_game_by_swarm(game, small_swarm());
  ASSERT_TRUE(s.ok()) << s.brief_report();
  const IndirectSolution ind =
      solve_indirect(game, *seed::field_recipe("ballistic-pursuit").shooting_guess, {});
  ASSERT_TRUE(ind.ok());
  EXPECT_NEAR(s.value, ind.final_time, 1e-8);
  for (std::size_t k = 0; k < ind.costate.size(); ++k)
    EXPECT_NEAR(s.shooting.costate[k], ind.costate[k], 1e-6) << k;
  EXPECT_TRUE(s.swarm_value_accurate);
  EXPECT_LE(s.swarm_value, ind.final_time + 1e-6);
  // The leader was re-answered from the naive start, so the swarm's score is
  // the refined response's, not a local optimum the evader exploited.
  EXPECT_NEAR(-s.swarm.best_cost, s.swarm_value, 1e-3 * s.swarm_value);
  std::printf("%s", s.brief_report().c_str());
}

// §5.6, the same from its bounds with the default swarm (about 12 s here;
// the sanitizer run skips it, as it does the other longest tests).
TEST(GameSwarm, OrbitalPursuitFromBoundsAloneGivesTheIndirectSaddlePoint) {
  const Problem game = seed::make_orbital_pursuit();
  const GameSwarmSolution s = solve_game_by_swarm(game);
  ASSERT_TRUE(s.ok()) << s.brief_report();
  const IndirectSolution ind =
      solve_indirect(game, *seed::field_recipe("orbital-pursuit").shooting_guess, {});
  ASSERT_TRUE(ind.ok());
  EXPECT_NEAR(s.value, ind.final_time, 1e-8);
  EXPECT_TRUE(s.swarm_value_accurate);
  EXPECT_LE(s.swarm_value, ind.final_time + 1e-6);
  std::printf("%s", s.brief_report().c_str());
}

// Searching the pursuer: its program held along +x from the origin is one
// no evader's open-loop response can meet, so there is nothing to score.
TEST(GameSwarm, AProgramTheOtherPlayerCannotAnswerIsReportedNotScored) {
  GameSwarmOptions o;
  o.searched_player = 0;
  const GameSwarmSolution s = solve_game_by_swarm(Problem{SimpleMotionPursuit{}}, o);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.status, GameSwarmStatus::SwarmFailed) << s.brief_report();
  EXPECT_NE(s.detail.find("held mid-bounds did not converge"), std::string::npos) << s.detail;
  EXPECT_TRUE(std::isnan(s.value));
}

namespace {
std::string refusal(const Problem& game, const GameSwarmOptions& o = {}) {
  try {
    solve_game_by_swarm(game, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST(GameSwarm, WhatTheSwarmCannotSearchIsRefusedByName) {
  EXPECT_NE(
      refusal(Problem{fieldguide::testing::SimpleMotionWithoutPlayers{}}).find("is not a game"),
      std::string::npos);
  EXPECT_NE(refusal(Problem{fieldguide::testing::SimpleMotionUnboundedEvader{}}).find("'theta_E'"),
            std::string::npos);
  GameSwarmOptions o;
  o.coefficients = 2;
  EXPECT_NE(refusal(Problem{SimpleMotionPursuit{}}, o).find("coefficients"), std::string::npos);
  o = {};
  o.searched_player = 2;
  EXPECT_NE(refusal(Problem{SimpleMotionPursuit{}}, o).find("searched_player"), std::string::npos);
  o = {};
  o.swarm.threads = 2;  // every particle is an IPOPT solve: not thread-safe
  EXPECT_NE(refusal(Problem{SimpleMotionPursuit{}}, o).find("threads"), std::string::npos);
  o = {};
  o.horizon_factor = 0.5;
  EXPECT_NE(refusal(Problem{SimpleMotionPursuit{}}, o).find("horizon_factor"), std::string::npos);
}
