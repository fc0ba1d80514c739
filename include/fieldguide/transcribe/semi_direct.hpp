// The semi-direct form of a two-player zero-sum game, derived from the game's
// own struct (Horie and Conway 2006; Ghosh 2013, §5.5). One player's controls
// stay the NLP's controls; the other player's come from its necessary
// conditions, u* = optimal_control(t, x, λ), with the costates λ carried as
// states, λ' = −∂H/∂x, H = L + λᵀf, and its transversality conditions as
// terminal constraints. Collocation of this ordinary optimal control problem
// finds the direct player's best program against an opponent who answers it
// optimally: at a saddle point, the game's open-loop saddle point.
// solve_semi_direct() then checks it by both players' best responses.
//
// The form is a template over the game's struct rather than a function of a
// Problem: −∂H/∂x is differentiated by nesting one more dual number inside
// the scalar type collocation asks for, so the form's exact first and second
// derivatives are the game's second and third derivatives, from the same
// templated members.
//
// Layout of the form (n states, q terminal constraints):
//   states      [x (n), s (n)], s(t0) = 0, with λ = s + π
//   parameters  [π (n), ν (q)]: λ(t0) and the multipliers of Ψ
//   terminal    [Ψ (q), λ(t_f) − ∂Φ/∂x_f (n)] with Φ = φ + νᵀΨ, and with a
//               free final time |π|² − 1 (below)
//   controls    the direct player's
//   path        with a free final time, H ≤ 0 (below)
// With a free final time, the condition H(t_f) = −∂Φ/∂t_f needs the controls
// at t_f, which terminal constraints do not see. For a game whose payoff is
// the capture time alone (φ depends on t_f only, no running cost), the
// necessary conditions are unchanged by a positive scaling of (λ, ν), and
// that condition only fixes the scale: the form fixes it by |λ(t0)| = 1
// instead, and its sign (H(t_f) = −1 < 0) by the path constraint H ≤ 0, which
// for an autonomous game holds with H constant along the extremal. Other
// free-time games are refused.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fieldguide/core/dual.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/problem.hpp"
#include "fieldguide/transcribe/collocation_solution.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"

namespace fieldguide {

/// How the semi-direct form is made.
struct SemiDirectOptions {
  /// Whose controls the NLP chooses (0 minimizes, 1 maximizes); the other's
  /// follow from its necessary conditions. Ghosh (2013) §5.5 keeps the
  /// evader's direct.
  int direct_player = 1;
  /// Bounds ±costate_bound on λ(t0) and ν, which the NLP needs bounded. With
  /// a free final time λ(t0) is normalized and bounded by ±1 instead.
  double costate_bound = 100.0;

  void validate() const;  ///< throws Error naming the option
};

namespace detail {

/// What the form's members need besides the game's struct: built once.
struct SemiDirectLayout {
  ProblemInfo info;      ///< the form's
  std::vector<int> own;  ///< per game control: index among the direct controls, or −1
  int states = 0, controls = 0, terminal = 0;
  int path = 0;  ///< 1: H ≤ 0 along the engagement (free final time, autonomous)
  bool free_time = false;
  double sign = 1.0;  ///< the form minimizes sign × J (−1: the direct player maximizes)
};

/// Checks that `game` can take the form (one phase, no parameters, path
/// constraints or terminal inequalities, optimal_control stated, a free final
/// time only for a capture-time payoff) and lays it out; throws Error naming
/// what is missing. `capture_time_payoff`: φ depends on t_f alone and grows
/// with it (checked at two points).
SemiDirectLayout semi_direct_layout(const Problem& game, const SemiDirectOptions& options,
                                    bool capture_time_payoff);

// The form keeps the game's control vector on the stack: its members run at
// every collocation node with nested dual numbers.
inline constexpr int kMaxSemiDirectControls = 16;
inline constexpr int kMaxSemiDirectTerminal = 16;

template <class Game>
class SemiDirectForm {
  static_assert(
      requires { Game::kStates; },
      "semi_direct_form: the game must state `static constexpr int kStates`: its "
      "costate equations differentiate the dynamics with a dual number of that size");
  static constexpr int N = static_cast<int>(Game::kStates);

 public:
  static constexpr int kStates = 2 * N;

  SemiDirectForm(Game game, const SemiDirectOptions& options)
      : game_(std::move(game)),
        layout_(std::make_shared<const SemiDirectLayout>(
            semi_direct_layout(Problem{game_}, options, capture_time_payoff()))) {}

  ProblemInfo info() const { return layout_->info; }
  int num_controls() const { return layout_->controls; }
  int num_parameters() const { return N + q(); }
  int num_terminal() const { return layout_->terminal; }
  int num_path() const { return layout_->path; }

  template <typename T>
  void dynamics(int phase, const T& t, In<T> z, In<T> u, In<T> p, Out<T> dz) const {
    std::array<T, N> lam;
    std::array<T, kMaxSemiDirectControls> all{};
    game_state<T>(phase, t, z, u, p, lam, all);
    const In<T> uall(all.data(), m());
    game_.template dynamics<T>(phase, t, z.first(N), uall, In<T>{}, dz.first(N));
    // λ' = −∂H/∂x at the controls just assembled, one dual level down.
    using D = Dual<T, N>;
    std::array<D, N> xd, f;
    for (int i = 0; i < N; ++i) xd[i] = D::variable(z[i], i);
    std::array<D, kMaxSemiDirectControls> ud;
    for (int c = 0; c < m(); ++c) ud[c] = D(all[c]);
    const D td(t);
    game_.template dynamics<D>(phase, td, In<D>(xd.data(), N), In<D>(ud.data(), m()), In<D>{},
                               Out<D>(f.data(), N));
    D h(T(0.0));
    for (int i = 0; i < N; ++i) h += D(lam[i]) * f[i];
    if constexpr (lagrange_callable<Game, D>)
      h += game_.template lagrange<D>(phase, td, In<D>(xd.data(), N), In<D>(ud.data(), m()),
                                      In<D>{});
    for (int i = 0; i < N; ++i) dz[N + i] = -h.d[i];
  }

  // H = λᵀf ≤ 0: the normalization |λ(t0)| = 1 leaves the sign of λ free, and
  // the flipped sign turns the other player's maximum into a minimum (an
  // opponent who helps). At the capture-time saddle H ≡ −c < 0, so the bound
  // is inactive there.
  template <typename T>
  void path(int phase, const T& t, In<T> z, In<T> u, In<T> p, Out<T> c) const {
    std::array<T, N> lam;
    std::array<T, kMaxSemiDirectControls> all{};
    game_state<T>(phase, t, z, u, p, lam, all);
    std::array<T, N> f;
    game_.template dynamics<T>(phase, t, z.first(N), In<T>(all.data(), m()), In<T>{},
                               Out<T>(f.data(), N));
    T h(0.0);
    for (int i = 0; i < N; ++i) h += lam[i] * f[i];
    c[0] = h;
  }

  template <typename T>
  requires lagrange_callable<Game, T> T lagrange(int phase, const T& t, In<T> z, In<T> u, In<T> p)
  const {
    std::array<T, N> lam;
    std::array<T, kMaxSemiDirectControls> all{};
    game_state<T>(phase, t, z, u, p, lam, all);
    return layout_->sign *
           game_.template lagrange<T>(phase, t, z.first(N), In<T>(all.data(), m()), In<T>{});
  }

  template <typename T>
  requires mayer_callable<Game, T> T mayer(const T& tf, In<T> zf, In<T>)
  const { return layout_->sign * game_.template mayer<T>(tf, zf.first(N), In<T>{}); }

  template <typename T>
  void terminal(const T& tf, In<T> zf, In<T> p, Out<T> psi) const {
    if constexpr (terminal_callable<Game, T>)
      game_.template terminal<T>(tf, zf.first(N), In<T>{}, psi.first(q()));
    // λ(t_f) = ∂Φ/∂x_f, Φ = φ + νᵀΨ, one dual level down.
    using D = Dual<T, N>;
    std::array<D, N> xd;
    for (int i = 0; i < N; ++i) xd[i] = D::variable(zf[i], i);
    const D td(tf);
    D big_phi(T(0.0));
    if constexpr (mayer_callable<Game, D>)
      big_phi = game_.template mayer<D>(td, In<D>(xd.data(), N), In<D>{});
    if constexpr (terminal_callable<Game, D>) {
      std::array<D, kMaxSemiDirectTerminal> psid;
      game_.template terminal<D>(td, In<D>(xd.data(), N), In<D>{}, Out<D>(psid.data(), q()));
      for (int j = 0; j < q(); ++j) big_phi += D(p[N + j]) * psid[j];
    }
    for (int i = 0; i < N; ++i) psi[q() + i] = zf[N + i] + p[i] - big_phi.d[i];
    if (layout_->free_time) {
      T norm(0.0);
      for (int i = 0; i < N; ++i) norm += p[i] * p[i];
      psi[q() + N] = norm - 1.0;
    }
  }

 private:
  int m() const { return static_cast<int>(layout_->own.size()); }
  int q() const { return layout_->terminal - N - (layout_->free_time ? 1 : 0); }

  // The game's costates λ = s + π and its whole control vector at a point
  // of the form.
  template <typename T>
  void game_state(int phase, const T& t, In<T> z, In<T> u, In<T> p, std::array<T, N>& lam,
                  std::array<T, kMaxSemiDirectControls>& all) const {
    for (int i = 0; i < N; ++i) lam[i] = z[N + i] + p[i];
    full_controls<T>(phase, t, z.first(N), lam, u, all);
  }

  // The game's whole control vector: the direct player's from the NLP, the
  // other's from its minimum (or maximum) principle.
  template <typename T>
  void full_controls(int phase, const T& t, In<T> x, const std::array<T, N>& lam, In<T> u,
                     std::array<T, kMaxSemiDirectControls>& all) const {
    std::array<T, kMaxSemiDirectControls> star{};
    game_.template optimal_control<T>(phase, t, x, In<T>(lam.data(), N), In<T>{},
                                      Out<T>(star.data(), m()));
    for (int c = 0; c < m(); ++c) all[c] = layout_->own[c] >= 0 ? u[layout_->own[c]] : star[c];
  }

  // φ's gradient in (x_f, t_f) at the initial state and at a shifted one: the
  // normalization and the sign row H ≤ 0 hold for a payoff of the final time
  // alone that grows with it (H(t_f) = −∂φ/∂t_f < 0), not for one that reads
  // the final state.
  bool capture_time_payoff() const {
    using D = Dual<double, N + 1>;  // x_f, then t_f
    if constexpr (!mayer_callable<Game, D>) {
      return false;
    } else {
      const ProblemInfo gi = game_.info();
      for (double shift : {0.0, 0.37}) {
        std::array<D, N> xd;
        for (int i = 0; i < N; ++i) {
          const double x0 =
              static_cast<std::size_t>(i) < gi.initial_state.size() ? gi.initial_state[i] : 0.0;
          xd[i] = D::variable(x0 + shift, i);
        }
        const D phi =
            game_.template mayer<D>(D::variable(1.0 + shift, N), In<D>(xd.data(), N), In<D>{});
        for (int i = 0; i < N; ++i)
          if (phi.d[i] != 0.0) return false;
        if (!(phi.d[N] > 0.0)) return false;
      }
      return true;
    }
  }

  Game game_;
  std::shared_ptr<const SemiDirectLayout> layout_;
};

}  // namespace detail

/// The semi-direct form of `game` as an ordinary Problem (layout above).
/// Throws Error naming what the game lacks for it.
template <class Game>
Problem semi_direct_form(Game game, const SemiDirectOptions& options = {}) {
  options.validate();
  return Problem{detail::SemiDirectForm<Game>(std::move(game), options)};
}

}  // namespace fieldguide
