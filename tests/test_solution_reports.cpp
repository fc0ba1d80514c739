// Brief reports say what the answer is worth: a warning line exactly when it
// is not accurate, with the numbers that decided it.
#include <gtest/gtest.h>

#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/transcribe/solution_reports.hpp"
#include "simple_problems.hpp"

using namespace fieldguide;

namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(SolutionReports, AnAccurateCollocationAnswerHasNoWarning) {
  const Problem p = classic::make_hypersensitive();
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, {});
  ASSERT_TRUE(s.accurate());
  const std::string r = brief_report(s);
  EXPECT_TRUE(contains(r, "Gauss collocation: accurate")) << r;
  EXPECT_TRUE(contains(r, "mesh converged")) << r;
  EXPECT_TRUE(contains(r, "re-flight   agrees")) << r;
  EXPECT_FALSE(contains(r, "warning")) << r;
  EXPECT_TRUE(contains(one_line(s), "accurate: J = 1.33080")) << one_line(s);
}

TEST(SolutionReports, TheFullReportAddsResidualsAndOneLinePerMeshSolve) {
  const Problem p = classic::make_bryson_denham();
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, {});
  ASSERT_TRUE(s.accurate());
  const std::string brief = brief_report(s), full = full_report(s);
  // Every line of the brief report, in its order, then the additions.
  std::size_t at = 0;
  for (std::size_t b = 0, e; (e = brief.find('\n', b)) != std::string::npos; b = e + 1) {
    at = full.find(brief.substr(b, e - b + 1), at);
    ASSERT_NE(at, std::string::npos) << "missing " << brief.substr(b, e - b) << "\n" << full;
  }
  EXPECT_TRUE(contains(full, "max |Psi|")) << full;
  EXPECT_TRUE(contains(full, "max path C")) << full;
  EXPECT_TRUE(contains(full, "residuals   constraint violation")) << full;
  int solves = 0;
  for (std::size_t b = 0; (b = full.find(" IPOPT iterations ", b)) != std::string::npos; ++b)
    ++solves;
  EXPECT_EQ(solves, static_cast<int>(s.mesh_history.size())) << full;
}

TEST(SolutionReports, ACoarseFixedMeshIsCalledInaccurateWithTheReason) {
  // The boundary layer on 20 nodes: the NLP converges, the re-flight does not agree.
  const Problem p = classic::make_hypersensitive();
  CollocationOptions o;
  o.nodes = {20};
  const CollocationSolution s = solve_gauss_collocation(p, std::nullopt, o);
  ASSERT_TRUE(s.ok());
  ASSERT_FALSE(s.verified);
  const std::string r = brief_report(s);
  EXPECT_TRUE(contains(r, "Gauss collocation: inaccurate")) << r;
  EXPECT_TRUE(contains(r, "mesh fixed")) << r;
  EXPECT_TRUE(contains(r, "re-flight   DISAGREES")) << r;
  EXPECT_TRUE(contains(r, "warning: the re-flown control does not reproduce")) << r;
  EXPECT_TRUE(contains(one_line(s), "inaccurate")) << one_line(s);
}

TEST(SolutionReports, AnInfeasibleSwarmAnswerSaysWhichConstraintItBreaks) {
  // Bryson–Denham with 4 particles for 2 iterations (seed 1): far from the
  // terminal conditions, so the report must name the constraint and warn.
  const Problem p = classic::make_bryson_denham();
  SwarmSolveOptions o = classic::bryson_denham_swarm();
  o.swarm.swarm_size = 4;
  o.swarm.iterations = 2;
  const SwarmSolution s = solve_by_swarm(p, o);
  ASSERT_EQ(s.status, SwarmStatus::Infeasible);
  ASSERT_GT(s.worst_violation, o.feasibility_tolerance);
  const std::string r = brief_report(s);
  EXPECT_TRUE(contains(r, "Particle swarm: infeasible")) << r;
  EXPECT_TRUE(contains(r, s.violation)) << r;
  EXPECT_TRUE(contains(r, "terminal constraint")) << r;
  EXPECT_TRUE(contains(r, "warning: a constraint is violated")) << r;
  EXPECT_TRUE(contains(r, ", tolerance 0.01")) << r;  // what it was held to
  EXPECT_TRUE(contains(one_line(s), "infeasible")) << one_line(s);
  // The full report adds the residuals: |Psi|, then the path constraint and bounds.
  const std::string full = full_report(s);
  EXPECT_TRUE(contains(full, r.substr(0, r.find("  violation")))) << full;
  EXPECT_TRUE(contains(full, "max |Psi|")) << full;
  EXPECT_TRUE(contains(full, "path/bounds largest violation")) << full;
  EXPECT_TRUE(contains(full, "final time  1\n")) << full;
}

// Shooting's report says how close the root is against the tolerance it
// was judged by; one that stopped short says so in a warning.
TEST(SolutionReports, IndirectShootingSaysItsResidualAgainstItsTolerance) {
  const Problem p{fieldguide::testing::MinimumEnergy{}};
  const IndirectSolution s = solve_indirect(p, {{0.5}, {}, 0.0, std::nullopt});
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.objective, 0.5, 1e-9);  // u = 1 over one unit of time
  const std::string brief = brief_report(s), full = full_report(s);
  EXPECT_TRUE(contains(brief, "Indirect shooting: converged")) << brief;
  EXPECT_TRUE(contains(brief, "against 1e-10")) << brief;
  EXPECT_FALSE(contains(full, "warning")) << full;
  EXPECT_TRUE(contains(full, "max |Psi|")) << full;
  EXPECT_TRUE(contains(full, "(residual evaluations, 1 segment)")) << full;
  IndirectOptions short_of_it;
  short_of_it.root.max_iterations = 1;
  short_of_it.root.tolerance = 1e-14;
  const IndirectSolution stopped = solve_indirect(p, {{5.0}, {}, 0.0, std::nullopt}, short_of_it);
  ASSERT_FALSE(stopped.ok());
  EXPECT_TRUE(contains(full_report(stopped), "against 1e-14")) << full_report(stopped);
  EXPECT_TRUE(contains(full_report(stopped), "warning: ")) << full_report(stopped);
}
