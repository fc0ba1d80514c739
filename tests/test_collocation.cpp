// Gauss collocation on IPOPT against analytic optima and the seed's GPM
// figures (each run well under a second).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fieldguide/core/io.hpp"
#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"
#include "simple_problems.hpp"
#include "test_support.hpp"

using namespace fieldguide;
using fieldguide::testing::DoubleIntegratorMinTime;
using fieldguide::testing::MinimumEnergy;
using fieldguide::testing::published_flight;

namespace {

CollocationOptions nodes(int n) {
  CollocationOptions o;
  o.nodes = {n};
  return o;
}

// ẋ = u, ẏ = 0 with Ψ = x³ − 8 at t_f = 1: the terminal constraint fixes x
// (to 2) nonlinearly and leaves y free.
struct CubicTarget {
  static constexpr int kStates = 2, kControls = 1, kTerminal = 1;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "cubic-target";
    i.state_names = {"x", "y"};
    i.control_names = {"u"};
    i.terminal_names = {"x^3 - 8"};
    i.phases = {{"only", Interval::fixed(1.0), {}, {}}};
    i.initial_state = {5.0, 7.0};
    return i;
  }
  template <class T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0];
    dx[1] = T(0.0);
  }
  template <class T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
  template <class T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] * xf[0] * xf[0] - 8.0;
  }
};

}  // namespace

TEST(NaiveStart, NearestTerminalStateMeetsTheConstraintsAndLeavesFreeStates) {
  const Problem cubic{CubicTarget{}};
  const std::vector<double> x0{5.0, 7.0};
  std::vector<double> xf = terminal_state_nearest(cubic, x0, 1.0, {}, {});
  EXPECT_NEAR(xf[0], 2.0, 1e-10);
  EXPECT_EQ(xf[1], 7.0);  // not in Ψ: untouched
  // Clamped into the final phase's bounds (a start, so a bound wins).
  const std::vector<Interval> bounds{{2.5, 10.0}, Interval::free()};
  xf = terminal_state_nearest(cubic, x0, 1.0, {}, bounds);
  EXPECT_EQ(xf[0], 2.5);
  // Linear constraints: the target itself (x, v) = (0, 0).
  const Problem di{DoubleIntegratorMinTime{}};
  xf = terminal_state_nearest(di, di.info().initial_state, 1.0, {}, {});
  EXPECT_NEAR(xf[0], 0.0, 1e-12);
  EXPECT_NEAR(xf[1], 0.0, 1e-12);
}

TEST(NaiveStart, InterpolatedStartSolvesTheMinimumEnergyTargetFromAStraightLine) {
  // ẋ = u from x = 5 to x³ = 8: the optimum x(t) = 5 − 3t, u = −3, J = 4.5
  // is the straight line itself, so from the interpolated start IPOPT needs
  // fewer iterations than from x0 held.
  const Problem p{CubicTarget{}};
  CollocationOptions o = nodes(10);
  o.naive_start = NaiveStart::Interpolated;
  const CollocationSolution line = solve_gauss_collocation(p, std::nullopt, o);
  o.naive_start = NaiveStart::Constant;
  const CollocationSolution held = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(line.ok() && held.ok());
  EXPECT_NEAR(line.objective, 4.5, 1e-8);
  EXPECT_NEAR(held.objective, 4.5, 1e-8);
  EXPECT_EQ(line.naive_start, NaiveStart::Interpolated);
  EXPECT_EQ(held.naive_start, NaiveStart::Constant);
  EXPECT_LT(line.nlp.iterations, held.nlp.iterations);
}

// ẋ = u, ẏ = 3 from (5, 7) to x³ = 8 at t_f = 1, u ∈ [−10, 10]: the line
// x = 5 − 3t, y = 7 + 3t with u = −3 solves the dynamics exactly, while the
// nearest end holds the free y at 7 and the middle of the bounds is u = 0.
struct RampTarget : CubicTarget {
  ProblemInfo info() const {
    ProblemInfo i = CubicTarget::info();
    i.id = "ramp-target";
    i.phases[0].control_bounds = {{-10.0, 10.0}};
    return i;
  }
  template <class T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0];
    dx[1] = T(3.0);
  }
};

TEST(NaiveStart, FittedLineFindsTheFreeEndAndControlThatSolveTheDynamics) {
  const Problem p{RampTarget{}};
  const std::vector<double> x0 = p.info().initial_state, times{0.0, 1.0};
  const NaiveLine nearest{terminal_state_nearest(p, x0, 1.0, {}, {}), {{0.0}}};
  ASSERT_NEAR(nearest.final_state[0], 2.0, 1e-10);
  const NaiveLine fitted = fit_line_to_dynamics(p, x0, times, {}, nearest);
  EXPECT_NEAR(fitted.final_state[0], 2.0, 1e-8);   // Ψ still met
  EXPECT_NEAR(fitted.final_state[1], 10.0, 1e-6);  // y(1) = 7 + 3
  EXPECT_NEAR(fitted.controls[0][0], -3.0, 1e-6);
}

TEST(NaiveStart, FittedStartReachesTheCycloidInFewerIterationsThanTheLine) {
  // The brachistochrone's speed is free at the end: the plain line holds it at
  // 0 and starts the wire angle horizontal, where neither moves the bead.
  const Problem p = classic::make_brachistochrone();
  CollocationOptions o = nodes(40);
  const CollocationSolution fitted = solve_gauss_collocation(p, std::nullopt, o);
  o.naive_start = NaiveStart::Interpolated;
  const CollocationSolution line = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(fitted.ok() && line.ok());
  const double cycloid = classic::brachistochrone_optimum().value;
  EXPECT_NEAR(fitted.objective, cycloid, 1e-7);
  EXPECT_NEAR(line.objective, cycloid, 1e-7);
  EXPECT_EQ(fitted.naive_start, NaiveStart::Fitted);
  EXPECT_LT(fitted.nlp.iterations, line.nlp.iterations);
}

TEST(GaussCollocation, MinimumEnergyIsExactWithCostates) {
  const Problem p{MinimumEnergy{}};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, nodes(10));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.objective, 0.5, 1e-9);
  for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
    EXPECT_NEAR(s.trajectory.control(i)[0], 1.0, 1e-7);
    EXPECT_NEAR(s.trajectory.state(i)[0], s.trajectory.time(i), 1e-8);
    EXPECT_NEAR(s.trajectory.costate(i)[0], -1.0, 1e-6) << "sample " << i;
  }
}

TEST(GaussCollocation, BangBangMinimumTimeNearAnalytic) {
  const Problem p{DoubleIntegratorMinTime{}};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, nodes(30));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.phase_end.back(), 2.0, 2e-3);
  EXPECT_LT(s.nlp.constraint_violation, 1e-7);
}

TEST(GaussCollocation, LimitedMemoryHessianAgrees) {
  const Problem p{MinimumEnergy{}};
  CollocationOptions o = nodes(8);
  o.nlp.exact_hessian = false;
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.objective, 0.5, 1e-7);
}

TEST(GaussCollocation, AStopRequestEndsTheSolveAsFailed) {
  // A host's Ctrl-C: the hook is polled once per IPOPT iteration; asked to
  // stop at the third poll, the solve ends there, and the answer is not
  // converged (nor, with it, accurate).
  const Problem p{DoubleIntegratorMinTime{}};
  CollocationOptions o = nodes(30);
  int polls = 0;
  o.nlp.stop_requested = [&polls] { return ++polls >= 3; };
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  EXPECT_EQ(s.nlp.status, NlpStatus::Failed);
  EXPECT_EQ(s.nlp.message, "stopped by the caller");
  EXPECT_LE(s.nlp.iterations, 3);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.accurate());
}

TEST(GaussCollocation, SolarSailMatchesSeedGpm) {
  // Table 3.4: J_SNOPT = −1.525 at 40 LG nodes (three digits printed).
  const Problem p = seed::make_solar_sail();
  const CollocationSolution s =
      solve_gauss_collocation(p, std::nullopt, seed::collocation_options("solar-sail"));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.objective, -1.525, 2.5e-3);
  EXPECT_LT(std::abs(s.terminal_residual[1]), 1e-8);
}

TEST(GaussCollocation, TwoLinkArmMatchesSeedAndPsoptMesh) {
  // Table 3.10: t_f = 2.982 at 50 nodes; the mesh-converged value is ≈ 2.98230.
  const Problem p = seed::make_two_link_arm();
  const CollocationSolution s =
      solve_gauss_collocation(p, std::nullopt, seed::collocation_options("two-link-arm"));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.phase_end.back(), 2.982, 1e-3);
}

TEST(GaussCollocation, TwoLinkArmEqualsPsoptAtItsNodeCount) {
  // PSOPT's Gauss method at "60 nodes" gave t_f = 2.983220 (issue #4). Its N
  // nodes are our N − 1 LG points: the same NLP, so the same optimum.
  const Problem p = seed::make_two_link_arm();
  CollocationOptions o;
  o.nodes = {59};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.phase_end.back(), 2.983220, 1e-6);
  EXPECT_EQ(s.presolved_nodes, 0);  // 59 ≤ 60 nodes: solved directly
}

TEST(GaussCollocation, HighDegreeNaiveStartIsPresolvedOnACoarseMesh) {
  // From x0 held constant, 119 LG points land in a worse local optimum
  // (t_f 3.2086); a 20-node solve first leads to PSOPT's 120-node 2.982507,
  // and so does the straight line from x0 to the target (the default start).
  const Problem p = seed::make_two_link_arm();
  CollocationOptions o;
  o.nodes = {119};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_EQ(s.presolved_nodes, 20);
  EXPECT_NEAR(s.phase_end.back(), 2.982507, 2e-6);
  o.presolve_nodes = 0;
  const CollocationSolution direct = solve_gauss_collocation(p, std::nullopt, o);
  EXPECT_EQ(direct.presolved_nodes, 0);
  EXPECT_NEAR(direct.phase_end.back(), 2.982507, 2e-6);
  o.naive_start = NaiveStart::Constant;
  const CollocationSolution constant = solve_gauss_collocation(p, std::nullopt, o);
  EXPECT_GT(constant.phase_end.back(), 3.0);  // why the presolve is on by default
}

TEST(GaussCollocation, B727PrintedLinearLiftSolvedExactlyAsItsEpigraph) {
  // The printed lift law is kinked at 12° and the optimum rides the kink, so
  // IPOPT stalls on it as written. Its epigraph (c_L a control, c_L ≤ both
  // lines) is smooth and exact where a bound is active. Independent checks:
  // the bound is active at every node, and α, σ flown through the printed
  // (kinked) law reach the same altitude. 20 to 80 nodes agree to 7e-6.
  const Problem epi = seed::make_b727_climb({.form = seed::LiftForm::Epigraph});
  const CollocationSolution s = solve_gauss_collocation(epi, std::nullopt, nodes(40));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.objective, -0.50606, 5e-5);
  const double kink = 12.0 * std::numbers::pi / 180.0;
  int on_kink = 0;
  for (std::size_t i = 1; i + 1 < s.trajectory.size(); ++i) {  // the LG nodes
    const auto u = s.trajectory.control(i);
    const double below = 0.1667 + 6.231 * u[0],
                 lift = std::min(below, below - 21.65 * (u[0] - kink));
    EXPECT_NEAR(u[2], lift, 1e-4) << "node " << i;  // no lift given away
    on_kink += std::abs(u[0] - kink) < 1e-4;
  }
  EXPECT_GT(on_kink, 5);  // the nonsmooth arc IPOPT cannot converge on as printed
  const Problem printed = seed::make_b727_climb();
  Trajectory ctrl({"V", "gamma", "psi", "h", "x", "y"}, {"alpha", "sigma"});
  for (std::size_t i = 0; i < s.trajectory.size(); ++i)
    ctrl.append(0, s.trajectory.time(i), s.trajectory.state(i), s.trajectory.control(i).first(2));
  const SimulationResult r = simulate(printed, control_from_trajectory(ctrl), s.phase_end,
                                      printed.info().initial_state, {}, {});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.objective, s.objective, 1e-3);  // linear interpolation of 40 nodes
  for (double psi : r.terminal) EXPECT_LT(std::abs(psi), 5e-3);
}

TEST(GaussCollocation, MultiburnThreeBurnsFromPublishedStructure) {
  // Table 3.8: three burns, J = 0.3955 at t_f = 19.45 (20 nodes per phase).
  const Problem p = seed::make_multiburn_transfer();
  const CollocationSolution s =
      solve_gauss_collocation(p, published_flight(p, seed::multiburn_transfer_published()),
                              seed::collocation_options("multiburn-transfer"));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(s.objective, 0.3955, 1e-4);
  EXPECT_NEAR(s.phase_end.back(), 19.45, 0.01);
  EXPECT_EQ(s.phase_end.size(), 5u);
  EXPECT_GT(s.phase_end[2] - s.phase_end[1], 0.5);  // the middle burn is flown
}

TEST(GaussCollocation, AotvUnconstrainedMatchesTable64) {
  // Table 6.4 GPM: τ_f = 78.5611, v_s = 0.950618, started from a flown swarm-like program.
  const Problem p = seed::make_aotv({.heat_rate_limit = false});
  const CollocationSolution s = solve_gauss_collocation(
      p, published_flight(p, seed::aotv_published()), seed::collocation_options("aotv"));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(-s.objective, 0.950618, 2e-5);
  EXPECT_NEAR(s.phase_end.back(), 78.5611, 0.1);
}

TEST(GaussCollocation, AotvHeatRateLimitIsActive) {
  const Problem p = seed::make_aotv();
  const CollocationSolution s =
      solve_gauss_collocation(p, published_flight(p, seed::aotv_published()), {});
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_LT(-s.objective, 0.950618);  // the limit costs final speed
  EXPECT_GT(s.path_max, -1e-3);       // Q̇ − Q̇_max reaches zero (active)
  EXPECT_LT(s.path_max, 1e-6);
}

TEST(GaussCollocation, GuessOfWrongShapeIsRejected) {
  const Problem p = seed::make_two_link_arm();
  Trajectory bad({"a"}, {"b"});
  bad.append(0, 0.0, std::vector<double>{0.0}, std::vector<double>{0.0});
  bad.append(0, 1.0, std::vector<double>{0.0}, std::vector<double>{0.0});
  EXPECT_THROW(solve_gauss_collocation(p, bad, {}), Error);
  EXPECT_THROW(solve_gauss_collocation(p, std::nullopt, nodes(1)), Error);
}

TEST(GaussCollocation, GuessIsMatchedByNameNotByPosition) {
  // The double integrator's solution with its state columns swapped: read by
  // position it would start x from v's history; matched by name it restarts
  // the same optimum. Names of another problem are refused.
  const Problem p{DoubleIntegratorMinTime{}};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, nodes(20));
  ASSERT_TRUE(s.ok());
  Trajectory swapped({"v", "x"}, {"u"});
  for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
    const auto x = s.trajectory.state(i);
    swapped.append(s.trajectory.phase(i), s.trajectory.time(i), std::vector<double>{x[1], x[0]},
                   s.trajectory.control(i));
  }
  const CollocationSolution again = solve_gauss_collocation(p, swapped, nodes(20));
  const CollocationSolution same = solve_gauss_collocation(p, s.trajectory, nodes(20));
  ASSERT_TRUE(again.ok());
  // The reordered guess is the original one: the same start, the same run.
  EXPECT_EQ(again.nlp.iterations, same.nlp.iterations);
  EXPECT_EQ(again.objective, same.objective);
  Trajectory other({"h", "v"}, {"u"});
  other.append(0, 0.0, std::vector<double>{0.0, 0.0}, std::vector<double>{0.0});
  other.append(0, 1.0, std::vector<double>{0.0, 0.0}, std::vector<double>{0.0});
  EXPECT_THROW(solve_gauss_collocation(p, other, nodes(20)), Error);
}

TEST(GaussCollocation, AGameIsRefusedNotSolvedAsAMinimization) {
  // §5.6 by collocation would make both players minimize (t_f 2.40385
  // against the saddle point's 2.47890): refused with the method that works.
  const Problem game = seed::make_orbital_pursuit();
  try {
    solve_gauss_collocation(game, std::nullopt, {});
    ADD_FAILURE() << "a game was solved by collocation";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a game"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("solve_indirect"), std::string::npos) << e.hint();
  }
}

TEST(GaussCollocation, IterationLimitIsAStatusNotAnException) {
  const Problem p = seed::make_two_link_arm();
  CollocationOptions o;
  o.nlp.max_iterations = 2;
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  EXPECT_EQ(s.nlp.status, NlpStatus::IterationLimit);
  EXPECT_FALSE(s.ok());
}

TEST(GaussCollocation, OrbitInsertionFollowsTheLinearTangentLaw) {
  // Flat Earth, constant thrust, free X(t_f): the optimal steering is
  // tan β = tan β0 − c t (Bryson & Ho §2.7), an independent optimality check.
  const Problem p = seed::make_orbit_insertion();
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, nodes(30));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  const Trajectory& tr = s.trajectory;
  double st = 0, sy = 0, stt = 0, sty = 0;
  int n = 0;
  for (std::size_t i = 1; i + 1 < tr.size(); ++i) {  // LG nodes only
    const double t = tr.time(i), y = std::tan(tr.control(i)[0]);
    st += t, sy += y, stt += t * t, sty += t * y, ++n;
  }
  const double slope = (n * sty - st * sy) / (n * stt - st * st), icpt = (sy - slope * st) / n;
  for (std::size_t i = 1; i + 1 < tr.size(); ++i)
    EXPECT_NEAR(std::tan(tr.control(i)[0]), icpt + slope * tr.time(i), 1e-5) << "node " << i;
  EXPECT_LT(slope, 0.0);
}

TEST(GaussCollocation, HcvNominalAvoidsBothZonesOnTheSeedsSides) {
  // §5.4: south of zone 1, then north of zone 2; both constraints touched.
  const Problem p = seed::make_hcv_no_fly();
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, nodes(40));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_LT(s.path_max, 1e-7);
  EXPECT_GT(s.path_max, -1e-4);
  EXPECT_LT(s.trajectory.state_at(2.5)[1], 0.600044);  // below zone 1's centre near x ≈ −0.7
  const auto mid = s.trajectory.state_at(5.96);        // x ≈ 0.14, above zone 2 (y_c = 0.395)
  EXPECT_GT(mid[1], 0.395317 + 0.2);
  // Mesh convergence: 60 nodes agree to 1e-3. (The printed nominal cost is
  // 7.6314; the printed data give 7.734, see docs/benchmarks.md.)
  const CollocationSolution fine = solve_gauss_collocation(p, s.trajectory, nodes(60));
  ASSERT_TRUE(fine.ok()) << fine.nlp.message;
  EXPECT_NEAR(s.objective, fine.objective, 1e-3);
}

TEST(GaussCollocation, MaxEnergySpiralNeedsSegmentsAndMatchesCalculusOfVariations) {
  // Table 3.2: J_COV = −0.09512 (energy). 5 segments × 20 nodes; the re-flight
  // of the control polynomial through DOPRI5 reproduces the NLP's final state.
  const Problem p = seed::make_max_energy_orbit();
  const CollocationSolution s =
      solve_gauss_collocation(p, std::nullopt, seed::collocation_options("max-energy-orbit"));
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_NEAR(-s.objective, -0.09512, 5e-6);
  EXPECT_TRUE(s.verified);
  EXPECT_LT(s.verification_error, 1e-6);
  // One global polynomial of the same total size does not resolve 8 revolutions.
  CollocationOptions one;
  one.nodes = {20};
  one.segments = {1};
  const CollocationSolution coarse = solve_gauss_collocation(p, std::nullopt, one);
  EXPECT_FALSE(coarse.ok() && coarse.verified);
}

TEST(GaussCollocation, AJunctionConditionHoldsAtThePhaseBoundary) {
  // There and back through x = 1 at the junction: t_1 = 2, t_f = 4.
  const Problem p{fieldguide::testing::ThereAndBack{}};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, {});
  ASSERT_TRUE(s.ok()) << s.nlp.message;
  EXPECT_TRUE(s.accurate()) << to_string(s.mesh_status) << ", error " << s.mesh_error;
  ASSERT_EQ(s.phase_end.size(), 2u);
  EXPECT_NEAR(s.phase_end[0], 2.0, 1e-5);
  EXPECT_NEAR(s.phase_end[1], 4.0, 1e-5);
  ASSERT_EQ(s.junction_residual.size(), 1u);
  EXPECT_NEAR(s.junction_residual[0], 0.0, 1e-8);
  EXPECT_NEAR(s.trajectory.state_at(2.0)[0], 1.0, 1e-5);
}

TEST(ProblemValidation, AJunctionConditionNeedsTwoPhases) {
  struct OnePhase : fieldguide::testing::ThereAndBack {
    ProblemInfo info() const {
      ProblemInfo i = ThereAndBack::info();
      i.phases.resize(1);
      return i;
    }
  };
  try {
    const Problem p{OnePhase{}};
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("declares junction conditions but has 1 phase"),
              std::string::npos)
        << e.what();
  }
}

namespace {
// Linear tangent steering (classic::make_particle_steering) in SI units: the
// same problem with lengths scaled by L and times by T (a = 4.86 m/s²,
// v_x(t_f) = 1700 m/s, height 5 L ≈ 146.8 km), so t_f* = 0.554570879 T
// (Betts 2010) ≈ 431.08 s, positions of 1e5 m and speeds of 1e3 m/s.
constexpr double kAscentA = 4.86, kAscentV = 1700.0;
constexpr double kSpeedScale = kAscentV / 45.0, kAccelerationScale = kAscentA / 100.0;
constexpr double kTimeScale = kSpeedScale / kAccelerationScale;
constexpr double kLengthScale = kSpeedScale * kTimeScale;
struct AscentInSiUnits {
  static constexpr int kStates = 4, kControls = 1, kTerminal = 3;
  ProblemInfo info() const {
    using std::numbers::pi;
    ProblemInfo i;
    i.id = "ascent-si";
    i.state_names = {"x", "y", "vx", "vy"};
    i.control_names = {"theta"};
    const double L = kLengthScale, V = kSpeedScale;
    i.phases = {{"climb",
                 {50.0, 2000.0},
                 {{-pi / 2, pi / 2}},
                 {{0.0, 30.0 * L}, {0.0, 10.0 * L}, {0.0, 60.0 * V}, {-60.0 * V, 60.0 * V}}}};
    i.initial_state = {0.0, 0.0, 0.0, 0.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = kAscentA * cos(u[0]);
    dx[3] = kAscentA * sin(u[0]);
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[1] - 5.0 * kLengthScale;
    psi[1] = xf[2] - kAscentV;
    psi[2] = xf[3];
  }
};
}  // namespace

TEST(GaussCollocation, AProblemInSiUnitsConvergesLikeItsScaledForm) {
  const Problem p{AscentInSiUnits{}};
  const double reference = 0.554570879 * kTimeScale;  // Betts' t_f* in these units
  CollocationOptions o;
  o.start = MeshStart{1, 40};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_EQ(s.nlp.status, NlpStatus::Converged) << s.nlp.message;
  EXPECT_EQ(s.nlp.scaling, NlpScaling::Automatic);  // bounds of 1e5 m: rescaled by default
  EXPECT_TRUE(s.accurate()) << to_string(s.mesh_status);
  EXPECT_NEAR(s.phase_end.back() / reference, 1.0, 1e-8);
  // Rescaled it takes about 20 iterations at any node count, IPOPT's
  // gradient-based scaling hundreds and at 80 nodes its iteration limit
  // (docs/benchmarks.md, NLP scaling).
  EXPECT_LT(s.nlp.iterations, 100);
}

TEST(GaussCollocation, RescaledDefectsAreHeldToTheirStatesScaleWhateverTheMesh) {
  // The defects are scaled like their states, not by their largest
  // derivative: a differentiation matrix entry grows like N², and dividing
  // by it let 80 nodes end with defects of 1.6e-4 m (measured), 2300 times
  // the 6.9e-8 m they reach scaled like the states.
  const Problem p{AscentInSiUnits{}};
  CollocationOptions o;
  o.nodes = {80};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_EQ(s.nlp.status, NlpStatus::Converged) << s.nlp.message;
  ASSERT_EQ(s.nlp.scaling, NlpScaling::Automatic);
  const double height_range = 10.0 * kLengthScale;  // the bound y ∈ [0, 10 L]
  EXPECT_LT(s.nlp.constraint_violation, 1e-10 * height_range);
}

TEST(GaussCollocation, AProblemOfOrderOneKeepsIpoptsGradientBasedScaling) {
  // Automatic scaling leaves it as stated: the same iterates, bit for bit.
  const Problem p{DoubleIntegratorMinTime{}};
  CollocationOptions o;
  o.nodes = {30};
  const CollocationSolution automatic = solve_gauss_collocation(p, std::nullopt, o);
  o.nlp.scaling = NlpScaling::GradientBased;
  const CollocationSolution gradient = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(automatic.ok()) << automatic.nlp.message;
  EXPECT_EQ(automatic.nlp.scaling, NlpScaling::GradientBased);
  EXPECT_EQ(automatic.nlp.iterations, gradient.nlp.iterations);
  EXPECT_EQ(automatic.objective, gradient.objective);
  EXPECT_NEAR(automatic.objective, 2.0, 1e-3);  // t_f* = 2 (a switch between nodes)
  // Forced on (every width counts as large), it rescales the same problem.
  o.nlp.scaling = NlpScaling::Automatic;
  o.nlp.order_one_width = 1.0;
  EXPECT_EQ(solve_gauss_collocation(p, std::nullopt, o).nlp.scaling, NlpScaling::Automatic);
  o.nlp.order_one_width = 0.5;
  EXPECT_THROW_MSG(o.nlp.validate(), "order_one_width");
}
