// A pursuit-evasion game with fieldguide: a pursuer P of speed 2 chases an
// evader E of speed 1 in the plane, each steering its heading. P wants
// capture soon, E late. Both play optimally when both run along the line of
// sight, so the game's value is known exactly: t_f = distance / (v_P − v_E).
// Every step below is checked against it.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/problem.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/extremal_field.hpp"
#include "fieldguide/transcribe/games.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/semi_direct_solver.hpp"

namespace fg = fieldguide;

constexpr double kPursuerSpeed = 2.0, kEvaderSpeed = 1.0;

// 1. The game: one struct, like any problem, plus who owns which control and
//    each player's optimal control from the minimum principle.
struct SimplePursuit {
  static constexpr int kStates = 4;    // x_P, y_P, x_E, y_E
  static constexpr int kControls = 2;  // headings theta_P, theta_E
  static constexpr int kTerminal = 2;  // capture: P where E is

  fg::ProblemInfo info() const {
    using std::numbers::pi;
    fg::ProblemInfo i;
    i.id = "simple-pursuit";
    i.title = "Simple-motion pursuit and evasion in the plane";
    i.state_names = {"x_P", "y_P", "x_E", "y_E"};
    i.control_names = {"theta_P", "theta_E"};
    i.terminal_names = {"x_P - x_E", "y_P - y_E"};
    i.phases = {{"chase", {0.1, 10.0}, {{-pi, pi}, {-pi, pi}}, {}}};
    i.initial_state = {0.0, 0.0, 1.0, 1.0};
    // Player 0 (P) minimizes the cost, player 1 (E) maximizes it.
    i.control_player = {0, 1};
    i.state_player = {0, 0, 1, 1};
    // Feedback from any start of E in this box.
    i.field.box = {{0.0, 0.0}, {0.0, 0.0}, {0.8, 1.2}, {0.8, 1.2}};
    // A flight ends at capture: x_P − x_E rising through zero.
    i.terminal_event = {0, +1, true};
    return i;
  }
  template <class T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fg::math;
    dx[0] = kPursuerSpeed * cos(u[0]);
    dx[1] = kPursuerSpeed * sin(u[0]);
    dx[2] = kEvaderSpeed * cos(u[1]);
    dx[3] = kEvaderSpeed * sin(u[1]);
  }
  // The saddle point of H = λᵀf: P turns its velocity against (λ_xP, λ_yP),
  // E along (λ_xE, λ_yE).
  template <class T>
  void optimal_control(int, const T&, std::span<const T>, std::span<const T> lam,
                       std::span<const T>, std::span<T> u) const {
    using namespace fg::math;
    u[0] = atan2(-lam[1], -lam[0]);
    u[1] = atan2(lam[3], lam[2]);
  }
  template <class T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;  // the capture time: P minimizes it, E maximizes it
  }
  template <class T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0] - xf[2];
    psi[1] = xf[1] - xf[3];
  }
};

// Where shooting starts (λ(t0), ν, t_f): P heading at E, E heading away,
// capture after about 1. Collocation cannot supply a game's costates, so a
// game's shooting needs a guess of its own.
const fg::IndirectGuess kShootingGuess{{-0.7, -0.7, 0.7, 0.7}, {-0.7, -0.7}, 1.0, std::nullopt};

// The game's value from a state: the distance closed at v_P − v_E.
double capture_time(const std::vector<double>& x) {
  return std::hypot(x[2] - x[0], x[3] - x[1]) / (kPursuerSpeed - kEvaderSpeed);
}

int run() {
  const fg::Problem game{SimplePursuit{}};
  const double exact = capture_time(game.info().initial_state);
  int failures = 0;
  auto check = [&failures](const char* what, double ours, double truth, double tol) {
    const bool ok = std::abs(ours - truth) <= tol;
    std::printf("%-40s %.8f  (exact %.8f, |diff| %.1e) %s\n", what, ours, truth,
                std::abs(ours - truth), ok ? "ok" : "FAILED");
    failures += !ok;
  };

  // 2. The open-loop saddle point by indirect shooting: the costate
  //    equations come from the struct by dual numbers; each player's
  //    optimal_control extremizes the common Hamiltonian.
  const fg::IndirectSolution saddle = fg::solve_indirect(game, kShootingGuess);
  std::printf("shooting: %s in %d iterations\n", fg::to_string(saddle.root.status),
              saddle.root.iterations);
  failures += !saddle.ok();
  check("game value t_f by shooting", saddle.final_time, exact, 1e-9);

  // 3. The saddle point checked by a second method: each player's best
  //    response to the other's frozen program is an ordinary optimal control
  //    problem, solved by collocation. Neither can do better than the value.
  for (int player : {0, 1}) {
    const fg::Problem response = fg::best_response_problem(game, player, saddle.trajectory);
    const fg::CollocationSolution c = fg::solve_gauss_collocation(
        response, fg::player_trajectory(game, player, saddle.trajectory), {});
    failures += !c.ok();
    check(player == 0 ? "pursuer's best response t_f" : "evader's best response t_f",
          c.phase_end.back(), exact, 1e-6);
  }

  // 3b. The same saddle point without a guess: the semi-direct form derived
  //     from the struct (E's heading by the NLP, P's from its minimum
  //     principle, the costates as states), checked by both best responses.
  const fg::SemiDirectSolution semi = fg::solve_semi_direct(SimplePursuit{});
  std::printf("semi-direct: %s\n", fg::to_string(semi.status));
  failures += !semi.ok();
  check("game value t_f by the semi-direct form", semi.value, exact, 1e-6);

  // 4. A field of extremals over E's start box (shooting continued from the
  //    saddle point) and one kriging law for both players and the time to go.
  fg::FieldRecipe field_recipe;  // 16 extremals of 20 sites
  field_recipe.extremals = 16;
  field_recipe.sites_per_extremal = 20;
  field_recipe.method = fg::ExtremalMethod::Indirect;
  field_recipe.shooting_guess = kShootingGuess;  // the nominal's start
  const fg::ExtremalField field = fg::generate_field(game, fg::field_options(field_recipe));
  fg::LawRecipe recipe;  // Gaussian, linear trend; every state → both headings and t_go
  recipe.regression = 1;
  const fg::FeedbackLaw law = fg::FeedbackLaw::fit(game, field, fg::law_options(recipe));
  std::printf("field: %zu extremals (%d failed), law: %d sites\n", field.extremals.size(),
              field.failed(), law.model().sites());
  failures += field.failed() > 0;

  // 5. Both players steered by the law from starts that are not in the field.
  for (const auto& start : {std::vector<double>{0.0, 0.0, 0.93, 1.07}, {0.0, 0.0, 1.15, 0.85}}) {
    const fg::ClosedLoopResult fb = fg::fly_closed_loop(game, law, start);
    std::printf("feedback from E at (%.2f, %.2f): %s, miss %.1e\n", start[2], start[3],
                fg::to_string(fb.status), fb.miss);
    failures += !fb.reached();
    check("  capture time by feedback", fb.flight.final_time, capture_time(start), 1e-3);
  }
  std::printf(failures ? "FAILED: %d check(s)\n" : "all checks passed\n", failures);
  return failures ? 1 : 0;
}

int main() {
  try {
    return run();
  } catch (const fg::Error& e) {  // bad setup or input: what went wrong and what to try
    std::fprintf(stderr, "error: %s\n  hint: %s\n", e.what(), e.hint().c_str());
    return 2;
  }
}
