// The feedback-guidance pipeline on the seed's §5.2 orbit insertion: field of
// extremals (resumable), kriging law, closed loop against re-solved open-loop
// optima and the seed's Tables 5.1–5.2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "problems/seed_problems.hpp"
#include "test_support.hpp"

using namespace fieldguide;
using fieldguide::testing::flown_sites_miss;
using fieldguide::testing::max_abs;
namespace fs = std::filesystem;

namespace {

struct Pipeline {
  Problem problem = seed::make_orbit_insertion();
  ExtremalField field;
  FeedbackLaw law;
  Pipeline() {
    field = generate_field(problem, {});
    law = fit_validated_law(problem, field, {});
  }
};

const Pipeline& pipeline() {
  static const Pipeline p;
  return p;
}

}  // namespace

TEST(Guidance, FieldHasTheSeedsSizeAndEveryExtremalConverged) {
  const Pipeline& p = pipeline();
  ASSERT_EQ(p.field.extremals.size(), 21u);
  EXPECT_EQ(p.field.failed(), 0);
  for (const Extremal& e : p.field.extremals) {
    EXPECT_EQ(e.trajectory.size(), 30u);  // the seed's 30 sites per extremal
    EXPECT_EQ(e.initial_state[2], 0.0);   // always from rest
    EXPECT_GE(e.initial_state[0], 0.0);
    EXPECT_LE(e.initial_state[0], 0.2);
  }
  // Table 5.3: p = 21 × 30 = 630 sites before the coincident terminal states merge.
  EXPECT_EQ(p.law.model().sites() + 20, 630);
  // The seed's trend, quadratic in (Y, U, V), has k = 10 terms. (The
  // validated law may pick another degree: whichever flies best.)
  FeedbackLawOptions o;
  o.from_problem = false;
  o.kriging = law_kriging_defaults(p.problem);
  o.kriging.regression = 2;
  EXPECT_EQ(FeedbackLaw::fit(p.problem, p.field, o).model().trend_terms(), 10);
}

TEST(Guidance, ClosedLoopMeetsTable51) {
  // Table 5.1's initial states: |Ψ| ≤ 1e-3 (the seed: ≤ 4.3e-4) and the
  // feedback flight time within 1e-3 of the re-solved open-loop optimum.
  const Pipeline& p = pipeline();
  for (const auto& x0 : std::vector<std::vector<double>>{{0.1265, 0.0906, 0, 0},
                                                         {0.1094, 0.0278, 0, 0},
                                                         {0.1941, 0.0485, 0, 0},
                                                         {0.0763, 0.0766, 0, 0}}) {
    const ClosedLoopResult fb = fly_closed_loop(p.problem, p.law, x0);
    ASSERT_TRUE(fb.ok()) << fb.flight.message;
    EXPECT_LT(max_abs(fb.flight.terminal), 1e-3);
    CollocationOptions o;
    o.initial_state = x0;
    const CollocationSolution ol = solve_gauss_collocation(p.problem, fb.flight.trajectory, o);
    ASSERT_TRUE(ol.ok());
    EXPECT_NEAR(fb.flight.final_time, ol.phase_end.back(), 1e-3);
  }
}

TEST(Guidance, DisturbanceIsCorrectedByFeedbackNotByTheProgram) {
  // Table 5.2: +5 % position, +10 % velocity at 0.6 t_f. The continued
  // open-loop program misses by (3.21e-2, 9.81e-2, 3.72e-2); feedback by < 1e-3.
  const Pipeline& p = pipeline();
  const std::vector<double> x0 = {0.1265, 0.0906, 0, 0};
  ClosedLoopOptions d;
  d.disturbances = {{0.6, {0.05, 0.05, 0.1, 0.1}}};
  const ClosedLoopResult fb = fly_closed_loop(p.problem, p.law, x0, d);
  ASSERT_TRUE(fb.ok()) << fb.flight.message;
  EXPECT_LT(max_abs(fb.flight.terminal), 1e-3);
  CollocationOptions o;
  o.initial_state = x0;
  const CollocationSolution ol = solve_gauss_collocation(p.problem, std::nullopt, o);
  const SimulationResult cont = fly_open_loop(p.problem, ol.trajectory, x0, d);
  EXPECT_NEAR(std::abs(cont.terminal[0]), 3.21e-2, 0.1 * 3.21e-2);
  EXPECT_NEAR(std::abs(cont.terminal[1]), 9.81e-2, 0.1 * 9.81e-2);
  EXPECT_NEAR(std::abs(cont.terminal[2]), 3.72e-2, 0.1 * 3.72e-2);
}

TEST(Guidance, InterruptedFieldResumesWithoutLossOrDuplication) {
  const Problem problem = seed::make_orbit_insertion();
  const fs::path dir = fs::temp_directory_path() / "fieldguide_field_resume";
  fs::remove_all(dir);
  fs::create_directories(dir);
  FieldOptions o;
  o.extremals = 8;
  o.path = (dir / "full.jsonl").string();
  const ExtremalField full = generate_field(problem, o);
  // Simulate a kill: keep the header, 3 extremals and half of the 4th line.
  std::ifstream in(o.path);
  std::string text, line;
  for (int i = 0; i < 4 && std::getline(in, line); ++i) text += line + "\n";
  std::getline(in, line);
  text += line.substr(0, line.size() / 2);
  const std::string cut = (dir / "cut.jsonl").string();
  std::ofstream(cut) << text;
  FieldOptions r = o;
  r.path = cut;
  const ExtremalField resumed = generate_field(problem, r);
  EXPECT_EQ(resumed.resumed, 3);
  ASSERT_EQ(resumed.extremals.size(), full.extremals.size());
  for (std::size_t i = 0; i < full.extremals.size(); ++i) {
    EXPECT_EQ(resumed.extremals[i].index, static_cast<int>(i));
    EXPECT_NEAR(resumed.extremals[i].objective, full.extremals[i].objective, 1e-12);
  }
  const ExtremalField back = read_field(cut);
  EXPECT_EQ(back.extremals.size(), 8u);
  // Another seed does not silently mix into this file.
  FieldOptions other = r;
  other.seed = 2;
  EXPECT_THROW(generate_field(problem, other), Error);
}

TEST(Guidance, LawFileRoundTripsAndIsValidated) {
  const Pipeline& p = pipeline();
  const std::string text = p.law.to_json();
  const FeedbackLaw back = FeedbackLaw::from_json(p.problem, text, "law.json");
  std::vector<double> u1(1), u2(1);
  double g1, g2;
  const std::vector<double> x = {0.1, 0.2, 1.0, 0.3};
  p.law.evaluate(0.3, x, u1, g1);
  back.evaluate(0.3, x, u2, g2);
  EXPECT_EQ(u1, u2);
  EXPECT_EQ(g1, g2);
  EXPECT_THROW(FeedbackLaw::from_json(p.problem, text.substr(0, 100), "t.json"), Error);
  EXPECT_THROW(FeedbackLaw::from_json(seed::make_two_link_arm(), text, "law.json"), Error);
}

TEST(Field, CollocationSitesAlongTheControlCurveDescribeTheExtremalBetter) {
  // Flown open loop with the control linear between its sites, an extremal
  // shows how well its sites describe it. Sites evenly along the (t, u)
  // curve, taken from the flown control polynomial, against the LG nodes
  // themselves (§5.2, 30 sites each; measured 3.1e-4 / 4.8e-4 against
  // 6.4e-4 / 9.1e-4).
  const Problem p = seed::make_orbit_insertion();
  auto misses = [&](SiteSpacing sites) {
    FieldOptions o;
    o.extremals = 2;
    o.sites = sites;
    const ExtremalField f = generate_field(p, o);
    std::vector<double> m;
    for (const Extremal& e : f.extremals) {
      EXPECT_TRUE(e.ok) << e.status;
      EXPECT_EQ(e.trajectory.size(), 30u);
      EXPECT_TRUE(e.trajectory.has_costates());
      m.push_back(flown_sites_miss(p, e));
    }
    return m;
  };
  const std::vector<double> nodes = misses(SiteSpacing::Time);
  const std::vector<double> arc = misses(SiteSpacing::ControlArcLength);
  ASSERT_EQ(nodes.size(), 2u);
  ASSERT_EQ(arc.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_LT(arc[i], 0.7 * nodes[i]) << "extremal " << i;
}
