#include "fieldguide/transcribe/game_swarm.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "fieldguide/core/error.hpp"
#include "fieldguide/numerics/bspline.hpp"
#include "fieldguide/transcribe/games.hpp"

namespace fieldguide {

const char* to_string(GameSwarmStatus s) {
  switch (s) {
    case GameSwarmStatus::Saddle: return "saddle point";
    case GameSwarmStatus::NotASaddle: return "not a saddle point";
    case GameSwarmStatus::ShootingFailed: return "shooting failed";
    case GameSwarmStatus::SwarmFailed: return "swarm failed";
  }
  return "?";
}

PsoOptions GameSwarmOptions::default_swarm() {
  PsoOptions o;
  o.swarm_size = 16;
  o.iterations = 20;
  o.velocity_limit = 0.5;  // damped, as pagmo's default: few iterations to settle
  return o;
}

void GameSwarmOptions::validate() const {
  if (searched_player != 0 && searched_player != 1)
    throw Error("game swarm: searched_player must be 0 (minimizer) or 1 (maximizer)");
  if (degree < 1 || degree > BSplineBasis::kMaxDegree)
    throw Error("game swarm: degree must be in 1.." + std::to_string(BSplineBasis::kMaxDegree));
  if (coefficients < degree + 1)
    throw Error("game swarm: coefficients must be at least degree + 1 (" +
                std::to_string(degree + 1) + ")");
  if (!(horizon_factor >= 1.0)) throw Error("game swarm: horizon_factor must be at least 1");
  if (swarm.threads != 1)
    throw Error("game swarm: swarm.threads must be 1",
                "each particle's response is an IPOPT solve, whose linear solver is not "
                "thread-safe");
  swarm.validate();
  check.validate();
}

namespace {

// The searched player's program: per own control, a spline over the horizon.
struct ProgramShape {
  std::vector<int> controls;   // the searched player's control indices
  std::vector<Interval> box;   // one interval per coefficient
  std::vector<double> middle;  // every control at the middle of its bounds (0 if unbounded)
  double t0 = 0.0, horizon = 1.0;
  int coefficients = 4, degree = 3;
};

std::vector<double> middle_controls(const Problem& game) {
  const PhaseInfo& ph = game.info().phases.front();
  std::vector<double> u(game.sizes().controls, 0.0);
  for (std::size_t c = 0; c < u.size() && c < ph.control_bounds.size(); ++c) {
    const Interval& b = ph.control_bounds[c];
    if (std::isfinite(b.lower) && std::isfinite(b.upper)) u[c] = 0.5 * (b.lower + b.upper);
  }
  return u;
}

// The program sampled densely (the response interpolates it linearly), and
// held after the horizon; the responder's columns are unused.
Trajectory program_trajectory(const Problem& game, const ProgramShape& shape,
                              std::span<const double> coefficients) {
  constexpr int kSamples = 201;
  const BSplineBasis basis = BSplineBasis::clamped_uniform(shape.degree, shape.coefficients);
  const ProblemInfo& gi = game.info();
  Trajectory program(gi.state_names, gi.control_names);
  std::vector<double> u = shape.middle;
  for (int j = 0; j < kSamples; ++j) {
    const double s = static_cast<double>(j) / (kSamples - 1);
    for (std::size_t k = 0; k < shape.controls.size(); ++k)
      u[shape.controls[k]] =
          basis.evaluate(coefficients.subspan(k * shape.coefficients, shape.coefficients), s);
    program.append(0, shape.t0 + s * shape.horizon, gi.initial_state, u);
  }
  return program;
}

// A trajectory whose every sample holds the middle controls: the response to
// it gives the horizon's scale t̂ and every particle's warm start.
Trajectory held_trajectory(const Problem& game, double end) {
  const ProblemInfo& gi = game.info();
  Trajectory held(gi.state_names, gi.control_names);
  const std::vector<double> u = middle_controls(game);
  held.append(0, gi.initial_time, gi.initial_state, u);
  held.append(0, end, gi.initial_state, u);
  return held;
}

// The game's trajectory of a program and its response: states and the
// responder's controls from the response, the program's own controls, and
// the response's costates as the game's (negated when the maximizer
// responded, whose problem minimizes −J).
Trajectory game_trajectory(const Problem& game, const ProgramShape& shape,
                           std::span<const double> coefficients, const Trajectory& response,
                           int responder) {
  const ProblemInfo& gi = game.info();
  const BSplineBasis basis = BSplineBasis::clamped_uniform(shape.degree, shape.coefficients);
  const double sign = responder == 1 ? -1.0 : 1.0;
  Trajectory out(gi.state_names, gi.control_names, true);
  std::vector<double> u(game.sizes().controls), lam(game.sizes().states);
  for (std::size_t i = 0; i < response.size(); ++i) {
    const double s = std::clamp((response.time(i) - shape.t0) / shape.horizon, 0.0, 1.0);
    for (int c = 0, k = 0; c < game.sizes().controls; ++c)
      u[c] = gi.control_player[c] == responder ? response.control(i)[k++] : 0.0;
    for (std::size_t k = 0; k < shape.controls.size(); ++k)
      u[shape.controls[k]] =
          basis.evaluate(coefficients.subspan(k * shape.coefficients, shape.coefficients), s);
    for (std::size_t k = 0; k < lam.size(); ++k) lam[k] = sign * response.costate(i)[k];
    out.append(0, response.time(i), response.state(i), u, lam);
  }
  return out;
}

void require_shootable_game(const Problem& game) {
  const ProblemInfo& gi = game.info();
  if (!gi.is_game())
    throw Error("game swarm: '" + gi.id + "' is not a game (no control_player roles)",
                "use solve_by_swarm for an optimal control problem");
  if (gi.phases.size() != 1 || game.sizes().parameters > 0)
    throw Error("game swarm: '" + gi.id + "' has several phases or static parameters",
                "the max-min swarm takes one-phase games without parameters");
  if (!game.has_optimal_control())
    throw Error("game swarm: '" + gi.id + "' states no optimal_control",
                "shooting needs both players' u*(t, x, lambda)");
}

ProgramShape program_shape(const Problem& game, const GameSwarmOptions& o) {
  const ProblemInfo& gi = game.info();
  const PhaseInfo& ph = gi.phases.front();
  ProgramShape shape;
  shape.t0 = gi.initial_time;
  shape.coefficients = o.coefficients;
  shape.degree = o.degree;
  shape.middle = middle_controls(game);
  for (int c = 0; c < game.sizes().controls; ++c) {
    if (gi.control_player[c] != o.searched_player) continue;
    const Interval b = static_cast<std::size_t>(c) < ph.control_bounds.size()
                           ? ph.control_bounds[c]
                           : Interval{-kInf, kInf};
    if (!std::isfinite(b.lower) || !std::isfinite(b.upper))
      throw Error("game swarm: control '" + gi.control_names[c] + "' of the searched player " +
                      "has no finite bounds",
                  "bound it: the swarm's box is the controls' bounds");
    shape.controls.push_back(c);
    for (int k = 0; k < o.coefficients; ++k) shape.box.push_back(b);
  }
  return shape;
}

// The responder's better answer of two: accurate before merely converged
// before failed, then the lower objective (every response minimizes).
CollocationSolution better_response(CollocationSolution a, CollocationSolution b) {
  const auto rank = [](const CollocationSolution& s) { return s.accurate() ? 0 : s.ok() ? 1 : 2; };
  const bool b_better = rank(b) < rank(a) || (rank(b) == rank(a) && b.objective < a.objective);
  return b_better ? std::move(b) : std::move(a);
}

// The swarm's score of every particle: the searched player's J against the
// responder's best (negated for the maximizer, since the swarm minimizes);
// NaN, a failed evaluation, when the response does not converge.
//
// The searched player gains from every error of the response, so the swarm
// is drawn to exactly the programs whose response went wrong. Hence the
// response is mesh-refined (on a fixed coarse mesh, §5.6's responses landed
// on spurious optima of the discretization, 2.50 to 2.78 for a true 2.4787,
// and the swarm found them), and a particle that would lead the swarm,
// scoring below the last iteration's best, is answered once more from
// collocation's naive start and scored by the better response (from one
// start alone, §5.5's best score was 1.246 where the true response gives
// 0.763). The leader is the last iteration's best, not a running one, so
// that the scores do not depend on the order in which threads evaluate.
struct ParticleScore {
  const Problem& game;
  const ProgramShape& shape;
  const Trajectory& warm;
  const CollocationOptions& collocation;
  int responder = 0;
  double leader = kInf;  // the last iteration's best score; written between iterations
  std::atomic<long> responses{0}, rescored{0}, failed{0};

  double searched_score(double responder_objective) const {
    const double j = responder == 0 ? responder_objective : -responder_objective;  // game's J
    return responder == 0 ? -j : j;  // the searched maximizer minimizes −J
  }
  double operator()(std::span<const double> decision) {
    const Problem problem =
        best_response_problem(game, responder, program_trajectory(game, shape, decision));
    CollocationSolution r = solve_gauss_collocation(problem, warm, collocation);
    ++responses;
    if (r.ok() && searched_score(r.objective) >= leader) return searched_score(r.objective);
    ++rescored;
    r = better_response(std::move(r), solve_gauss_collocation(problem, std::nullopt, collocation));
    if (r.ok()) return searched_score(r.objective);
    ++failed;
    return NAN;
  }
};

}  // namespace

GameSwarmSolution solve_game_by_swarm(const Problem& game, const GameSwarmOptions& o) {
  o.validate();
  require_shootable_game(game);
  o.shooting.validate(game);
  const auto start = std::chrono::steady_clock::now();
  GameSwarmSolution out;
  auto finish = [&](GameSwarmStatus status, std::string detail) {
    out.status = status;
    out.detail = std::move(detail);
    out.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  };
  const int responder = 1 - o.searched_player;
  ProgramShape shape = program_shape(game, o);
  const Interval duration = game.info().phases.front().duration;
  const double cap = std::isfinite(duration.upper) ? duration.upper : 10.0;
  const CollocationSolution held = solve_gauss_collocation(
      best_response_problem(game, responder, held_trajectory(game, shape.t0 + cap)), std::nullopt,
      o.collocation);
  if (!held.ok())
    return finish(GameSwarmStatus::SwarmFailed,
                  "player " + std::to_string(responder) +
                      "'s response to the other's controls held mid-bounds did not converge (" +
                      held.nlp.message + "): no horizon for the program");
  const double held_duration = held.phase_end.back() - shape.t0;
  if (!(held_duration > 0.0))
    return finish(GameSwarmStatus::SwarmFailed,
                  "the response to the other's controls held mid-bounds ends where it starts: "
                  "no horizon for the program");
  shape.horizon = std::min(o.horizon_factor * held_duration, cap);
  out.horizon = shape.horizon;
  out.searched_player = o.searched_player;

  ParticleScore score{game, shape, held.trajectory, o.collocation, responder};
  PsoOptions swarm = o.swarm;
  swarm.on_iteration = [&score, user = o.swarm.on_iteration](int j, double best) {
    score.leader = best;
    if (user) user(j, best);
  };
  out.swarm =
      minimize_pso([&score](std::span<const double> d, int) { return score(d); }, shape.box, swarm);
  out.responses = score.responses;
  out.rescored_responses = score.rescored;
  out.failed_responses = score.failed;
  if (out.swarm.failed_evaluations == out.swarm.evaluations)
    return finish(GameSwarmStatus::SwarmFailed, "no particle's response converged");

  const std::span<const double> best = out.swarm.best_decision;
  // The best program's response from both starts, whether or not it was
  // answered twice while it led.
  const Problem response =
      best_response_problem(game, responder, program_trajectory(game, shape, best));
  const CollocationSolution r =
      better_response(solve_gauss_collocation(response, held.trajectory, o.collocation),
                      solve_gauss_collocation(response, std::nullopt, o.collocation));
  if (!r.ok())
    return finish(GameSwarmStatus::SwarmFailed,
                  "the best program's response did not converge (" + r.nlp.message + ")");
  out.swarm_value = responder == 0 ? r.objective : -r.objective;
  out.swarm_value_accurate = r.accurate();
  out.swarm_trajectory = game_trajectory(game, shape, best, r.trajectory, responder);

  IndirectGuess guess = indirect_guess_from(game, out.swarm_trajectory);
  guess.trajectory = out.swarm_trajectory;
  IndirectOptions shooting = o.shooting;
  if (shooting.output_points == 0) shooting.output_points = 1001;  // the check interpolates it
  out.shooting = solve_indirect(game, guess, shooting);
  if (!out.shooting.ok())
    return finish(GameSwarmStatus::ShootingFailed,
                  "shooting from the swarm's answer: " + out.shooting.failure());
  out.value = out.shooting.objective;
  out.check = check_saddle_point(game, out.shooting.trajectory, out.value, o.check);
  return out.check.passed ? finish(GameSwarmStatus::Saddle, "")
                          : finish(GameSwarmStatus::NotASaddle, out.check.detail);
}

std::string GameSwarmSolution::brief_report() const {
  char b[512];
  // The swarm minimized the maximizer's −J: its best score as the game's J
  // (NaN when no particle was scored).
  const double best_j = swarm.failed_evaluations == swarm.evaluations ? NAN
                        : searched_player == 1                        ? -swarm.best_cost
                                                                      : swarm.best_cost;
  std::snprintf(b, sizeof b,
                "Max-min swarm: %s; value %.10g, %.3g s\n"
                "  swarm over player %d's program: %d iterations, %ld responses (%ld answered "
                "again, %ld failed), horizon %.4g; best particle's J %.8g, against its best "
                "response from two starts %.8g%s\n",
                to_string(status), value, wall_seconds, searched_player, swarm.iterations,
                responses, rescored_responses, failed_responses, horizon, best_j, swarm_value,
                swarm_value_accurate ? "" : " (that response is not accurate)");
  std::string s = b;
  if (!detail.empty()) s.append("  ").append(detail).append("\n");
  if (status == GameSwarmStatus::Saddle || status == GameSwarmStatus::NotASaddle ||
      status == GameSwarmStatus::ShootingFailed) {
    std::snprintf(b, sizeof b, "  shooting: max |F| %.3g (tolerance %.3g), %d iterations\n",
                  shooting.root.residual_norm, shooting.tolerance, shooting.root.iterations);
    s += b;
  }
  if (std::isfinite(check.value)) s.append("  ").append(check.brief_report()).append("\n");
  return s;
}

}  // namespace fieldguide
