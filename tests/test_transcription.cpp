// The public Gauss transcription: its layout, constraints and costs added by
// the user (held at the nodes, at the end point, through mesh refinement),
// their exact derivatives, and the solution rebuilt from a direct NLP solve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "examples/brachistochrone/brachistochrone.hpp"
#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/gauss_transcription.hpp"
#include "fieldguide/transcribe/solution_reports.hpp"
#include "tests/simple_problems.hpp"
#include "tests/test_support.hpp"

namespace fieldguide::testing {
namespace {

// The double integrator of Bryson and Denham without its state constraint
// (the classic problem's boxes kept): x' = v, v' = u, (x, v) from (0, 1) to
// (0, −1) at t = 1, J = ½∫u². Free, u ≡ −2 and J = 2; with x ≤ ℓ for
// ℓ ≤ 1/6, J = 4/(9ℓ) (Bryson and Ho §3.11).
struct FreeBrysonDenham {
  static constexpr int kStates = 2, kControls = 1, kTerminal = 2;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "free-bryson-denham";
    i.state_names = {"x", "v"};
    i.control_names = {"u"};
    i.phases = {{"one", Interval::fixed(1.0), {}, {{-0.25, 0.25}, {-2.0, 2.0}}}};
    i.initial_state = {0.0, 1.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = x[1];
    dx[1] = u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0];
    psi[1] = xf[1] + 1.0;
  }
};

// x' = u from x(0) = 0 over t ∈ [0, 1], J = ½∫u², no terminal condition:
// what is added at the end point decides the answer.
struct FreeEnd {
  static constexpr int kStates = 1, kControls = 1;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "free-end";
    i.phases = {{"one", Interval::fixed(1.0), {{-10.0, 10.0}}, {}}};
    i.initial_state = {0.0};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[0];
  }
  template <typename T>
  T lagrange(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
};

// z = [t, x, v, u]: the position.
NodeConstraint ceiling(double level) {
  return node_constraint("ceiling",
                         []<typename T>(std::span<const T> z, std::span<T> out) { out[0] = z[1]; },
                         {-kInf}, {level});
}

CollocationMesh one_segment(int nodes) {
  return CollocationMesh{{PhaseMesh::uniform(1, nodes)}};
}

TEST(GaussTranscription, ANodeConstraintIsHeldThroughRefinementLikeTheProblemsOwnPathConstraint) {
  const Problem p{FreeBrysonDenham{}};
  CollocationOptions o;
  o.start = MeshStart{1, 40};
  const CollocationSolution free = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(free.accurate()) << free.nlp.message;
  EXPECT_NEAR(free.objective, 2.0, 1e-8);

  const double level = 1.0 / 9.0;
  o.additions.node_constraints.push_back(ceiling(level));
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(s.accurate()) << s.nlp.message << " mesh " << to_string(s.mesh_status);
  EXPECT_GT(s.mesh_history.size(), 1u);  // refinement rebuilt the term on every mesh
  EXPECT_LT(s.added_constraint_violation, 1e-7);
  // The same NLP as the classic problem stating x − 1/9 ≤ 0 as its path
  // constraint, so the same answer; both approach J* = 4 from below (the
  // bound is held at the nodes only).
  const Problem stated = classic::make_bryson_denham(classic::LimitForm::PathConstraint);
  CollocationOptions plain;
  plain.start = o.start;
  const CollocationSolution c = solve_gauss_collocation(stated, std::nullopt, plain);
  ASSERT_TRUE(c.accurate());
  EXPECT_NEAR(s.objective, c.objective, 1e-9);
  EXPECT_EQ(s.mesh.total_nodes(), c.mesh.total_nodes());
  EXPECT_NEAR(s.objective, 4.0 / (9.0 * level), 2e-5);
  double highest = -kInf;
  for (std::size_t i = 0; i < s.trajectory.size(); ++i)
    highest = std::max(highest, s.trajectory.state(i)[0]);
  EXPECT_NEAR(highest, level, 1e-6);  // the bound is active on its arc
}

TEST(GaussTranscription, AnEndpointCostJoinsJAndTheReflightChecksTheProblemsOwnPart) {
  // J = ½∫u² + ½(x(1) − 1)²: u ≡ c with c = 1/2, J = 1/4, half of it added.
  const Problem p{FreeEnd{}};
  CollocationOptions o;
  o.additions.endpoint_costs.push_back(
      endpoint_cost("miss", []<typename T>(std::span<const T> z, std::span<T> out) {
        out[0] = 0.5 * (z[1] - 1.0) * (z[1] - 1.0);
      }));
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(s.accurate()) << s.nlp.message;
  EXPECT_NEAR(s.objective, 0.25, 1e-9);
  EXPECT_NEAR(s.added_cost, 0.125, 1e-9);
  EXPECT_NEAR(s.verified_objective, 0.125, 1e-9);  // the re-flown ½∫u²
  EXPECT_NEAR(s.trajectory.state(s.trajectory.size() - 1)[0], 0.5, 1e-9);
  EXPECT_NE(
      brief_report(s).find("added       1 term: constraints within 0 of their bounds, cost 0.125"),
      std::string::npos)
      << brief_report(s);
}

TEST(GaussTranscription, AnEndpointConstraintDecidesAFreeEnd) {
  // x(1) ∈ [0.8, 2] with J = ½∫u²: the nearest end, x(1) = 0.8, J = 0.32.
  const Problem p{FreeEnd{}};
  CollocationOptions o;
  o.additions.endpoint_constraints.push_back(endpoint_constraint(
      "reach", []<typename T>(std::span<const T> z, std::span<T> out) { out[0] = z[1]; }, {0.8},
      {2.0}));
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(s.accurate()) << s.nlp.message;
  // IPOPT may end inside its bound relaxation (1e-8 relative).
  EXPECT_NEAR(s.objective, 0.32, 1e-7);
  EXPECT_NEAR(s.trajectory.state(s.trajectory.size() - 1)[0], 0.8, 1e-7);
  EXPECT_LT(s.added_constraint_violation, 1e-7);
}

TEST(GaussTranscription, ItsLayoutAndADirectSolveRebuildTheSolution) {
  const Problem p{MinimumEnergy{}};
  const int N = 5;
  GaussTranscription tr(p, one_segment(N));
  // States at τ = −1, the N nodes and τ = +1; N controls; T_0, T_1.
  EXPECT_EQ(tr.num_variables(), (N + 2) + N + 2);
  EXPECT_EQ(tr.segments(), 1);
  EXPECT_EQ(tr.nodes(0), N);
  EXPECT_EQ(tr.state_variable(0, N + 1, 0), N + 1);
  EXPECT_EQ(tr.control_variable(0, 1, 0), N + 2);
  EXPECT_EQ(tr.time_variable(1), tr.num_variables() - 1);
  ASSERT_EQ(tr.set_start_from(std::nullopt), NaiveStart::Fitted);
  const NlpSummary nlp = solve_with_ipopt(tr, NlpOptions{});
  ASSERT_TRUE(nlp.ok()) << nlp.message;
  for (int i = 1; i <= N; ++i) EXPECT_NEAR(nlp.x[tr.control_variable(0, i, 0)], 1.0, 1e-8);
  CollocationSolution s = tr.reconstruct(nlp);
  EXPECT_NEAR(s.objective, 0.5, 1e-10);
  EXPECT_LT(max_abs(s.terminal_residual), 1e-10);
  EXPECT_NEAR(s.trajectory.costate(2)[0], -1.0, 1e-6);
  verify_by_reflight(p, s, 1e-8);
  EXPECT_TRUE(s.verified);
}

// Central differences of the constraints, the objective and the Lagrangian's
// gradient against the transcription's exact derivatives at a random point.
void expect_exact_derivatives(GaussTranscription& tr) {
  const int n = tr.num_variables(), m = tr.num_constraints();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.2, 0.8);
  std::vector<double> x(n), lambda(m), g(m), gp(m), gm(m);
  for (double& v : x) v = U(rng);
  x[tr.time_variable(0)] = 0.0;
  for (double& l : lambda) l = U(rng) - 0.5;
  std::vector<int> jr, jc, hr, hc;
  tr.jacobian_pattern(jr, jc);
  tr.hessian_pattern(hr, hc);
  std::vector<double> J(jr.size()), H(hr.size()), grad(n);
  ASSERT_TRUE(tr.jacobian(x.data(), J.data()));
  ASSERT_TRUE(tr.hessian(x.data(), 1.3, lambda.data(), H.data()));
  ASSERT_TRUE(tr.gradient(x.data(), grad.data()));
  Eigen::MatrixXd Jd = Eigen::MatrixXd::Zero(m, n), Hd = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t e = 0; e < jr.size(); ++e) Jd(jr[e], jc[e]) += J[e];
  for (std::size_t e = 0; e < hr.size(); ++e) Hd(hr[e], hc[e]) += H[e];
  // ∇(σ f + λᵀg) from the exact gradient and Jacobian at a point.
  auto lagrangian_gradient = [&](std::vector<double> at) {
    std::vector<double> gr(n), jv(jr.size());
    tr.gradient(at.data(), gr.data());
    tr.jacobian(at.data(), jv.data());
    Eigen::VectorXd out = 1.3 * Eigen::Map<Eigen::VectorXd>(gr.data(), n);
    for (std::size_t e = 0; e < jr.size(); ++e) out[jc[e]] += lambda[jr[e]] * jv[e];
    return out;
  };
  const double h = 1e-6;
  for (int v = 0; v < n; ++v) {
    std::vector<double> xp = x, xm = x;
    xp[v] += h, xm[v] -= h;
    double fp = 0.0, fm = 0.0;
    tr.constraints(xp.data(), gp.data());
    tr.constraints(xm.data(), gm.data());
    tr.objective(xp.data(), fp);
    tr.objective(xm.data(), fm);
    EXPECT_NEAR(grad[v], (fp - fm) / (2 * h), 1e-6) << "variable " << v;
    for (int r = 0; r < m; ++r)
      EXPECT_NEAR(Jd(r, v), (gp[r] - gm[r]) / (2 * h), 1e-6) << "row " << r << " var " << v;
    const Eigen::VectorXd dL = (lagrangian_gradient(xp) - lagrangian_gradient(xm)) / (2 * h);
    for (int w = v; w < n; ++w)  // the lower triangle: row w ≥ column v
      EXPECT_NEAR(Hd(w, v), dL[w], 1e-5) << "Hessian (" << w << ", " << v << ")";
  }
}

TEST(GaussTranscription, AddedTermsHaveExactFirstAndSecondDerivatives) {
  const Problem p{TwoPhaseMove{}};
  CollocationMesh mesh{{PhaseMesh::uniform(1, 3), PhaseMesh::uniform(2, 3)}};
  GaussTranscription tr(p, mesh);
  const int rows_before = tr.num_constraints();
  // Nonlinear in t, x, v, u: a node term in phase 1 only.
  tr.add(node_constraint("energy",
                         []<typename T>(std::span<const T> z, std::span<T> out) {
                           using std::sin;
                           out[0] = z[0] * z[2] * z[2] + sin(z[1]) * z[3];
                           out[1] = z[3] * z[3] * z[1];
                         },
                         {-kInf, -kInf}, {1.0, 1.0}, {1}));
  EXPECT_EQ(tr.num_constraints(), rows_before + 2 * (3 + 3));  // 2 rows × phase 1's nodes
  tr.add(endpoint_constraint(
      "end",
      []<typename T>(std::span<const T> z, std::span<T> out) { out[0] = z[0] * z[1] * z[2]; },
      {-1.0}, {1.0}));
  tr.add(endpoint_cost("end cost", []<typename T>(std::span<const T> z, std::span<T> out) {
    using std::exp;
    out[0] = exp(z[1]) * z[0];
  }));
  EXPECT_EQ(tr.num_constraints(), rows_before + 13);
  expect_exact_derivatives(tr);
}

// The tutorial's wall (docs/tutorial.md §4): y − x ≤ 0.05 cuts the cycloid's
// vertical start, so the walled descent is slower than the cycloid and
// touches the wall.
TEST(GaussTranscription, TheTutorialsWallHoldsAndLengthensTheDescent) {
  const fg::Problem problem{Brachistochrone{}};
  CollocationOptions o;
  o.additions.node_constraints.push_back(fg::node_constraint(
      "wall", []<typename T>(std::span<const T> z, std::span<T> out) { out[0] = z[2] - z[1]; },
      {-fg::kInf}, {0.05}));
  const CollocationSolution walled = solve_gauss_collocation(problem, std::nullopt, o);
  ASSERT_TRUE(walled.accurate()) << walled.nlp.message;
  const double exact = cycloid_time(0.0, 0.0);
  EXPECT_GT(walled.phase_end.back(), exact + 1e-3);
  EXPECT_LT(walled.added_constraint_violation, 1e-7);
  double closest = -kInf;
  for (std::size_t i = 0; i < walled.trajectory.size(); ++i)
    closest = std::max(closest, walled.trajectory.state(i)[1] - walled.trajectory.state(i)[0]);
  // The samples include the segments' ends, where only the mesh's accuracy
  // holds the wall.
  EXPECT_NEAR(closest, 0.05, 1e-5);
  std::printf("walled t_f %.8f, cycloid %.8f, %d meshes\n", walled.phase_end.back(), exact,
              static_cast<int>(walled.mesh_history.size()));
}

TEST(GaussTranscription, MalformedTermsAreRefusedByName) {
  const Problem p{TwoPhaseMove{}};
  auto x = []<typename T>(std::span<const T> z, std::span<T> out) { out[0] = z[1]; };
  CollocationOptions o;
  o.additions.node_constraints.push_back(node_constraint("two bounds", x, {0.0}, {1.0}));
  o.additions.node_constraints.back().upper.push_back(2.0);
  EXPECT_THROW_MSG(solve_gauss_collocation(p, std::nullopt, o), "'two bounds' has 1 outputs");
  o.additions.node_constraints = {node_constraint("crossed", x, {1.0}, {0.0})};
  EXPECT_THROW_MSG(solve_gauss_collocation(p, std::nullopt, o), "'crossed': output 0");
  o.additions.node_constraints = {node_constraint("phase 2", x, {0.0}, {1.0}, {2})};
  EXPECT_THROW_MSG(solve_gauss_collocation(p, std::nullopt, o), "names phase 2");
  o.additions.node_constraints.clear();
  o.additions.endpoint_costs = {{"empty", GenericFunction{}}};
  EXPECT_THROW_MSG(solve_gauss_collocation(p, std::nullopt, o), "'empty' has no function");
  GaussTranscription tr(p, CollocationMesh{{PhaseMesh::uniform(1, 3), PhaseMesh::uniform(1, 3)}});
  EXPECT_THROW_MSG(tr.add(EndpointCost{"two", GenericFunction(x, 2)}), "'two' has 2 outputs");
  EXPECT_THROW_MSG(GaussTranscription(p, one_segment(4)), "1 phase meshes for 2 phases");
}

}  // namespace
}  // namespace fieldguide::testing
