// The semi-direct form's layout: what a game must be to take it, and the
// form's names, bounds and roles.
#include <cmath>

#include "fieldguide/transcribe/semi_direct.hpp"

namespace fieldguide {

void SemiDirectOptions::validate() const {
  if (direct_player != 0 && direct_player != 1)
    throw Error("semi-direct: direct_player must be 0 or 1, not " + std::to_string(direct_player));
  if (!(costate_bound > 0.0 && std::isfinite(costate_bound)))
    throw Error("semi-direct: costate_bound must be positive and finite");
}

namespace detail {
namespace {

void refuse_what_the_form_cannot_state(const Problem& game, bool free_time,
                                       bool capture_time_payoff) {
  const ProblemInfo& gi = game.info();
  const ProblemSizes& s = game.sizes();
  const std::string who = "semi-direct: '" + gi.id + "' ";
  if (!gi.is_game()) throw Error(who + "is not a game (no control_player roles)");
  if (gi.phases.size() != 1) throw Error(who + "has several phases; the form takes one");
  if (s.parameters > 0 || s.path > 0 || s.terminal_inequality > 0)
    throw Error(who + "has static parameters, path constraints or terminal inequalities",
                "their multipliers would enter the costate equations, which the form does not "
                "write yet; solve the game by solve_indirect");
  if (!game.has_optimal_control())
    throw Error(who + "states no optimal_control",
                "the other player's controls come from its minimum principle: state "
                "optimal_control(t, x, lambda, p, u)");
  if (s.controls > kMaxSemiDirectControls || s.terminal > kMaxSemiDirectTerminal)
    throw Error(who + "has more than 16 controls or terminal constraints");
  if (free_time && (game.has_lagrange() || !capture_time_payoff || !gi.autonomous))
    throw Error(who +
                    "has a free final time and a payoff that is not the final time alone (growing "
                    "with it), or depends on t",
                "the form fixes the costates' scale in place of H(t_f) = -dPhi/dt_f, which "
                "holds only for a capture-time payoff; solve the game by solve_indirect");
}

}  // namespace

SemiDirectLayout semi_direct_layout(const Problem& game, const SemiDirectOptions& options,
                                    bool capture_time_payoff) {
  const ProblemInfo& gi = game.info();
  const PhaseInfo& phase = gi.phases.empty() ? PhaseInfo{} : gi.phases.front();
  SemiDirectLayout l;
  l.free_time = phase.duration.lower < phase.duration.upper;
  refuse_what_the_form_cannot_state(game, l.free_time, capture_time_payoff);
  const int n = game.sizes().states, q = game.sizes().terminal, d = options.direct_player;
  l.states = 2 * n;
  l.sign = d == 0 ? 1.0 : -1.0;
  ProblemInfo& info = l.info;
  info.id = gi.id + "-semi-direct";
  info.title = "semi-direct form of " + gi.id + " (player " + std::to_string(d) +
               "'s controls direct, the other's from its necessary conditions)";
  info.source = gi.source;
  info.state_names = gi.state_names;
  for (const auto& x : gi.state_names) info.state_names.push_back("dlambda_" + x);
  info.initial_state = gi.initial_state;
  info.initial_state.resize(2 * n, 0.0);
  PhaseInfo form_phase{phase.name, phase.duration, {}, phase.state_bounds};
  if (!form_phase.state_bounds.empty()) form_phase.state_bounds.resize(2 * n, Interval::free());
  for (int c = 0; c < game.sizes().controls; ++c) {
    const bool direct = gi.control_player[c] == d;
    l.own.push_back(direct ? l.controls++ : -1);
    if (!direct) continue;
    info.control_names.push_back(gi.control_names[c]);
    if (static_cast<std::size_t>(c) < phase.control_bounds.size())
      form_phase.control_bounds.push_back(phase.control_bounds[c]);
  }
  if (l.controls == 0) throw Error("semi-direct: player " + std::to_string(d) + " has no controls");
  info.phases = {form_phase};
  info.initial_time = gi.initial_time;
  info.autonomous = gi.autonomous;
  const double lam = l.free_time ? 1.0 : options.costate_bound;
  for (const auto& x : gi.state_names) {
    info.parameter_names.push_back("lambda0_" + x);
    info.parameter_bounds.push_back({-lam, lam});
  }
  for (const auto& t : gi.terminal_names) {
    info.parameter_names.push_back("nu_" + t);
    info.parameter_bounds.push_back({-options.costate_bound, options.costate_bound});
  }
  info.terminal_names = gi.terminal_names;
  for (const auto& x : gi.state_names) info.terminal_names.push_back("transversality " + x);
  if (l.free_time) {
    info.terminal_names.push_back("|lambda(t0)|^2 - 1");
    info.path_names = {"H (<= 0: the sign of lambda)"};
    l.path = 1;
  }
  l.terminal = q + n + (l.free_time ? 1 : 0);
  info.reported_objective_scale = gi.reported_objective_scale * l.sign;
  info.notes = gi.notes;
  return l;
}

}  // namespace detail
}  // namespace fieldguide
