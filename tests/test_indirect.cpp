// Indirect shooting and games: the costate equations derived by duals are
// checked against the seed's printed ones, and every extremal against a
// second method (collocation, or the other formulation of the game).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fieldguide/numerics/root_finding.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/games.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"
#include "fieldguide/transcribe/switching_function.hpp"
#include "simple_problems.hpp"
#include "test_support.hpp"

using namespace fieldguide;
using fieldguide::testing::MinimumEnergy;

namespace {

// Zermelo-like free-time problem with a known answer: reach x = 1 with
// x' = cos u, y' = sin u, y free, min t_f: u = 0, t_f = 1.
struct StraightLine {
  static constexpr int kStates = 2, kControls = 1, kTerminal = 1;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "straight-line";
    i.phases = {{"one", {0.1, 5.0}, {{-4, 4}}, {}}};
    i.initial_state = {0.0, 0.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    dx[0] = cos(u[0]);
    dx[1] = sin(u[0]);
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - 1.0;
  }
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    using namespace fieldguide::math;
    u[0] = atan2(-lam[1], -lam[0]);
  }
};

}  // namespace

TEST(RootFinding, SolvesRosenbrockAsEquations) {
  // F = (10 (y − x²), 1 − x): root (1, 1) from the classic start (−1.2, 1).
  auto f = [](std::span<const double> z, std::span<double> r) {
    r[0] = 10 * (z[1] - z[0] * z[0]);
    r[1] = 1 - z[0];
    return true;
  };
  const RootSummary s = solve_nonlinear(f, {-1.2, 1.0}, 2);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_NEAR(s.z[0], 1.0, 1e-10);
  EXPECT_NEAR(s.z[1], 1.0, 1e-10);
}

TEST(RootFinding, ReportsALocalMinimumThatIsNotARoot) {
  // x² + 1 = 0 has no real root: the status says so instead of looping.
  auto f = [](std::span<const double> z, std::span<double> r) {
    r[0] = z[0] * z[0] + 1.0;
    return true;
  };
  const RootSummary s = solve_nonlinear(f, {3.0}, 1);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.status, RootStatus::Converged);
  EXPECT_NEAR(s.residual_norm, 1.0, 1e-6);
  EXPECT_FALSE(s.message.empty());
}

TEST(RootFinding, BacksOffFromPointsWhereTheResidualFails) {
  // The residual is undefined for z ≤ 0 (like a trajectory that crashes):
  // the solver must shrink its steps, not give up.
  auto f = [](std::span<const double> z, std::span<double> r) {
    if (z[0] <= 0) return false;
    r[0] = std::log(z[0]) - 2.0;
    return true;
  };
  const RootSummary s = solve_nonlinear(f, {0.05}, 1);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_NEAR(s.z[0], std::exp(2.0), 1e-8);
}

TEST(RootFinding, RejectsUnderdeterminedSystems) {
  auto f = [](std::span<const double>, std::span<double>) { return true; };
  EXPECT_THROW(solve_nonlinear(f, {1.0, 2.0}, 1), Error);
}

TEST(SwitchingFunction, IsTheHamiltoniansDerivativeInTheControls) {
  // H = u²/2 + λu: ∂H/∂u = u + λ, zero at the minimum principle's u* = −λ.
  const Problem energy{fieldguide::testing::MinimumEnergy{}};
  double s = 0;
  const double x[] = {0.3}, u[] = {0.4}, lam[] = {-0.7};
  switching_function(energy, 0, 0.2, x, u, lam, {}, std::span<double>(&s, 1));
  EXPECT_DOUBLE_EQ(s, 0.4 - 0.7);
  // Minimum time, H = λ_x v + λ_v u: ∂H/∂u = λ_v whatever u is.
  const Problem bang{fieldguide::testing::DoubleIntegratorMinTime{}};
  const double xs[] = {0.3, -0.2}, us[] = {1.0}, ls[] = {1.5, -0.7};
  switching_function(bang, 0, 0.0, xs, us, ls, {}, std::span<double>(&s, 1));
  EXPECT_DOUBLE_EQ(s, -0.7);
  // The two-link arm: two controls through a nonlinear mass matrix; against
  // central differences of H = λᵀf.
  const Problem arm = seed::make_two_link_arm();
  const double xa[] = {0.1, -0.2, 0.7, 0.1}, ua[] = {0.3, -0.6}, la[] = {0.4, -1.1, 0.9, 2.0};
  double sa[2];
  switching_function(arm, 0, 0.0, xa, ua, la, {}, sa);
  for (int k = 0; k < 2; ++k) {
    auto h = [&](double du) {
      double uu[] = {ua[0], ua[1]}, f[4];
      uu[k] += du;
      arm.dynamics<double>(0, 0.0, xa, uu, {}, f);
      double v = 0;
      for (int i = 0; i < 4; ++i) v += la[i] * f[i];
      return v;
    };
    EXPECT_NEAR(sa[k], (h(1e-6) - h(-1e-6)) / 2e-6, 1e-8) << "control " << k;
  }
  EXPECT_THROW(switching_function(arm, 0, 0.0, xs, ua, la, {}, sa), Error);
}

TEST(Indirect, MinimumEnergyFromZeroGuess) {
  const Problem p{MinimumEnergy{}};
  const IndirectSolution s = solve_indirect(p, {});
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(s.costate[0], -1.0, 1e-10);
  EXPECT_NEAR(s.multipliers[0], -1.0, 1e-10);
  EXPECT_NEAR(s.objective, 0.5, 1e-10);
  EXPECT_NEAR(s.hamiltonian_drift, 0.0, 1e-12);
}

TEST(Indirect, FreeFinalTimeUsesTheHamiltonianCondition) {
  const Problem p{StraightLine{}};
  IndirectGuess g;
  g.costate = {-0.5, 0.1};
  g.multipliers = {-0.5};
  g.final_time = 2.0;
  const IndirectSolution s = solve_indirect(p, g);
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(s.final_time, 1.0, 1e-10);
  EXPECT_NEAR(s.trajectory.control(0)[0], 0.0, 1e-9);
  EXPECT_NEAR(s.costate[0], -1.0, 1e-9);  // H(t_f) = −1 with λ_x = ν
}

TEST(Indirect, ProblemWithoutControlLawIsRejectedWithAHint) {
  const Problem p = seed::make_solar_sail();
  try {
    solve_indirect(p, {});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("optimal_control"), std::string::npos);
  }
}

TEST(Indirect, MaxEnergySpiralByCalculusOfVariationsMatchesCollocation) {
  // Table 3.2: J_COV = −0.09512. Costates from collocation start the shooting.
  const Problem p = seed::make_max_energy_orbit();
  const CollocationSolution gpm =
      solve_gauss_collocation(p, std::nullopt, seed::collocation_options("max-energy-orbit"));
  ASSERT_TRUE(gpm.ok()) << gpm.nlp.message;
  const IndirectSolution s = solve_indirect(p, indirect_guess_from(p, gpm.trajectory));
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_NEAR(-s.objective, -0.09512, 5e-6);
  EXPECT_NEAR(s.objective, gpm.objective, 1e-6);
  // (3.13): λ(t_f) = [−1/r², 0, −v_r, −v_t]; λ_θ ≡ 0.
  const auto n = s.trajectory.size() - 1;
  const auto xf = s.trajectory.state(n), lf = s.trajectory.costate(n);
  EXPECT_NEAR(lf[0], -1.0 / (xf[0] * xf[0]), 1e-9);
  EXPECT_NEAR(lf[1], 0.0, 1e-9);
  EXPECT_NEAR(lf[2], -xf[2], 1e-9);
  EXPECT_NEAR(lf[3], -xf[3], 1e-9);
  EXPECT_LT(s.hamiltonian_drift, 1e-9);
}

TEST(Indirect, DerivedCostateEquationsMatchThePrintedOnes) {
  // Eqs. (3.9)–(3.12) and (5.18)–(5.20) at an arbitrary point: the duals
  // reproduce what the seed derived by hand.
  const double r = 1.3, th = 0.4, vr = 0.07, vt = 0.83;
  const double lr = -0.6, lth = 0.2, lvr = 0.35, lvt = -1.1;
  {
    const Problem p = seed::make_max_energy_orbit();
    const auto d =
        costate_derivative(p, 3.0, std::vector{r, th, vr, vt}, std::vector{lr, lth, lvr, lvt});
    EXPECT_NEAR(
        d[0],
        vt * lth / (r * r) + lvr * (vt * vt / (r * r) - 2 / (r * r * r)) - lvt * vr * vt / (r * r),
        1e-14);
    EXPECT_NEAR(d[1], 0.0, 1e-15);
    EXPECT_NEAR(d[2], -lr + lvt * vt / r, 1e-14);
    EXPECT_NEAR(d[3], (-lth - 2 * lvr * vt + lvt * vr) / r, 1e-14);
  }
  {
    const Problem p = seed::make_orbit_transfer();
    const double u = vr, v = vt, lu = lvr, lv = lvt;
    const auto d = costate_derivative(p, 1.7, std::vector{r, u, v}, std::vector{lr, lu, lv});
    EXPECT_NEAR(d[0], -lu * (-v * v / (r * r) + 2 / (r * r * r)) - lv * u * v / (r * r), 1e-14);
    EXPECT_NEAR(d[1], -lr + lv * v / r, 1e-14);
    EXPECT_NEAR(d[2], -2 * lu * v / r + lv * u / r, 1e-14);
  }
  {
    // (5.60)–(5.67) per player (the source's costates carry the other sign,
    // which the linear equations do not see).
    const Problem p = seed::make_orbital_pursuit();
    const std::vector<double> x{1.01, 0.02, 0.99, 0.3, 1.08, -0.01, 0.96, 0.5};
    const std::vector<double> l{0.4, -0.3, 0.8, 0.15, -0.4, 0.2, -0.05, -0.15};
    const auto d = costate_derivative(p, 0.0, x, l);
    for (int k = 0; k < 2; ++k) {
      const double ri = x[4 * k], ui = x[4 * k + 1], vi = x[4 * k + 2];
      const double lri = l[4 * k], lui = l[4 * k + 1], lvi = l[4 * k + 2], lti = l[4 * k + 3];
      EXPECT_NEAR(d[4 * k],
                  (lui * (-2 + ri * vi * vi) + ri * vi * (lti - ui * lvi)) / (ri * ri * ri), 1e-14);
      EXPECT_NEAR(d[4 * k + 1], vi * lvi / ri - lri, 1e-14);
      EXPECT_NEAR(d[4 * k + 2], (-2 * vi * lui + ui * lvi - lti) / ri, 1e-14);
      EXPECT_NEAR(d[4 * k + 3], 0.0, 1e-15);
    }
  }
}

TEST(Indirect, OrbitTransferNominalAgreesWithCollocation) {
  // §5.3 nominal r0 = 1 (Bryson & Ho: t_f ≈ 3.3155). Shooting converges even
  // from the costates of a poor collocation answer (the naive guess thrusts
  // backwards); collocation warm-started from the extremal then agrees on t_f
  // to 1e-6.
  const Problem p = seed::make_orbit_transfer();
  CollocationOptions co;
  co.nodes = {40};
  const CollocationSolution naive = solve_gauss_collocation(p, std::nullopt, co);
  const IndirectSolution s = solve_indirect(p, indirect_guess_from(p, naive.trajectory));
  ASSERT_TRUE(s.ok()) << s.root.message;
  for (double v : s.terminal_residual) EXPECT_LT(std::abs(v), 1e-9);
  EXPECT_NEAR(s.final_time, 3.3155, 2e-4);
  // The problem's default mesh (4 segments × 20 nodes): one 40- or 60-node
  // polynomial is off by 4e-6..1e-5, because the thrust turns fast mid-transfer.
  const CollocationSolution gpm =
      solve_gauss_collocation(p, s.trajectory, seed::collocation_options("orbit-transfer"));
  ASSERT_TRUE(gpm.ok()) << gpm.nlp.message;
  std::printf("naive %.10f gpm tf %.10f indirect tf %.10f iters %d evals %ld res %.3g\n",
              naive.phase_end[0], gpm.phase_end[0], s.final_time, s.root.iterations,
              s.root.evaluations, s.root.residual_norm);
  EXPECT_TRUE(gpm.verified);
  EXPECT_NEAR(s.final_time, gpm.phase_end[0], 1e-6);
}

TEST(Games, OrbitalPursuitSaddlePointIsThePursuersBestResponse) {
  // §5.6 nominal: r_P0 = 1, r_E0 = 1.08, ϑ_E0 = 20°. 9 unknowns in the
  // source (ν eliminated), 11 here (ν kept).
  const Problem game = seed::make_orbital_pursuit();
  IndirectOptions fine;
  fine.output_points = 2001;  // the frozen programs are interpolated linearly
  const IndirectSolution s =
      solve_indirect(game, *seed::orbital_pursuit_field().shooting_guess, fine);
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_EQ(s.unknowns, 11);
  for (double v : s.terminal_residual) EXPECT_LT(std::abs(v), 1e-9);
  EXPECT_LT(s.hamiltonian_drift, 1e-9);
  // (5.68): λ_rP(t_f) = −λ_rE(t_f), λ_ϑP = −λ_ϑE, λ_u = λ_v = 0.
  const auto lf = s.trajectory.costate(s.trajectory.size() - 1);
  EXPECT_NEAR(lf[0], -lf[4], 1e-9);
  EXPECT_NEAR(lf[3], -lf[7], 1e-9);
  for (int i : {1, 2, 5, 6}) EXPECT_NEAR(lf[i], 0.0, 1e-9);
  // Independent check: with E's saddle-point program frozen, P's minimum-time
  // interception by collocation must capture at the game's value.
  const Problem response = best_response_problem(game, 0, s.trajectory);
  CollocationOptions co;
  co.nodes = {30};
  const CollocationSolution gpm =
      solve_gauss_collocation(response, player_trajectory(game, 0, s.trajectory), co);
  ASSERT_TRUE(gpm.ok()) << gpm.nlp.message;
  std::printf("game value %.10f, pursuer's best response %.10f\n", s.final_time, gpm.phase_end[0]);
  EXPECT_NEAR(gpm.phase_end[0], s.final_time, 1e-6);
  // And E, with P's program frozen, cannot delay capture past it (a local
  // maximum of the capture time).
  const Problem evader = best_response_problem(game, 1, s.trajectory);
  const CollocationSolution ge =
      solve_gauss_collocation(evader, player_trajectory(game, 1, s.trajectory), co);
  ASSERT_TRUE(ge.ok()) << ge.nlp.message;
  std::printf("evader's best response %.10f (collocation %.3f s + %.3f s, shooting %.3f s)\n",
              ge.phase_end[0], gpm.wall_seconds, ge.wall_seconds, s.wall_seconds);
  EXPECT_NEAR(ge.phase_end[0], s.final_time, 1e-6);
}

TEST(Games, ShootingAGameStartsFromAGuessOfItsOwnOrTheSwarms) {
  // Collocation minimizes over every control, so it has no saddle-point
  // costates to start a game's shooting from: without a stated guess the
  // start is the max-min swarm's checked saddle point, which shoots to the
  // analytic √2 of the simple pursuit; a stated one is used as it is.
  const Problem simple{fieldguide::testing::SimpleMotionPursuit{}};
  const IndirectSolution s = solve_indirect(simple, starting_guess(simple, std::nullopt));
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.final_time, std::sqrt(2.0), 1e-9);
  const Problem game = seed::make_ballistic_pursuit();
  const std::optional<IndirectGuess> stated = seed::ballistic_pursuit_field().shooting_guess;
  ASSERT_TRUE(stated.has_value());
  EXPECT_EQ(starting_guess(game, stated).costate, stated->costate);
  EXPECT_EQ(starting_guess(game, stated).final_time, stated->final_time);
}

// A game the max-min swarm cannot search (the evader's heading unbounded).
TEST(Games, AGameNoSwarmCanStartIsRefusedWithTheReason) {
  EXPECT_THROW_MSG(
      starting_guess(Problem{fieldguide::testing::SimpleMotionUnboundedEvader{}}, std::nullopt),
      "no shooting guess was given, and the max-min swarm cannot take it");
}

TEST(Games, BallisticSemiDirectAgreesWithIndirectSaddlePoint) {
  // §5.5 nominal: P at the origin (v_P = 2), E at (1, 0) (v_E = 1), g = 1.
  const Problem game = seed::make_ballistic_pursuit();
  const IndirectSolution s = solve_indirect(game, *seed::ballistic_pursuit_field().shooting_guess);
  ASSERT_TRUE(s.ok()) << s.root.message;
  for (double v : s.terminal_residual) EXPECT_LT(std::abs(v), 1e-9);
  // Semi-direct on collocation, from the seed's NLP guess: states at their
  // initial values, μ0 = 0, w_E linear from 0 to 1, t_f = 1.
  const Problem semi = seed::make_ballistic_pursuit_semidirect();
  Trajectory guess(semi.info().state_names, semi.info().control_names);
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i, w = t;
    guess.append(0, t, semi.info().initial_state, std::vector{w});
  }
  const CollocationSolution c = solve_gauss_collocation(semi, guess, {});
  ASSERT_TRUE(c.ok()) << c.nlp.message;
  std::printf("value: indirect %.10f semi-direct %.10f\n", s.final_time, c.phase_end[0]);
  EXPECT_NEAR(c.phase_end[0], s.final_time, 1e-6);
  // Both players' initial controls agree: w_P = atan μ0, w_E from the NLP.
  const double wp0 = std::atan(c.parameters[0]);
  EXPECT_NEAR(wp0, s.trajectory.control(0)[0], 1e-4);
  // (the evader's boundary control is extrapolated from the LG nodes)
  EXPECT_NEAR(c.trajectory.control(1)[0], s.trajectory.control_at(c.trajectory.time(1))[1], 1e-3);
}

TEST(Indirect, OrbitTransferFieldEdgeAgreesWithCollocation) {
  // The far corner of the §5.3 box, r0 = 1.1, continued from the nominal's
  // unknowns, as the field does; collocation agrees on t_f to 1e-6.
  const Problem p = seed::make_orbit_transfer();
  const CollocationSolution naive =
      solve_gauss_collocation(p, std::nullopt, seed::collocation_options("orbit-transfer"));
  const IndirectSolution nominal = solve_indirect(p, indirect_guess_from(p, naive.trajectory));
  ASSERT_TRUE(nominal.ok()) << nominal.root.message;
  IndirectOptions o;
  o.initial_state = p.initial_state_from(std::vector{1.1});
  const IndirectSolution s = solve_indirect(p, nominal.as_guess(), o);
  ASSERT_TRUE(s.ok()) << s.root.message;
  EXPECT_LT(s.final_time, nominal.final_time);  // a shorter climb
  CollocationOptions co;
  co.initial_state = o.initial_state;
  const CollocationSolution gpm = solve_gauss_collocation(p, s.trajectory, co);
  ASSERT_TRUE(gpm.ok()) << gpm.nlp.message;
  EXPECT_NEAR(gpm.phase_end[0], s.final_time, 1e-6);
}

namespace {
// MinimumEnergy with a path constraint u ≤ 2 (inactive at u* = 1) or a
// bound on x (inactive too): shooting does not enforce either, it checks them.
struct MinimumEnergyWithPathConstraint : MinimumEnergy {
  static constexpr int kPath = 1;
  template <typename T>
  void path(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
            std::span<T> c) const {
    c[0] = u[0] - 2.0;
  }
};
struct MinimumEnergyWithStateBound : MinimumEnergy {
  ProblemInfo info() const {
    ProblemInfo i = MinimumEnergy::info();
    i.phases[0].state_bounds = {{-1.0, 2.0}};
    return i;
  }
};

// The same with u ≤ 0.5, which u* = 1 breaks, and with x ≤ 0.75, which
// x(t_f) = 1 breaks.
struct TightPath : MinimumEnergyWithPathConstraint {
  template <typename T>
  void path(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
            std::span<T> c) const {
    c[0] = u[0] - 0.5;
  }
};
struct TightBound : MinimumEnergy {
  ProblemInfo info() const {
    ProblemInfo i = MinimumEnergy::info();
    i.state_names = {"x"};
    i.phases[0].state_bounds = {{-1.0, 0.75}};
    return i;
  }
};
}  // namespace

namespace {
// Betts' Rayleigh problem with its mixed constraint u + x1/6 ≤ 0 (Betts
// 2010, §4.14: J* = 44.8044433), and the same without it (`kPath` 0).
// optimal_control is the unconstrained u* = −2 λ_2, which breaks the
// constraint: the case issue #24 reported as a silent success.
template <int Paths>
struct Rayleigh {
  static constexpr int kStates = 2, kControls = 1, kPath = Paths;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "rayleigh";
    i.state_names = {"x1", "x2"};
    i.control_names = {"u"};
    if (Paths) i.path_names = {"u + x1/6"};
    i.phases = {{"only", Interval::fixed(4.5), {}, {}}};
    i.initial_state = {-5.0, -5.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = -x[0] + x[1] * (1.4 - 0.14 * x[1] * x[1]) + 4.0 * u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>) const {
    return u[0] * u[0] + x[0] * x[0];
  }
  template <typename T>
  void path(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
            std::span<T> c) const {
    c[0] = u[0] + x[0] / 6.0;
  }
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    u[0] = -2.0 * lam[1];
  }
};
}  // namespace

TEST(Indirect, TheRayleighProblemsUnconstrainedExtremalIsNotItsAnswer) {
  const Problem free{Rayleigh<0>{}}, constrained{Rayleigh<1>{}};
  const IndirectGuess start = starting_guess(free, std::nullopt);
  const IndirectSolution unconstrained = solve_indirect(free, start);
  ASSERT_TRUE(unconstrained.ok()) << unconstrained.failure();
  // Shooting the constrained problem from the same start converges to the
  // same extremal (29.7489), which breaks u + x1/6 ≤ 0 by 5.3: not an answer.
  const IndirectSolution s = solve_indirect(constrained, start);
  EXPECT_TRUE(s.root.ok());
  EXPECT_NEAR(s.objective, unconstrained.objective, 1e-8);
  EXPECT_FALSE(s.ok());
  EXPECT_GT(s.constraint_violation, 5.0);
  EXPECT_NE(s.failure().find("'u + x1/6'"), std::string::npos) << s.failure();
  // Collocation, which enforces it, reaches Betts' 44.8044433.
  const CollocationSolution c = solve_gauss_collocation(constrained, std::nullopt, {});
  ASSERT_TRUE(c.ok() && c.accurate()) << c.nlp.message;
  EXPECT_NEAR(c.objective, 44.8044433, 1e-5);
}

TEST(Indirect, InactiveBoundsAndPathConstraintsAreKeptActiveOnesReported) {
  // u* = 1 and x from 0 to 1: u ≤ 2 and x ∈ [−1, 2] are never reached, so
  // the extremal is the answer (J = 1/2).
  for (const Problem& p :
       {Problem{MinimumEnergyWithPathConstraint{}}, Problem{MinimumEnergyWithStateBound{}}}) {
    const IndirectSolution s = solve_indirect(p, {});
    ASSERT_TRUE(s.ok()) << s.failure();
    EXPECT_NEAR(s.objective, 0.5, 1e-10);
    EXPECT_EQ(s.constraint_violation, 0.0);
  }
  // The tight ones are reported with the constraint's name, not accepted.
  const IndirectSolution path = solve_indirect(Problem{TightPath{}}, {});
  EXPECT_TRUE(path.root.ok());
  EXPECT_FALSE(path.ok());
  EXPECT_NEAR(path.constraint_violation, 0.5, 1e-7);
  EXPECT_NE(path.failure().find("path constraint"), std::string::npos) << path.failure();
  EXPECT_NE(path.failure().find("collocation"), std::string::npos) << path.failure();
  // A u* that does not saturate itself breaks a control bound: u ∈ [−10, 0.5].
  struct TightControl : MinimumEnergy {
    ProblemInfo info() const {
      ProblemInfo i = MinimumEnergy::info();
      i.control_names = {"u"};
      i.phases[0].control_bounds = {{-10.0, 0.5}};
      return i;
    }
  };
  const IndirectSolution control = solve_indirect(Problem{TightControl{}}, {});
  EXPECT_FALSE(control.ok());
  EXPECT_NEAR(control.constraint_violation, 0.5, 1e-7);
  EXPECT_NE(control.failure().find("control 'u' above its bound in phase 'one'"), std::string::npos)
      << control.failure();
  const IndirectSolution bound = solve_indirect(Problem{TightBound{}}, {});
  EXPECT_FALSE(bound.ok());
  EXPECT_NEAR(bound.constraint_violation, 0.25, 1e-7);
  EXPECT_NE(bound.failure().find("state 'x' above its bound"), std::string::npos)
      << bound.failure();
}

namespace {
// A small linear-quadratic game for the best-response test: x' = u_P + u_E,
// J = ∫ (x² + u_P² − u_E²), the pursuer (player 0) minimizing, the evader
// maximizing, with a swarm setup for both controls.
struct TugOfWar {
  static constexpr int kStates = 1, kControls = 2;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "tug-of-war";
    i.state_names = {"x"};
    i.control_names = {"u_P", "u_E"};
    i.phases = {{"only", Interval::fixed(1.0), {{-2.0, 2.0}, {-1.0, 1.0}}, {}}};
    i.initial_state = {1.0};
    i.control_player = {0, 1};
    return i;
  }
  // Its swarm: a B-spline per control, each over its own control's bounds.
  static SwarmSolveOptions swarm() {
    SwarmSolveOptions o;
    ShootingParameterization& s = o.shooting.parameterization;
    s.control = ControlKind::BSpline;
    s.coefficients_per_control = 4;
    s.coefficient_bounds = {{-2.0, 2.0}, {-1.0, 1.0}};
    o.swarm.swarm_size = 30;
    o.swarm.iterations = 150;
    return o;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0] + u[1];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>) const {
    return x[0] * x[0] + u[0] * u[0] - u[1] * u[1];
  }
};
}  // namespace

TEST(Games, ABestResponseTakesTheGamesSwarmSetupAndAgreesWithCollocation) {
  const Problem game{TugOfWar{}};
  // The evader's program frozen at u_E = 0.5; the pursuer responds.
  Trajectory program({"x"}, {"u_P", "u_E"});
  const std::vector<double> x{1.0}, u{0.0, 0.5};
  program.append(0, 0.0, x, u);
  program.append(0, 1.0, x, u);
  const Problem response = best_response_problem(game, 0, program);
  // The game's swarm, its parameterization cut down to the pursuer's controls.
  SwarmSolveOptions o = TugOfWar::swarm();
  o.shooting.parameterization =
      best_response_parameterization(game, 0, o.shooting.parameterization);
  const std::vector<Interval> box = shooting_bounds(response, o.shooting.parameterization);
  ASSERT_EQ(box.size(), 5u);  // the pursuer's 4 coefficients and its degree gene
  EXPECT_EQ(box[0].lower, -2.0);
  o.swarm.seed = 1;
  const SwarmSolution swarm = solve_by_swarm(response, o);
  ASSERT_EQ(swarm.status, SwarmStatus::Converged) << swarm.violation;
  const CollocationSolution gpm = solve_gauss_collocation(response, std::nullopt, {});
  ASSERT_TRUE(gpm.accurate()) << gpm.nlp.message;
  // The swarm cannot beat the optimum, and lands near it.
  EXPECT_GT(swarm.objective, gpm.objective - 1e-6);
  EXPECT_NEAR(swarm.objective, gpm.objective, 1e-2);
}
