// Two-player zero-sum games (pursuit–evasion): the player roles live in
// ProblemInfo (control_player: 0 or 1 for every control, each player owning
// at least one; player 0 minimizes the Mayer cost, player 1 maximizes it).
// state_player is descriptive only: the dynamics already say which controls
// move which states. Open-loop saddle points come from solve_indirect (each
// player's optimal_control extremizes the common Hamiltonian) or from
// solve_semi_direct (semi_direct_solver.hpp: collocation of the semi-direct
// form derived from the game's struct) or, from the bounds alone, from
// solve_game_by_swarm (game_swarm.hpp: a max–min swarm handed to shooting).
// Collocation and the optimal-control swarm refuse a game: minimizing over
// all controls would answer a different question (both players minimizing).
//
// A saddle point is checked here by a second, independent method: with the
// other player's open-loop program frozen, one player's best response is an
// ordinary optimal control problem that collocation solves; at a saddle point
// its optimum equals the game's value.
#pragma once

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"

namespace fieldguide {

/// The optimal control problem of `player` (0 = minimizer, 1 = maximizer,
/// whose cost is negated so that every solver minimizes) against the other
/// player's controls frozen to `program`'s control history (linear
/// interpolation in t; held constant past its end). Throws Error if the
/// problem is not a game or the program's controls do not match.
Problem best_response_problem(const Problem& game, int player, const Trajectory& program);

/// The game's shooting parameterization made one for `player`'s
/// best_response_problem: the coefficient bounds of that player's controls
/// only (the rest is per control kind, not per control). Throws Error if the
/// problem is not a game.
ShootingParameterization best_response_parameterization(const Problem& game, int player,
                                                        ShootingParameterization shooting);

/// `solution` with only `player`'s controls (and no costates): the guess for
/// its best_response_problem.
Trajectory player_trajectory(const Problem& game, int player, const Trajectory& solution);

}  // namespace fieldguide
