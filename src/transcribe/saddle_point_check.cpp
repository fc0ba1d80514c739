#include "fieldguide/transcribe/saddle_point_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fieldguide/core/error.hpp"
#include "fieldguide/transcribe/games.hpp"

namespace fieldguide {

void SaddlePointCheckOptions::validate() const {
  if (!(tolerance > 0.0)) throw Error("saddle-point check: tolerance must be positive");
}

namespace {

// Player `player`'s best J against the other's frozen program, or NaN (and
// why, in `why`) when collocation did not solve it accurately.
double best_response_value(const Problem& game, int player, const Trajectory& program,
                           const CollocationOptions& options, std::string& why) {
  const Problem response = best_response_problem(game, player, program);
  const CollocationSolution s =
      solve_gauss_collocation(response, player_trajectory(game, player, program), options);
  if (!s.accurate()) {
    why += std::string(why.empty() ? "" : "; ") + "player " + std::to_string(player) +
           "'s best response is not accurate (NLP " + to_string(s.nlp.status) + ", mesh " +
           to_string(s.mesh_status) + (s.verified ? "" : ", re-flight disagrees") + ")";
    return NAN;
  }
  return player == 0 ? s.objective : -s.objective;  // player 1's problem minimizes −J
}

}  // namespace

SaddlePointCheck check_saddle_point(const Problem& game, const Trajectory& program, double value,
                                    const SaddlePointCheckOptions& options) {
  options.validate();
  SaddlePointCheck c;
  c.value = value;
  c.tolerance = options.tolerance;
  c.minimizer_best = best_response_value(game, 0, program, options.collocation, c.detail);
  c.maximizer_best = best_response_value(game, 1, program, options.collocation, c.detail);
  if (!c.detail.empty()) return c;
  const double gain = std::max({value - c.minimizer_best, c.maximizer_best - value, 0.0});
  c.gap = gain / std::max(1.0, std::abs(value));
  c.passed = c.gap <= c.tolerance;
  if (!c.passed) {
    char b[160];
    std::snprintf(b, sizeof b, "a player gains %.3g by leaving the program (tolerance %.3g)", c.gap,
                  c.tolerance);
    c.detail = b;
  }
  return c;
}

std::string SaddlePointCheck::brief_report() const {
  char b[256];
  std::snprintf(b, sizeof b,
                "Saddle-point check: %s; value %.10g, minimizer's best response %.10g, "
                "maximizer's %.10g, gap %.3g (tolerance %.3g)",
                passed ? "passed" : "NOT passed", value, minimizer_best, maximizer_best, gap,
                tolerance);
  std::string s = b;
  if (!detail.empty()) s.append(": ").append(detail);
  return s;
}

}  // namespace fieldguide
