// Indirect shooting over several phases: the costates jump at a junction
// condition by its multiplier, and each free phase end satisfies its
// Hamiltonian condition. Checked against closed forms and collocation.
#include <gtest/gtest.h>

#include <cmath>

#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/solution_reports.hpp"
#include "simple_problems.hpp"
#include "test_support.hpp"

using namespace fieldguide;
using fieldguide::testing::Waypoint;

namespace {

Waypoint free_legs(Interval leg = {0.5, 5.0}) {
  Waypoint w;
  w.time_cost = true;
  w.leg = leg;
  return w;
}

// A moving waypoint, x(t_1) = 1 + t_1/2, and the legs' dynamics differ (the
// second leg drags: v' = u − v/2), so ∂c/∂t enters the junction's
// Hamiltonian condition and each phase has its own costate equations.
struct MovingWaypoint : Waypoint {
  MovingWaypoint() {
    time_cost = true;
    leg = {0.5, 5.0};
  }
  template <typename T>
  void dynamics(int phase, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = phase == 0 ? u[0] : u[0] - 0.5 * x[1];
  }
  template <typename T>
  void junction(int, const T& t, std::span<const T> x, std::span<const T>, std::span<T> c) const {
    c[0] = x[0] - 1.0 - 0.5 * t;
  }
};

// Passing x ≥ 1 at the junction: an inequality shooting cannot take.
struct AtLeastOne : Waypoint {
  static constexpr int kJunction = 0, kJunctionInequality = 1;
  ProblemInfo info() const {
    ProblemInfo i = Waypoint::info();
    i.junction_names.clear();
    i.junction_inequality_names = {"1 - x"};
    return i;
  }
  template <typename T>
  void junction_inequality(int, const T&, std::span<const T> x, std::span<const T>,
                           std::span<T> c) const {
    c[0] = 1.0 - x[0];
  }
};

// The there-and-back (x = 1 at the junction, least time, |u| ≤ 1)
// with the minimum principle's bang-bang steering.
struct ThereAndBackShot : fieldguide::testing::ThereAndBack {
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    u[0] = lam[1] > 0.0 ? T(-1.0) : T(1.0);
  }
};

}  // namespace

TEST(IndirectPhases, AWaypointMakesTheCostatesJumpByItsMultiplier) {
  const Problem p{Waypoint{}};
  const IndirectSolution s = solve_indirect(p, {});
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(s.objective, 24.0, 1e-8);
  ASSERT_EQ(s.phase_end.size(), 2u);
  EXPECT_NEAR(s.phase_end[0], 1.0, 1e-14);
  EXPECT_NEAR(s.final_time, 2.0, 1e-14);
  EXPECT_NEAR(s.costate[0], -24.0, 1e-8);
  EXPECT_NEAR(s.costate[1], -12.0, 1e-8);
  ASSERT_EQ(s.junction_multipliers.size(), 1u);
  EXPECT_NEAR(s.junction_multipliers[0], -48.0, 1e-7);
  EXPECT_NEAR(s.multipliers[0], 24.0, 1e-7);
  EXPECT_NEAR(s.multipliers[1], -12.0, 1e-7);
  // The junction is sampled on both sides: x = 1 there, λ_x from −24 to +24.
  EXPECT_NEAR(s.trajectory.state_at(1.0)[0], 1.0, 1e-9);
  const std::vector<double> ends = s.trajectory.phase_boundaries();
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_NEAR(ends[0], 1.0, 1e-14);
  EXPECT_NEAR(s.trajectory.costate(0)[0], -24.0, 1e-8);
  EXPECT_NEAR(s.trajectory.costate(s.trajectory.size() - 1)[0], 24.0, 1e-7);
  EXPECT_LT(s.hamiltonian_drift, 1e-8);
}

TEST(IndirectPhases, SegmentsOfAPhaseEndExactlyAtItsJunction) {
  // Fixed legs of 5.9 in 3 segments each (5.9 · 3 / 3 rounds past 5.9):
  // J = 24 / 5.9³, and the junction's two samples share its time.
  Waypoint w;
  w.leg = Interval::fixed(5.9);
  const Problem p{w};
  IndirectOptions o;
  o.segments = 3;
  const IndirectSolution s = solve_indirect(p, {}, o);
  ASSERT_TRUE(s.ok()) << s.failure();
  EXPECT_NEAR(s.objective, 24.0 / (5.9 * 5.9 * 5.9), 1e-10);
  const std::vector<double> ends = s.trajectory.phase_boundaries();
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_EQ(ends[0], 5.9);
  EXPECT_EQ(s.trajectory.final_time(), s.final_time);
}

TEST(IndirectPhases, FreeLegsMeetTheirHamiltonianConditions) {
  const Problem p{free_legs()};
  const double leg = std::sqrt(6.0);
  // From collocation's costates, ends and the junction's ν fitted to its jump.
  const IndirectGuess g = starting_guess(p, std::nullopt);
  ASSERT_EQ(g.phase_end.size(), 2u);
  ASSERT_EQ(g.junction_multipliers.size(), 1u);
  EXPECT_NEAR(g.phase_end[0], leg, 1e-4);
  const IndirectSolution s = solve_indirect(p, g);
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(s.objective, 16.0 / leg, 1e-9);
  EXPECT_NEAR(s.phase_end[0], leg, 1e-9);
  EXPECT_NEAR(s.final_time, 2.0 * leg, 1e-9);
  EXPECT_NEAR(s.junction_multipliers[0], -48.0 / (leg * leg * leg), 1e-8);
  // H = −1 on both legs (∂J/∂t_f = 0 with Φ = t_f; no jump at the junction).
  EXPECT_LT(s.hamiltonian_drift, 1e-8);
  EXPECT_NEAR(hamiltonian(p, 0.0, s.trajectory.state(0), s.trajectory.costate(0), 0), -1.0, 1e-8);
  // Multiple shooting reaches the same extremal from a plain guess.
  IndirectOptions o;
  o.segments = 3;
  IndirectGuess plain;
  plain.final_time = 4.0;
  const IndirectSolution m = solve_indirect(p, plain, o);
  ASSERT_TRUE(m.ok()) << m.root.message;
  EXPECT_NEAR(m.objective, 16.0 / leg, 1e-9);
  EXPECT_NEAR(m.phase_end[0], leg, 1e-9);
}

TEST(IndirectPhases, AMovingWaypointAgreesWithCollocation) {
  const Problem p{MovingWaypoint{}};
  const CollocationSolution c = solve_gauss_collocation(p, std::nullopt, {});
  ASSERT_TRUE(c.ok() && c.accurate()) << c.nlp.message;
  IndirectGuess g = indirect_guess_from(p, c.trajectory);
  g.trajectory = c.trajectory;
  const IndirectSolution s = solve_indirect(p, g);
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(s.objective, c.objective, 1e-6 * std::abs(c.objective));
  EXPECT_NEAR(s.phase_end[0], c.phase_end[0], 1e-5);
  EXPECT_NEAR(s.final_time, c.phase_end[1], 1e-5);
  EXPECT_NEAR(s.trajectory.state_at(s.phase_end[0])[0], 1.0 + 0.5 * s.phase_end[0], 1e-9);
}

TEST(IndirectPhases, ThereAndBackThroughTheJunctionInLeastTime) {
  // t_1 = 2, t_f = 4; H = −1 gives λ(0) = (−1, −1) (the switch at t = 1),
  // and λ_x turns from −1 to +1 at the junction: ν = −2.
  const Problem p{ThereAndBackShot{}};
  const IndirectSolution s = solve_indirect(p, starting_guess(p, std::nullopt));
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(s.phase_end[0], 2.0, 1e-9);
  EXPECT_NEAR(s.final_time, 4.0, 1e-9);
  EXPECT_NEAR(s.objective, 4.0, 1e-9);
  EXPECT_NEAR(s.costate[0], -1.0, 1e-8);
  EXPECT_NEAR(s.costate[1], -1.0, 1e-8);
  EXPECT_NEAR(s.junction_multipliers[0], -2.0, 1e-8);
  EXPECT_NEAR(s.trajectory.state_at(2.0)[0], 1.0, 1e-9);
}

TEST(IndirectPhases, ALegThatNeedsItsDurationBoundIsNotTheAnswer) {
  // Legs at most 2 long: the stationary point (√6) lies outside, and shooting,
  // which treats a free duration as unconstrained, must not call it solved.
  const Problem p{free_legs({0.5, 2.0})};
  IndirectGuess g;
  g.final_time = 4.0;
  IndirectOptions o;
  o.segments = 3;
  const IndirectSolution s = solve_indirect(p, g, o);
  EXPECT_TRUE(s.root.ok()) << s.root.message;
  EXPECT_NEAR(s.phase_end[0], std::sqrt(6.0), 1e-8);
  EXPECT_NEAR(s.duration_violation, std::sqrt(6.0) - 2.0, 1e-8);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(brief_report(s).find("outside"), std::string::npos) << brief_report(s);
}

TEST(IndirectPhases, JunctionInequalitiesAndMisfitGuessesAreRefused) {
  try {
    solve_indirect(Problem{AtLeastOne{}}, {});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junction inequalities"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("solve_gauss_collocation"), std::string::npos) << e.hint();
  }
  IndirectGuess g;
  g.junction_multipliers = {1.0, 2.0};
  EXPECT_THROW(solve_indirect(Problem{Waypoint{}}, g), Error);
  g.junction_multipliers.clear();
  g.phase_end = {1.0};
  EXPECT_THROW(solve_indirect(Problem{Waypoint{}}, g), Error);
  g.phase_end = {2.0, 1.5};  // not increasing
  EXPECT_THROW_MSG(solve_indirect(Problem{free_legs()}, g), "increase from t0");
}

TEST(IndirectPhases, ThreeBurnTransferIsShotThroughItsFourSwitches) {
  // §3.5 as five phases burn/coast/burn/coast/burn with free durations: each
  // switch's Hamiltonian condition is the switching function's zero. From
  // collocation of Table 3.7's flight (Table 3.8: J = 0.3955, t_f = 19.45).
  const Problem p = seed::make_multiburn_transfer();
  const CollocationSolution c = solve_gauss_collocation(
      p, fieldguide::testing::published_flight(p, seed::multiburn_transfer_published()),
      seed::collocation_options("multiburn-transfer"));
  ASSERT_TRUE(c.ok() && c.accurate()) << c.nlp.message;
  IndirectGuess g = indirect_guess_from(p, c.trajectory);
  g.trajectory = c.trajectory;
  const IndirectSolution s = solve_indirect(p, g);
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(s.objective, 0.3955, 1e-4);
  EXPECT_NEAR(s.objective, c.objective, 1e-9);
  EXPECT_NEAR(s.final_time, 19.45, 0.01);
  ASSERT_EQ(s.phase_end.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(s.phase_end[k], c.phase_end[k], 1e-5) << "phase " << k;
  EXPECT_GT(s.phase_end[2] - s.phase_end[1], 0.5);  // the middle burn is flown
  EXPECT_LT(s.hamiltonian_drift, 1e-9);
}

TEST(IndirectPhases, MoonLanderSwitchesWhereTheHamiltonianIsContinuous) {
  // A coast then a full-thrust burn, each a phase with free duration, its
  // state bounds inactive: the burn starts at speed −√17, after a coast of
  // (√17 − 2)/1.5, lasts √17/1.5, and J = 2√17.
  const Problem p = classic::make_moon_lander();
  const IndirectSolution s = solve_indirect(p, starting_guess(p, std::nullopt));
  ASSERT_TRUE(s.ok()) << s.failure();
  const double r17 = std::sqrt(17.0);
  EXPECT_NEAR(s.objective, 2.0 * r17, 1e-9);
  EXPECT_NEAR(s.phase_end[0], (r17 - 2.0) / 1.5, 1e-9);
  EXPECT_NEAR(s.final_time, (2.0 * r17 - 2.0) / 1.5, 1e-9);
  EXPECT_EQ(s.constraint_violation, 0.0);
}
