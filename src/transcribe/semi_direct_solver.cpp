#include "fieldguide/transcribe/semi_direct_solver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "fieldguide/transcribe/games.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/solution_reports.hpp"

namespace fieldguide {

const char* to_string(SemiDirectStatus s) {
  switch (s) {
    case SemiDirectStatus::Saddle: return "saddle point";
    case SemiDirectStatus::NotASaddle: return "not a saddle point";
    case SemiDirectStatus::CollocationFailed: return "collocation failed";
    case SemiDirectStatus::StartFailed: return "start failed";
  }
  return "?";
}

void SemiDirectSolveOptions::validate() const {
  form.validate();
  check.validate();
}

namespace {

// Every control at the middle of its bounds (0 where unbounded), held over the
// longest engagement: what the direct player starts from.
Trajectory held_program(const Problem& game) {
  const ProblemInfo& gi = game.info();
  const PhaseInfo& ph = gi.phases.front();
  std::vector<double> u(game.sizes().controls, 0.0);
  for (std::size_t c = 0; c < u.size() && c < ph.control_bounds.size(); ++c) {
    const Interval& b = ph.control_bounds[c];
    if (std::isfinite(b.lower) && std::isfinite(b.upper)) u[c] = 0.5 * (b.lower + b.upper);
  }
  const double end = gi.initial_time + (std::isfinite(ph.duration.upper) ? ph.duration.upper : 1.0);
  Trajectory program(gi.state_names, gi.control_names);
  program.append(0, gi.initial_time, gi.initial_state, u);
  program.append(0, std::max(end, gi.initial_time + 1e-6), gi.initial_state, u);
  return program;
}

// The form's start from one player's best response: its states, its costate
// estimates as λ = s + π (scaled to |π| = 1 with a free final time), and the
// direct controls (the response's own when it is the direct player's, else
// held). The costates are the game's whichever player responded: H is common.
Trajectory form_start(const Problem& game, const Problem& form, const Trajectory& response,
                      int responder, const Trajectory& program, int direct,
                      std::vector<double>& parameters) {
  const ProblemInfo& gi = game.info();
  const int n = game.sizes().states;
  const IndirectGuess g = indirect_guess_from(game, response);
  // The maximizer's best response minimizes −J: its costates are the game's
  // negated.
  double scale = responder == 1 ? -1.0 : 1.0;
  if (form.sizes().terminal > game.sizes().terminal + n) {  // free final time: |π| = 1
    double norm = 0.0;
    for (double l : g.costate) norm += l * l;
    if (norm > 0.0) scale /= std::sqrt(norm);
  }
  parameters.clear();
  for (double l : g.costate) parameters.push_back(scale * l);
  for (double v : g.multipliers) parameters.push_back(scale * v);
  std::vector<double> held;
  for (int c = 0; c < game.sizes().controls; ++c)
    if (gi.control_player[c] == direct) held.push_back(program.control(0)[c]);
  Trajectory start(form.info().state_names, form.info().control_names);
  std::vector<double> z(2 * n);
  for (std::size_t i = 0; i < response.size(); ++i) {
    for (int k = 0; k < n; ++k) {
      z[k] = response.state(i)[k];
      z[n + k] = scale * response.costate(i)[k] - parameters[k];
    }
    start.append(0, response.time(i), z, responder == direct ? response.control(i) : held);
  }
  return start;
}

// The first player whose best response to the other held converges: the
// implicit player's first (§5.5's order), then the direct player's, since
// against a held program one of them may have no feasible answer.
std::optional<std::pair<int, CollocationSolution>> starting_response(const Problem& game,
                                                                     const Trajectory& program,
                                                                     int direct,
                                                                     const CollocationOptions& o,
                                                                     std::string& why) {
  for (int player : {1 - direct, direct}) {
    CollocationSolution r =
        solve_gauss_collocation(best_response_problem(game, player, program), std::nullopt, o);
    if (r.ok()) return std::make_pair(player, std::move(r));
    why += std::string(why.empty() ? "" : "; ") + "player " + std::to_string(player) +
           "'s best response to the other held did not converge (" + r.nlp.message + ")";
  }
  return std::nullopt;
}

// The game's trajectory from the form's polynomials, sampled densely: the
// check freezes one player's controls by linear interpolation between its
// samples, and the node samples alone would cost it ~1e-5 of the value.
// The other player's controls come from its optimal_control at λ = s + π.
Trajectory game_trajectory(const Problem& game, const Problem& form, const CollocationSolution& s,
                           int direct) {
  constexpr int kSamplesPerSegment = 100;
  const ProblemInfo& gi = game.info();
  const int n = game.sizes().states, m = game.sizes().controls;
  const Trajectory tr =
      s.polynomial.sample(kSamplesPerSegment, form.info().state_names, form.info().control_names);
  Trajectory out(gi.state_names, gi.control_names, true);
  std::vector<double> lam(n), u(m), star(m);
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const auto z = tr.state(i);
    for (int k = 0; k < n; ++k) lam[k] = z[n + k] + s.parameters[k];
    game.optimal_control<double>(0, tr.time(i), z.first(n), lam, {}, star);
    for (int c = 0, k = 0; c < m; ++c)
      u[c] = gi.control_player[c] == direct ? tr.control(i)[k++] : star[c];
    out.append(tr.phase(i), tr.time(i), z.first(n), u, lam);
  }
  return out;
}

// With a free final time the form normalized |λ(t0)| = 1; the game's own
// costates meet H(t_f) = −∂φ/∂t_f, which fixes the scale (positive where the
// sign is right; otherwise the check reports the answer, unscaled).
Trajectory with_game_scale(const Problem& game, const Trajectory& tr) {
  const int n = game.sizes().states;
  const std::size_t last = tr.size() - 1;
  std::vector<double> f(n);
  game.dynamics<double>(0, tr.time(last), tr.state(last), tr.control(last), {}, f);
  double h = 0.0;
  for (int k = 0; k < n; ++k) h += tr.costate(last)[k] * f[k];
  std::vector<Dual1> xf(n);
  for (int k = 0; k < n; ++k) xf[k] = Dual1(tr.state(last)[k]);
  const double phi_t =
      game.mayer<Dual1>(Dual1::variable(tr.time(last), 0), xf, std::span<const Dual1>{}).d[0];
  const double scale = h < 0.0 && phi_t > 0.0 ? -phi_t / h : 1.0;
  Trajectory out(tr.state_names(), tr.control_names(), true);
  std::vector<double> lam(n);
  for (std::size_t i = 0; i < tr.size(); ++i) {
    for (int k = 0; k < n; ++k) lam[k] = scale * tr.costate(i)[k];
    out.append(tr.phase(i), tr.time(i), tr.state(i), tr.control(i), lam);
  }
  return out;
}

}  // namespace

SemiDirectSolution solve_semi_direct(const Problem& game, const Problem& form,
                                     const SemiDirectSolveOptions& o) {
  o.validate();
  const int n = game.sizes().states;
  if (form.id() != game.id() + "-semi-direct" || form.sizes().states != 2 * n ||
      form.sizes().parameters != n + game.sizes().terminal)
    throw Error(
        "semi-direct: '" + form.id() + "' is not the semi-direct form of '" + game.id() + "'",
        "make it by semi_direct_form(the game's struct, options.form)");
  const auto t0 = std::chrono::steady_clock::now();
  const int direct = o.form.direct_player;
  SemiDirectSolution out;
  const Trajectory program = held_program(game);
  auto finish = [&] {
    out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  const auto response = starting_response(game, program, direct, o.collocation, out.detail);
  if (!response) return finish();
  out.detail.clear();
  const auto& [responder, r] = *response;
  out.start_value = responder == 0 ? r.objective : -r.objective;
  CollocationOptions copt = o.collocation;
  const Trajectory start =
      form_start(game, form, r.trajectory, responder, program, direct, copt.parameter_guess);
  out.collocation = solve_gauss_collocation(form, start, copt);
  if (!out.collocation.ok()) {
    out.status = SemiDirectStatus::CollocationFailed;
    return finish();
  }
  out.trajectory = game_trajectory(game, form, out.collocation, direct);
  const bool normalized = form.sizes().path > 0;  // free final time: |λ(t0)| = 1, H ≤ 0
  if (normalized) out.trajectory = with_game_scale(game, out.trajectory);
  out.value = form.info().reported_objective_scale / game.info().reported_objective_scale *
              out.collocation.objective;
  if (!out.collocation.accurate()) {
    out.status = SemiDirectStatus::CollocationFailed;
    return finish();
  }
  out.check = check_saddle_point(game, out.trajectory, out.value, o.check);
  out.status = out.check.passed ? SemiDirectStatus::Saddle : SemiDirectStatus::NotASaddle;
  return finish();
}

std::string SemiDirectSolution::brief_report() const {
  char b[200];
  std::snprintf(b, sizeof b,
                "Semi-direct collocation: %s; value %.10g (the start's %.6g), %.3g s\n",
                to_string(status), value, start_value, wall_seconds);
  std::string s = b;
  if (!detail.empty()) s.append("  ").append(detail).append("\n");
  if (status != SemiDirectStatus::StartFailed) s += fieldguide::brief_report(collocation);
  if (std::isfinite(check.value)) s.append(check.brief_report()).append("\n");
  return s;
}

}  // namespace fieldguide
