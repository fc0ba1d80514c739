// Guess-free swarm solutions on reduced swarms: the structure chosen and J
// within a stated tolerance of an independent truth (collocation or the
// calculus of variations).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/guess_free_solver.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"
#include "simple_problems.hpp"
#include "test_support.hpp"

using namespace fieldguide;
using fieldguide::testing::max_abs;

TEST(SwarmSolve, MaxEnergyOrbitNearCalculusOfVariations) {
  // J_COV = −0.09512 (seed §3.2). The seed's N × n_iter = 200 × 50 with a
  // tighter velocity clamp reaches it within 0.5 % (10 seeds: 0.05–0.25 %).
  const Problem p = seed::make_max_energy_orbit();
  SwarmSolveOptions o = seed::max_energy_orbit_swarm();
  o.swarm.velocity_limit = 0.2;
  o.swarm.threads = 2;
  const SwarmSolution s = solve_by_swarm(p, o);
  EXPECT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  EXPECT_NEAR(-s.objective, -0.09512, 0.005 * 0.09512);
  ASSERT_EQ(s.program.chosen.kind, ControlKind::BSpline);
  EXPECT_EQ(s.swarm.history_best_cost.size(), 50u);
  // The history is monotone: gbest never gets worse.
  for (std::size_t j = 1; j < s.swarm.history_best_cost.size(); ++j)
    EXPECT_LE(s.swarm.history_best_cost[j], s.swarm.history_best_cost[j - 1]);
}

TEST(SwarmSolve, SameSeedSameAnswerForAnyThreadCount) {
  const Problem p = seed::make_solar_sail();
  SwarmSolveOptions o = seed::solar_sail_swarm();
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
  SwarmSolveOptions o;  // no parameterization: a static problem's decision is its parameters
  o.swarm.swarm_size = 50;
  o.swarm.iterations = 100;
  const SwarmSolution s = solve_by_swarm(p, o);
  EXPECT_NEAR(s.objective, 6.55965, 1e-3);
  EXPECT_EQ(s.status, SwarmStatus::Converged) << s.violation;
}

TEST(SwarmSolve, FailedIntegrationsAreCountedAndFinite) {
  // The B-727 box contains controls that stall the aircraft (V → 0): those
  // evaluations fail, are scored finite, and are counted.
  const Problem p = seed::make_b727_climb();
  SwarmSolveOptions o = seed::b727_climb_swarm();
  o.swarm.swarm_size = 40;
  o.swarm.iterations = 3;
  const SwarmSolution s = solve_by_swarm(p, o);
  EXPECT_GT(s.swarm.failed_evaluations, 0);
  EXPECT_TRUE(std::isfinite(s.swarm.best_cost));
}

TEST(SwarmSolve, GeneHistoryNamesEveryCategoricalGene) {
  const std::vector<GeneSlot> g = categorical_genes(
      seed::make_multiburn_transfer(), seed::multiburn_transfer_swarm().shooting.parameterization);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].name, "burn count");
  EXPECT_EQ(g[0].index, 12);
  const std::vector<GeneSlot> arm = categorical_genes(
      seed::make_two_link_arm(), seed::two_link_arm_swarm().shooting.parameterization);
  ASSERT_EQ(arm.size(), 4u);
  EXPECT_EQ(arm[3].name, "switches u2");
}

namespace {
// The problem's swarm reduced, with the tighter velocity clamp of docs/benchmarks.md's
// "tuned" rows.
SwarmSolveOptions tuned_swarm(SwarmSolveOptions o, int size, std::uint64_t seed) {
  o.swarm.swarm_size = size;
  o.swarm.velocity_limit = 0.2;
  o.swarm.seed = seed;
  o.swarm.threads = 2;
  return o;
}
}  // namespace

TEST(SwarmSolve, TwoLinkArmChoosesTheSeedsSwitchingStructure) {
  // Table 3.9: u1 +1 with one switch, u2 +1 with two (Lee's SGRA and Luus's
  // IDP agree). Collocation's optimum is t_f = 2.98174 (50 LG nodes; seed
  // 2.982). A 200-particle swarm with a tighter velocity clamp finds the
  // structure from bounds alone (at this seed; 10 seeds: docs/benchmarks.md).
  const Problem p = seed::make_two_link_arm();
  const SwarmSolution s = solve_by_swarm(p, tuned_swarm(seed::two_link_arm_swarm(), 200, 4));
  EXPECT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  ASSERT_EQ(s.program.chosen.kind, ControlKind::BangBang);
  EXPECT_EQ(s.program.chosen.start_levels, (std::vector<int>{1, 1}));
  ASSERT_EQ(s.program.chosen.switch_times.size(), 2u);
  EXPECT_EQ(s.program.chosen.switch_times[0].size(), 1u);
  EXPECT_EQ(s.program.chosen.switch_times[1].size(), 2u);
  EXPECT_NEAR(s.objective, 2.98174, 0.005 * 2.98174);
  EXPECT_LT(max_abs(s.terminal_residual), 5e-3);  // the seed's own: 2.7e-3
  // u2's first switch precedes the earliest final time searched (t_sw 0.945).
  EXPECT_LT(s.program.chosen.switch_times[1][0],
            seed::two_link_arm_swarm().shooting.parameterization.time_search.lower);
}

TEST(SwarmSolve, MultiburnTransferChoosesThreeBurns) {
  // The seed's swarm picks 3 burns; collocation's 3-burn optimum is
  // J = 0.395494 at t_f 19.4539 (seed 0.3955). A 50-particle swarm picks 3
  // burns too and lands within 15 % of it, feasible to the seed's tolerance.
  const Problem p = seed::make_multiburn_transfer();
  const SwarmSolution s = solve_by_swarm(p, tuned_swarm(seed::multiburn_transfer_swarm(), 50, 4));
  EXPECT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  ASSERT_EQ(s.program.chosen.kind, ControlKind::BurnCoast);
  EXPECT_EQ(s.program.structure.substr(0, 7), "3 burns");
  EXPECT_GT(s.objective, 0.395494 - 1e-3);  // no shooting answer beats the optimum
  EXPECT_LT(s.objective, 1.15 * 0.395494);
}

TEST(SwarmSolve, SolarSailLandsNearTheCollocationOptimum) {
  // Collocation's optimum is r(t_f) = 1.523784 (40 nodes; seed GPM 1.525).
  // The swarm is a start for collocation, not the optimum: a 100-particle
  // swarm meets the constraints and lands within 15 % (seed's best of 10 at
  // 200 × 50: 17 %, docs/benchmarks.md).
  const Problem p = seed::make_solar_sail();
  const SwarmSolution s = solve_by_swarm(p, tuned_swarm(seed::solar_sail_swarm(), 100, 1));
  EXPECT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  EXPECT_LT(max_abs(s.terminal_residual), 2e-3);
  EXPECT_LT(-s.objective, 1.523784 + 2e-3);  // no shooting answer beats the optimum
  EXPECT_GT(-s.objective, 0.85 * 1.523784);
}

TEST(SwarmSolve, AFlightThatLeavesTheStateDomainIsAbandonedAsFailed) {
  // The B-727 declares V ≥ 0.05 and |γ| ≤ 1.5 as where its point-mass model
  // means something: a flight that leaves it fails at the crossing instead of
  // integrating on into the singularity. α = 0.8 rad at σ = 1.5 rad is one.
  const Problem p = seed::make_b727_climb();
  std::vector<double> d(14, 0.0);
  for (int i = 0; i < 6; ++i) d[i] = 0.8;   // α coefficients
  for (int i = 6; i < 12; ++i) d[i] = 1.5;  // σ coefficients
  d[12] = d[13] = 0.5;                      // cubic degree genes
  const ShootingOptions so = seed::b727_climb_swarm().shooting;
  EXPECT_EQ(shooting_fitness(p, d, 1, so), kInf);
  // The same flight without the domain runs on until the step size underflows.
  const OpenLoopProgram prog = decode_decision(p, so.parameterization, d);
  SimulationOptions sim;
  sim.ode = so.ode;
  const SimulationResult r = simulate(p, prog.law, prog.phase_end, p.info().initial_state, {}, sim);
  EXPECT_FALSE(r.ok()) << r.message;
  const std::vector<Interval>& domain = so.parameterization.state_domain;
  bool outside = false;
  for (std::size_t i = 0; i < domain.size(); ++i)
    outside = outside || !domain[i].contains(r.final_state[i]);
  EXPECT_TRUE(outside) << "V " << r.final_state[0] << ", gamma " << r.final_state[1];
}

namespace {
// The one-state minimum-energy problem (x(0) = 0); its swarm's domain is given per test.
struct DomainProblem : fieldguide::testing::MinimumEnergy {
  ProblemInfo info() const {
    ProblemInfo i = MinimumEnergy::info();
    i.id = "domain-check";
    return i;
  }
};

// The domain belongs to the shooting, not the problem: the problem is built
// whatever the domain, and the parameterization's validate (which
// shooting_bounds calls before any swarm flies) refuses one that does not fit.
std::string validation_error(std::vector<Interval> domain) {
  const Problem p{DomainProblem{}};
  ShootingParameterization s;
  s.state_domain = std::move(domain);
  try {
    s.validate(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SwarmSolve, StateDomainIsValidatedBeforeTheSwarmFlies) {
  EXPECT_EQ(validation_error({{-1.0, 1.0}}), "");
  EXPECT_NE(validation_error({{-1.0, 1.0}, {0.0, 1.0}}).find("the shooting's state_domain has 2"),
            std::string::npos);
  EXPECT_NE(validation_error({{0.5, 1.0}}).find("initial_state[0] lies outside"),
            std::string::npos);
}

TEST(SwarmSolve, PathConstraintIsPenalizedAndNeverPassesAsConverged) {
  // Bryson–Denham, x ≤ 1/9: J* = 4 exactly; without the constraint the
  // optimum (u = −2, J = 2) peaks at x = 1/4. Fixed seed, 60 × 150 swarm.
  const Problem p = classic::make_bryson_denham();
  SwarmSolveOptions o = classic::bryson_denham_swarm();
  o.swarm.seed = 1;
  const SwarmSolution penalized = solve_by_swarm(p, o);
  ASSERT_EQ(penalized.status, SwarmStatus::Converged) << penalized.violation;
  ASSERT_EQ(penalized.path_violation.size(), 3u);  // one path constraint, two state bounds
  EXPECT_LE(penalized.flight.path_max[0], o.feasibility_tolerance);
  // A feasible answer cannot beat the constrained optimum by more than the
  // slack the tolerance leaves (J* = 4/(9 l) with l = 1/9 + 1e-2: 3.67).
  EXPECT_GT(penalized.objective, 4.0 / (9.0 * (1.0 / 9 + o.feasibility_tolerance)));

  // The seed's swarm penalizes the terminal constraints alone: its best
  // flight breaks the path constraint, and the status says so by name.
  o.shooting.path_constraints = PathConstraintHandling::Ignored;
  const SwarmSolution ignored = solve_by_swarm(p, o);
  EXPECT_EQ(ignored.status, SwarmStatus::Infeasible);
  EXPECT_GT(ignored.flight.path_max[0], 0.05);
  EXPECT_EQ(ignored.worst_violation, ignored.path_violation[0]);
  EXPECT_NE(ignored.violation.find("path constraint 'x - 1/9' exceeded by"), std::string::npos)
      << ignored.violation;
  // The amount reads back as the violation to its three digits.
  const double printed = std::stod(ignored.violation.substr(ignored.violation.rfind(' ') + 1));
  EXPECT_NEAR(printed, ignored.worst_violation, 5e-3 * ignored.worst_violation);
  EXPECT_FALSE(swarm_preferred(ignored, penalized));

  // From the penalized swarm's start collocation reaches J* = 4.
  GuessFreeOptions g;
  g.swarm = classic::bryson_denham_swarm();
  g.swarm.swarm.seed = 1;
  g.naive_candidate = false;
  const GuessFreeSolution truth = solve_guess_free(p, g);
  ASSERT_TRUE(truth.swarm.has_value()) << truth.start;
  EXPECT_TRUE(truth.best.accurate()) << to_string(truth.best.mesh_status);
  EXPECT_NEAR(truth.best.objective, 4.0, 1e-4);
}

TEST(SwarmSolve, TheEpsilonLevelRuleMeetsThePathConstraintWhereThePenaltyDoesNot) {
  // Bryson–Denham (x ≤ 1/9, J* = 4), seeds 1–5 of the problem's swarm: with
  // objective and violation compared apart every answer is feasible to the
  // tolerance and none beats the slack it leaves (3.67); the penalty's
  // answers are feasible from fewer seeds and dearer (measured: 5 of 5,
  // median J 4.77, against 3 of 5, median of all five 6.23).
  const Problem p = classic::make_bryson_denham();
  std::vector<double> eps_j, pen_j;
  int pen_converged = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SwarmSolveOptions o = classic::bryson_denham_swarm();
    o.swarm.seed = seed;
    const SwarmSolution pen = solve_by_swarm(p, o);
    pen_converged += pen.converged() ? 1 : 0;
    pen_j.push_back(pen.objective);
    o.shooting.constraints = SwarmConstraints::EpsilonLevel;
    const SwarmSolution s = solve_by_swarm(p, o);
    ASSERT_EQ(s.status, SwarmStatus::Converged) << "seed " << seed << ": " << s.violation;
    EXPECT_LE(s.swarm.best_violation, o.feasibility_tolerance);
    EXPECT_EQ(s.swarm.final_epsilon, o.feasibility_tolerance);
    EXPECT_GT(s.objective, 4.0 / (9.0 * (1.0 / 9 + o.feasibility_tolerance)));
    eps_j.push_back(s.objective);
  }
  std::sort(eps_j.begin(), eps_j.end());
  std::sort(pen_j.begin(), pen_j.end());
  EXPECT_LT(eps_j[2], pen_j[2]);
  EXPECT_LT(pen_converged, 5);
  EXPECT_STREQ(to_string(SwarmConstraints::EpsilonLevel), "epsilon");
  EXPECT_EQ(swarm_constraints_from_string("penalty"), SwarmConstraints::Penalty);
  EXPECT_THROW(swarm_constraints_from_string("deb"), Error);
}

TEST(SwarmSolve, TheSwitchTimePolishLandsTheArmOnItsMinimumTime) {
  // The seed's two-link arm swarm (500 × 100, velocity limit 0.2, seed 5)
  // ends at J 3.439 with u1 switching twice; polished
  // in its own parameterization it is Table 3.9's structure at the
  // mesh-converged minimum time 2.98228 (PSOPT's refined figure 2.98230),
  // exactly feasible.
  const Problem p = seed::make_two_link_arm();
  SwarmSolveOptions o = seed::two_link_arm_swarm();
  o.swarm.seed = 5;
  o.swarm.velocity_limit = 0.2;
  o.polish = SwarmPolish::SwitchTimes;
  const SwarmSolution s = solve_by_swarm(p, o);
  ASSERT_TRUE(s.polish.applied) << s.polish.message;
  EXPECT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  EXPECT_NEAR(s.flight.final_time, 2.98229, 2e-5);
  EXPECT_LE(s.worst_violation, 1e-6);
  EXPECT_EQ(s.program.structure, "u1 starts +1, 1 switch; u2 starts +1, 2 switches");
  EXPECT_NE(s.polish.structure_before, s.program.structure);
  EXPECT_GT(s.polish.objective_before, 3.4);
  EXPECT_EQ(swarm_polish_from_string("switch-times"), SwarmPolish::SwitchTimes);
  EXPECT_THROW(swarm_polish_from_string("newton"), Error);
  // Not a bang-bang problem: not tried, and the answer is the swarm's.
  const Problem orbit = seed::make_max_energy_orbit();
  SwarmSolveOptions oo = seed::max_energy_orbit_swarm();
  oo.swarm.swarm_size = 10;
  oo.swarm.iterations = 5;
  oo.polish = SwarmPolish::SwitchTimes;
  const SwarmSolution so = solve_by_swarm(orbit, oo);
  EXPECT_FALSE(so.polish.tried);
  EXPECT_EQ(so.polish.message, "the control is not bang-bang");
}

TEST(SwarmSolve, StateBoundsOfThePhaseArePenalizedLikePathConstraints) {
  // The swarm honours a state bound as it does a path constraint, and
  // reports its excess per state.
  const Problem p = classic::make_bryson_denham(classic::LimitForm::StateBound);
  SwarmSolveOptions o = classic::bryson_denham_swarm();
  o.swarm.seed = 1;
  const SwarmSolution s = solve_by_swarm(p, o);
  ASSERT_EQ(s.path_violation.size(), 2u);  // no path constraint, two states
  EXPECT_LE(s.flight.state_bound_excess[0], o.feasibility_tolerance);
  EXPECT_LE(s.path_violation[0], o.feasibility_tolerance);
  // Whatever else this 60 × 150 swarm misses (measured: v(1) by 0.016), the
  // bound is not what it names.
  EXPECT_EQ(s.violation.find("bound"), std::string::npos) << s.violation;
  o.shooting.path_constraints = PathConstraintHandling::Ignored;
  const SwarmSolution ignored = solve_by_swarm(p, o);
  EXPECT_EQ(ignored.status, SwarmStatus::Infeasible);
  EXPECT_NE(ignored.violation.find("bound of state 'x' exceeded by"), std::string::npos)
      << ignored.violation;
}

namespace {
// From (0, 0) to (1, 0) in unit time, minimum ½∫|u|², around a disc of
// radius 0.2 centred a little above the straight line, (0.5, 0.05): two
// local optima, below the disc (cheaper) and above it.
struct AroundAnObstacle {
  static constexpr int kStates = 2, kControls = 2, kTerminal = 2, kPath = 1;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "around-an-obstacle";
    i.state_names = {"x", "y"};
    i.control_names = {"u", "v"};
    i.path_names = {"inside the disc"};
    i.phases = {{"move", {1.0, 1.0}, {{-5.0, 5.0}, {-5.0, 5.0}}, {}}};
    i.initial_state = {0.0, 0.0};
    return i;
  }
  // Its swarm: one cubic spline per control, a small swarm.
  static SwarmSolveOptions swarm() {
    SwarmSolveOptions o;
    ShootingParameterization& s = o.shooting.parameterization;
    s.control = ControlKind::BSpline;
    o.swarm.swarm_size = 40;
    o.swarm.iterations = 60;
    s.coefficients_per_control = 5;
    s.coefficient_bounds = {{-3.0, 3.0}, {-3.0, 3.0}};
    s.fixed_degree = 3;
    return o;
  }
  template <class T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0];
    dx[1] = u[1];
  }
  template <class T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * (u[0] * u[0] + u[1] * u[1]);
  }
  template <class T>
  void path(int, const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
            std::span<T> c) const {
    const T dx = x[0] - 0.5, dy = x[1] - 0.05;
    c[0] = 0.04 - (dx * dx + dy * dy);
  }
  template <class T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - 1.0;
    psi[1] = xf[1];
  }
};

// Collocation from an arc bowing to `side` (−1 below the disc, +1 above).
CollocationSolution around_the_disc(const Problem& p, double side) {
  Trajectory guess({"x", "y"}, {"u", "v"});
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0, a = 0.35 * side;
    const double x[2] = {t, a * std::sin(std::numbers::pi * t)},
                 u[2] = {1.0, a * std::numbers::pi * std::cos(std::numbers::pi * t)};
    guess.append(0, t, x, u);
  }
  return solve_gauss_collocation(p, guess, {});
}
}  // namespace

TEST(GuessFree, TheBestAccurateCandidateWinsWhateverItsOrder) {
  // Swarm seed 2 lands above the disc, in the worse local optimum, accurate
  // there; the naive start, tried second, finds the better one below. The
  // pipeline keeps the better, says it came from the naive start, and lists
  // both. Each optimum is checked against collocation from its own side.
  const Problem p{AroundAnObstacle{}};
  const CollocationSolution below = around_the_disc(p, -1.0), above = around_the_disc(p, +1.0);
  ASSERT_TRUE(below.accurate() && above.accurate());
  ASSERT_GT(above.objective, below.objective + 0.05);  // 0.6334 against 0.5469 (measured)
  GuessFreeOptions g;
  g.swarm = AroundAnObstacle::swarm();
  g.swarm.swarm.seed = 2;
  const GuessFreeSolution s = solve_guess_free(p, g);
  ASSERT_EQ(s.candidates.size(), 2u);
  EXPECT_TRUE(s.candidates[0].accurate()) << s.candidates[0].detail;
  EXPECT_NEAR(s.candidates[0].objective, above.objective, 1e-7);
  EXPECT_EQ(s.candidates[1].start, "naive");
  EXPECT_EQ(s.start, "naive");
  EXPECT_TRUE(s.best.accurate());
  EXPECT_NEAR(s.best.objective, below.objective, 1e-7);
}

TEST(GuessFree, MoreSwarmsRunOnlyWhileNoStartIsAccurate) {
  const Problem p = classic::make_bryson_denham();
  GuessFreeOptions g;
  g.swarm = classic::bryson_denham_swarm();
  g.swarm.swarm.seed = 1;
  g.swarm.swarm.iterations = 20;
  g.structures = 1;
  g.max_restarts = 3;
  g.naive_candidate = false;  // only the swarms' starts count here
  // The first swarm's start gives an accurate answer: no second swarm.
  GuessFreeSolution s = solve_guess_free(p, g);
  EXPECT_EQ(s.swarms, 1);
  ASSERT_EQ(s.candidates.size(), 1u);
  EXPECT_TRUE(s.candidates[0].accurate()) << s.candidates[0].start;
  EXPECT_TRUE(s.best.accurate());
  // With two NLP iterations nothing converges: the whole budget is spent,
  // every start is listed, and the answer says it failed.
  g.collocation.nlp.max_iterations = 2;
  s = solve_guess_free(p, g);
  EXPECT_EQ(s.swarms, 3);
  EXPECT_EQ(s.candidates.size(), 3u);  // one structure of each swarm
  for (const GuessFreeCandidate& c : s.candidates) EXPECT_FALSE(c.accurate()) << c.start;
  EXPECT_FALSE(s.best.ok());
  // Asked for, every restart runs even when the first is accurate.
  g.collocation.nlp.max_iterations = 3000;
  g.restarts = 2;
  EXPECT_EQ(solve_guess_free(p, g).swarms, 2);
}

namespace {
// The guess-free pipeline from this swarm's best structure alone (no naive start).
GuessFreeSolution collocation_from_the_swarm(const Problem& p, const SwarmSolveOptions& o) {
  GuessFreeOptions g;
  g.swarm = o;
  g.naive_candidate = false;
  g.structures = 1;
  return solve_guess_free(p, g);
}
}  // namespace

TEST(SwarmSolve, StaticParametersAreInTheDecisionAndReachCollocation) {
  // x' = p + u, J = ∫u² + p²: p* = 1/2, J* = 1/2 (simple_problems.hpp).
  const Problem p{fieldguide::testing::ParameterInTheDynamics{}};
  SwarmSolveOptions o = fieldguide::testing::ParameterInTheDynamics::swarm();
  const std::vector<Interval> box = shooting_bounds(p, o.shooting.parameterization);
  ASSERT_EQ(box.size(), 3u);  // two spline coefficients, then p
  EXPECT_EQ(box.back().lower, 0.0);
  EXPECT_EQ(box.back().upper, 2.0);
  o.swarm.seed = 3;
  const SwarmSolution s = solve_by_swarm(p, o);
  ASSERT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  ASSERT_EQ(s.program.parameters.size(), 1u);
  EXPECT_NEAR(s.program.parameters[0], 0.5, 0.1);
  EXPECT_NEAR(s.objective, 0.5, 0.02);
  // The pipeline hands the swarm's p to collocation, which reaches p*.
  const GuessFreeSolution truth = collocation_from_the_swarm(p, o);
  ASSERT_TRUE(truth.swarm.has_value()) << truth.start;
  EXPECT_TRUE(truth.best.accurate()) << to_string(truth.best.mesh_status);
  ASSERT_EQ(truth.best.parameters.size(), 1u);
  EXPECT_NEAR(truth.best.parameters[0], 0.5, 1e-6);
  EXPECT_NEAR(truth.best.objective, 0.5, 1e-8);
}

TEST(SwarmSolve, EveryPhaseHasItsOwnControlAndDuration) {
  // Two phases of one move, J = ∫u² + t_f: t_f* = √6, J* = 8/√6.
  const Problem p{fieldguide::testing::TwoPhaseMove{}};
  SwarmSolveOptions o = fieldguide::testing::TwoPhaseMove::swarm();
  // Two coefficients per phase, then phase 1's duration within its bounds.
  const std::vector<Interval> box = shooting_bounds(p, o.shooting.parameterization);
  ASSERT_EQ(box.size(), 5u);
  EXPECT_EQ(box.back().lower, 0.5);
  EXPECT_EQ(box.back().upper, 2.0);
  o.swarm.seed = 1;
  const SwarmSolution s = solve_by_swarm(p, o);
  ASSERT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  ASSERT_EQ(s.program.phase_end.size(), 2u);
  EXPECT_DOUBLE_EQ(s.program.phase_end[0], 1.0);
  EXPECT_GE(s.program.phase_end[1] - 1.0, 0.5);
  EXPECT_LE(s.program.phase_end[1] - 1.0, 2.0);
  // A feasible flight cannot beat the optimum by more than the slack the
  // tolerance leaves; this swarm lands well above it (measured J = 9.07 for
  // seed 1: coefficients on their bounds, issue #23), and collocation from it
  // still reaches J*.
  EXPECT_GT(s.objective, 8.0 / std::sqrt(6.0) - 0.05);
  const GuessFreeSolution truth = collocation_from_the_swarm(p, o);
  ASSERT_TRUE(truth.swarm.has_value()) << truth.start;
  EXPECT_TRUE(truth.best.accurate()) << to_string(truth.best.mesh_status);
  EXPECT_NEAR(truth.best.phase_end.back(), std::sqrt(6.0), 1e-5);
  EXPECT_NEAR(truth.best.objective, 8.0 / std::sqrt(6.0), 1e-7);
}

TEST(SwarmSolve, TheDecisionPolishReachesTheOptimumItsParameterizationHolds) {
  // One linear spline per phase represents the two-phase move's optimum
  // exactly (u linear in t), so the polished decision must reach it:
  // t_f* = √6, J* = 8/√6, from the swarm's J = 9.07 (seed 1, above).
  const Problem p{fieldguide::testing::TwoPhaseMove{}};
  SwarmSolveOptions o = fieldguide::testing::TwoPhaseMove::swarm();
  o.swarm.seed = 1;
  o.polish = SwarmPolish::Decision;
  const SwarmSolution s = solve_by_swarm(p, o);
  ASSERT_TRUE(s.polish.applied) << s.polish.message;
  EXPECT_EQ(s.status, SwarmStatus::Converged) << s.violation;
  EXPECT_GT(s.polish.objective_before, 8.0 / std::sqrt(6.0) + 1.0);
  EXPECT_NEAR(s.objective, 8.0 / std::sqrt(6.0), 1e-6);
  EXPECT_NEAR(s.program.phase_end.back(), std::sqrt(6.0), 1e-4);
  EXPECT_LT(max_abs(s.terminal_residual), 1e-7);
  EXPECT_EQ(s.polish.decision.size(), s.swarm.best_decision.size());
  EXPECT_GT(s.polish.flights, 0);

  // A static parameter is a continuous gene too: p* = 1/2, J* = 1/2.
  const Problem q{fieldguide::testing::ParameterInTheDynamics{}};
  SwarmSolveOptions oq = fieldguide::testing::ParameterInTheDynamics::swarm();
  oq.swarm.seed = 3;
  oq.polish = SwarmPolish::Decision;
  const SwarmSolution sq = solve_by_swarm(q, oq);
  ASSERT_TRUE(sq.polish.applied) << sq.polish.message;
  ASSERT_EQ(sq.program.parameters.size(), 1u);
  EXPECT_NEAR(sq.program.parameters[0], 0.5, 1e-5);
  EXPECT_NEAR(sq.objective, 0.5, 1e-8);
}

TEST(SwarmSolve, TheDecisionPolishSaysWhyItDoesNotApply) {
  // Bang-bang decisions have their own polish; a path constraint is not a
  // smooth function of a flight's values, so it is refused, not ignored.
  const Problem arm{fieldguide::testing::ThereAndBack{}};
  SwarmSolveOptions o = fieldguide::testing::ThereAndBack::swarm();
  o.swarm.iterations = 5;
  o.polish = SwarmPolish::Decision;
  const SwarmSolution s = solve_by_swarm(arm, o);
  EXPECT_FALSE(s.polish.tried);
  EXPECT_NE(s.polish.message.find("switch-times"), std::string::npos) << s.polish.message;
  const Problem limited = fieldguide::classic::make_bryson_denham();
  SwarmSolveOptions b = fieldguide::classic::bryson_denham_swarm();
  b.swarm.iterations = 5;
  b.polish = SwarmPolish::Decision;
  const SwarmSolution sb = solve_by_swarm(limited, b);
  EXPECT_FALSE(sb.polish.applied);
  EXPECT_NE(sb.polish.message.find("path constraints"), std::string::npos) << sb.polish.message;
}

TEST(SwarmSolve, ASplineWithTooFewCoefficientsIsRefusedBeforeTheSwarmRuns) {
  // A free degree gene can pick a cubic, which needs four coefficients.
  struct ThreeCoefficients : fieldguide::testing::ParameterInTheDynamics {
    static SwarmSolveOptions swarm() {
      SwarmSolveOptions o = ParameterInTheDynamics::swarm();
      o.shooting.parameterization.fixed_degree = 0;
      o.shooting.parameterization.coefficients_per_control = 3;
      return o;
    }
  };
  const Problem p{ThreeCoefficients{}};
  try {
    shooting_bounds(p, ThreeCoefficients::swarm().shooting.parameterization);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least 4"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("fixed_degree"), std::string::npos) << e.hint();
  }
}

TEST(GuessFree, AProblemTheSwarmRefusesFallsBackToTheNaiveStartAndSaysSo) {
  // Particle steering with a B-spline that states no coefficient count: the
  // swarm refuses, and collocation from its naive start reaches Betts' t_f*.
  const Problem p = classic::make_particle_steering();
  GuessFreeOptions g;
  g.swarm = classic::particle_steering_swarm();
  g.swarm.shooting.parameterization.coefficients_per_control = 0;
  g.naive_candidate = false;  // not asked for, but the only start left
  const GuessFreeSolution s = solve_guess_free(p, g);
  EXPECT_EQ(s.swarms, 0);
  ASSERT_EQ(s.candidates.size(), 2u);
  EXPECT_EQ(s.candidates[0].status, CandidateStatus::SwarmRefused);
  EXPECT_NE(s.candidates[0].detail.find("coefficients_per_control"), std::string::npos);
  EXPECT_EQ(s.start, "naive");
  EXPECT_TRUE(s.best.accurate());
  EXPECT_NEAR(s.best.objective, 0.554570879, 1e-6);
}

TEST(SwarmSolve, AJunctionConditionIsPenalizedAndHandedToCollocation) {
  // There and back through x = 1 at the junction: t_f* = 4.
  const Problem p{fieldguide::testing::ThereAndBack{}};
  SwarmSolveOptions o = fieldguide::testing::ThereAndBack::swarm();
  // Seed 1's best flight misses the junction (measured: x(t_1) off by 0.43,
  // a weak swarm, issue #23): the status says so and names the condition.
  o.swarm.seed = 1;
  const SwarmSolution missed = solve_by_swarm(p, o);
  ASSERT_EQ(missed.junction_violation.size(), 1u);
  EXPECT_EQ(missed.status, SwarmStatus::Infeasible);
  EXPECT_NE(missed.violation.find("junction constraint 'x - 1' at the end of phase 'out' off by"),
            std::string::npos)
      << missed.violation;
  // Seed 4's meets it, and no feasible flight beats t_f* by more than the slack.
  o.swarm.seed = 4;
  const SwarmSolution met = solve_by_swarm(p, o);
  EXPECT_EQ(met.status, SwarmStatus::Converged) << met.violation;
  EXPECT_LE(met.junction_violation[0], o.feasibility_tolerance);
  EXPECT_GT(met.objective, 4.0 - 0.05);
  // Collocation from even the missing start reaches the optimum.
  o.swarm.seed = 1;
  const GuessFreeSolution truth = collocation_from_the_swarm(p, o);
  EXPECT_TRUE(truth.best.accurate()) << to_string(truth.best.mesh_status);
  EXPECT_NEAR(truth.best.phase_end.front(), 2.0, 1e-5);
  EXPECT_NEAR(truth.best.phase_end.back(), 4.0, 1e-5);
  ASSERT_EQ(truth.best.junction_residual.size(), 1u);
  EXPECT_NEAR(truth.best.junction_residual[0], 0.0, 1e-8);
}

TEST(SwarmSolve, DegreeGenesFollowEveryPhasesCoefficients) {
  // Two phases with a free degree: 2 × 4 coefficients, then the degree gene.
  struct FreeDegree : fieldguide::testing::TwoPhaseMove {
    static SwarmSolveOptions swarm() {
      SwarmSolveOptions o = TwoPhaseMove::swarm();
      o.shooting.parameterization.fixed_degree = 0;
      o.shooting.parameterization.coefficients_per_control = 4;
      return o;
    }
  };
  const Problem p{FreeDegree{}};
  const ShootingParameterization s = FreeDegree::swarm().shooting.parameterization;
  const std::vector<GeneSlot> genes = categorical_genes(p, s);
  ASSERT_EQ(genes.size(), 1u);
  EXPECT_EQ(genes[0].index, 8);
  std::vector<double> d(shooting_bounds(p, s).size(), 0.0);  // 8 + 1 + one duration
  ASSERT_EQ(d.size(), 10u);
  d.back() = 1.0;
  d[genes[0].index] = -1.5;  // Eq. 2.44: linear
  EXPECT_EQ(decode_decision(p, s, d).chosen.degrees, std::vector<int>{1});
  d[genes[0].index] = 0.5;  // cubic
  EXPECT_EQ(decode_decision(p, s, d).chosen.degrees, std::vector<int>{3});
}

TEST(Simulate, AZeroLengthPhaseStillRecordsItsJunction) {
  // There and back with the first phase of zero length: the junction is
  // evaluated at x0 (x − 1 = −1), not skipped with the phase.
  const Problem p{fieldguide::testing::ThereAndBack{}};
  const ControlLaw still = [](int, double, std::span<const double>, std::span<double> u) {
    u[0] = 0.0;
  };
  const std::vector<double> ends{0.0, 1.0};
  const SimulationResult r = simulate(p, still, ends, p.info().initial_state);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.junction.size(), 1u);
  EXPECT_EQ(r.junction[0], -1.0);
}
