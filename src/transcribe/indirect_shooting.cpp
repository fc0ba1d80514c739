#include "fieldguide/transcribe/indirect_shooting.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/numerics/derivatives.hpp"
#include "fieldguide/transcribe/game_swarm.hpp"

namespace fieldguide {

void IndirectOptions::validate(const Problem& problem) const {
  const auto& sz = problem.sizes();
  const auto& info = problem.info();
  if (!problem.has_optimal_control())
    throw Error(
        "indirect: problem '" + info.id + "' does not define optimal_control(t, x, λ)",
        "add the minimum principle's control law to the problem, or solve it by collocation "
        "(solve_gauss_collocation)");
  if (info.phases.size() != 1)
    throw Error("indirect: problem '" + info.id + "' has " + std::to_string(info.phases.size()) +
                    " phases; indirect shooting here handles one phase",
                "solve multi-phase problems by collocation (solve_gauss_collocation)");
  if (sz.parameters > 0 || sz.terminal_inequality > 0)
    throw Error("indirect: problem '" + info.id +
                    "' has static parameters or terminal inequalities, which indirect shooting "
                    "does not treat",
                "solve it by collocation (solve_gauss_collocation)");
  // Constrained arcs need their multipliers in the costate equations and
  // junction conditions, which this shooting does not add: the extremal would
  // be the unconstrained one, breaking the constraint.
  if (sz.path > 0)
    throw Error(
        "indirect: problem '" + info.id + "' has " + std::to_string(sz.path) +
            " path constraint(s), which indirect shooting does not enforce",
        "solve it by collocation (solve_gauss_collocation), which enforces them at every node");
  for (const Interval& b : info.phases[0].state_bounds)
    if (b.lower > -kInf || b.upper < kInf)
      throw Error("indirect: problem '" + info.id +
                      "' bounds its states, which indirect shooting does not enforce",
                  "solve it by collocation (solve_gauss_collocation), which enforces the bounds at "
                  "every node");
  if (!initial_state.empty() && static_cast<int>(initial_state.size()) != sz.states)
    throw Error("indirect: initial_state has " + std::to_string(initial_state.size()) +
                " entries, '" + info.id + "' has " + std::to_string(sz.states) + " states");
  if (segments < 1) throw Error("indirect: segments must be >= 1");
  if (output_points != 0 && output_points < 2)
    throw Error("indirect: output_points must be 0 (default) or >= 2");
  root.validate();
}

namespace {

/// The augmented system y = [x, λ] (and ∫L when y has one more entry) of one problem.
class AugmentedSystem {
 public:
  explicit AugmentedSystem(const Problem& p)
      : pb_(p),
        nx_(p.sizes().states),
        nu_(p.sizes().controls),
        u_(nu_),
        xd_(nx_),
        ud_(nu_),
        fd_(nx_) {}

  int states() const { return nx_; }

  void control(double t, std::span<const double> x, std::span<const double> lam,
               std::span<double> u) const {
    pb_.optimal_control<double>(0, t, x, lam, {}, u);
  }

  void rhs(double t, std::span<const double> y, std::span<double> dy) {
    const auto x = y.first(nx_), lam = y.subspan(nx_, nx_);
    control(t, x, lam, u_);
    pb_.dynamics<double>(0, t, x, u_, {}, dy.first(nx_));
    if (static_cast<int>(y.size()) > 2 * nx_) dy[2 * nx_] = pb_.lagrange<double>(0, t, x, u_, {});
    // λ' = −∂H/∂x at fixed u (the minimizing u makes ∂H/∂u·∂u/∂x vanish).
    for (int i = 0; i < nu_; ++i) ud_[i] = Dual1(u_[i]);
    const Dual1 td(t);
    for (int c0 = 0; c0 < nx_; c0 += kDualChunk) {
      const int c1 = std::min(nx_, c0 + kDualChunk);
      for (int i = 0; i < nx_; ++i)
        xd_[i] = (i >= c0 && i < c1) ? Dual1::variable(x[i], i - c0) : Dual1(x[i]);
      pb_.dynamics<Dual1>(0, td, xd_, ud_, {}, fd_);
      Dual1 h = pb_.lagrange<Dual1>(0, td, xd_, ud_, {});
      for (int i = 0; i < nx_; ++i) h += lam[i] * fd_[i];
      for (int j = c0; j < c1; ++j) dy[nx_ + j] = -h.d[j - c0];
    }
  }

  double hamiltonian(double t, std::span<const double> x, std::span<const double> lam) {
    control(t, x, lam, u_);
    std::vector<double> f(nx_);
    pb_.dynamics<double>(0, t, x, u_, {}, f);
    double h = pb_.lagrange<double>(0, t, x, u_, {});
    for (int i = 0; i < nx_; ++i) h += lam[i] * f[i];
    return h;
  }

 private:
  const Problem& pb_;
  int nx_, nu_;
  std::vector<double> u_;
  std::vector<Dual1> xd_, ud_, fd_;
};

/// Layout of the unknowns z = [λ0 | ν | t_f (if free) | y_1 .. y_{K−1}].
struct Layout {
  int nx = 0, nq = 0, segments = 1;
  bool free_tf = false;
  int tf_index() const { return nx + nq; }
  int node_index(int k) const { return nx + nq + (free_tf ? 1 : 0) + 2 * nx * (k - 1); }
  int size() const { return node_index(segments); }
};

}  // namespace

double hamiltonian(const Problem& problem, double t, std::span<const double> x,
                   std::span<const double> lambda) {
  AugmentedSystem e(problem);
  return e.hamiltonian(t, x, lambda);
}

std::vector<double> costate_derivative(const Problem& problem, double t, std::span<const double> x,
                                       std::span<const double> lambda) {
  const int nx = problem.sizes().states;
  if (static_cast<int>(x.size()) != nx || static_cast<int>(lambda.size()) != nx)
    throw Error("costate_derivative: x and lambda need " + std::to_string(nx) + " entries");
  AugmentedSystem e(problem);
  std::vector<double> y(x.begin(), x.end()), dy(2 * nx);
  y.insert(y.end(), lambda.begin(), lambda.end());
  e.rhs(t, y, dy);
  return {dy.begin() + nx, dy.end()};
}

namespace {

// One shooting problem: the unknowns z = [λ(t0), ν, t_f (free), then the
// state and costate at each interior node], the residual the root finder
// zeroes, and the extremal flown from a solution.
class Shooting {
 public:
  Shooting(const Problem& problem, const IndirectOptions& options)
      : problem_(problem),
        options_(options),
        ex_(problem),
        layout_{problem.sizes().states, problem.sizes().terminal, options.segments,
                !problem.info().phases[0].duration.is_fixed()},
        t0_(problem.info().initial_time),
        x0_(options.initial_state.empty() ? problem.info().initial_state : options.initial_state),
        duration_(problem.info().phases[0].duration) {}

  const Layout& layout() const { return layout_; }
  double final_time(std::span<const double> z) const {
    return layout_.free_tf ? z[layout_.tf_index()] : t0_ + duration_.lower;
  }
  // The residual: continuity at the interior nodes, Ψ, transversality, H(t_f).
  bool residual(std::span<const double> z, std::span<double> r) {
    const int nx = layout_.nx, K = layout_.segments;
    const double tf = final_time(z);
    if (!std::isfinite(tf) || tf <= t0_) return false;
    std::vector<double> yf;
    int row = 0;
    for (int k = 0; k < K; ++k) {
      const auto y0 = start_of(z, k);
      auto res = integrate_dopri5<double>(rhs(), node_time(tf, k), node_time(tf, k + 1),
                                          std::span<const double>(y0), options_.ode);
      if (!res.ok()) return false;
      if (k + 1 < K) {
        const auto next = z.subspan(layout_.node_index(k + 1), 2 * nx);
        for (int i = 0; i < 2 * nx; ++i) r[row++] = res.x[i] - next[i];
      } else {
        yf = std::move(res.x);
      }
    }
    boundary_conditions(z, tf, yf, r.subspan(row));
    return true;
  }
  std::vector<double> starting_point(const IndirectGuess& guess);
  void fly_extremal(std::span<const double> z, IndirectSolution& sol);

 private:
  // The augmented right-hand side (states, costates, running cost) for the integrator.
  struct Rhs {
    AugmentedSystem* ex;
    void operator()(double t, std::span<const double> y, std::span<double> dy) const {
      ex->rhs(t, y, dy);
    }
  };
  Rhs rhs() { return {&ex_}; }
  double node_time(double tf, int k) const { return t0_ + (tf - t0_) * k / layout_.segments; }
  std::vector<double> start_of(std::span<const double> z, int k) const {
    const int nx = layout_.nx;
    std::vector<double> y(2 * nx);
    if (k == 0) {
      std::copy(x0_.begin(), x0_.end(), y.begin());
      std::copy(z.begin(), z.begin() + nx, y.begin() + nx);
    } else {
      const auto s = z.subspan(layout_.node_index(k), 2 * nx);
      std::copy(s.begin(), s.end(), y.begin());
    }
    return y;
  }
  // Ψ, λ(t_f) = ∂Φ/∂x + νᵀ∂Ψ/∂x and (free t_f) H(t_f) = −∂Φ/∂t_f − νᵀ∂Ψ/∂t_f, into r.
  void boundary_conditions(std::span<const double> z, double tf, const std::vector<double>& yf,
                           std::span<double> r) {
    const int nx = layout_.nx, nq = layout_.nq;
    const auto xf = std::span<const double>(yf).first(nx);
    const auto lf = std::span<const double>(yf).subspan(nx, nx);
    std::vector<double> ze(1 + nx);
    ze[0] = tf;
    std::copy(xf.begin(), xf.end(), ze.begin() + 1);
    std::vector<double> psi(nq);
    problem_.terminal<double>(tf, xf, {}, psi);
    int row = 0;
    for (int i = 0; i < nq; ++i) r[row++] = psi[i];
    const Eigen::MatrixXd dphi = endpoint_jacobian(problem_, EndpointFunction::Mayer, ze);
    Eigen::MatrixXd dpsi = nq ? endpoint_jacobian(problem_, EndpointFunction::Terminal, ze)
                              : Eigen::MatrixXd::Zero(0, 1 + nx);
    const Eigen::Map<const Eigen::VectorXd> nu(z.data() + nx, nq);
    const Eigen::VectorXd target = dphi.row(0).transpose() + dpsi.transpose() * nu;
    for (int i = 0; i < nx; ++i) r[row++] = lf[i] - target[1 + i];
    if (layout_.free_tf) r[row++] = ex_.hamiltonian(tf, xf, lf) + target[0];
  }
  void fly_segment(std::span<const double> z, int k, double tf, int npts, int& next_sample,
                   double& lagrange, std::vector<double>& xfinal, IndirectSolution& sol, bool& ok);

  Problem problem_;
  const IndirectOptions& options_;
  AugmentedSystem ex_;
  Layout layout_;
  double t0_;
  std::vector<double> x0_;
  Interval duration_;
  double h0_ = 0.0;
  bool first_sample_ = true;
};

std::vector<double> Shooting::starting_point(const IndirectGuess& guess) {
  const int nx = layout_.nx, K = layout_.segments;
  std::vector<double> z(layout_.size(), 0.0);
  if (!guess.costate.empty()) std::copy(guess.costate.begin(), guess.costate.end(), z.begin());
  if (!guess.multipliers.empty())
    std::copy(guess.multipliers.begin(), guess.multipliers.end(), z.begin() + nx);
  const Interval& dur = duration_;
  if (layout_.free_tf)
    z[layout_.tf_index()] =
        guess.final_time > t0_
            ? guess.final_time
            : t0_ + 0.5 * (dur.lower + (std::isfinite(dur.upper) ? dur.upper : dur.lower + 1));
  if (K == 1) return z;
  const double tf = final_time(z);
  const bool from_trajectory =
      guess.trajectory && guess.trajectory->has_costates() && guess.trajectory->num_states() == nx;
  std::vector<double> y = start_of(z, 0);
  for (int k = 1; k < K; ++k) {
    const double tk = node_time(tf, k);
    if (from_trajectory) {
      const Trajectory& tr = *guess.trajectory;
      // nearest sample's costate, the interpolated state
      std::size_t best = 0;
      for (std::size_t i = 0; i < tr.size(); ++i)
        if (std::abs(tr.time(i) - tk) < std::abs(tr.time(best) - tk)) best = i;
      const auto xs = tr.state_at(tk);
      const auto ls = tr.costate(best);
      std::copy(xs.begin(), xs.end(), z.begin() + layout_.node_index(k));
      std::copy(ls.begin(), ls.end(), z.begin() + layout_.node_index(k) + nx);
    } else {
      auto res = integrate_dopri5<double>(rhs(), node_time(tf, k - 1), tk,
                                          std::span<const double>(y), options_.ode);
      y = res.x;
      std::copy(y.begin(), y.end(), z.begin() + layout_.node_index(k));
    }
  }
  return z;
}

// Segment k flown from its node, sampled evenly, with the running cost
// integrated alongside; ok turns false when the integration fails.
void Shooting::fly_segment(std::span<const double> z, int k, double tf, int npts, int& next_sample,
                           double& lagrange, std::vector<double>& xfinal, IndirectSolution& sol,
                           bool& ok) {
  const int nx = layout_.nx, K = layout_.segments;
  const ProblemInfo& info = problem_.info();
  std::vector<double> u(problem_.sizes().controls);
  auto sample_time = [&](int i) { return t0_ + (tf - t0_) * i / (npts - 1); };
  std::vector<double> y = start_of(z, k);
  y.push_back(0.0);
  const double ta = node_time(tf, k), tb = node_time(tf, k + 1);
  std::vector<double> buf(2 * nx + 1), left(2 * nx + 1);
  // `yu`: where u* is evaluated (yy itself, except at t_f: see below).
  auto record = [&](double t, std::span<const double> yy, std::span<const double> yu = {}) {
    const auto x = yy.first(nx), lam = yy.subspan(nx, nx);
    if (yu.empty())
      ex_.control(t, x, lam, u);
    else
      ex_.control(t, yu.first(nx), yu.subspan(nx, nx), u);
    sol.trajectory.append(0, t, x, u, lam);
    const double h = ex_.hamiltonian(t, x, lam);
    if (first_sample_) h0_ = h, first_sample_ = false;
    if (info.autonomous) sol.hamiltonian_drift = std::max(sol.hamiltonian_drift, std::abs(h - h0_));
  };
  auto observer = [&](const DenseStep<double>& st) {
    while (next_sample < npts && sample_time(next_sample) <= st.t1() + 1e-14 * (1 + tf)) {
      const double ts = std::min(sample_time(next_sample), st.t1());
      if (ts >= st.t0) {
        st.evaluate(ts, buf);
        if (next_sample + 1 == npts) {
          // At t_f the transversality conditions often zero the costates
          // u* depends on (the games' velocity costates), leaving u* =
          // atan2(~1e-13, ~1e-13): noise that differed between builds and
          // polluted the feedback law's terminal sites. Take u(t_f) as
          // its limit from inside: u* at t_f − 1e-7 (t_f − t_0).
          const double tl = std::max(st.t0, ts - 1e-7 * (tf - t0_));
          st.evaluate(tl, left);
          record(ts, buf, left);
        } else {
          record(ts, buf);
        }
      }
      ++next_sample;
    }
  };
  if (k == 0) {
    record(ta, y);
    next_sample = 1;
  }
  auto res =
      integrate_dopri5<double>(rhs(), ta, tb, std::span<const double>(y), options_.ode, observer);
  if (!res.ok()) {
    ok = false;
    return;
  }
  lagrange += res.x[2 * nx];
  if (k + 1 < K) return;
  xfinal.assign(res.x.begin(), res.x.begin() + nx);
  for (; next_sample < npts; ++next_sample) record(tb, res.x);  // a last sample lost to rounding
}

// The extremal of solution z: trajectory, terminal residual and cost.
void Shooting::fly_extremal(std::span<const double> z, IndirectSolution& sol) {
  const ProblemInfo& info = problem_.info();
  sol.trajectory = Trajectory(info.state_names, info.control_names, true);
  const double tf = sol.final_time;
  double lagrange = 0.0;
  std::vector<double> xfinal(x0_);
  if (std::isfinite(tf) && tf > t0_) {
    int next_sample = 0;
    const int npts = options_.output_points > 0 ? options_.output_points : 201;
    bool ok = true;
    for (int k = 0; k < layout_.segments && ok; ++k)
      fly_segment(z, k, tf, npts, next_sample, lagrange, xfinal, sol, ok);
  }
  sol.terminal_residual.assign(layout_.nq, 0.0);
  problem_.terminal<double>(tf, xfinal, {}, sol.terminal_residual);
  sol.objective = problem_.mayer<double>(tf, xfinal, {}) + lagrange;
}

}  // namespace

IndirectSolution solve_indirect(const Problem& problem, const IndirectGuess& guess,
                                const IndirectOptions& options) {
  options.validate(problem);
  const auto start = std::chrono::steady_clock::now();
  const int nx = problem.sizes().states, nq = problem.sizes().terminal;
  if (!guess.costate.empty() && static_cast<int>(guess.costate.size()) != nx)
    throw Error("indirect: guess has " + std::to_string(guess.costate.size()) +
                " costates, the problem has " + std::to_string(nx) + " states");
  if (!guess.multipliers.empty() && static_cast<int>(guess.multipliers.size()) != nq)
    throw Error("indirect: guess has " + std::to_string(guess.multipliers.size()) +
                " multipliers, the problem has " + std::to_string(nq) + " terminal constraints");
  Shooting shooting(problem, options);
  IndirectSolution sol;
  sol.unknowns = shooting.layout().size();
  sol.tolerance = options.root.tolerance;
  sol.segments = options.segments;
  sol.root = solve_nonlinear([&shooting](std::span<const double> z,
                                         std::span<double> r) { return shooting.residual(z, r); },
                             shooting.starting_point(guess), sol.unknowns, options.root);
  const std::span<const double> zs(sol.root.z);
  sol.costate.assign(zs.begin(), zs.begin() + nx);
  sol.multipliers.assign(zs.begin() + nx, zs.begin() + nx + nq);
  sol.final_time = shooting.final_time(zs);
  shooting.fly_extremal(zs, sol);
  sol.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sol;
}

IndirectGuess IndirectSolution::as_guess() const {
  return {costate, multipliers, final_time, std::nullopt};
}

namespace {

// A game's start without a stated guess: the max–min swarm's checked saddle
// point, or a refusal saying why there is none. The swarm keeps its own
// defaults (its responses need mesh refinement, which a caller's fixed mesh
// would turn off) and takes only the caller's stop request.
IndirectGuess swarm_guess(const Problem& game, const CollocationOptions& caller) {
  const auto refuse = [&game](const std::string& why) {
    return Error("indirect: '" + game.id() + "' is a game, no shooting guess was given, and " + why,
                 "give an IndirectGuess (λ(t0), ν, t_f) near the saddle point");
  };
  GameSwarmOptions o;
  o.collocation.nlp.stop_requested = caller.nlp.stop_requested;
  o.check.collocation.nlp.stop_requested = caller.nlp.stop_requested;
  GameSwarmSolution s;
  try {
    s = solve_game_by_swarm(game, o);
  } catch (const Error& e) {
    throw refuse(std::string("the max-min swarm cannot take it: ") + e.what());
  }
  if (!s.ok())
    throw refuse(std::string("the max-min swarm found no checked saddle point: ") +
                 to_string(s.status) + (s.detail.empty() ? "" : " (" + s.detail + ")"));
  IndirectGuess g = s.shooting.as_guess();
  g.trajectory = s.shooting.trajectory;
  return g;
}

}  // namespace

IndirectGuess starting_guess(const Problem& problem, const std::optional<IndirectGuess>& stated,
                             const CollocationOptions& collocation,
                             const std::optional<Trajectory>& collocation_guess) {
  if (stated) return *stated;
  // Collocation minimizes one cost over every control, so it has no costates
  // of a saddle point to offer; the max–min swarm finds a checked one.
  if (problem.info().is_game()) return swarm_guess(problem, collocation);
  const CollocationSolution c = solve_gauss_collocation(problem, collocation_guess, collocation);
  IndirectGuess g = indirect_guess_from(problem, c.trajectory);
  g.trajectory = c.trajectory;
  return g;
}

IndirectGuess indirect_guess_from(const Problem& problem, const Trajectory& solution) {
  if (!solution.has_costates() || solution.empty())
    throw Error("indirect guess: the trajectory has no costates",
                "use a collocation solution (it estimates costates from the multipliers)");
  const int nx = problem.sizes().states, nq = problem.sizes().terminal;
  if (solution.num_states() != nx)
    throw Error("indirect guess: trajectory has " + std::to_string(solution.num_states()) +
                " states, problem '" + problem.id() + "' has " + std::to_string(nx));
  IndirectGuess g;
  const auto l0 = solution.costate(0);
  g.costate.assign(l0.begin(), l0.end());
  g.final_time = solution.final_time();
  const std::size_t last = solution.size() - 1;
  const auto xf = solution.state(last), lf = solution.costate(last);
  std::vector<double> ze(1 + nx);
  ze[0] = g.final_time;
  std::copy(xf.begin(), xf.end(), ze.begin() + 1);
  g.multipliers.assign(nq, 0.0);
  if (nq > 0) {
    const Eigen::MatrixXd dphi = endpoint_jacobian(problem, EndpointFunction::Mayer, ze);
    const Eigen::MatrixXd dpsi = endpoint_jacobian(problem, EndpointFunction::Terminal, ze);
    // λ(t_f) − ∂Φ/∂x = (∂Ψ/∂x)ᵀ ν in the least-squares sense.
    Eigen::VectorXd rhs(nx);
    for (int i = 0; i < nx; ++i) rhs[i] = lf[i] - dphi(0, 1 + i);
    const Eigen::MatrixXd A = dpsi.rightCols(nx).transpose();
    const Eigen::VectorXd nu = A.completeOrthogonalDecomposition().solve(rhs);
    for (int i = 0; i < nq; ++i) g.multipliers[i] = nu[i];
  }
  return g;
}

}  // namespace fieldguide
