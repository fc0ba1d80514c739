#include "fieldguide/transcribe/indirect_shooting.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "fieldguide/core/error.hpp"
#include "fieldguide/numerics/derivatives.hpp"

namespace fieldguide {

namespace {

// How far the extremal breaks its phases' state and control bounds and the
// path constraints, beyond rounding and the root finder's tolerance (which
// a state held to a bound by Ψ may miss it by), and which, where.
class ArcViolation {
 public:
  ArcViolation(const Problem& problem, double tolerance)
      : problem_(&problem), slack_(std::max(1e-8, tolerance)) {}
  double amount() const { return amount_; }
  const std::string& what() const { return what_; }

  void track(int phase, double t, std::span<const double> x, std::span<const double> u) {
    const ProblemInfo& info = problem_->info();
    const PhaseInfo& ph = info.phases[phase];
    bounds(ph.state_bounds, x, "state", info.state_names, phase, t);
    bounds(ph.control_bounds, u, "control", info.control_names, phase, t);
    const int np = problem_->sizes().path;
    if (np == 0) return;
    std::vector<double> c(np);
    problem_->path<double>(phase, t, x, u, {}, c);
    for (int i = 0; i < np; ++i)
      if (exceeds(c[i] - slack_)) where("path constraint " + name(info.path_names, i), phase, t);
  }

 private:
  void bounds(const std::vector<Interval>& box, std::span<const double> v, const char* kind,
              const std::vector<std::string>& names, int phase, double t) {
    for (std::size_t i = 0; i < box.size() && i < v.size(); ++i) {
      const Interval& b = box[i];
      if (exceeds(b.lower - v[i] - slack_ * (1.0 + std::abs(b.lower))))
        where(std::string(kind) + " " + name(names, i) + " below its bound", phase, t);
      if (exceeds(v[i] - b.upper - slack_ * (1.0 + std::abs(b.upper))))
        where(std::string(kind) + " " + name(names, i) + " above its bound", phase, t);
    }
  }
  static std::string name(const std::vector<std::string>& names, std::size_t i) {
    return i < names.size() && !names[i].empty() ? "'" + names[i] + "'" : std::to_string(i);
  }
  void where(const std::string& which, int phase, double t) {
    std::ostringstream o;
    o.precision(6);
    o << which << " in phase '" << problem_->info().phases[phase].name << "' at t = " << t;
    what_ = o.str();
  }
  // True (and the amount raised) when `by` is a new worst.
  bool exceeds(double by) {
    // NaN is a violation, not a pass.
    if (std::isnan(by)) by = kInf;
    if (!(by > amount_)) return false;
    amount_ = by;
    return true;
  }

  const Problem* problem_;
  double slack_;
  double amount_ = 0.0;
  std::string what_;
};

}  // namespace

void IndirectOptions::validate(const Problem& problem) const {
  const auto& sz = problem.sizes();
  const auto& info = problem.info();
  if (!problem.has_optimal_control())
    throw Error(
        "indirect: problem '" + info.id + "' does not define optimal_control(t, x, λ)",
        "add the minimum principle's control law to the problem, or solve it by collocation "
        "(solve_gauss_collocation)");
  if (sz.parameters > 0 || sz.terminal_inequality > 0)
    throw Error("indirect: problem '" + info.id +
                    "' has static parameters or terminal inequalities, which indirect shooting "
                    "does not treat",
                "solve it by collocation (solve_gauss_collocation)");
  // An inequality at a junction is either active (an equality with a
  // multiplier of fixed sign) or not there at all: shooting would need that
  // active set guessed, and a wrong guess answers a different problem.
  if (sz.junction_inequality > 0)
    throw Error("indirect: problem '" + info.id +
                    "' has junction inequalities, which indirect shooting does not treat",
                "solve it by collocation (solve_gauss_collocation), or state the active ones as "
                "junction equalities");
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

  void control(int phase, double t, std::span<const double> x, std::span<const double> lam,
               std::span<double> u) const {
    pb_.optimal_control<double>(phase, t, x, lam, {}, u);
  }

  void rhs(int phase, double t, std::span<const double> y, std::span<double> dy) {
    const auto x = y.first(nx_), lam = y.subspan(nx_, nx_);
    control(phase, t, x, lam, u_);
    pb_.dynamics<double>(phase, t, x, u_, {}, dy.first(nx_));
    if (static_cast<int>(y.size()) > 2 * nx_)
      dy[2 * nx_] = pb_.lagrange<double>(phase, t, x, u_, {});
    // λ' = −∂H/∂x at fixed u (the minimizing u makes ∂H/∂u·∂u/∂x vanish).
    for (int i = 0; i < nu_; ++i) ud_[i] = Dual1(u_[i]);
    const Dual1 td(t);
    for (int c0 = 0; c0 < nx_; c0 += kDualChunk) {
      const int c1 = std::min(nx_, c0 + kDualChunk);
      for (int i = 0; i < nx_; ++i)
        xd_[i] = (i >= c0 && i < c1) ? Dual1::variable(x[i], i - c0) : Dual1(x[i]);
      pb_.dynamics<Dual1>(phase, td, xd_, ud_, {}, fd_);
      Dual1 h = pb_.lagrange<Dual1>(phase, td, xd_, ud_, {});
      for (int i = 0; i < nx_; ++i) h += lam[i] * fd_[i];
      for (int j = c0; j < c1; ++j) dy[nx_ + j] = -h.d[j - c0];
    }
  }

  double hamiltonian(int phase, double t, std::span<const double> x, std::span<const double> lam) {
    control(phase, t, x, lam, u_);
    std::vector<double> f(nx_);
    pb_.dynamics<double>(phase, t, x, u_, {}, f);
    double h = pb_.lagrange<double>(phase, t, x, u_, {});
    for (int i = 0; i < nx_; ++i) h += lam[i] * f[i];
    return h;
  }

 private:
  const Problem& pb_;
  int nx_, nu_;
  std::vector<double> u_;
  std::vector<Dual1> xd_, ud_, fd_;
};

/// Layout of the unknowns z = [λ(t0) | ν | ν_1 .. ν_{P−1} | free phase ends |
/// y = [x, λ] at nodes 1 .. G−1], with G = phases × segments shooting
/// segments; node g starts segment g, and a node at a phase start holds the
/// values just after the junction.
struct Layout {
  int nx = 0, nq = 0, ne = 0, phases = 1, segments = 1;
  std::vector<int> end_slot;  ///< per phase: its place among the free ends, or −1 (fixed)
  int free_ends = 0;

  Layout(const Problem& problem, int segments_per_phase)
      : nx(problem.sizes().states),
        nq(problem.sizes().terminal),
        ne(problem.sizes().junction),
        phases(static_cast<int>(problem.info().phases.size())),
        segments(segments_per_phase) {
    for (const PhaseInfo& ph : problem.info().phases)
      end_slot.push_back(ph.duration.is_fixed() ? -1 : free_ends++);
  }
  int junction_index(int j) const { return nx + nq + ne * j; }
  int end_index(int k) const { return junction_index(phases - 1) + end_slot[k]; }
  int node_index(int g) const { return junction_index(phases - 1) + free_ends + 2 * nx * (g - 1); }
  int shooting_segments() const { return phases * segments; }
  int size() const { return node_index(shooting_segments()); }
};

}  // namespace

double hamiltonian(const Problem& problem, double t, std::span<const double> x,
                   std::span<const double> lambda, int phase) {
  AugmentedSystem e(problem);
  return e.hamiltonian(phase, t, x, lambda);
}

std::vector<double> costate_derivative(const Problem& problem, double t, std::span<const double> x,
                                       std::span<const double> lambda, int phase) {
  const int nx = problem.sizes().states;
  if (static_cast<int>(x.size()) != nx || static_cast<int>(lambda.size()) != nx)
    throw Error("costate_derivative: x and lambda need " + std::to_string(nx) + " entries");
  AugmentedSystem e(problem);
  std::vector<double> y(x.begin(), x.end()), dy(2 * nx);
  y.insert(y.end(), lambda.begin(), lambda.end());
  e.rhs(phase, t, y, dy);
  return {dy.begin() + nx, dy.end()};
}

namespace {

// One shooting problem: the unknowns (Layout), the residual the root finder
// zeroes, and the extremal flown from a solution.
class Shooting {
 public:
  Shooting(const Problem& problem, const IndirectOptions& options)
      : problem_(problem),
        options_(options),
        ex_(problem),
        layout_(problem, options.segments),
        t0_(problem.info().initial_time),
        x0_(options.initial_state.empty() ? problem.info().initial_state : options.initial_state) {}

  const Layout& layout() const { return layout_; }
  // Every phase's end time: a free one is an unknown, a fixed one follows
  // the end before it.
  std::vector<double> phase_ends(std::span<const double> z) const {
    std::vector<double> ends(layout_.phases);
    double t = t0_;
    for (int k = 0; k < layout_.phases; ++k) {
      t = layout_.end_slot[k] >= 0 ? z[layout_.end_index(k)]
                                   : t + problem_.info().phases[k].duration.lower;
      ends[k] = t;
    }
    return ends;
  }
  bool residual(std::span<const double> z, std::span<double> r);
  std::vector<double> starting_point(const IndirectGuess& guess);
  void fly_extremal(std::span<const double> z, IndirectSolution& sol);
  double duration_violation(const std::vector<double>& ends) const;

 private:
  // The augmented right-hand side (states, costates, running cost) of one phase.
  struct Rhs {
    AugmentedSystem* ex;
    int phase;
    void operator()(double t, std::span<const double> y, std::span<double> dy) const {
      ex->rhs(phase, t, y, dy);
    }
  };
  Rhs rhs(int phase) { return {&ex_, phase}; }
  int phase_of(int g) const { return g / layout_.segments; }
  double phase_start(const std::vector<double>& ends, int k) const {
    return k == 0 ? t0_ : ends[k - 1];
  }
  // The ends of shooting segment g.
  std::pair<double, double> segment_times(const std::vector<double>& ends, int g) const {
    const int k = phase_of(g), s = g % layout_.segments, S = layout_.segments;
    const double a = phase_start(ends, k), d = ends[k] - a;
    // A phase's own ends exactly: a rounded a + d·S/S past ends[k] would put
    // the next phase's first sample before this one's last.
    return {s == 0 ? a : a + d * s / S, s + 1 == S ? ends[k] : a + d * (s + 1) / S};
  }
  bool durations_positive(const std::vector<double>& ends) const {
    for (int k = 0; k < layout_.phases; ++k)
      if (!std::isfinite(ends[k]) || !(ends[k] > phase_start(ends, k))) return false;
    return true;
  }
  std::vector<double> start_of(std::span<const double> z, int g) const;
  Eigen::VectorXd costate_jump(int k, double t, std::span<const double> x,
                               std::span<const double> nu, double& time_share,
                               std::span<double> value) const;
  double junction_conditions(std::span<const double> z, int k, double t,
                             std::span<const double> before, std::span<double> r);
  std::vector<double> guessed_ends(const IndirectGuess& guess) const;
  double boundary_conditions(std::span<const double> z, double tf, const std::vector<double>& yf,
                             std::span<double> r);
  void time_conditions(const std::vector<double>& gradient, std::span<double> r) const;
  std::vector<double> node_from(const IndirectGuess& guess, int g,
                                const std::vector<double>& ends) const;
  void fly_segment(std::span<const double> z, int g, const std::vector<double>& ends, int npts,
                   int& next_sample, double& lagrange, std::vector<double>& xfinal,
                   IndirectSolution& sol, bool& ok);

  Problem problem_;
  const IndirectOptions& options_;
  AugmentedSystem ex_;
  Layout layout_;
  double t0_;
  std::vector<double> x0_;
  double h0_ = 0.0;
  std::optional<ArcViolation> arc_;
};

std::vector<double> Shooting::start_of(std::span<const double> z, int g) const {
  const int nx = layout_.nx;
  std::vector<double> y(2 * nx);
  if (g == 0) {
    std::copy(x0_.begin(), x0_.end(), y.begin());
    std::copy(z.begin(), z.begin() + nx, y.begin() + nx);
  } else {
    const auto s = z.subspan(layout_.node_index(g), 2 * nx);
    std::copy(s.begin(), s.end(), y.begin());
  }
  return y;
}

// The residual: continuity at the nodes (with the costates' jump at the
// junctions), each junction's c_j, Ψ, transversality, the free ends' ∂J/∂t.
bool Shooting::residual(std::span<const double> z, std::span<double> r) {
  const int nx = layout_.nx, G = layout_.shooting_segments();
  const std::vector<double> ends = phase_ends(z);
  if (!durations_positive(ends)) return false;
  std::vector<double> gradient(layout_.phases, 0.0);  // ∂J/∂t_k with every other end held
  std::vector<double> yf;
  int row = 0;
  for (int g = 0; g < G; ++g) {
    const auto [ta, tb] = segment_times(ends, g);
    const std::vector<double> y0 = start_of(z, g);
    auto res = integrate_dopri5<double>(rhs(phase_of(g)), ta, tb, std::span<const double>(y0),
                                        options_.ode);
    if (!res.ok()) return false;
    if (g + 1 == G) {
      yf = std::move(res.x);
    } else if ((g + 1) % layout_.segments == 0) {
      const int k = phase_of(g);
      gradient[k] = junction_conditions(z, k, tb, res.x, r.subspan(row));
      row += 2 * nx + layout_.ne;
    } else {
      const auto next = z.subspan(layout_.node_index(g + 1), 2 * nx);
      for (int i = 0; i < 2 * nx; ++i) r[row++] = res.x[i] - next[i];
    }
  }
  gradient.back() = boundary_conditions(z, ends.back(), yf, r.subspan(row));
  row += layout_.nq + nx;
  time_conditions(gradient, r.subspan(row));
  return true;
}

// Junction k's equalities at (t, x): ∂c/∂xᵀ ν (what λ drops by), ν ᵀ∂c/∂t
// into time_share and c itself into value (when not empty).
Eigen::VectorXd Shooting::costate_jump(int k, double t, std::span<const double> x,
                                       std::span<const double> nu, double& time_share,
                                       std::span<double> value) const {
  const int nx = layout_.nx, ne = layout_.ne;
  time_share = 0.0;
  if (ne == 0) return Eigen::VectorXd::Zero(nx);
  std::vector<double> ze(1 + nx);
  ze[0] = t;
  std::copy(x.begin(), x.end(), ze.begin() + 1);
  auto c = [&]<typename S>(std::span<const S> zz, std::span<S> out) {
    problem_.junction<S>(k, zz[0], zz.subspan(1, nx), {}, out);
  };
  const Eigen::MatrixXd C = jacobian(c, std::span<const double>(ze), ne);
  if (!value.empty()) c(std::span<const double>(ze), value);
  const Eigen::Map<const Eigen::VectorXd> n(nu.data(), ne);
  time_share = C.col(0).dot(n);
  return C.rightCols(nx).transpose() * n;
}

// At the end t of phase k: the next phase's node against the states carried
// over and the costates' jump λ⁺ = λ⁻ − ∂c/∂xᵀ ν_k, then c(t, x) = 0, into r;
// returns this end's share of ∂J/∂t_k, H⁻ − H⁺ + ν_kᵀ ∂c/∂t.
double Shooting::junction_conditions(std::span<const double> z, int k, double t,
                                     std::span<const double> before, std::span<double> r) {
  const int nx = layout_.nx, ne = layout_.ne;
  const auto after = z.subspan(layout_.node_index((k + 1) * layout_.segments), 2 * nx);
  const auto xm = before.first(nx), lm = before.subspan(nx, nx);
  double time_share = 0.0;
  const Eigen::VectorXd jump = costate_jump(k, t, xm, z.subspan(layout_.junction_index(k), ne),
                                            time_share, r.subspan(2 * nx, ne));
  for (int i = 0; i < nx; ++i) r[i] = after[i] - xm[i];
  for (int i = 0; i < nx; ++i) r[nx + i] = after[nx + i] - (lm[i] - jump[i]);
  return ex_.hamiltonian(k, t, xm, lm) -
         ex_.hamiltonian(k + 1, t, after.first(nx), after.subspan(nx, nx)) + time_share;
}

// Ψ and λ(t_f) = ∂Φ/∂x + νᵀ∂Ψ/∂x into r; returns the final end's share of
// ∂J/∂t_f, H(t_f) + ∂Φ/∂t_f + νᵀ∂Ψ/∂t_f.
double Shooting::boundary_conditions(std::span<const double> z, double tf,
                                     const std::vector<double>& yf, std::span<double> r) {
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
  return ex_.hamiltonian(layout_.phases - 1, tf, xf, lf) + target[0];
}

// One row per free end t_k: moving it moves every later end up to the next
// free one, so ∂J/∂t_k sums their shares.
void Shooting::time_conditions(const std::vector<double>& gradient, std::span<double> r) const {
  int row = 0;
  for (int k = 0; k < layout_.phases; ++k) {
    if (layout_.end_slot[k] < 0) continue;
    double sum = gradient[k];
    for (int i = k + 1; i < layout_.phases && layout_.end_slot[i] < 0; ++i) sum += gradient[i];
    r[row++] = sum;
  }
}

double Shooting::duration_violation(const std::vector<double>& ends) const {
  double worst = 0.0;
  for (int k = 0; k < layout_.phases; ++k) {
    const Interval& b = problem_.info().phases[k].duration;
    if (b.is_fixed()) continue;
    const double d = ends[k] - phase_start(ends, k);
    if (!std::isfinite(d)) return kInf;
    // Rounding of the ends themselves is not a violation.
    const double slack = 1e-12 * (1.0 + std::abs(ends[k]));
    worst = std::max({worst, b.lower - d - slack, d - b.upper - slack});
  }
  return std::max(worst, 0.0);
}

// Every phase's end from the guess. A free end is taken as given
// (phase_end; with one phase final_time, else phase_end), or else from its
// duration at the middle of its bounds, stretched so that the last end is
// the guessed t_f; a fixed end follows the end before it.
std::vector<double> Shooting::guessed_ends(const IndirectGuess& guess) const {
  const int P = layout_.phases;
  const bool stated = static_cast<int>(guess.phase_end.size()) == P;
  if (P == 1 && (guess.final_time > t0_ || stated) && layout_.end_slot[0] >= 0)
    return {guess.final_time > t0_ ? guess.final_time : guess.phase_end[0]};
  std::vector<double> d(P);
  double fixed = 0.0, free = 0.0;
  for (int k = 0; k < P; ++k) {
    const Interval& b = problem_.info().phases[k].duration;
    d[k] =
        b.is_fixed() ? b.lower : 0.5 * (b.lower + (std::isfinite(b.upper) ? b.upper : b.lower + 1));
    (b.is_fixed() ? fixed : free) += d[k];
  }
  const double wanted = guess.final_time - t0_ - fixed;
  if (!stated && guess.final_time > t0_ && free > 0.0 && wanted > 0.0)
    for (int k = 0; k < P; ++k)
      if (layout_.end_slot[k] >= 0) d[k] *= wanted / free;
  std::vector<double> ends(P);
  double t = t0_;
  for (int k = 0; k < P; ++k)
    ends[k] = t = stated && layout_.end_slot[k] >= 0 ? guess.phase_end[k] : t + d[k];
  return ends;
}

// Node g's start read from the guess's trajectory (the state interpolated
// in the node's phase, the costate of its nearest sample there) when it has
// costates and samples in that phase; empty otherwise (then it is flown).
std::vector<double> Shooting::node_from(const IndirectGuess& guess, int g,
                                        const std::vector<double>& ends) const {
  const int nx = layout_.nx, k = phase_of(g);
  const bool from_trajectory =
      guess.trajectory && guess.trajectory->has_costates() && guess.trajectory->num_states() == nx;
  if (!from_trajectory) return {};
  const Trajectory& tr = *guess.trajectory;
  const double tk = segment_times(ends, g).first;
  std::size_t best = tr.size();
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (tr.phase(i) == k &&
        (best == tr.size() || std::abs(tr.time(i) - tk) < std::abs(tr.time(best) - tk)))
      best = i;
  if (best == tr.size()) return {};
  std::vector<double> y = tr.state_at(tk);
  const auto l = tr.costate(best);
  y.insert(y.end(), l.begin(), l.end());
  return y;
}

std::vector<double> Shooting::starting_point(const IndirectGuess& guess) {
  const int nx = layout_.nx, G = layout_.shooting_segments();
  std::vector<double> z(layout_.size(), 0.0);
  std::copy(guess.costate.begin(), guess.costate.end(), z.begin());
  std::copy(guess.multipliers.begin(), guess.multipliers.end(), z.begin() + nx);
  std::copy(guess.junction_multipliers.begin(), guess.junction_multipliers.end(),
            z.begin() + layout_.junction_index(0));
  const std::vector<double> ends = guessed_ends(guess);
  for (int k = 0; k < layout_.phases; ++k)
    if (layout_.end_slot[k] >= 0) z[layout_.end_index(k)] = ends[k];
  std::vector<double> y = start_of(z, 0);
  for (int g = 1; g < G; ++g) {
    if (std::vector<double> read = node_from(guess, g, ends); !read.empty()) {
      y = std::move(read);
      std::copy(y.begin(), y.end(), z.begin() + layout_.node_index(g));
      continue;
    }
    const auto [ta, tb] = segment_times(ends, g - 1);
    auto res = integrate_dopri5<double>(rhs(phase_of(g - 1)), ta, tb, std::span<const double>(y),
                                        options_.ode);
    if (g % layout_.segments == 0 && res.ok()) {
      // Across a junction the costates jump by the guessed ν.
      const int k = phase_of(g - 1);
      double unused = 0.0;
      const Eigen::VectorXd jump = costate_jump(
          k, tb, std::span<const double>(res.x).first(nx),
          std::span<const double>(z).subspan(layout_.junction_index(k), layout_.ne), unused, {});
      for (int i = 0; i < nx; ++i) res.x[nx + i] -= jump[i];
    }
    y = std::move(res.x);
    std::copy(y.begin(), y.end(), z.begin() + layout_.node_index(g));
  }
  return z;
}

// Segment g flown from its node, sampled on the even grid of npts over
// [t0, t_f], with the running cost integrated alongside. A phase gets a
// sample at each of its ends (so a junction has two at the same t), the
// grid's samples inside. ok turns false when the integration fails.
void Shooting::fly_segment(std::span<const double> z, int g, const std::vector<double>& ends,
                           int npts, int& next_sample, double& lagrange,
                           std::vector<double>& xfinal, IndirectSolution& sol, bool& ok) {
  const int nx = layout_.nx, k = phase_of(g), s = g % layout_.segments;
  // Sample times are rounded relative to |t| as well as to the duration.
  const double tf = ends.back(),
               eps = 1e-12 * (tf - t0_) + 1e-15 * std::max(std::abs(t0_), std::abs(tf));
  std::vector<double> u(problem_.sizes().controls);
  auto sample_time = [&](int i) { return t0_ + (tf - t0_) * i / (npts - 1); };
  std::vector<double> y = start_of(z, g);
  y.push_back(0.0);
  // Plain variables, not a structured binding: the lambdas below capture them.
  const std::pair<double, double> times = segment_times(ends, g);
  const double ta = times.first, tb = times.second;
  std::vector<double> buf(2 * nx + 1), left(2 * nx + 1), step_end(2 * nx + 1);
  // `yu`: where u* is evaluated (yy itself, except at a phase end: see below).
  auto record = [&](double t, std::span<const double> yy, std::span<const double> yu) {
    const auto x = yy.first(nx), lam = yy.subspan(nx, nx);
    ex_.control(k, t, yu.first(nx), yu.subspan(nx, nx), u);
    sol.trajectory.append(k, t, x, u, lam);
    arc_->track(k, t, x, u);
    const double h = ex_.hamiltonian(k, t, x, lam);
    if (problem_.info().autonomous)
      sol.hamiltonian_drift = std::max(sol.hamiltonian_drift, std::abs(h - h0_));
  };
  if (s == 0) {
    h0_ = ex_.hamiltonian(k, ta, std::span<const double>(y).first(nx),
                          std::span<const double>(y).subspan(nx, nx));
    record(ta, y, y);
    while (next_sample < npts && sample_time(next_sample) <= ta + eps) ++next_sample;
  }
  // At a phase end the transversality conditions often zero the costates
  // u* depends on (the games' velocity costates), leaving u* =
  // atan2(~1e-13, ~1e-13): noise that differed between builds and polluted
  // the feedback law's terminal sites. Take u there as its limit from
  // inside: u* at t − 1e-7 (t_f − t_0).
  const double tl = std::max(ta, tb - 1e-7 * (tf - t0_));
  bool have_left = false;
  auto observer = [&](const DenseStep<double>& st) {
    while (next_sample < npts && sample_time(next_sample) < tb - eps &&
           sample_time(next_sample) <= st.t1() + eps) {
      const double ts = std::clamp(sample_time(next_sample), st.t0, st.t1());
      st.evaluate(ts, buf);
      record(ts, buf, buf);
      ++next_sample;
    }
    // Bounds and path constraints at every step's middle and end too, not
    // only at the samples; a phase's end is its sample's, with the control's
    // limit from inside.
    for (const double te : {st.t0 + 0.5 * st.h, st.t1()}) {
      if (s + 1 == layout_.segments && te >= tb - eps) continue;
      st.evaluate(te, step_end);
      ex_.control(k, te, std::span<const double>(step_end).first(nx),
                  std::span<const double>(step_end).subspan(nx, nx), u);
      arc_->track(k, te, std::span<const double>(step_end).first(nx), u);
    }
    // The step holding tl, or (tl lost to rounding) the last step.
    if ((st.t1() >= tl && st.t0 <= tl) || (!have_left && st.t1() >= tb))
      st.evaluate(std::clamp(tl, st.t0, st.t1()), left), have_left = true;
  };
  auto res =
      integrate_dopri5<double>(rhs(k), ta, tb, std::span<const double>(y), options_.ode, observer);
  if (!res.ok()) {
    ok = false;
    return;
  }
  lagrange += res.x[2 * nx];
  if (s + 1 < layout_.segments) return;
  record(tb, res.x, have_left ? std::span<const double>(left) : std::span<const double>(res.x));
  while (next_sample < npts && sample_time(next_sample) <= tb + eps) ++next_sample;
  if (g + 1 == layout_.shooting_segments()) xfinal.assign(res.x.begin(), res.x.begin() + nx);
}

// The extremal of solution z: trajectory, terminal residual and cost.
void Shooting::fly_extremal(std::span<const double> z, IndirectSolution& sol) {
  const ProblemInfo& info = problem_.info();
  sol.trajectory = Trajectory(info.state_names, info.control_names, true);
  const std::vector<double> ends = phase_ends(z);
  const double tf = ends.back();
  double lagrange = 0.0;
  std::vector<double> xfinal(x0_);
  arc_.emplace(problem_, options_.root.tolerance);
  sol.flown = durations_positive(ends);
  if (sol.flown) {
    int next_sample = 0;
    const int npts = options_.output_points > 0 ? options_.output_points : 201;
    for (int g = 0; g < layout_.shooting_segments() && sol.flown; ++g)
      fly_segment(z, g, ends, npts, next_sample, lagrange, xfinal, sol, sol.flown);
  }
  sol.constraint_violation = arc_->amount();
  sol.violated_constraint = arc_->what();
  sol.terminal_residual.assign(layout_.nq, 0.0);
  problem_.terminal<double>(tf, xfinal, {}, sol.terminal_residual);
  sol.objective = problem_.mayer<double>(tf, xfinal, {}) + lagrange;
}

void check_guess_sizes(const Problem& problem, const IndirectGuess& guess) {
  const auto& sz = problem.sizes();
  const int phases = static_cast<int>(problem.info().phases.size());
  const auto check = [&](std::size_t given, int wanted, const char* what, const char* of) {
    if (given != 0 && static_cast<int>(given) != wanted)
      throw Error("indirect: guess has " + std::to_string(given) + " " + what +
                      ", the problem has " + std::to_string(wanted) + " " + of,
                  "give " + std::to_string(wanted) + " " + what + ", or none (zeros)");
  };
  check(guess.costate.size(), sz.states, "costates", "states");
  check(guess.multipliers.size(), sz.terminal, "multipliers", "terminal constraints");
  check(guess.phase_end.size(), phases, "phase ends", "phases");
  check(guess.junction_multipliers.size(), sz.junction * (phases - 1), "junction multipliers",
        "junction equalities over its junctions");
  double last = problem.info().initial_time;
  for (double t : guess.phase_end) {
    if (!std::isfinite(t) || !(t > last))
      throw Error("indirect: the guessed phase ends must be finite and increase from t0 = " +
                      std::to_string(problem.info().initial_time),
                  "give every phase's end time, in order (the last is t_f)");
    last = t;
  }
}

}  // namespace

IndirectSolution solve_indirect(const Problem& problem, const IndirectGuess& guess,
                                const IndirectOptions& options) {
  options.validate(problem);
  check_guess_sizes(problem, guess);
  const auto start = std::chrono::steady_clock::now();
  const int nx = problem.sizes().states, nq = problem.sizes().terminal;
  Shooting shooting(problem, options);
  const Layout& layout = shooting.layout();
  IndirectSolution sol;
  sol.unknowns = layout.size();
  sol.tolerance = options.root.tolerance;
  sol.segments = options.segments;
  sol.root = solve_nonlinear([&shooting](std::span<const double> z,
                                         std::span<double> r) { return shooting.residual(z, r); },
                             shooting.starting_point(guess), sol.unknowns, options.root);
  const std::span<const double> zs(sol.root.z);
  sol.costate.assign(zs.begin(), zs.begin() + nx);
  sol.multipliers.assign(zs.begin() + nx, zs.begin() + nx + nq);
  sol.junction_multipliers.assign(zs.begin() + layout.junction_index(0),
                                  zs.begin() + layout.junction_index(layout.phases - 1));
  sol.phase_end = shooting.phase_ends(zs);
  sol.final_time = sol.phase_end.back();
  sol.duration_violation = shooting.duration_violation(sol.phase_end);
  shooting.fly_extremal(zs, sol);
  sol.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sol;
}

std::string IndirectSolution::failure() const {
  if (!root.ok()) return root.message;
  if (!flown) return "the extremal could not be flown to t_f after the root was found";
  std::ostringstream o;
  o.precision(3);
  if (duration_violation > 0.0)
    o << "converged, but a phase duration lies " << duration_violation
      << " outside its bounds: shooting treats a free duration as unconstrained, so this "
         "extremal is not the problem's answer (collocation holds the bounds)";
  else if (constraint_violation > 0.0)
    o << "converged, but the extremal breaks its " << violated_constraint << " by "
      << constraint_violation
      << ": shooting does not enforce bounds or path constraints (collocation does)";
  return o.str();
}

IndirectGuess IndirectSolution::as_guess() const {
  return {costate, multipliers, final_time, std::nullopt, phase_end, junction_multipliers};
}

}  // namespace fieldguide
