// The Gauss transcription's starting point: the phase and segment times, the
// states and controls from a guess or the naive start, the parameters; and
// the bound scaling of its variables.
#include <algorithm>
#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/transcribe/naive_start.hpp"
#include "gauss_nlp.hpp"

namespace fieldguide::detail {
namespace {

double mid(const Interval& b, double fallback) {
  if (b.is_bounded()) return 0.5 * (b.lower + b.upper);
  if (std::isfinite(b.lower)) return std::max(b.lower, fallback);
  if (std::isfinite(b.upper)) return std::min(b.upper, fallback);
  return fallback;
}

// Absolute boundary times of every phase: from the guess's phase boundaries,
// or the middle of the duration bounds.
std::vector<double> phase_times(const Problem& problem, const std::optional<Trajectory>& guess) {
  const ProblemInfo& info = problem.info();
  const int K = static_cast<int>(info.phases.size());
  std::vector<double> T(K + 1, info.initial_time);
  if (guess) {
    const std::vector<double> b = guess->phase_boundaries();
    for (int k = 1; k < K; ++k)
      T[k] = k - 1 < static_cast<int>(b.size()) ? b[k - 1]
                                                : guess->final_time() * k / static_cast<double>(K);
    T[K] = guess->final_time();
    for (int k = 1; k <= K; ++k) T[k] = std::max(T[k], T[k - 1]);
  } else {
    for (int k = 0; k < K; ++k) T[k + 1] = T[k] + mid(info.phases[k].duration, 1.0);
  }
  return T;
}

// Absolute boundary times of every segment: the phase times split at the
// mesh's breakpoint fractions.
std::vector<double> segment_times(const Problem& problem, const std::optional<Trajectory>& guess,
                                  const CollocationMesh& mesh) {
  const std::vector<double> T = phase_times(problem, guess);
  const int K = static_cast<int>(T.size()) - 1;
  std::vector<double> TS{T[0]};
  for (int P = 0; P < K; ++P) {
    const PhaseMesh& m = mesh.phases[P];
    for (int s = 1; s <= m.segments(); ++s) TS.push_back(T[P] + (T[P + 1] - T[P]) * m.breaks[s]);
  }
  return TS;
}

// The line a start without a guess runs along (only its controls count
// with a guess or x0 held). `naive` comes back Constant when the line would
// not move.
NaiveLine naive_line(const Problem& problem, const std::optional<Trajectory>& guess,
                     const std::vector<double>& x0, const std::vector<double>& parameters,
                     NaiveStart& naive) {
  const ProblemInfo& info = problem.info();
  const int nu = problem.sizes().controls;
  NaiveLine line{x0, {}};
  for (const PhaseInfo& phase : info.phases) {
    std::vector<double> u(nu, 0.0);
    for (int c = 0; c < nu && c < static_cast<int>(phase.control_bounds.size()); ++c)
      u[c] = mid(phase.control_bounds[c], 0.0);
    line.controls.push_back(u);
  }
  if (guess || naive == NaiveStart::Constant) return line;
  const std::vector<double> T = phase_times(problem, guess);
  line.final_state =
      terminal_state_nearest(problem, x0, T.back(), parameters, info.phases.back().state_bounds);
  if (naive == NaiveStart::Fitted) {
    NaiveLine fitted = fit_line_to_dynamics(problem, x0, T, parameters, line);
    // No step improved on the line: report the start it really was.
    if (fitted.final_state == line.final_state && fitted.controls == line.controls)
      naive = NaiveStart::Interpolated;
    line = std::move(fitted);
  }
  if (line.final_state == x0) naive = NaiveStart::Constant;  // nothing to interpolate towards
  return line;
}

}  // namespace

// The NLP's starting point: times from segment_times, states and controls
// from the guess (or the naive start's states and the middle of the control
// bounds), parameters at the middle of their bounds; clamped into the
// variable bounds. `naive` comes back Constant when the line would not move.
std::vector<double> gauss_starting_point(const GaussNlp& nlp, const Problem& problem,
                                         const std::optional<Trajectory>& guess,
                                         const CollocationMesh& mesh, const std::vector<double>& x0,
                                         const std::vector<double>& parameter_guess,
                                         NaiveStart& naive) {
  const ProblemInfo& info = problem.info();
  const ProblemSizes& sz = problem.sizes();
  const std::vector<double> T = segment_times(problem, guess, mesh);
  std::vector<double> xs(nlp.num_variables(), 0.0);
  for (int b = 0; b <= nlp.phases(); ++b) xs[nlp.time_index(b)] = T[b];
  // The parameters' start: the caller's guess (a swarm's choice, the last
  // mesh's solution), else the middle of their bounds.
  std::vector<double> p_mid(sz.parameters, 0.0);
  for (int l = 0; l < sz.parameters; ++l)
    if (l < static_cast<int>(info.parameter_bounds.size()))
      p_mid[l] = mid(info.parameter_bounds[l], 0.0);
  if (static_cast<int>(parameter_guess.size()) == sz.parameters) p_mid = parameter_guess;
  // Without a guess: x0 held, or a straight line to a final state that meets
  // the terminal constraints, with the middle of the control bounds or with
  // both fitted to the dynamics.
  const NaiveLine line = naive_line(problem, guess, x0, p_mid, naive);
  const std::vector<double>& xf = line.final_state;
  auto naive_state = [&](double t) {
    const double f = T.back() > T.front() ? (t - T.front()) / (T.back() - T.front()) : 0.0;
    std::vector<double> x(x0);
    for (std::size_t r = 0; r < x.size(); ++r) x[r] += f * (xf[r] - x0[r]);
    return x;
  };
  for (int k = 0; k < nlp.phases(); ++k) {
    const int P = nlp.segment_phase(k), N = nlp.nodes(k);
    const Quadrature& q = nlp.quadrature(k);
    for (int j = 0; j <= N + 1; ++j) {
      const double tau = j == 0 ? -1.0 : j == N + 1 ? 1.0 : q.nodes[j - 1];
      // Nudge boundary samples inside the phase so a guess's jump lands right.
      const double eps = 1e-9 * std::max(1.0, std::abs(T[k + 1] - T[k]));
      double t = 0.5 * (T[k + 1] - T[k]) * tau + 0.5 * (T[k + 1] + T[k]);
      if (j == 0) t += eps;
      if (j == N + 1) t -= eps;
      const std::vector<double> xg = guess ? guess->state_at(t) : naive_state(t);
      for (int r = 0; r < sz.states; ++r) xs[nlp.state_index(k, j, r)] = xg[r];
      if (j < 1 || j > N) continue;
      std::vector<double> ug(sz.controls, 0.0);
      ug = guess ? guess->control_at(t) : line.controls[P];
      for (int c = 0; c < sz.controls; ++c) xs[nlp.control_index(k, j, c)] = ug[c];
    }
  }
  for (int r = 0; r < sz.states; ++r) xs[nlp.state_index(0, 0, r)] = x0[r];
  for (int l = 0; l < sz.parameters; ++l) xs[nlp.param_index(l)] = p_mid[l];
  std::vector<double> xl, xu, gl, gu;
  nlp.bounds(xl, xu, gl, gu);
  for (int v = 0; v < nlp.num_variables(); ++v) xs[v] = std::clamp(xs[v], xl[v], xu[v]);
  return xs;
}

// User scaling: 1 / the width of finite variable bounds.
std::vector<double> gauss_bound_scaling(const GaussNlp& nlp) {
  std::vector<double> xl, xu, gl, gu;
  nlp.bounds(xl, xu, gl, gu);
  std::vector<double> scale(nlp.num_variables(), 1.0);
  for (int v = 0; v < nlp.num_variables(); ++v)
    if (std::isfinite(xl[v]) && std::isfinite(xu[v]) && xu[v] > xl[v])
      scale[v] = 1.0 / std::max(1e-8, xu[v] - xl[v]);
  return scale;
}

// The guess with the problem's columns in the problem's order (columns are
// read by position: a guess of another problem, or with its columns in
// another order, is matched by name); throws Error for a guess of the wrong
// shape.
std::optional<Trajectory> guess_in_problem_order(const Problem& problem,
                                                 const std::optional<Trajectory>& guess) {
  if (!guess) return std::nullopt;
  const ProblemInfo& info = problem.info();
  const ProblemSizes& sz = problem.sizes();
  if (guess->num_states() != sz.states || guess->num_controls() != sz.controls)
    throw Error("collocation guess has " + std::to_string(guess->num_states()) + " states and " +
                    std::to_string(guess->num_controls()) + " controls, '" + problem.id() +
                    "' has " + std::to_string(sz.states) + " and " + std::to_string(sz.controls),
                "give a trajectory of this problem (e.g. the CSV of an earlier solve)");
  if (guess->size() < 2) throw Error("collocation guess needs at least two samples");
  if (guess->state_names() != info.state_names || guess->control_names() != info.control_names)
    return match_names(*guess, info.state_names, info.control_names);
  return guess;
}

}  // namespace fieldguide::detail
