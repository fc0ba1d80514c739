// A game's open-loop saddle point from its bounds alone, by a max–min swarm
// (the dissertation's future work, chapter 7): the swarm searches one
// player's open-loop program, a clamped B-spline per control over a horizon,
// and scores each particle by the other player's best response to it, solved
// by collocation (best_response_problem). The best program and its response,
// whose collocation costates are the game's (H is common to both players),
// then start indirect shooting, and the shot extremal is checked by both
// players' best responses (check_saddle_point).
//
// Why a swarm over one player scored by the other's exact response, rather
// than two co-evolving swarms: an open-loop response to an arbitrary program
// may have no feasible answer (an evader cannot be made to meet a pursuer),
// so the player searched should be the one whose every program the other can
// answer, by default the maximizer (the evader: a faster pursuer can always
// capture). With the maximizer searched, each score is its program against
// the minimizer's best answer, which does no worse than the minimizer's
// saddle program would wherever that program still ends the game; so the
// swarm's value estimates the saddle value from below, up to the response's
// collocation error and provided collocation found the responder's best.
// It finds a local one, and the searched player gains from any error of the
// response, so the swarm is drawn to exactly those programs: each response
// is therefore mesh-refined, and one that would lead the swarm is answered
// again from collocation's naive start and scored by the better answer.
#pragma once

#include <string>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/optimize/pso.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/saddle_point_check.hpp"

namespace fieldguide {

enum class GameSwarmStatus {
  Saddle,          ///< shooting converged and the best-response check passed
  NotASaddle,      ///< shooting converged, but a player gains by leaving it (check.detail)
  ShootingFailed,  ///< shooting from the swarm's answer did not converge
  /// No answer to hand on (detail): the response to the held controls, every
  /// particle's response, or the best program's response did not converge.
  SwarmFailed
};
const char* to_string(GameSwarmStatus status);

/// The max–min swarm's settings; validate() throws Error naming a bad field.
struct GameSwarmOptions {
  /// Whose program the swarm searches (0 minimizer, 1 maximizer); the other
  /// player answers each particle by collocation.
  int searched_player = 1;
  /// Clamped uniform B-spline per control of the searched player: its
  /// coefficients (each within that control's bounds) and degree.
  int coefficients = 4;
  int degree = 3;
  /// The program is a spline over [t0, t0 + H], held at its last value after,
  /// with H = min(horizon_factor · t̂, the phase's upper duration bound, or
  /// 10 when it is unbounded), where t̂ is the duration of the response to
  /// the searched player's controls held at the middle of their bounds.
  double horizon_factor = 2.0;
  /// The swarm (its seed, size and iterations). Small by default: every
  /// particle costs a mesh-refined collocation solve or two. threads must
  /// be 1: each particle's response is an IPOPT solve, whose linear solver
  /// (MUMPS) is not thread-safe.
  PsoOptions swarm = default_swarm();
  /// Every response (mesh-refined unless it fixes the mesh: the swarm is
  /// drawn to any error of the response, and a fixed coarse mesh has
  /// spurious optima), the check's best responses, and shooting.
  CollocationOptions collocation;
  IndirectOptions shooting;
  SaddlePointCheckOptions check;
  void validate() const;

  static PsoOptions default_swarm();  ///< 16 particles, 20 iterations, seed 1
};

/// What the max–min swarm found and what became of it.
struct GameSwarmSolution {
  GameSwarmStatus status = GameSwarmStatus::SwarmFailed;
  std::string detail;       ///< why not a saddle point; empty when it is
  int searched_player = 1;  ///< whose program the swarm searched
  PsoSummary swarm;         ///< best_cost: the game's J, negated when player 1 was searched
  long responses = 0;       ///< particles answered during the swarm
  /// Of which answered a second time, from collocation's naive start: those
  /// that would have led the swarm, and those whose first answer failed.
  long rescored_responses = 0;
  long failed_responses = 0;  ///< of which had no converged answer (scored as failed)
  double horizon = NAN;       ///< the program's spline horizon
  /// The game's J of the best program against its best response (from two
  /// starts): from below when the maximizer was searched (see above).
  double swarm_value = NAN;
  /// That response met its mesh tolerance and its re-flight agreed.
  bool swarm_value_accurate = false;
  /// The best program and its response: states, every control, costates.
  Trajectory swarm_trajectory;
  IndirectSolution shooting;  ///< from swarm_trajectory's costates
  double value = NAN;         ///< the shot extremal's J (player 0 minimizes)
  SaddlePointCheck check;     ///< of the shot extremal
  double wall_seconds = 0.0;

  bool ok() const { return status == GameSwarmStatus::Saddle; }
  /// The verdict, the swarm's bound, shooting and the check.
  std::string brief_report() const;
};

/// Solves a game (one phase, no static parameters, an optimal_control for
/// shooting) from its bounds alone. Throws Error for a problem that is not
/// such a game or bad options; a failed solve is a status, not a throw.
/// Cost: about swarm_size × (iterations + 2) mesh-refined collocation solves
/// (measured in docs/benchmarks.md), then shooting and the check's two.
GameSwarmSolution solve_game_by_swarm(const Problem& game, const GameSwarmOptions& options = {});

}  // namespace fieldguide
