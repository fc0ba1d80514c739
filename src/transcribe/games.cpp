#include "fieldguide/transcribe/games.hpp"

#include <algorithm>
#include <array>
#include <memory>

#include "fieldguide/core/error.hpp"

namespace fieldguide {
namespace {

// The game's full control vector is assembled on the stack: these functions
// run at every collocation node with dual numbers.
constexpr int kMaxGameControls = 16;

/// The frozen controls of the other player as a piecewise-linear function of t.
struct FrozenProgram {
  std::vector<double> t;
  std::vector<std::vector<double>> u;  // per frozen control
};

struct BestResponse {
  Problem game;
  int player = 0;
  std::vector<int> own, frozen;  // control indices of the game
  std::shared_ptr<const FrozenProgram> program;
  ProblemInfo info_;

  int num_states() const { return game.sizes().states; }
  int num_controls() const { return static_cast<int>(own.size()); }
  int num_parameters() const { return game.sizes().parameters; }
  int num_terminal() const { return game.sizes().terminal; }
  int num_terminal_inequality() const { return game.sizes().terminal_inequality; }
  int num_path() const { return game.sizes().path; }
  int num_junction() const { return game.sizes().junction; }
  int num_junction_inequality() const { return game.sizes().junction_inequality; }
  ProblemInfo info() const { return info_; }

  template <typename T>
  void full_controls(const T& t, std::span<const T> u, std::span<T> all) const {
    for (std::size_t k = 0; k < own.size(); ++k) all[own[k]] = u[k];
    const auto& ts = program->t;
    const double tv = value_of(t);
    std::size_t i = std::upper_bound(ts.begin(), ts.end(), tv) - ts.begin();
    i = std::clamp<std::size_t>(i, 1, ts.size() - 1);
    const double t0 = ts[i - 1], t1 = ts[i];
    for (std::size_t k = 0; k < frozen.size(); ++k) {
      const auto& v = program->u[k];
      if (tv >= ts.back()) {
        all[frozen[k]] = T(v.back());
      } else if (tv <= ts.front() || t1 == t0) {
        all[frozen[k]] = T(v[i - 1]);
      } else {
        all[frozen[k]] = v[i - 1] + (t - t0) * ((v[i] - v[i - 1]) / (t1 - t0));
      }
    }
  }
  template <typename T>
  void dynamics(int phase, const T& t, std::span<const T> x, std::span<const T> u,
                std::span<const T> p, std::span<T> dx) const {
    std::array<T, kMaxGameControls> buf;
    const std::span<T> all(buf.data(), own.size() + frozen.size());
    full_controls<T>(t, u, all);
    game.dynamics<T>(phase, t, x, std::span<const T>(all), p, dx);
  }
  template <typename T>
  T lagrange(int phase, const T& t, std::span<const T> x, std::span<const T> u,
             std::span<const T> p) const {
    std::array<T, kMaxGameControls> buf;
    const std::span<T> all(buf.data(), own.size() + frozen.size());
    full_controls<T>(t, u, all);
    const T l = game.lagrange<T>(phase, t, x, std::span<const T>(all), p);
    return player == 0 ? l : -l;
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T> xf, std::span<const T> p) const {
    const T m = game.mayer<T>(tf, xf, p);
    return player == 0 ? m : -m;
  }
  template <typename T>
  void terminal(const T& tf, std::span<const T> xf, std::span<const T> p, std::span<T> psi) const {
    game.terminal<T>(tf, xf, p, psi);
  }
  template <typename T>
  void terminal_inequality(const T& tf, std::span<const T> xf, std::span<const T> p,
                           std::span<T> g) const {
    game.terminal_inequality<T>(tf, xf, p, g);
  }
  template <typename T>
  void junction(int phase, const T& t, std::span<const T> x, std::span<const T> p,
                std::span<T> c) const {
    game.junction<T>(phase, t, x, p, c);
  }
  template <typename T>
  void junction_inequality(int phase, const T& t, std::span<const T> x, std::span<const T> p,
                           std::span<T> c) const {
    game.junction_inequality<T>(phase, t, x, p, c);
  }
  template <typename T>
  void path(int phase, const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p,
            std::span<T> c) const {
    std::array<T, kMaxGameControls> buf;
    const std::span<T> all(buf.data(), own.size() + frozen.size());
    full_controls<T>(t, u, all);
    game.path<T>(phase, t, x, std::span<const T>(all), p, c);
  }
};

}  // namespace

Problem best_response_problem(const Problem& game, int player, const Trajectory& program) {
  const ProblemInfo& gi = game.info();
  if (!gi.is_game())
    throw Error("best response: '" + gi.id + "' is not a game (no control_player roles)");
  if (player != 0 && player != 1) throw Error("best response: player must be 0 or 1");
  if (program.num_controls() != game.sizes().controls || program.size() < 2)
    throw Error("best response: the program needs all " + std::to_string(game.sizes().controls) +
                " controls and at least 2 samples");
  if (game.sizes().controls > kMaxGameControls)
    throw Error("best response: at most " + std::to_string(kMaxGameControls) + " controls");
  BestResponse br{game, player, {}, {}, nullptr, gi};
  auto prog = std::make_shared<FrozenProgram>();
  prog->t = program.times();
  for (int c = 0; c < game.sizes().controls; ++c) {
    if (gi.control_player[c] == player) {
      br.own.push_back(c);
    } else {
      br.frozen.push_back(c);
      std::vector<double> v(program.size());
      for (std::size_t i = 0; i < program.size(); ++i) v[i] = program.control(i)[c];
      prog->u.push_back(std::move(v));
    }
  }
  if (br.own.empty())
    throw Error("best response: player " + std::to_string(player) + " has no controls");
  br.program = prog;
  ProblemInfo& info = br.info_;
  info.id = gi.id + (player == 0 ? "-pursuer-response" : "-evader-response");
  info.title = "best response of player " + std::to_string(player) + " in " + gi.id;
  info.control_names.clear();
  for (int c : br.own) info.control_names.push_back(gi.control_names[c]);
  for (auto& ph : info.phases) {
    std::vector<Interval> b;
    for (int c : br.own)
      if (static_cast<std::size_t>(c) < ph.control_bounds.size()) b.push_back(ph.control_bounds[c]);
    ph.control_bounds = b;
  }
  info.control_player.clear();  // an ordinary problem now: no roles
  info.state_player.clear();
  info.field = {};  // the response is one engagement, not a field
  info.autonomous = false;
  info.reported_objective_scale = player == 0 ? 1.0 : -1.0;
  return Problem{std::move(br)};
}

ShootingParameterization best_response_parameterization(const Problem& game, int player,
                                                        ShootingParameterization shooting) {
  const ProblemInfo& gi = game.info();
  if (!gi.is_game()) throw Error("best response: '" + gi.id + "' is not a game");
  if (shooting.coefficient_bounds.empty()) return shooting;
  std::vector<Interval> own;
  for (int c = 0; c < game.sizes().controls; ++c)
    if (gi.control_player[c] == player &&
        static_cast<std::size_t>(c) < shooting.coefficient_bounds.size())
      own.push_back(shooting.coefficient_bounds[c]);
  shooting.coefficient_bounds = std::move(own);
  return shooting;
}

Trajectory player_trajectory(const Problem& game, int player, const Trajectory& solution) {
  const ProblemInfo& gi = game.info();
  if (!gi.is_game()) throw Error("player trajectory: '" + gi.id + "' is not a game");
  if (solution.num_controls() != game.sizes().controls)
    throw Error("player trajectory: the solution has " + std::to_string(solution.num_controls()) +
                " controls, '" + gi.id + "' has " + std::to_string(game.sizes().controls));
  std::vector<int> own;
  std::vector<std::string> names;
  for (int c = 0; c < game.sizes().controls; ++c)
    if (gi.control_player[c] == player) own.push_back(c), names.push_back(gi.control_names[c]);
  Trajectory out(solution.state_names(), names);
  std::vector<double> u(own.size());
  for (std::size_t i = 0; i < solution.size(); ++i) {
    for (std::size_t k = 0; k < own.size(); ++k) u[k] = solution.control(i)[own[k]];
    out.append(solution.phase(i), solution.time(i), solution.state(i), u);
  }
  return out;
}

}  // namespace fieldguide
