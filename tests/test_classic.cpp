// The classic benchmarks (problems/classic/): the quick subset solved by
// collocation from the naive start with mesh refinement must reach its
// published optimum and say it is accurate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/problems/classic_suite_run.hpp"

using namespace fieldguide;

namespace {

// How close to the reference an accurate answer must be, relative: half a
// unit of the last printed digit, or wider where the reference is itself a
// discretization's optimum (measured, see docs/benchmarks.md).
double tolerance(const classic::ClassicEntry& e) {
  if (e.id == "hypersensitive") return 2e-6;  // PSOPT's 50-node value; fine meshes: 1.3308069
  if (e.id == "goddard-rocket") return 1e-5;  // COPS prints 1.01283; fine meshes: 1.0128367
  if (e.id == "bryson-denham") return 5e-6;   // x ≤ l holds at the nodes and to ~1e-6 between
  return 0.5 * std::pow(10.0, 1 - e.reference_digits);
}

}  // namespace

TEST(ClassicSuite, EveryProblemStatesItsReferenceAndBuilds) {
  const auto suite = classic::classic_suite();
  EXPECT_GE(suite.size(), 12u);
  for (const auto& e : suite) {
    const Problem p = e.make();
    EXPECT_EQ(p.id(), e.id);
    EXPECT_FALSE(e.reference_source.empty()) << e.id;
    EXPECT_GT(e.reference_digits, 0) << e.id;
  }
}

// Through solve_classic(), as `fieldguide suite --fast --no-guess-free` runs
// them: the row's numbers are the solution's, and its line says them.
TEST(ClassicSuite, QuickSubsetReachesThePublishedOptimaByRefinementAlone) {
  classic::SuiteOptions options;
  options.guess_free = false;
  int checked = 0;
  for (const auto& e : classic::classic_suite()) {
    if (!e.fast) continue;
    const classic::SuiteRow row = classic::solve_classic(e, options);
    const classic::SuiteAttempt& a = row.naive;
    ASSERT_TRUE(a.ran) << e.id;
    EXPECT_EQ(a.status, to_string(MeshStatus::Converged)) << e.id << " error " << a.mesh_error;
    EXPECT_TRUE(a.accurate) << e.id;
    EXPECT_LE(a.mesh_error, options.mesh_tolerance) << e.id;
    EXPECT_NEAR(a.objective, e.reference, tolerance(e) * std::abs(e.reference)) << e.id;
    EXPECT_NEAR(a.relative_difference, std::abs(a.objective - e.reference) / std::abs(e.reference),
                1e-15)
        << e.id;
    EXPECT_FALSE(row.guess_free.ran) << e.id;
    const std::string line = classic::brief_report(row);
    EXPECT_EQ(line.rfind(e.id, 0), 0u) << line;
    EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
    EXPECT_NE(line.find(a.status), std::string::npos) << line;
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST(ClassicSuite, OptionsOutOfRangeAreRejectedByName) {
  classic::SuiteOptions o;
  o.max_restarts = 0;
  EXPECT_THROW(o.validate(), Error);
  o = {};
  o.mesh_tolerance = 0.0;
  try {
    o.validate();
    FAIL() << "a zero mesh tolerance passed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh_tolerance"), std::string::npos) << e.what();
  }
}
