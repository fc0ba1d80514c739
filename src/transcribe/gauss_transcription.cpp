// GaussTranscription: the Gauss NLP of one mesh behind a public face, and the
// solution rebuilt from an NLP answer (node trajectory with costates,
// residuals, the solved mesh, polynomials, error estimates).
#include "fieldguide/transcribe/gauss_transcription.hpp"

#include <algorithm>
#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/transcribe/mesh_error.hpp"
#include "gauss_nlp.hpp"

namespace fieldguide {

using detail::gauss_bound_scaling;
using detail::gauss_starting_point;
using detail::GaussNlp;
using detail::guess_in_problem_order;

namespace {

// the defects written D X − h f, so the costate of the optimal control
// problem is the negated multiplier map. Also records the largest path value.
Trajectory node_trajectory(const GaussNlp& nlp, const Problem& problem,
                           const std::vector<double>& x, const std::vector<double>& lam,
                           double& path_max) {
  const ProblemInfo& info = problem.info();
  const ProblemSizes& sz = problem.sizes();
  Trajectory traj(info.state_names, info.control_names, true);
  std::vector<double> w(nlp.node_vars(0, 1).size()), out(nlp.max_node_outputs());
  path_max = -kInf;
  for (int k = 0; k < nlp.phases(); ++k) {
    const Quadrature& q = nlp.quadrature(k);
    const int N = nlp.nodes(k);
    const double t0 = x[nlp.time_index(k)], t1 = x[nlp.time_index(k + 1)];
    const std::vector<double> bw = barycentric_weights(q.nodes);
    std::vector<double> lamF(sz.states);
    for (int r = 0; r < sz.states; ++r) lamF[r] = -lam[nlp.quad_row(k, r)];
    std::vector<std::vector<double>> node_l(sz.states, std::vector<double>(N)),
        U(sz.controls, std::vector<double>(N));
    for (int i = 1; i <= N; ++i) {
      for (int r = 0; r < sz.states; ++r)
        node_l[r][i - 1] = lamF[r] - lam[nlp.defect_row(k, i, r)] / q.weights[i - 1];
      for (int c = 0; c < sz.controls; ++c) U[c][i - 1] = x[nlp.control_index(k, i, c)];
    }
    const std::vector<Interval>& cb = info.phases[nlp.segment_phase(k)].control_bounds;
    for (int j = 0; j <= N + 1; ++j) {
      const double tau = j == 0 ? -1.0 : j == N + 1 ? 1.0 : q.nodes[j - 1];
      // Exact ends so consecutive segments meet without rounding going
      // backwards; an unconverged NLP may leave a segment of negative length:
      // keep the samples in time order so the (failed) solution can be written.
      double t = j == 0 ? t0 : j == N + 1 ? t1 : 0.5 * (t1 - t0) * tau + 0.5 * (t1 + t0);
      if (traj.size() > 0) t = std::max(t, traj.final_time());
      std::vector<double> xv(sz.states), lv = lamF, u(sz.controls);
      for (int r = 0; r < sz.states; ++r) xv[r] = x[nlp.state_index(k, j, r)];
      for (int c = 0; c < sz.controls; ++c) {
        u[c] = lagrange_interpolate(q.nodes, bw, U[c], tau);
        if (c < static_cast<int>(cb.size())) u[c] = std::clamp(u[c], cb[c].lower, cb[c].upper);
      }
      if (j >= 1 && j <= N) {
        for (int r = 0; r < sz.states; ++r) lv[r] = node_l[r][j - 1];
        if (sz.path) {
          nlp.local(x.data(), k, j, w);
          nlp.node_function<double>(k, tau, w, out);
          for (int c = 0; c < sz.path; ++c) path_max = std::max(path_max, out[sz.states + 1 + c]);
        }
      } else if (j == 0) {
        // λ(t_0): the polynomial extrapolation of the node costates, which is
        // what the quadrature estimate implies.
        for (int r = 0; r < sz.states; ++r)
          lv[r] = lagrange_interpolate(q.nodes, bw, node_l[r], -1.0);
      }
      traj.append(nlp.segment_phase(k), t, xv, u, lv);
    }
  }
  return traj;
}

// Per junction: the equalities c, then max(0, c) of the inequalities.
std::vector<double> junction_residuals(const GaussNlp& nlp, const Problem& problem,
                                       const std::vector<double>& x) {
  const ProblemSizes& sz = problem.sizes();
  const int n = sz.junction + sz.junction_inequality;
  std::vector<double> out, c(n);
  for (int j = 0; j < nlp.junctions(); ++j) {
    const std::vector<int> jv = nlp.junction_vars(j);
    std::vector<double> z(jv.size());
    for (std::size_t a = 0; a < jv.size(); ++a) z[a] = x[jv[a]];
    nlp.junction_function<double>(j, z, c);
    // NaN passes through: std::max would call an undefined value met.
    for (int r = 0; r < n; ++r)
      out.push_back(r < sz.junction || std::isnan(c[r]) ? c[r] : std::max(0.0, c[r]));
  }
  return out;
}

std::vector<double> terminal_residuals(const GaussNlp& nlp, const Problem& problem,
                                       const std::vector<double>& x) {
  const ProblemSizes& sz = problem.sizes();
  const std::vector<int> ev = nlp.end_vars();
  std::vector<double> z(ev.size()), e(nlp.end_outputs()), out;
  for (std::size_t a = 0; a < ev.size(); ++a) z[a] = x[ev[a]];
  nlp.end_function<double>(z, e);
  for (int r = 0; r < sz.terminal; ++r) out.push_back(e[1 + r]);
  for (int r = 0; r < sz.terminal_inequality; ++r) {
    const double g = e[1 + sz.terminal + r];
    out.push_back(std::isnan(g) ? g : std::max(0.0, g));  // NaN is not met
  }
  return out;
}

// The mesh as solved: free breaks at the fractions the NLP chose.
CollocationMesh solved_mesh(const GaussNlp& nlp, CollocationMesh mesh,
                            const std::vector<double>& x) {
  int k = 0;
  for (PhaseMesh& m : mesh.phases) {
    const double t0 = x[nlp.time_index(k)], t1 = x[nlp.time_index(k + m.segments())];
    for (int s = 1; s < m.segments(); ++s)
      if (m.free_break[s] && t1 > t0)
        m.breaks[s] = std::clamp((x[nlp.time_index(k + s)] - t0) / (t1 - t0), 0.0, 1.0);
    k += m.segments();
  }
  return mesh;
}

std::vector<std::vector<Interval>> control_bounds_of(const ProblemInfo& info) {
  std::vector<std::vector<Interval>> b;
  for (const PhaseInfo& ph : info.phases) b.push_back(ph.control_bounds);
  return b;
}

// The largest distance of the added rows from their bounds (NaN passes).
double added_violation(GaussNlp& nlp, const std::vector<double>& x) {
  const std::vector<int> rows = nlp.added_rows();
  if (rows.empty()) return 0.0;
  std::vector<double> g(nlp.num_constraints()), xl, xu, gl, gu;
  nlp.constraints(x.data(), g.data());
  nlp.bounds(xl, xu, gl, gu);
  double worst = 0.0;
  for (int r : rows) {
    if (std::isnan(g[r])) return g[r];
    worst = std::max({worst, gl[r] - g[r], g[r] - gu[r]});
  }
  return worst;
}

// Everything the solution reports, read from the NLP's answer x: objective,
// phase ends, parameters, node trajectory with costates, residuals, the
// solved mesh, its polynomials and error estimates.
void read_solution(GaussNlp& nlp, const Problem& problem, const CollocationMesh& mesh,
                   CollocationSolution& sol) {
  const std::vector<double>& x = sol.nlp.x;
  nlp.objective(x.data(), sol.objective);
  sol.added_cost = nlp.added_cost(x.data());
  const TranscriptionAdditions& add = nlp.additions();
  sol.added_terms = static_cast<int>(add.node_constraints.size() + add.endpoint_constraints.size() +
                                     add.endpoint_costs.size());
  for (int k = 0; k < nlp.phases(); ++k)
    if (nlp.last_of_phase(k)) sol.phase_end.push_back(x[nlp.time_index(k + 1)]);
  for (int l = 0; l < problem.sizes().parameters; ++l)
    sol.parameters.push_back(x[nlp.param_index(l)]);
  sol.trajectory = node_trajectory(nlp, problem, x, sol.nlp.lambda, sol.path_max);
  sol.terminal_residual = terminal_residuals(nlp, problem, x);
  sol.junction_residual = junction_residuals(nlp, problem, x);
  sol.added_constraint_violation = added_violation(nlp, x);
  sol.mesh = solved_mesh(nlp, mesh, x);
  sol.polynomial =
      CollocationPolynomial(sol.trajectory, sol.mesh, control_bounds_of(problem.info()));
  sol.segment_errors =
      estimate_segment_errors(problem, sol.polynomial, sol.parameters, nlp.additions());
  sol.mesh_error = 0.0;
  for (double e : sol.segment_errors) sol.mesh_error = std::max(sol.mesh_error, e);
}

}  // namespace

struct GaussTranscription::Impl {
  Problem problem;
  CollocationMesh mesh;
  TranscriptionAdditions additions;
  std::vector<double> x0;
  std::unique_ptr<GaussNlp> nlp;  // refers to `problem`: Impl never moves
};

namespace {

// What one NLP cannot state: a problem without states, and a game (the
// transcription minimizes one cost over all controls: for a game that is
// both players minimizing, a different problem from its saddle point).
void require_collocatable(const Problem& problem) {
  if (problem.is_static())
    throw Error("collocation: '" + problem.id() + "' has no states",
                "static problems are solved by the swarm alone");
  if (problem.info().is_game())
    throw Error("collocation: '" + problem.id() +
                    "' is a game, and collocation would make "
                    "both players minimize its cost instead of finding its saddle point",
                "solve it by indirect shooting (solve_indirect), by collocation of its "
                "semi-direct form (solve_semi_direct, semi_direct.hpp), or from its bounds by the "
                "max-min swarm (solve_game_by_swarm, game_swarm.hpp); a best_response_problem "
                "is an ordinary problem");
}

}  // namespace

GaussTranscription::GaussTranscription(Problem problem, CollocationMesh mesh,
                                       TranscriptionAdditions additions,
                                       std::vector<double> initial_state)
    : impl_(std::make_unique<Impl>(Impl{std::move(problem), std::move(mesh), std::move(additions),
                                        std::move(initial_state), nullptr})) {
  const Problem& p = impl_->problem;
  require_collocatable(p);
  impl_->mesh.validate(static_cast<int>(p.info().phases.size()));
  if (impl_->x0.empty()) impl_->x0 = p.info().initial_state;
  if (static_cast<int>(impl_->x0.size()) != p.sizes().states)
    throw Error("collocation: initial state has " + std::to_string(impl_->x0.size()) +
                " values, the problem has " + std::to_string(p.sizes().states) + " states");
  impl_->additions.validate(p);
  rebuild();
}

GaussTranscription::~GaussTranscription() = default;
GaussTranscription::GaussTranscription(GaussTranscription&&) noexcept = default;
GaussTranscription& GaussTranscription::operator=(GaussTranscription&&) noexcept = default;

// Rows and patterns depend on every term, so a new term builds the NLP
// again; the start carries over when the variables did not change.
void GaussTranscription::rebuild() {
  std::vector<double> start;
  if (impl_->nlp) start = impl_->nlp->starting_point();
  impl_->nlp = std::make_unique<GaussNlp>(impl_->problem, impl_->mesh, impl_->x0, impl_->additions);
  impl_->nlp->set_variable_scaling(gauss_bound_scaling(*impl_->nlp));
  if (static_cast<int>(start.size()) == impl_->nlp->num_variables())
    impl_->nlp->set_start(std::move(start));
}

const Problem& GaussTranscription::problem() const {
  return impl_->problem;
}
const CollocationMesh& GaussTranscription::mesh() const {
  return impl_->mesh;
}

// A refused term leaves the transcription as it was.
void GaussTranscription::replace_additions(TranscriptionAdditions additions) {
  additions.validate(impl_->problem);
  impl_->additions = std::move(additions);
  rebuild();
}
void GaussTranscription::add(NodeConstraint constraint) {
  TranscriptionAdditions more = impl_->additions;
  more.node_constraints.push_back(std::move(constraint));
  replace_additions(std::move(more));
}
void GaussTranscription::add(EndpointConstraint constraint) {
  TranscriptionAdditions more = impl_->additions;
  more.endpoint_constraints.push_back(std::move(constraint));
  replace_additions(std::move(more));
}
void GaussTranscription::add(EndpointCost cost) {
  TranscriptionAdditions more = impl_->additions;
  more.endpoint_costs.push_back(std::move(cost));
  replace_additions(std::move(more));
}

int GaussTranscription::segments() const {
  return impl_->nlp->phases();
}
int GaussTranscription::nodes(int segment) const {
  return impl_->nlp->nodes(segment);
}
int GaussTranscription::segment_phase(int segment) const {
  return impl_->nlp->segment_phase(segment);
}
int GaussTranscription::state_variable(int segment, int point, int state) const {
  return impl_->nlp->state_index(segment, point, state);
}
int GaussTranscription::control_variable(int segment, int node, int control) const {
  return impl_->nlp->control_index(segment, node, control);
}
int GaussTranscription::time_variable(int boundary) const {
  return impl_->nlp->time_index(boundary);
}
int GaussTranscription::parameter_variable(int parameter) const {
  return impl_->nlp->param_index(parameter);
}

std::optional<NaiveStart> GaussTranscription::set_start_from(
    const std::optional<Trajectory>& guess, const std::vector<double>& parameter_guess,
    NaiveStart naive) {
  const std::optional<Trajectory> named = guess_in_problem_order(impl_->problem, guess);
  impl_->nlp->set_start(gauss_starting_point(*impl_->nlp, impl_->problem, named, impl_->mesh,
                                             impl_->x0, parameter_guess, naive));
  if (guess) return std::nullopt;
  return naive;
}

void GaussTranscription::set_start(std::vector<double> x) {
  if (static_cast<int>(x.size()) != num_variables())
    throw Error("collocation: a start of " + std::to_string(x.size()) + " values for " +
                std::to_string(num_variables()) + " variables");
  impl_->nlp->set_start(std::move(x));
}

CollocationSolution GaussTranscription::reconstruct(const NlpSummary& summary) {
  CollocationSolution sol;
  sol.nlp = summary;
  if (sol.nlp.x.empty()) sol.nlp.x = impl_->nlp->starting_point();
  if (sol.nlp.x.empty()) sol.nlp.x.assign(num_variables(), 0.0);
  if (sol.nlp.lambda.empty()) sol.nlp.lambda.assign(num_constraints(), 0.0);
  read_solution(*impl_->nlp, impl_->problem, impl_->mesh, sol);
  sol.mesh_history.push_back({sol.mesh.segments(), sol.mesh.total_nodes(), sol.mesh_error,
                              sol.nlp.iterations, sol.nlp.status, 0.0});
  return sol;
}

int GaussTranscription::num_variables() const {
  return impl_->nlp->num_variables();
}
int GaussTranscription::num_constraints() const {
  return impl_->nlp->num_constraints();
}
void GaussTranscription::bounds(std::vector<double>& x_l, std::vector<double>& x_u,
                                std::vector<double>& g_l, std::vector<double>& g_u) const {
  impl_->nlp->bounds(x_l, x_u, g_l, g_u);
}
std::vector<double> GaussTranscription::starting_point() const {
  return impl_->nlp->starting_point();
}
std::vector<double> GaussTranscription::variable_scaling() const {
  return impl_->nlp->variable_scaling();
}
std::vector<double> GaussTranscription::automatic_row_scaling() const {
  return impl_->nlp->automatic_row_scaling();
}
bool GaussTranscription::objective(const double* x, double& f) {
  return impl_->nlp->objective(x, f);
}
bool GaussTranscription::gradient(const double* x, double* grad) {
  return impl_->nlp->gradient(x, grad);
}
bool GaussTranscription::constraints(const double* x, double* g) {
  return impl_->nlp->constraints(x, g);
}
void GaussTranscription::jacobian_pattern(std::vector<int>& rows, std::vector<int>& cols) const {
  impl_->nlp->jacobian_pattern(rows, cols);
}
bool GaussTranscription::jacobian(const double* x, double* values) {
  return impl_->nlp->jacobian(x, values);
}
void GaussTranscription::hessian_pattern(std::vector<int>& rows, std::vector<int>& cols) const {
  impl_->nlp->hessian_pattern(rows, cols);
}
bool GaussTranscription::hessian(const double* x, double sigma, const double* lambda,
                                 double* values) {
  return impl_->nlp->hessian(x, sigma, lambda, values);
}

}  // namespace fieldguide
