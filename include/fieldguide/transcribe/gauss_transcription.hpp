// The Gauss (Legendre–Gauss) transcription of a problem on one mesh, as the
// NLP it owns (docs/methods.md §3; Benson 2005, Garg et al. 2010). This is
// what solve_gauss_collocation builds on every mesh; use it directly to see
// the variables, add constraints or costs, solve with your own NLP options or
// solver, and rebuild the continuous solution from the answer:
//
//   GaussTranscription tr(problem, CollocationMesh{{PhaseMesh::uniform(4, 10)}});
//   tr.add(node_constraint("ceiling", ceiling, {-kInf}, {1.0 / 9.0}));
//   tr.set_start_from(std::nullopt);               // the naive start
//   CollocationSolution s = tr.reconstruct(solve_with_ipopt(tr, NlpOptions{}));
//   verify_by_reflight(problem, s, 1e-6);          // gauss_collocation.hpp
//
// Variables, in this order: the state points of every segment (τ = −1, then
// its N LG nodes; the end point τ = +1 of a segment is the first point of the
// next, the last one is x(t_f)), the controls at the LG nodes, the segment
// boundary times T_0..T_S, the static parameters. Rows: per segment the
// dynamics defects at its nodes, its quadrature end-state row and its path
// rows (the problem's C ≤ 0, then the added node constraints), one link row
// per segment (its length, or where its break sits), order rows for free
// breaks, the end point's Ψ, g and added endpoint constraints, the junction
// conditions. Every derivative is exact (dual numbers through the problem's
// and the terms' templated functions), first and second.
//
// Thread-safety: evaluating one object from several threads at once is not
// safe (IPOPT does not); separate objects are independent.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/optimize/nlp.hpp"
#include "fieldguide/transcribe/collocation_mesh.hpp"
#include "fieldguide/transcribe/collocation_solution.hpp"
#include "fieldguide/transcribe/naive_start.hpp"
#include "fieldguide/transcribe/transcription_terms.hpp"

namespace fieldguide {

namespace detail {
class GaussNlp;
}

class GaussTranscription final : public SparseNlp {
 public:
  /// Throws Error for a static problem, a mesh that does not match its
  /// phases, an initial state of the wrong length (empty: the problem's
  /// nominal x0), additions that do not validate, or more than 63 states +
  /// controls + parameters. The initial state is fixed in the bounds.
  GaussTranscription(Problem problem, CollocationMesh mesh, TranscriptionAdditions additions = {},
                     std::vector<double> initial_state = {});
  ~GaussTranscription() override;
  GaussTranscription(GaussTranscription&&) noexcept;
  GaussTranscription& operator=(GaussTranscription&&) noexcept;

  const Problem& problem() const;
  const CollocationMesh& mesh() const;

  /// Adds a term; the rows and sparsity patterns are rebuilt, so add before
  /// solving. Throws Error when the term does not validate.
  void add(NodeConstraint constraint);
  void add(EndpointConstraint constraint);
  void add(EndpointCost cost);

  // ---- the variable layout
  int segments() const;                  ///< S, over all phases, in time order
  int nodes(int segment) const;          ///< N of a segment's LG nodes
  int segment_phase(int segment) const;  ///< the phase a segment belongs to
  /// point 0: τ = −1; 1..N: the LG nodes; N + 1: τ = +1 (the next segment's point 0).
  int state_variable(int segment, int point, int state) const;
  int control_variable(int segment, int node, int control) const;  ///< node 1..N
  int time_variable(int boundary) const;  ///< T_0 (fixed at t_0) .. T_S (= t_f)
  int parameter_variable(int parameter) const;

  /// Sets the starting point from a guess (any trajectory of the problem,
  /// its columns matched by name, interpolated onto the nodes; its phase
  /// boundaries give the phase times) or, without one, as `naive` says
  /// (naive_start.hpp; durations at the middle of their bounds). Parameters
  /// start at `parameter_guess`, else the middle of their bounds. Returns
  /// the naive start used (Constant when a line would not move; empty with
  /// a guess). Throws Error for a guess of the wrong shape.
  std::optional<NaiveStart> set_start_from(const std::optional<Trajectory>& guess,
                                           const std::vector<double>& parameter_guess = {},
                                           NaiveStart naive = NaiveStart::Fitted);
  /// Sets the starting point directly (num_variables() values).
  void set_start(std::vector<double> x);

  /// The solution an NLP answer describes: objective, phase ends,
  /// parameters, the node trajectory with costate estimates, the
  /// polynomials, the residuals of the problem's and the added constraints,
  /// the solved mesh (free breaks where the NLP put them) and its error
  /// estimate. An empty answer (the solver gave none) reads as the starting
  /// point. The re-flight check is verify_by_reflight's (gauss_collocation.hpp);
  /// mesh_history holds this one solve.
  CollocationSolution reconstruct(const NlpSummary& summary);

  // ---- SparseNlp
  int num_variables() const override;
  int num_constraints() const override;
  void bounds(std::vector<double>& x_l, std::vector<double>& x_u, std::vector<double>& g_l,
              std::vector<double>& g_u) const override;
  std::vector<double> starting_point() const override;
  /// 1 / the width of every finitely bounded variable, 1 elsewhere.
  std::vector<double> variable_scaling() const override;
  /// Each defect and quadrature row scaled like its state.
  std::vector<double> automatic_row_scaling() const override;
  bool objective(const double* x, double& f) override;
  bool gradient(const double* x, double* grad) override;
  bool constraints(const double* x, double* g) override;
  void jacobian_pattern(std::vector<int>& rows, std::vector<int>& cols) const override;
  bool jacobian(const double* x, double* values) override;
  void hessian_pattern(std::vector<int>& rows, std::vector<int>& cols) const override;
  bool hessian(const double* x, double sigma, const double* lambda, double* values) override;

 private:
  struct Impl;
  void rebuild();
  void replace_additions(TranscriptionAdditions additions);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fieldguide
