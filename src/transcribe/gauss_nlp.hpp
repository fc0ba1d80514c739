// The NLP of the Gauss transcription (internal: the public face is
// GaussTranscription in fieldguide/transcribe/gauss_transcription.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/numerics/derivatives.hpp"
#include "fieldguide/numerics/legendre.hpp"
#include "fieldguide/optimize/nlp.hpp"
#include "fieldguide/transcribe/collocation_mesh.hpp"
#include "fieldguide/transcribe/naive_start.hpp"
#include "fieldguide/transcribe/transcription_terms.hpp"

namespace fieldguide::detail {

// The NLP of the Gauss transcription. Variable layout:
//   [state points | controls | phase boundary times T_0..T_K | parameters]
// with state points per phase k at τ = −1 and the N_k LG nodes, the end of
// phase k being the first point of phase k + 1 (the last one is X_F).
class GaussNlp final : public SparseNlp {
 public:
  // One LG interval per mesh segment, in time order; segments of a phase are
  // consecutive. An interior break is either a fixed fraction of its phase or
  // free (a switching time the NLP places; only ordered against its neighbours).
  // `additions` are held at every node of their phases and at the end point
  // besides the problem's own constraints (validated by the caller).
  GaussNlp(const Problem& problem, const CollocationMesh& mesh, std::vector<double> x0,
           TranscriptionAdditions additions = {})
      : pb_(problem), x0_(std::move(x0)), add_(std::move(additions)) {
    const ProblemSizes& s = pb_.sizes();
    nx_ = s.states, nu_ = s.controls, np_ = s.parameters, nc_ = s.path;
    std::vector<int> nodes;
    for (std::size_t P = 0; P < mesh.phases.size(); ++P) {
      const PhaseMesh& m = mesh.phases[P];
      const int first = static_cast<int>(nodes.size());
      for (int k = 0; k < m.segments(); ++k) {
        nodes.push_back(m.nodes[k]);
        seg_phase_.push_back(static_cast<int>(P));
        seg_first_.push_back(first);
        seg_last_.push_back(first + m.segments() - 1);
        end_fraction_.push_back(m.breaks[k + 1]);
        end_free_.push_back(m.free_break[k + 1]);
        start_free_.push_back(m.free_break[k]);
      }
    }
    K_ = static_cast<int>(nodes.size());
    assign_node_additions();
    int point = 0, control = 0;
    for (int k = 0; k < K_; ++k) {
      Phase ph;
      ph.N = nodes[k];
      ph.q = legendre_gauss(ph.N);
      ph.D = gauss_differentiation_matrix(ph.N);
      ph.point0 = point;
      ph.control0 = control;
      point += ph.N + 1;
      control += ph.N;
      phases_.push_back(std::move(ph));
    }
    points_ = point + 1;
    controls_ = control;
    time0_ = points_ * nx_ + controls_ * nu_;
    param0_ = time0_ + K_ + 1;
    n_ = param0_ + np_;
    nl_ = nx_ + nu_ + 2 + np_;
    build_constraints();
    build_patterns();
  }

  int num_variables() const override { return n_; }
  int num_constraints() const override { return m_; }

  // ---- layout helpers
  int state_index(int k, int j, int r) const {  // j = 0..N_k, j = N_k + 1 is the phase end
    return (phases_[k].point0 + j) * nx_ + r;
  }
  int control_index(int k, int i, int c) const {  // i = 1..N_k
    return points_ * nx_ + (phases_[k].control0 + i - 1) * nu_ + c;
  }
  int time_index(int b) const { return time0_ + b; }
  int param_index(int l) const { return param0_ + l; }
  std::vector<int> node_vars(int k, int i) const {
    std::vector<int> v;
    for (int r = 0; r < nx_; ++r) v.push_back(state_index(k, i, r));
    for (int c = 0; c < nu_; ++c) v.push_back(control_index(k, i, c));
    v.push_back(time_index(k));
    v.push_back(time_index(k + 1));
    for (int l = 0; l < np_; ++l) v.push_back(param_index(l));
    return v;
  }
  std::vector<int> end_vars() const {
    std::vector<int> v{time_index(K_)};
    for (int r = 0; r < nx_; ++r) v.push_back(state_index(K_ - 1, phases_[K_ - 1].N + 1, r));
    for (int l = 0; l < np_; ++l) v.push_back(param_index(l));
    return v;
  }
  // [T, X, p] at the end of phase `phase` (its last segment's end point).
  std::vector<int> junction_vars(int phase) const {
    const int k = junction_segment_[phase];
    std::vector<int> v{time_index(k + 1)};
    for (int r = 0; r < nx_; ++r) v.push_back(state_index(k, phases_[k].N + 1, r));
    for (int l = 0; l < np_; ++l) v.push_back(param_index(l));
    return v;
  }
  int junctions() const { return static_cast<int>(junction_segment_.size()); }
  int junction_row(int phase, int r) const { return junction0_ + phase * nj_ + r; }
  const Problem& problem() const { return pb_; }
  const TranscriptionAdditions& additions() const { return add_; }
  int phases() const { return K_; }
  int segment_phase(int k) const { return seg_phase_[k]; }
  bool last_of_phase(int k) const { return seg_last_[k] == k; }
  // Segment k needs a row keeping its length non-negative besides its link
  // row: it starts at a free break but does not end at one.
  bool needs_order_row(int k) const { return start_free_[k] && !end_free_[k]; }
  int nodes(int k) const { return phases_[k].N; }
  const Quadrature& quadrature(int k) const { return phases_[k].q; }
  int defect_row(int k, int i, int r) const { return phases_[k].defect0 + (i - 1) * nx_ + r; }
  int quad_row(int k, int r) const { return phases_[k].quad0 + r; }
  // Row c of node i's path block: the problem's C (c < n_c), then the added
  // node constraints of the segment's phase.
  int path_row(int k, int i, int c) const { return phases_[k].path0 + (i - 1) * node_rows(k) + c; }
  int node_rows(int k) const { return nc_ + added_outputs_[k]; }
  int node_outputs(int k) const { return nx_ + 1 + node_rows(k); }
  int terminal_row(int r) const { return terminal0_ + r; }

  // ---- bounds and start
  void bounds(std::vector<double>& xl, std::vector<double>& xu, std::vector<double>& gl,
              std::vector<double>& gu) const override {
    const ProblemInfo& info = pb_.info();
    xl.assign(n_, -kInf);
    xu.assign(n_, kInf);
    for (int k = 0; k < K_; ++k) {
      const PhaseInfo& pi = info.phases[seg_phase_[k]];
      for (int j = 0; j <= phases_[k].N + 1; ++j)
        for (int r = 0; r < nx_ && r < static_cast<int>(pi.state_bounds.size()); ++r) {
          const int v = state_index(k, j, r);
          xl[v] = std::max(xl[v], pi.state_bounds[r].lower);
          xu[v] = std::min(xu[v], pi.state_bounds[r].upper);
        }
      for (int i = 1; i <= phases_[k].N; ++i)
        for (int c = 0; c < nu_ && c < static_cast<int>(pi.control_bounds.size()); ++c) {
          xl[control_index(k, i, c)] = pi.control_bounds[c].lower;
          xu[control_index(k, i, c)] = pi.control_bounds[c].upper;
        }
    }
    for (int r = 0; r < nx_; ++r) xl[state_index(0, 0, r)] = xu[state_index(0, 0, r)] = x0_[r];
    double lo = info.initial_time, hi = info.initial_time;
    xl[time_index(0)] = xu[time_index(0)] = info.initial_time;
    for (int k = 0; k < K_; ++k) {
      if (!last_of_phase(k)) continue;
      const Interval& d = info.phases[seg_phase_[k]].duration;
      // Interior segment boundaries lie between the phase's earliest start
      // and latest end.
      for (int s2 = seg_first_[k]; s2 < k; ++s2) {
        xl[time_index(s2 + 1)] = lo;
        xu[time_index(s2 + 1)] = hi + d.upper;
      }
      lo += d.lower;
      hi += d.upper;
      xl[time_index(k + 1)] = lo;
      xu[time_index(k + 1)] = hi;
    }
    // parameter_bounds may be empty (unbounded parameters).
    for (int l = 0; l < np_ && l < static_cast<int>(info.parameter_bounds.size()); ++l) {
      xl[param_index(l)] = info.parameter_bounds[l].lower;
      xu[param_index(l)] = info.parameter_bounds[l].upper;
    }
    gl.assign(m_, 0.0);
    gu.assign(m_, 0.0);
    for (int k = 0; k < K_; ++k) {
      for (int i = 1; i <= phases_[k].N; ++i)
        for (int c = 0; c < nc_; ++c) gl[path_row(k, i, c)] = -kInf;
      for (int i = 1; i <= phases_[k].N; ++i) {
        int c = nc_;
        for (int a : added_[k]) {
          const NodeConstraint& nc = add_.node_constraints[a];
          for (int r = 0; r < nc.function.outputs(); ++r, ++c) {
            gl[path_row(k, i, c)] = nc.lower[r];
            gu[path_row(k, i, c)] = nc.upper[r];
          }
        }
      }
      if (last_of_phase(k)) {
        gl[duration0_ + k] = info.phases[seg_phase_[k]].duration.lower;
        gu[duration0_ + k] = info.phases[seg_phase_[k]].duration.upper;
      } else if (end_free_[k]) {
        gu[duration0_ + k] = kInf;  // T_k+1 − T_k ≥ 0
      }
    }
    for (std::size_t j = 0; j < order_segments_.size(); ++j) gu[order0_ + j] = kInf;
    for (int r = 0; r < pb_.sizes().terminal_inequality; ++r)
      gl[terminal_row(pb_.sizes().terminal + r)] = -kInf;
    int row = terminal_row(pb_.sizes().terminal + pb_.sizes().terminal_inequality);
    for (const EndpointConstraint& e : add_.endpoint_constraints)
      for (int r = 0; r < e.function.outputs(); ++r, ++row) {
        gl[row] = e.lower[r];
        gu[row] = e.upper[r];
      }
    for (int j = 0; j < junctions(); ++j)
      for (int r = pb_.sizes().junction; r < nj_; ++r) gl[junction_row(j, r)] = -kInf;
  }
  std::vector<double> starting_point() const override { return start_; }
  void set_start(std::vector<double> x) { start_ = std::move(x); }
  std::vector<double> variable_scaling() const override { return xscale_; }
  void set_variable_scaling(std::vector<double> s) { xscale_ = std::move(s); }
  std::vector<double> automatic_row_scaling() const override { return defect_scaling(); }
  // Each defect and quadrature row in its state's units, scaled like that
  // state (its interior nodes' scale): the scaled defects are then those of
  // the problem written in units of the state bounds, whatever N. Other rows
  // are left to the solver (0).
  std::vector<double> defect_scaling() const {
    std::vector<double> s(m_, 0.0);
    if (static_cast<int>(xscale_.size()) != n_) return s;
    for (int k = 0; k < K_; ++k)
      for (int r = 0; r < nx_; ++r) {
        const double sr = xscale_[state_index(k, 1, r)];
        s[quad_row(k, r)] = sr;
        for (int i = 1; i <= phases_[k].N; ++i) s[defect_row(k, i, r)] = sr;
      }
    return s;
  }

  // ---- local functions
  // Node function of the local variables w = [x, u, T_k, T_k+1, p]:
  // out = [h f (n_x), h L (1), C (n_c)], h = (T_k+1 − T_k)/2.
  template <typename S>
  void node_function(int k, double tau, std::span<const S> w, std::span<S> out) const {
    const S t0 = w[nx_ + nu_], t1 = w[nx_ + nu_ + 1];
    const S h = (t1 - t0) * 0.5;
    S z[kMaxArgs];
    z[0] = h * tau + (t1 + t0) * 0.5;
    for (int a = 0; a < nx_ + nu_; ++a) z[1 + a] = w[a];
    for (int l = 0; l < np_; ++l) z[1 + nx_ + nu_ + l] = w[nx_ + nu_ + 2 + l];
    const std::span<const S> zs(z, 1 + nx_ + nu_ + np_);
    pb_.evaluate<S>(NodeFunction::Dynamics, seg_phase_[k], zs, out.subspan(0, nx_));
    for (int r = 0; r < nx_; ++r) out[r] = out[r] * h;
    S L[1] = {S(0.0)};
    if (pb_.has_lagrange())
      pb_.evaluate<S>(NodeFunction::Lagrange, seg_phase_[k], zs, std::span<S>(L, 1));
    out[nx_] = L[0] * h;
    if (nc_) pb_.evaluate<S>(NodeFunction::Path, seg_phase_[k], zs, out.subspan(nx_ + 1, nc_));
    int c = nx_ + 1 + nc_;
    for (int a : added_[k]) {
      const GenericFunction& f = add_.node_constraints[a].function;
      f(zs, out.subspan(c, f.outputs()));
      c += f.outputs();
    }
  }
  // End-point function of [T_K, X_F, p]: [Mayer, Ψ, g].
  template <typename S>
  void end_function(std::span<const S> z, std::span<S> out) const {
    const ProblemSizes& s = pb_.sizes();
    S M[1] = {S(0.0)};
    if (pb_.has_mayer()) pb_.evaluate<S>(EndpointFunction::Mayer, z, std::span<S>(M, 1));
    out[0] = M[0];
    if (s.terminal) pb_.evaluate<S>(EndpointFunction::Terminal, z, out.subspan(1, s.terminal));
    if (s.terminal_inequality)
      pb_.evaluate<S>(EndpointFunction::TerminalInequality, z,
                      out.subspan(1 + s.terminal, s.terminal_inequality));
    for (const EndpointCost& e : add_.endpoint_costs) {
      S A[1] = {S(0.0)};
      e.function(z, std::span<S>(A, 1));
      out[0] = out[0] + A[0];
    }
    int row = 1 + s.terminal + s.terminal_inequality;
    for (const EndpointConstraint& e : add_.endpoint_constraints) {
      e.function(z, out.subspan(row, e.function.outputs()));
      row += e.function.outputs();
    }
  }

  template <typename S>
  void junction_function(int phase, std::span<const S> z, std::span<S> out) const {
    pb_.evaluate_junction<S>(phase, z, out);
  }

  // ---- evaluation
  bool objective(const double* x, double& f) override {
    f = 0.0;
    std::vector<double> w(nl_), out(max_node_outputs());
    if (pb_.has_lagrange())
      for (int k = 0; k < K_; ++k)
        for (int i = 1; i <= phases_[k].N; ++i) {
          local(x, k, i, w);
          node_function<double>(k, phases_[k].q.nodes[i - 1], w, out);
          f += phases_[k].q.weights[i - 1] * out[nx_];
        }
    std::vector<double> z = gather(x, end_vars()), e(end_outputs());
    end_function<double>(z, e);
    f += e[0];
    return std::isfinite(f);
  }
  bool gradient(const double* x, double* g) override {
    std::fill(g, g + n_, 0.0);
    std::vector<double> w(nl_);
    if (pb_.has_lagrange())
      for (int k = 0; k < K_; ++k)
        for (int i = 1; i <= phases_[k].N; ++i) {
          local(x, k, i, w);
          const Eigen::MatrixXd J = node_jac(k, i, w);
          const std::vector<int> v = node_vars(k, i);
          for (int a = 0; a < nl_; ++a) g[v[a]] += phases_[k].q.weights[i - 1] * J(nx_, a);
        }
    const std::vector<int> ev = end_vars();
    const Eigen::MatrixXd J = end_jac(gather(x, ev));
    for (std::size_t a = 0; a < ev.size(); ++a) g[ev[a]] += J(0, a);
    return true;
  }
  bool constraints(const double* x, double* g) override {
    std::fill(g, g + m_, 0.0);
    std::vector<double> w(nl_), out(max_node_outputs());
    for (int k = 0; k < K_; ++k) {
      const Phase& ph = phases_[k];
      for (int r = 0; r < nx_; ++r)
        g[quad_row(k, r)] = x[state_index(k, ph.N + 1, r)] - x[state_index(k, 0, r)];
      for (int i = 1; i <= ph.N; ++i) {
        local(x, k, i, w);
        node_function<double>(k, ph.q.nodes[i - 1], w, out);
        for (int r = 0; r < nx_; ++r) {
          double dx = 0.0;
          for (int j = 0; j <= ph.N; ++j) dx += ph.D(i - 1, j) * x[state_index(k, j, r)];
          g[defect_row(k, i, r)] = dx - out[r];
          g[quad_row(k, r)] -= ph.q.weights[i - 1] * out[r];
        }
        for (int c = 0; c < node_rows(k); ++c) g[path_row(k, i, c)] = out[nx_ + 1 + c];
      }
      g[duration0_ + k] = link_value(x, k);
    }
    for (std::size_t j = 0; j < order_segments_.size(); ++j) {
      const int k = order_segments_[j];
      g[order0_ + j] = x[time_index(k + 1)] - x[time_index(k)];
    }
    std::vector<double> z = gather(x, end_vars()), e(end_outputs());
    end_function<double>(z, e);
    for (int r = 0; r + 1 < end_outputs(); ++r) g[terminal_row(r)] = e[1 + r];
    std::vector<double> c(nj_);
    for (int j = 0; j < junctions(); ++j) {
      const std::vector<double> zj = gather(x, junction_vars(j));
      junction_function<double>(j, zj, c);
      for (int r = 0; r < nj_; ++r) g[junction_row(j, r)] = c[r];
    }
    return true;
  }
  void jacobian_pattern(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = jrows_;
    cols = jcols_;
  }
  bool jacobian(const double* x, double* v) override {
    std::fill(v, v + jrows_.size(), 0.0);
    for (const auto& [pos, value] : jconst_) v[pos] += value;
    std::vector<double> w(nl_);
    for (int k = 0; k < K_; ++k)
      for (int i = 1; i <= phases_[k].N; ++i) {
        local(x, k, i, w);
        const Eigen::MatrixXd J = node_jac(k, i, w);
        const NodePositions& P = node_pos_[k][i - 1];
        const double wq = phases_[k].q.weights[i - 1];
        for (int r = 0; r < nx_; ++r)
          for (int a = 0; a < nl_; ++a) {
            v[P.defect[r * nl_ + a]] -= J(r, a);
            v[P.quad[r * nl_ + a]] -= wq * J(r, a);
          }
        for (int c = 0; c < node_rows(k); ++c)
          for (int a = 0; a < nl_; ++a) v[P.path[c * nl_ + a]] += J(nx_ + 1 + c, a);
      }
    const std::vector<int> ev = end_vars();
    const Eigen::MatrixXd J = end_jac(gather(x, ev));
    for (int r = 0; r + 1 < end_outputs(); ++r)
      for (std::size_t a = 0; a < ev.size(); ++a) v[end_pos_[r * ev.size() + a]] += J(1 + r, a);
    for (int j = 0; j < junctions(); ++j) {
      const std::vector<int> jv = junction_vars(j);
      const Eigen::MatrixXd Jj = fieldguide::jacobian(
          [&]<typename S>(std::span<const S> zz, std::span<S> out) {
            junction_function<S>(j, zz, out);
          },
          std::span<const double>(gather(x, jv)), nj_);
      for (int r = 0; r < nj_; ++r)
        for (std::size_t a = 0; a < jv.size(); ++a)
          v[junction_pos_[j][r * jv.size() + a]] += Jj(r, a);
    }
    return true;
  }
  void hessian_pattern(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = hrows_;
    cols = hcols_;
  }
  bool hessian(const double* x, double sigma, const double* lambda, double* v) override {
    std::fill(v, v + hrows_.size(), 0.0);
    std::vector<double> w(nl_), all_weights(max_node_outputs());
    for (int k = 0; k < K_; ++k)
      for (int i = 1; i <= phases_[k].N; ++i) {
        // This segment's outputs only (its phase's added rows).
        const std::span<double> weights(all_weights.data(), node_outputs(k));
        const double wq = phases_[k].q.weights[i - 1];
        for (int r = 0; r < nx_; ++r)
          weights[r] = -lambda[defect_row(k, i, r)] - wq * lambda[quad_row(k, r)];
        weights[nx_] = sigma * wq;
        for (int c = 0; c < node_rows(k); ++c) weights[nx_ + 1 + c] = lambda[path_row(k, i, c)];
        local(x, k, i, w);
        const double tau = phases_[k].q.nodes[i - 1];
        const Eigen::MatrixXd H = fieldguide::hessian(
            [&]<typename S>(std::span<const S> ww, std::span<S> out) {
              node_function<S>(k, tau, ww, out);
            },
            std::span<const double>(w), std::span<const double>(weights));
        const std::vector<int>& P = node_hpos_[k][i - 1];
        for (int a = 0; a < nl_; ++a)
          for (int b = 0; b <= a; ++b) v[P[a * nl_ + b]] += H(a, b);
      }
    const std::vector<int> ev = end_vars();
    std::vector<double> ew(end_outputs());
    ew[0] = sigma;
    for (int r = 0; r + 1 < end_outputs(); ++r) ew[1 + r] = lambda[terminal_row(r)];
    const Eigen::MatrixXd H = fieldguide::hessian(
        [&]<typename S>(std::span<const S> zz, std::span<S> out) { end_function<S>(zz, out); },
        std::span<const double>(gather(x, ev)), ew);
    const int ne = static_cast<int>(ev.size());
    for (int a = 0; a < ne; ++a)
      for (int b = 0; b <= a; ++b) v[end_hpos_[a * ne + b]] += H(a, b);
    for (int j = 0; j < junctions(); ++j) {
      const std::vector<int> jv = junction_vars(j);
      std::vector<double> jw(nj_);
      for (int r = 0; r < nj_; ++r) jw[r] = lambda[junction_row(j, r)];
      const Eigen::MatrixXd Hj = fieldguide::hessian(
          [&]<typename S>(std::span<const S> zz, std::span<S> out) {
            junction_function<S>(j, zz, out);
          },
          std::span<const double>(gather(x, jv)), jw);
      for (int a = 0; a < ne; ++a)
        for (int b = 0; b <= a; ++b) v[junction_hpos_[j][a * ne + b]] += Hj(a, b);
    }
    return true;
  }

  // Gauss-node polynomial of the controls of phase k extrapolated to τ.
  void local(const double* x, int k, int i, std::vector<double>& w) const {
    int a = 0;
    for (int r = 0; r < nx_; ++r) w[a++] = x[state_index(k, i, r)];
    for (int c = 0; c < nu_; ++c) w[a++] = x[control_index(k, i, c)];
    w[a++] = x[time_index(k)];
    w[a++] = x[time_index(k + 1)];
    for (int l = 0; l < np_; ++l) w[a++] = x[param_index(l)];
  }
  // [J's end part, Ψ, g, the added endpoint constraints].
  int end_outputs() const {
    int added = 0;
    for (const EndpointConstraint& e : add_.endpoint_constraints) added += e.function.outputs();
    return 1 + pb_.sizes().terminal + pb_.sizes().terminal_inequality + added;
  }
  int max_node_outputs() const {
    return nx_ + 1 + nc_ + *std::max_element(added_outputs_.begin(), added_outputs_.end());
  }
  // The rows of the added node and endpoint constraints, for reporting
  // how far the answer is from their bounds.
  std::vector<int> added_rows() const {
    std::vector<int> rows;
    for (int k = 0; k < K_; ++k)
      for (int i = 1; i <= phases_[k].N; ++i)
        for (int c = nc_; c < node_rows(k); ++c) rows.push_back(path_row(k, i, c));
    const ProblemSizes& s = pb_.sizes();
    for (int r = s.terminal + s.terminal_inequality; r + 1 < end_outputs(); ++r)
      rows.push_back(terminal_row(r));
    return rows;
  }
  // The added endpoint costs at the end point [t_f, x_f, p] of x.
  double added_cost(const double* x) const {
    const std::vector<double> z = gather(x, end_vars());
    double sum = 0.0;
    for (const EndpointCost& e : add_.endpoint_costs) {
      double a = 0.0;
      e.function(std::span<const double>(z), std::span<double>(&a, 1));
      sum += a;
    }
    return sum;
  }
  // The link row of segment k, linear in the boundary times: the last segment
  // of a phase carries the phase's duration; a fixed break sits at its
  // fraction φ of the phase, T_k+1 = (1 − φ) T_first + φ T_end; a free break
  // only follows the segment's start.
  std::vector<std::pair<int, double>> link_terms(int k) const {
    const int first = time_index(seg_first_[k]), end = time_index(seg_last_[k] + 1);
    if (last_of_phase(k)) return {{end, 1.0}, {first, -1.0}};
    if (end_free_[k]) return {{time_index(k + 1), 1.0}, {time_index(k), -1.0}};
    const double phi = end_fraction_[k];
    return {{time_index(k + 1), 1.0}, {first, -(1.0 - phi)}, {end, -phi}};
  }
  double link_value(const double* x, int k) const {
    double v = 0.0;
    for (const auto& [var, c] : link_terms(k)) v += c * x[var];
    return v;
  }
  static constexpr int kMaxArgs = 64;

 private:
  struct Phase {
    int N = 0;
    Quadrature q;
    Eigen::MatrixXd D;
    int point0 = 0, control0 = 0;
    int defect0 = 0, quad0 = 0, path0 = 0;
  };
  struct NodePositions {
    std::vector<int> defect, quad, path;  // [row r][local a] → value position
  };

  static std::vector<double> gather(const double* x, const std::vector<int>& idx) {
    std::vector<double> z(idx.size());
    for (std::size_t a = 0; a < idx.size(); ++a) z[a] = x[idx[a]];
    return z;
  }
  Eigen::MatrixXd node_jac(int k, int i, const std::vector<double>& w) const {
    const double tau = phases_[k].q.nodes[i - 1];
    return fieldguide::jacobian(
        [&]<typename S>(std::span<const S> ww, std::span<S> out) {
          node_function<S>(k, tau, ww, out);
        },
        std::span<const double>(w), node_outputs(k));
  }
  Eigen::MatrixXd end_jac(const std::vector<double>& z) const {
    return fieldguide::jacobian(
        [&]<typename S>(std::span<const S> zz, std::span<S> out) { end_function<S>(zz, out); },
        std::span<const double>(z), end_outputs());
  }

  // Which added node constraints hold in each segment (those of its phase)
  // and how many rows they add at each of its nodes.
  void assign_node_additions() {
    added_.assign(K_, {});
    added_outputs_.assign(K_, 0);
    for (int k = 0; k < K_; ++k)
      for (int a = 0; a < static_cast<int>(add_.node_constraints.size()); ++a) {
        const NodeConstraint& c = add_.node_constraints[a];
        if (!c.phases.empty() &&
            std::find(c.phases.begin(), c.phases.end(), seg_phase_[k]) == c.phases.end())
          continue;
        added_[k].push_back(a);
        added_outputs_[k] += c.function.outputs();
      }
  }

  void build_constraints() {
    int row = 0;
    for (int k = 0; k < K_; ++k) {
      Phase& ph = phases_[k];
      ph.defect0 = row;
      row += ph.N * nx_;
      ph.quad0 = row;
      row += nx_;
      ph.path0 = row;
      row += ph.N * node_rows(k);
    }
    duration0_ = row;
    row += K_;
    order0_ = row;
    for (int k = 0; k < K_; ++k)
      if (needs_order_row(k)) order_segments_.push_back(k);
    row += static_cast<int>(order_segments_.size());
    terminal0_ = row;
    row += end_outputs() - 1;
    // Junctions: the end of every phase but the last (its last segment).
    nj_ = pb_.sizes().junction + pb_.sizes().junction_inequality;
    if (nj_ > 0)
      for (int k = 0; k + 1 < K_; ++k)
        if (last_of_phase(k)) junction_segment_.push_back(k);
    junction0_ = row;
    row += junctions() * nj_;
    m_ = row;
  }

  void build_patterns() {
    if (1 + nx_ + nu_ + np_ > kMaxArgs)
      throw Error("collocation: more than " + std::to_string(kMaxArgs - 1) +
                  " states + controls + parameters are not supported");
    std::map<std::pair<int, int>, int> jmap, hmap;
    auto jpos = [&](int r, int c) {
      auto [it, fresh] = jmap.try_emplace({r, c}, static_cast<int>(jrows_.size()));
      if (fresh) jrows_.push_back(r), jcols_.push_back(c);
      return it->second;
    };
    auto hpos = [&](int r, int c) {
      if (r < c) std::swap(r, c);
      auto [it, fresh] = hmap.try_emplace({r, c}, static_cast<int>(hrows_.size()));
      if (fresh) hrows_.push_back(r), hcols_.push_back(c);
      return it->second;
    };
    node_pos_.resize(K_);
    node_hpos_.resize(K_);
    for (int k = 0; k < K_; ++k) {
      const Phase& ph = phases_[k];
      for (int i = 1; i <= ph.N; ++i)
        for (int r = 0; r < nx_; ++r)
          for (int j = 0; j <= ph.N; ++j)
            jconst_.push_back({jpos(defect_row(k, i, r), state_index(k, j, r)), ph.D(i - 1, j)});
      for (int r = 0; r < nx_; ++r) {
        jconst_.push_back({jpos(quad_row(k, r), state_index(k, ph.N + 1, r)), 1.0});
        jconst_.push_back({jpos(quad_row(k, r), state_index(k, 0, r)), -1.0});
      }
      for (int i = 1; i <= ph.N; ++i) {
        const std::vector<int> v = node_vars(k, i);
        NodePositions P;
        for (int r = 0; r < nx_; ++r)
          for (int a = 0; a < nl_; ++a) {
            P.defect.push_back(jpos(defect_row(k, i, r), v[a]));
            P.quad.push_back(jpos(quad_row(k, r), v[a]));
          }
        for (int c = 0; c < node_rows(k); ++c)
          for (int a = 0; a < nl_; ++a) P.path.push_back(jpos(path_row(k, i, c), v[a]));
        node_pos_[k].push_back(std::move(P));
        std::vector<int> H(nl_ * nl_, -1);
        for (int a = 0; a < nl_; ++a)
          for (int b = 0; b <= a; ++b) H[a * nl_ + b] = hpos(v[a], v[b]);
        node_hpos_[k].push_back(std::move(H));
      }
      for (const auto& [var, c] : link_terms(k)) jconst_.push_back({jpos(duration0_ + k, var), c});
    }
    for (std::size_t j = 0; j < order_segments_.size(); ++j) {
      const int k = order_segments_[j];
      jconst_.push_back({jpos(order0_ + static_cast<int>(j), time_index(k + 1)), 1.0});
      jconst_.push_back({jpos(order0_ + static_cast<int>(j), time_index(k)), -1.0});
    }
    const std::vector<int> ev = end_vars();
    const int ne = static_cast<int>(ev.size());
    for (int r = 0; r + 1 < end_outputs(); ++r)
      for (int a = 0; a < ne; ++a) end_pos_.push_back(jpos(terminal_row(r), ev[a]));
    end_hpos_.assign(ne * ne, -1);
    for (int a = 0; a < ne; ++a)
      for (int b = 0; b <= a; ++b) end_hpos_[a * ne + b] = hpos(ev[a], ev[b]);
    // Each junction's variables have the end point's layout (ne of them).
    for (int j = 0; j < junctions(); ++j) {
      const std::vector<int> jv = junction_vars(j);
      std::vector<int> jp, hp(ne * ne, -1);
      for (int r = 0; r < nj_; ++r)
        for (int a = 0; a < ne; ++a) jp.push_back(jpos(junction_row(j, r), jv[a]));
      for (int a = 0; a < ne; ++a)
        for (int b = 0; b <= a; ++b) hp[a * ne + b] = hpos(jv[a], jv[b]);
      junction_pos_.push_back(std::move(jp));
      junction_hpos_.push_back(std::move(hp));
    }
  }

  const Problem& pb_;
  std::vector<double> x0_, start_, xscale_;
  TranscriptionAdditions add_;
  std::vector<std::vector<int>> added_;  // per segment: the node constraints it holds
  std::vector<int> added_outputs_;       // per segment: their rows per node
  std::vector<int> seg_phase_, seg_first_, seg_last_, order_segments_;
  std::vector<double> end_fraction_;
  std::vector<bool> end_free_, start_free_;
  int nx_ = 0, nu_ = 0, np_ = 0, nc_ = 0, K_ = 0, nl_ = 0;
  int points_ = 0, controls_ = 0, time0_ = 0, param0_ = 0, n_ = 0, m_ = 0;
  int duration0_ = 0, order0_ = 0, terminal0_ = 0, junction0_ = 0, nj_ = 0;
  std::vector<int> junction_segment_;  // last segment of each phase but the last
  std::vector<std::vector<int>> junction_pos_, junction_hpos_;
  std::vector<Phase> phases_;
  std::vector<int> jrows_, jcols_, hrows_, hcols_, end_pos_, end_hpos_;
  std::vector<std::pair<int, double>> jconst_;
  std::vector<std::vector<NodePositions>> node_pos_;
  std::vector<std::vector<std::vector<int>>> node_hpos_;
};

// The NLP's starting point: times from the guess's phase boundaries (or the
// middle of the duration bounds) split at the mesh's breaks, states and
// controls from the guess (or the naive start's line and controls),
// parameters from parameter_guess (or the middle of their bounds); clamped
// into the variable bounds. `naive` comes back Constant when the line would
// not move, Interpolated when fitting it changed nothing.
std::vector<double> gauss_starting_point(const GaussNlp& nlp, const Problem& problem,
                                         const std::optional<Trajectory>& guess,
                                         const CollocationMesh& mesh, const std::vector<double>& x0,
                                         const std::vector<double>& parameter_guess,
                                         NaiveStart& naive);

// 1 / the width of finite variable bounds, 1 elsewhere.
std::vector<double> gauss_bound_scaling(const GaussNlp& nlp);

// The guess with its columns in the problem's order (matched by name when
// they differ); throws Error for a guess of the wrong shape.
std::optional<Trajectory> guess_in_problem_order(const Problem& problem,
                                                 const std::optional<Trajectory>& guess);

}  // namespace fieldguide::detail
