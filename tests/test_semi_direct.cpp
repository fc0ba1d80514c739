// Games by collocation of their semi-direct form, derived from the game's
// struct: the saddle point against its analytic value and against indirect
// shooting, both players' best responses as the check, and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/semi_direct_solver.hpp"
#include "simple_problems.hpp"

using namespace fieldguide;
using fieldguide::testing::SimpleMotionPursuit;

TEST(SemiDirect, SimpleMotionPursuitReachesTheAnalyticSaddlePoint) {
  const SemiDirectSolution s = solve_semi_direct(SimpleMotionPursuit{});
  ASSERT_TRUE(s.ok()) << s.brief_report();
  EXPECT_NEAR(s.value, std::sqrt(2.0), 1e-6) << s.brief_report();
  EXPECT_NEAR(s.check.minimizer_best, std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(s.check.maximizer_best, std::sqrt(2.0), 1e-6);
  EXPECT_LE(s.check.gap, s.check.tolerance);
  // E flees along the line of sight (45°), P heads straight at the capture
  // point: both controls constant at π/4.
  for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
    EXPECT_NEAR(s.trajectory.control(i)[0], std::numbers::pi / 4, 1e-5) << i;
    EXPECT_NEAR(s.trajectory.control(i)[1], std::numbers::pi / 4, 1e-5) << i;
  }
  // The game's costates, rescaled from the form's |λ(t0)| = 1: H(t_f) = −1
  // (φ = t_f), and λ_P = −λ_E along the line of sight, as shooting finds them.
  const std::size_t last = s.trajectory.size() - 1;
  const auto lf = s.trajectory.costate(last);
  const double c = std::cos(std::numbers::pi / 4);
  const double h = lf[0] * 2 * c + lf[1] * 2 * c + lf[2] * c + lf[3] * c;
  EXPECT_NEAR(h, -1.0, 1e-6);
  EXPECT_NEAR(lf[0], -lf[2], 1e-6);
  EXPECT_NEAR(lf[0], -c, 1e-5);  // λ_P = −(cos 45°, sin 45°) / (v_P − v_E)
  std::printf("%s", s.brief_report().c_str());
}

// With the minimizer's controls direct, the NLP minimizes over every
// stationary answer of the evader, not only its best: here it lands on one
// that is not a saddle point, and the best-response check says so.
TEST(SemiDirect, AStationaryButNotBestResponseIsCaughtByTheCheck) {
  SemiDirectSolveOptions o;
  o.form.direct_player = 0;
  const SemiDirectSolution s = solve_semi_direct(SimpleMotionPursuit{}, o);
  EXPECT_FALSE(s.ok()) << s.brief_report();
  EXPECT_EQ(s.status, SemiDirectStatus::NotASaddle) << s.brief_report();
  EXPECT_LT(s.value, std::sqrt(2.0) - 0.1);  // the evader "helps": capture too early
  EXPECT_FALSE(s.check.passed);
  EXPECT_NE(s.brief_report().find("NOT passed"), std::string::npos);
}

// §5.5 and §5.6 by the form derived from the games' own structs, guess-free,
// against indirect shooting from the problems' stated guesses: the same
// saddle point, and both best responses agree with it.
TEST(SemiDirect, TheDissertationsGamesGiveTheirIndirectSaddlePoints) {
  for (const char* id : {"ballistic-pursuit", "orbital-pursuit"}) {
    const Problem game = seed::make_seed_problem(id);
    const auto form = seed::derived_semi_direct_form(id);
    ASSERT_TRUE(form.has_value()) << id;
    const SemiDirectSolution s = solve_semi_direct(game, *form, {});
    ASSERT_TRUE(s.ok()) << id << "\n" << s.brief_report();
    const IndirectSolution ind = solve_indirect(game, *seed::field_recipe(id).shooting_guess, {});
    ASSERT_TRUE(ind.ok()) << id;
    EXPECT_NEAR(s.value, ind.final_time, 1e-6) << id;
    // The costates too, once rescaled from the form's |λ(t0)| = 1 to H(t_f) = −1.
    for (std::size_t k = 0; k < ind.costate.size(); ++k)
      EXPECT_NEAR(s.trajectory.costate(0)[k], ind.costate[k],
                  1e-4 * std::max(1.0, std::abs(ind.costate[k])))
          << id << " lambda " << k;
    std::printf("%s: semi-direct %.10f, indirect %.10f\n%s", id, s.value, ind.final_time,
                s.brief_report().c_str());
  }
  EXPECT_FALSE(seed::derived_semi_direct_form("max-energy-orbit").has_value());
}

namespace {
// The simple-motion game with a running cost: the capture-time scaling no
// longer holds, so with a free final time the form refuses it.
struct CostlyPursuit : SimpleMotionPursuit {
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.1 * u[0] * u[0];
  }
};
// A free-time payoff that falls with t_f: H(t_f) = −∂φ/∂t_f > 0, against the
// form's sign row H ≤ 0.
struct FallingPayoff : SimpleMotionPursuit {
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return -tf;
  }
};
}  // namespace

TEST(SemiDirect, GamesTheFormCannotStateAreRefusedWithTheReason) {
  auto refusal = [](auto game) {
    try {
      semi_direct_form(game);
    } catch (const Error& e) {
      return std::string(e.what()) + " | " + e.hint();
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal(CostlyPursuit{}).find("not the final time alone"), std::string::npos);
  EXPECT_NE(refusal(fieldguide::testing::SimpleMotionWithoutPlayers{}).find("is not a game"),
            std::string::npos);
  EXPECT_NE(refusal(FallingPayoff{}).find("growing with it"), std::string::npos);
  SemiDirectOptions bad;
  bad.direct_player = 2;
  EXPECT_THROW(semi_direct_form(SimpleMotionPursuit{}, bad), Error);
  // The form's layout: states [x, s], parameters [λ(t0), ν], H ≤ 0.
  const Problem form = semi_direct_form(SimpleMotionPursuit{});
  EXPECT_EQ(form.sizes().states, 8);
  EXPECT_EQ(form.sizes().controls, 1);  // the evader's
  EXPECT_EQ(form.sizes().parameters, 4 + 2);
  EXPECT_EQ(form.sizes().terminal, 2 + 4 + 1);
  EXPECT_EQ(form.sizes().path, 1);
  EXPECT_FALSE(form.info().is_game());
  EXPECT_EQ(form.info().reported_objective_scale, -1.0);  // it maximizes t_f
}

namespace {
// A fixed-time linear-quadratic game: x' = u_P + u_E, J = ∫ x² + u_P² − u_E²
// over [0, 1], x(0) = 1, free end. u_P = −λ/2, u_E = λ/2 cancel, so x ≡ 1,
// λ = 2(1 − t) (λ(1) = 0), u_P = −(1 − t), u_E = 1 − t and the value is 1.
struct FixedTimeTug {
  static constexpr int kStates = 1, kControls = 2;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "fixed-time-tug";
    i.state_names = {"x"};
    i.control_names = {"u_P", "u_E"};
    i.phases = {{"only", Interval::fixed(1.0), {{-5.0, 5.0}, {-5.0, 5.0}}, {}}};
    i.initial_state = {1.0};
    i.control_player = {0, 1};
    return i;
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
  template <typename T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    u[0] = -0.5 * lam[0];
    u[1] = 0.5 * lam[0];
  }
};
}  // namespace

// A fixed final time needs no normalization: the form carries the running
// cost and the free end's λ(1) = 0, and reaches the analytic saddle point.
TEST(SemiDirect, AFixedTimeGameWithARunningCostReachesItsAnalyticSaddlePoint) {
  const Problem form = semi_direct_form(FixedTimeTug{});
  EXPECT_EQ(form.sizes().terminal, 1);  // λ(1) − ∂Φ/∂x = 0 only
  EXPECT_EQ(form.sizes().path, 0);
  const SemiDirectSolution s = solve_semi_direct(FixedTimeTug{});
  ASSERT_TRUE(s.ok()) << s.brief_report();
  EXPECT_NEAR(s.value, 1.0, 1e-6) << s.brief_report();
  for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
    const double t = s.trajectory.time(i);
    EXPECT_NEAR(s.trajectory.state(i)[0], 1.0, 1e-6) << t;
    EXPECT_NEAR(s.trajectory.control(i)[0], -(1.0 - t), 1e-5) << t;
    EXPECT_NEAR(s.trajectory.control(i)[1], 1.0 - t, 1e-5) << t;
    EXPECT_NEAR(s.trajectory.costate(i)[0], 2.0 * (1.0 - t), 1e-5) << t;
  }
}
