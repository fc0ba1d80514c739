// Feedback guidance from fields of indirect extremals: §5.3 (time-varying
// orbit transfer) and the two pursuit-evasion games of §5.5 and §5.6, flown
// from the seed's test states (Tables 5.4, 5.9, 5.11) against the open-loop
// optimum re-solved from the same start.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/guidance/open_loop_reference.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "simple_problems.hpp"
#include "test_support.hpp"

using namespace fieldguide;
using fieldguide::testing::fixed_model;
using fieldguide::testing::flown_sites_miss;
using fieldguide::testing::max_abs;

namespace {

struct Flight {
  double psi, gap;
};

Flight fly(const Problem& p, const FeedbackLaw& law, const OpenLoopReference& ref,
           const std::vector<double>& x0) {
  const ClosedLoopResult fb = fly_closed_loop(p, law, x0);
  EXPECT_TRUE(fb.integrated()) << fb.flight.message;
  const OpenLoopOptimum ol = ref.solve(x0, std::nullopt);
  EXPECT_TRUE(ol.ok()) << ol.describe();
  return {max_abs(fb.flight.terminal), std::abs(fb.flight.objective - ol.objective)};
}

double deg(double d) {
  return d * std::numbers::pi / 180;
}

}  // namespace

TEST(IndirectGuidance, OrbitTransferMeetsTable54) {
  const Problem p = seed::make_orbit_transfer();
  const ExtremalField field = generate_field(p, field_options(seed::orbit_transfer_field()));
  EXPECT_EQ(field.method, ExtremalMethod::Indirect);  // the recipe's, §5.3
  ASSERT_EQ(field.failed(), 0);
  // Candidates chosen in closed loop (every model with the seed's quadratic
  // trend misses by > 2e-3 here; see select_validated_law).
  const FeedbackLaw law =
      select_validated_law(p, field, selection_options(seed::orbit_transfer_law())).law;
  EXPECT_EQ(law.model().sites(), 1092);  // Table 5.5: 21 × 52
  const OpenLoopReference ref(p, {}, field.method);
  EXPECT_EQ(ref.method(), ExtremalMethod::Indirect);
  // Table 5.4 (the seed: |Ψ| ≤ 6.1e-4, |ΔJ| ≤ 6.5e-7). Sites evenly along
  // the (t, α) curve: measured |Ψ| 6.1e-5 / 2.7e-5 / 1.0e-5 / 1.3e-5 (evenly
  // in time: up to 1.6e-3). Our flights stop on the law's t_go, so |ΔJ| is
  // the t_go error (measured ≤ 2.3e-4), not the seed's 1e-7.
  for (double r0 : {1.0815, 1.0599, 1.0423, 1.0278}) {
    const Flight f = fly(p, law, ref, {r0, 0.0, std::sqrt(1.0 / r0)});
    EXPECT_LT(f.psi, 2e-4) << "r0 " << r0;
    EXPECT_LT(f.gap, 1e-3) << "r0 " << r0;
  }
}

TEST(IndirectGuidance, OrbitTransferSitesFollowTheThrustSwing) {
  // An extremal's own sites, flown open loop with the control linear between
  // them, show how well they describe it: the thrust swings by 2.9 rad in
  // 15 % of the flight, which 52 sites evenly in time do not resolve.
  const Problem p = seed::make_orbit_transfer();
  auto replay_miss = [&](SiteSpacing sites) {
    FieldOptions o = field_options(seed::orbit_transfer_field());
    o.extremals = 1;
    o.sites = sites;
    const ExtremalField f = generate_field(p, o);
    const Extremal& e = f.extremals.at(0);
    EXPECT_EQ(e.trajectory.size(), 52u);
    return flown_sites_miss(p, e);
  };
  const double by_time = replay_miss(SiteSpacing::Time);
  const double by_arc = replay_miss(SiteSpacing::ControlArcLength);
  EXPECT_GT(by_time, 1e-3);          // measured 1.5e-3
  EXPECT_LT(by_arc, 0.5 * by_time);  // measured 5.7e-4
}

TEST(IndirectGuidance, BallisticGameMeetsTable59) {
  const Problem p = seed::make_ballistic_pursuit();
  const ExtremalField field = generate_field(p, field_options(seed::ballistic_pursuit_field()));
  ASSERT_EQ(field.failed(), 0);
  // The seed's model of Table 5.10: spline correlation, constant trend.
  LawSelectionOptions table_model = selection_options(seed::ballistic_pursuit_law());
  table_model.shooting_guess = seed::ballistic_pursuit_field().shooting_guess;
  table_model.correlations = {Correlation::Spline};
  table_model.regressions = {0};
  const FeedbackLaw law = select_validated_law(p, field, table_model).law;
  EXPECT_EQ(law.model().sites(), 702);  // Table 5.10
  EXPECT_EQ(law.model().trend_terms(), 1);
  const OpenLoopReference ref(p, {}, std::nullopt, seed::ballistic_pursuit_field().shooting_guess);
  // Table 5.9 (the seed: |Ψ_PE| ≤ 2.5e-4, |ΔJ| ≤ 1.4e-4).
  for (const auto& e : std::vector<std::array<double, 2>>{
           {1.3541, -0.0377}, {1.1758, -0.3466}, {1.1082, -0.2393}, {1.4445, -0.2501}}) {
    const Flight f = fly(p, law, ref, {0, 0, e[0], e[1]});
    EXPECT_LT(f.psi, 5e-4) << e[0];
    EXPECT_LT(f.gap, 1e-3) << e[0];
  }
  // The disturbance tests (+2 % of every position at 0.3, 0.5, 0.7 t_f from
  // the nominal start [A]), ended at capture where x_P rises through x_E:
  // the miss |y_P − y_E| is the seed's order (seed max component 4.3e-4 to
  // 1.9e-3; ours measured 1.4e-3 to 2.7e-3). Ended on t_go instead, P has
  // passed E by 3e-2.
  for (double at : {0.3, 0.5, 0.7}) {
    ClosedLoopOptions o;
    o.disturbances = {{at, {0.02, 0.02, 0.02, 0.02}}};
    o.end = FlightEnd::Manifold;
    const ClosedLoopResult r = fly_closed_loop(p, law, p.info().initial_state, o);
    ASSERT_TRUE(r.integrated()) << r.flight.message;
    EXPECT_LT(std::abs(r.flight.terminal[0]), 1e-9);
    EXPECT_LT(std::abs(r.flight.terminal[1]), 4e-3) << "jump at " << at;
  }
}

TEST(IndirectGuidance, BallisticGameDenserFieldPastTheBoxCapturesEveryRandomStart) {
  // Monte Carlo at capture (x_P rising through x_E): the seed-sized field (26
  // extremals inside the box) misses by more than 1e-3 near the box's edges
  // (measured 965 of 1000 within); 52 extremals sampled 30 % past each side
  // capture all 1000 (worst 8.5e-4; docs/benchmarks.md). Reduced: 150 starts
  // (measured: 146 and 150 within 1e-3, dense worst 7.8e-4).
  const Problem p = seed::make_ballistic_pursuit();
  auto law_for = [&p](int extremals, double margin) {
    FieldOptions fo = field_options(seed::ballistic_pursuit_field());
    fo.extremals = extremals;
    fo.margin = margin;
    const ExtremalField field = generate_field(p, fo);
    EXPECT_EQ(field.failed(), 0);
    // Table 5.10's model: spline correlation, constant trend.
    return FeedbackLaw::fit(p, field,
                            fixed_model(seed::ballistic_pursuit_law(), Correlation::Spline, 0));
  };
  const FeedbackLaw seed_sized = law_for(26, 0.0), dense = law_for(52, 0.3);
  EXPECT_EQ(dense.model().sites(), 52 * 27);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const auto& box = p.info().field.box;
  ClosedLoopOptions o;
  o.end = FlightEnd::Manifold;
  int seed_sized_within = 0, dense_within = 0;
  double dense_worst = 0.0;
  const int trials = 150;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> x0;
    for (const auto& b : box) x0.push_back(b.lower + U(rng) * (b.upper - b.lower));
    const ClosedLoopResult a = fly_closed_loop(p, seed_sized, x0, o);
    const ClosedLoopResult b = fly_closed_loop(p, dense, x0, o);
    ASSERT_TRUE(b.integrated()) << b.flight.message;
    seed_sized_within += a.reached();
    dense_within += max_abs(b.flight.terminal) <= 1e-3;
    dense_worst = std::max(dense_worst, max_abs(b.flight.terminal));
  }
  std::printf("within 1e-3: seed-sized %d, dense %d of %d (dense worst %.3g)\n", seed_sized_within,
              dense_within, trials, dense_worst);
  EXPECT_EQ(dense_within, trials) << "worst " << dense_worst;
  EXPECT_LT(seed_sized_within, trials);  // the edges the denser field covers
}

TEST(IndirectGuidance, OrbitalGameMeetsTable511) {
  const Problem p = seed::make_orbital_pursuit();
  const ExtremalField field = generate_field(p, field_options(seed::orbital_pursuit_field()));
  ASSERT_EQ(field.failed(), 0);
  // Spline with a constant trend (the seed: spline, linear trend; both fly),
  // fitted directly to keep the suite short.
  const FeedbackLaw law =
      FeedbackLaw::fit(p, field, fixed_model(seed::orbital_pursuit_law(), Correlation::Spline, 0));
  EXPECT_EQ(law.model().sites(), 1281);  // Table 5.12: 21 × 61
  const OpenLoopReference ref(p, {}, std::nullopt, seed::orbital_pursuit_field().shooting_guess);
  // Table 5.11 {r_P, ϑ_P, r_E, ϑ_E} (the seed: |Ψ_PE| ≤ 7e-4, |ΔJ| ≤ 4.9e-3).
  for (const auto& s : std::vector<std::array<double, 2>>{
           {1.0125, 21.79}, {1.0024, 24.39}, {1.011, 17.3}, {1.0069, 21.6}}) {
    const std::vector<double> x0 = p.initial_state_from(std::vector{s[0], deg(s[1])});
    const Flight f = fly(p, law, ref, x0);
    std::printf("r_P %.4f theta_E %.2f: |Psi| %.3g |dJ| %.3g\n", s[0], s[1], f.psi, f.gap);
    EXPECT_LT(f.psi, 1e-3) << s[0];  // measured ≤ 2e-4
    EXPECT_LT(f.gap, 2e-3) << s[0];  // measured ≤ 6.4e-4
  }
}

namespace {
// The simple pursuit's field: the evader starts anywhere in [1, 1.5]² and
// the capture time is its distance from the pursuer at the origin (speeds
// 2 and 1), whatever the start.
struct SimpleMotionField : fieldguide::testing::SimpleMotionPursuit {
  ProblemInfo info() const {
    ProblemInfo i = SimpleMotionPursuit::info();
    i.field.box = {{0.0, 0.0}, {0.0, 0.0}, {1.0, 1.5}, {1.0, 1.5}};
    i.field.box_names = i.state_names;
    return i;
  }
};
}  // namespace

// A game that states no shooting guess: the field's nominal starts from the
// max-min swarm's checked saddle point, and every extremal then reaches the
// analytic capture time of its own start.
TEST(IndirectGuidance, AGameWithoutAGuessGetsItsFieldFromTheSwarmsSaddlePoint) {
  const Problem p{SimpleMotionField{}};
  FieldOptions o;
  o.extremals = 6;
  const ExtremalField field = generate_field(p, o);
  ASSERT_EQ(field.failed(), 0) << brief_report(field);
  for (const Extremal& e : field.extremals)
    EXPECT_NEAR(e.final_time, std::hypot(e.initial_state[2], e.initial_state[3]), 1e-8) << e.index;
}
