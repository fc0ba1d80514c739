// Bang-bang arcs, exact switch times and the switch-time feedback law,
// against closed-form minimum times and the two-link arm's mesh-converged
// optimum.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/c_export.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/law_evaluation.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/bang_bang_arcs.hpp"
#include "simple_problems.hpp"

using namespace fieldguide;

namespace {

// ẋ = v, v̇ = u, |u| ≤ 1, to rest at the origin in minimum time. Every start
// of the box has s = x + v|v|/2 > 0: brake first (u = −1) until
// t_1 = v + sqrt(x + v²/2), then u = +1 until t_f = v + 2 sqrt(x + v²/2).
struct BrakeThenAccelerate : fieldguide::testing::DoubleIntegratorMinTime {
  ProblemInfo info() const {
    ProblemInfo i = DoubleIntegratorMinTime::info();
    i.id = "double-integrator-min-time";
    i.field.box = {{0.5, 1.5}, {-0.5, 0.5}};
    return i;
  }
};

double switch_time(double x, double v) {
  return v + std::sqrt(x + v * v / 2);
}
double minimum_time(double x, double v) {
  return v + 2 * std::sqrt(x + v * v / 2);
}

// A collocation-like record of the optimum from (x, v): u = −1, one sample
// smeared across the switch, u = +1, and a switch time off by `error`.
Trajectory smeared_record(double x, double v, double error) {
  Trajectory tr({"x", "v"}, {"u"});
  const double t1 = switch_time(x, v) + error, tf = minimum_time(x, v);
  const double state[2] = {x, v};  // only the first sample's state is read
  for (int i = 0; i <= 20; ++i) {
    const double t = tf * i / 20.0;
    const double u = std::abs(t - t1) < tf / 40 ? 0.2 : t < t1 ? -1.0 : 1.0;
    tr.append(0, t, state, std::span<const double>(&u, 1));
  }
  return tr;
}

FieldOptions small_field(int extremals) {
  FieldOptions o;
  o.extremals = extremals;
  o.sites_per_extremal = 32;
  o.method = ExtremalMethod::Collocation;
  return o;
}

FeedbackLawOptions switch_time_options() {
  FeedbackLawOptions o;
  o.form = LawForm::SwitchTimes;
  return o;
}

}  // namespace

TEST(BangBangArcs, SwitchTimesAreSolvedToTheClosedFormMinimumTime) {
  const Problem problem{BrakeThenAccelerate{}};
  for (const auto& [x, v] : {std::pair{1.0, 0.0}, {1.3, -0.4}, {0.6, 0.45}}) {
    BangBangArcs arcs = bang_bang_arcs(problem, smeared_record(x, v, 0.03));
    ASSERT_EQ(arcs.durations.size(), 2u);
    EXPECT_EQ(arcs.switched, std::vector<int>{0});
    EXPECT_EQ(arcs.controls[0], std::vector<double>{-1.0});
    EXPECT_EQ(arcs.controls[1], std::vector<double>{1.0});
    EXPECT_EQ(arcs.structure({"u"}), "u - | u");
    // Read from the record, the switch is where u crosses 0: 0.03 late, to
    // within a sample's spacing.
    EXPECT_NEAR(arcs.durations[0], switch_time(x, v) + 0.03, minimum_time(x, v) / 20);
    const SwitchTimeSolve st = solve_switch_times(problem, arcs);
    ASSERT_TRUE(st.converged) << st.message;
    EXPECT_LE(st.residual, 1e-10);
    EXPECT_NEAR(arcs.durations[0], switch_time(x, v), 1e-9);
    EXPECT_NEAR(arcs.final_time(), minimum_time(x, v), 1e-9);
  }
}

TEST(BangBangArcs, OptimizedSwitchTimesDropAnArcTheOptimumDoesNotNeed) {
  // From (1, 0) with one switch too many (−1, +1, −1): the minimum time is
  // 2 (switch at 1) and the third arc shrinks to nothing.
  const Problem problem{BrakeThenAccelerate{}};
  ControlStructure s;
  s.kind = ControlKind::BangBang;
  s.start_levels = {-1};
  s.switch_times = {{0.8, 1.7}};
  BangBangArcs arcs = arcs_from_structure(problem, s, 2.3);
  ASSERT_EQ(arcs.durations.size(), 3u);
  const ArcOptimization opt = optimize_switch_times(problem, arcs);
  ASSERT_TRUE(opt.nlp.ok()) << opt.nlp.message;
  EXPECT_NEAR(opt.objective, 2.0, 1e-6);
  const BangBangArcs kept = without_negligible_arcs(problem, arcs, 1e-5);
  ASSERT_EQ(kept.durations.size(), 2u);
  BangBangArcs exact = kept;
  ASSERT_TRUE(solve_switch_times(problem, exact).converged);
  EXPECT_NEAR(exact.durations[0], 1.0, 1e-9);
  EXPECT_NEAR(exact.final_time(), 2.0, 1e-9);
  const OpenLoopProgram prog = program_from_arcs(problem, exact);
  EXPECT_EQ(prog.structure, "u starts -1, 1 switch");
  ASSERT_EQ(prog.chosen.switch_times[0].size(), 1u);
  EXPECT_NEAR(prog.chosen.switch_times[0][0], 1.0, 1e-9);
}

TEST(BangBangArcs, AProgramCountsOnlyTheSwitchesThatHappen) {
  const Problem problem{BrakeThenAccelerate{}};
  BangBangArcs arcs;
  arcs.start_time = 0.0;
  arcs.initial_state = {1.0, 0.0};
  // Off at once (a zero-length first arc), a switch pair at one instant
  // (a zero-length middle arc) and a switch at t_f (a zero-length last
  // arc): none of them happens, and the control is +1 throughout.
  arcs.controls = {{-1.0}, {1.0}, {-1.0}, {1.0}, {-1.0}};
  arcs.durations = {0.0, 0.5, 0.0, 0.5, 0.0};
  arcs.switched = {0, 0, 0, 0};
  const OpenLoopProgram prog = program_from_arcs(problem, arcs);
  EXPECT_EQ(prog.structure, "u starts +1, 0 switches");
  EXPECT_EQ(prog.chosen.start_levels, std::vector<int>{1});
  const double x[2] = {0, 0};
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    double u = 0;
    prog.law(0, t, x, std::span<double>(&u, 1));
    EXPECT_EQ(u, 1.0) << "t = " << t;
  }
  EXPECT_EQ(without_negligible_arcs(problem, arcs).durations.size(), 1u);
}

TEST(BangBangArcs, RefusesAControlThatIsNotBangBang) {
  const Problem problem{BrakeThenAccelerate{}};
  Trajectory tr({"x", "v"}, {"u"});
  const double state[2] = {1.0, 0.0};
  for (int i = 0; i <= 20; ++i) {
    const double u = i < 5 ? -1.0 : i < 12 ? 0.3 : 1.0;  // an interior arc of 7 samples
    tr.append(0, 0.1 * i, state, std::span<const double>(&u, 1));
  }
  try {
    bang_bang_arcs(problem, tr);
    FAIL() << "an interior control was read as bang-bang";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("off its bounds"), std::string::npos) << e.what();
  }
}

TEST(SwitchTimeLaw, FliesEveryStartToItsClosedFormMinimumTime) {
  const Problem problem{BrakeThenAccelerate{}};
  const ExtremalField field = generate_field(problem, small_field(8));
  KrigingFitSummary summary;
  const FeedbackLaw law = FeedbackLaw::fit(problem, field, switch_time_options(), &summary);
  ASSERT_EQ(law.form(), LawForm::SwitchTimes);
  ASSERT_EQ(law.arcs().size(), 2u);
  EXPECT_EQ(law.arcs()[0].control, std::vector<double>{-1.0});
  EXPECT_EQ(law.responses(), std::vector<std::string>{"t_go"});
  for (const std::string& w : summary.warnings)
    EXPECT_EQ(w.find("left out"), std::string::npos) << w;
  // The kriging law of u on this field misses (LawSelection.
  // BangBangMinimumTimeMissesTheTargetAndSaysSo); this one lands.
  const FeedbackLaw reread = FeedbackLaw::from_json(problem, law.to_json(), "law.json");
  for (const std::vector<double>& x0 : random_starts(problem, 20, 7)) {
    const ClosedLoopResult r = fly_closed_loop(problem, law, x0);
    ASSERT_TRUE(r.reached()) << "from (" << x0[0] << ", " << x0[1] << "): miss " << r.miss << ", "
                             << r.flight.message;
    // Ten times inside the guidance target (measured: at most 2.9e-5).
    EXPECT_LE(r.miss, 1e-4);
    EXPECT_NEAR(r.flight.final_time, minimum_time(x0[0], x0[1]), 1e-4);
    const ClosedLoopResult again = fly_closed_loop(problem, reread, x0);
    EXPECT_EQ(again.flight.final_time, r.flight.final_time);
    EXPECT_EQ(again.miss, r.miss);
  }
  // What it cannot do, it refuses.
  ClosedLoopOptions hold;
  hold.hold_period = 0.01;
  EXPECT_THROW(fly_closed_loop(problem, law, problem.info().initial_state, hold), Error);
  EXPECT_THROW(export_law_c(law, "law"), Error);
}

TEST(SwitchTimeLaw, RefusesAFieldWhoseExtremalsSwitchDifferently) {
  // Across x = 0 the optimum starts with u = +1 on one side and −1 on the other.
  struct BothSides : BrakeThenAccelerate {
    ProblemInfo info() const {
      ProblemInfo i = BrakeThenAccelerate::info();
      i.field.box = {{-1.0, 1.0}, {0.0, 0.0}};
      return i;
    }
  };
  const Problem problem{BothSides{}};
  const ExtremalField field = generate_field(problem, small_field(6));
  try {
    FeedbackLaw::fit(problem, field, switch_time_options());
    FAIL() << "a field of two structures gave one switch-time law";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("switch the same way"), std::string::npos) << e.what();
  }
}

TEST(SwitchTimeLaw, RefusesResponsesOtherThanTimeToGo) {
  FeedbackLawOptions o = switch_time_options();
  o.responses = {"u", "t_go"};
  const Problem problem{BrakeThenAccelerate{}};
  const ExtremalField field = generate_field(problem, small_field(3));
  EXPECT_THROW(FeedbackLaw::fit(problem, field, o), Error);
  LawRecipe r;
  r.form = LawForm::SwitchTimes;
  r.responses = {"u"};
  EXPECT_THROW(r.validate(), Error);
  EXPECT_EQ(law_form_from_string("switch-times"), LawForm::SwitchTimes);
  EXPECT_THROW(law_form_from_string("arcs"), Error);
}

// Issue #19 item 3 on the seed's two-link arm (§3.6, a box of initial joint
// angles): the recipe's switch-time law meets the guidance target in
// validation, and from the nominal start lands on the mesh-converged minimum
// time, 2.98228–2.98230 (PSOPT's refined figure 2.98230), not on the field's
// 50-node one.
TEST(SwitchTimeLaw, TwoLinkArmMeetsTheTargetAndFliesTheConvergedMinimumTime) {
  const Problem problem = seed::make_two_link_arm();
  FieldOptions fo = field_options(seed::two_link_arm_field());
  fo.extremals = 12;
  const ExtremalField field = generate_field(problem, fo);
  const LawSelection s =
      select_validated_law(problem, field, selection_options(seed::law_recipe("two-link-arm")));
  ASSERT_TRUE(s.met()) << "best score " << s.best_score;
  ASSERT_EQ(s.law.form(), LawForm::SwitchTimes);
  ASSERT_EQ(s.law.arcs().size(), 4u);  // Table 3.9: u2, u1, u2
  const ClosedLoopResult nominal = fly_closed_loop(problem, s.law, problem.info().initial_state);
  ASSERT_TRUE(nominal.reached()) << nominal.miss;
  EXPECT_NEAR(nominal.flight.final_time, 2.98229, 2e-5);
  int reached = 0;
  const std::vector<std::vector<double>> starts = random_starts(problem, 10, 3);
  for (const std::vector<double>& x0 : starts)
    reached += fly_closed_loop(problem, s.law, x0).reached() ? 1 : 0;
  EXPECT_EQ(reached, 10);
}
