// The feedback-guidance pipeline on the seed's §5.2 orbit insertion: field of
// extremals (resumable), kriging law, closed loop against re-solved open-loop
// optima and the seed's Tables 5.1–5.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/interval.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/law_evaluation.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/guidance/open_loop_reference.hpp"
#include "fieldguide/guidance/remote_workers.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/swarm_solver.hpp"
#include "fieldguide/transcribe/switching_function.hpp"
#include "loopback_workers.hpp"
#include "simple_problems.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"

using namespace fieldguide;
using fieldguide::testing::flown_sites_miss;
using fieldguide::testing::max_abs;
namespace fs = std::filesystem;

namespace {

struct Pipeline {
  Problem problem = seed::make_orbit_insertion();
  ExtremalField field;
  LawSelection selection;
  FeedbackLaw law;
  Pipeline() {
    field = generate_field(problem, field_options(seed::orbit_insertion_field()));
    selection =
        select_validated_law(problem, field, selection_options(seed::orbit_insertion_law()));
    law = selection.law;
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
  FeedbackLawOptions o = law_options(seed::orbit_insertion_law());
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
    ASSERT_TRUE(fb.integrated()) << fb.flight.message;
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
  ASSERT_TRUE(fb.integrated()) << fb.flight.message;
  EXPECT_LT(max_abs(fb.flight.terminal), 1e-3);
  CollocationOptions o;
  o.initial_state = x0;
  const CollocationSolution ol = solve_gauss_collocation(p.problem, std::nullopt, o);
  const SimulationResult cont = fly_open_loop(p.problem, ol.trajectory, x0, d);
  EXPECT_NEAR(std::abs(cont.terminal[0]), 3.21e-2, 0.1 * 3.21e-2);
  EXPECT_NEAR(std::abs(cont.terminal[1]), 9.81e-2, 0.1 * 9.81e-2);
  EXPECT_NEAR(std::abs(cont.terminal[2]), 3.72e-2, 0.1 * 3.72e-2);
}

// A field's report counts its failures, lists each with its reason, and
// warns; the spread of t_f and J is over the solved extremals only.
TEST(Guidance, AFieldsReportListsEachFailureAndWarns) {
  ExtremalField f;
  f.method = ExtremalMethod::Indirect;
  for (int i = 0; i < 8; ++i) {
    Extremal e;
    e.index = i;
    e.status = i % 3 == 1 ? ExtremalStatus::ShootingFailed : ExtremalStatus::Solved;
    e.detail = e.ok() ? "converged" : "iteration limit at max |F| 0.3";
    e.start = "neighbour";
    e.final_time = 1.0 + i;
    e.objective = e.ok() ? 10.0 + i : -99.0;  // a failed one's J is not a result
    f.extremals.push_back(e);
  }
  const std::string r = brief_report(f);
  EXPECT_EQ(r.rfind("Field of extremals: 5 of 8 solved by indirect shooting, 3 failed\n", 0), 0u)
      << r;
  EXPECT_NE(r.find("final time  1 to 7\n"), std::string::npos) << r;
  EXPECT_NE(r.find("objective   10 to 16 (minimized J)"), std::string::npos) << r;
  EXPECT_NE(r.find("#4 shooting-failed: iteration limit at max |F| 0.3 (from neighbour)"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("warning: 3 extremal(s) failed"), std::string::npos) << r;
}

TEST(Guidance, InterruptedFieldResumesWithoutLossOrDuplication) {
  const Problem problem = seed::make_orbit_insertion();
  const fieldguide::testing::TempDir dir("field_resume");
  FieldOptions o = field_options(seed::orbit_insertion_field());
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
  // The report says what was read back and what was solved, and no failure.
  const std::string report = brief_report(resumed);
  EXPECT_EQ(
      report.rfind("Field of extremals: 8 of 8 solved by Gauss collocation, 0 failed (3 read back "
                   "from the file)\n",
                   0),
      0u)
      << report;
  EXPECT_EQ(report.find("warning"), std::string::npos) << report;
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

TEST(Guidance, OneLawServesSeveralThreadsEachWithItsOwnWorkspace) {
  // evaluate() is const and writes only into the workspace it is given, so
  // two threads flying one law get what one thread gets, bit for bit.
  const Pipeline& p = pipeline();
  std::vector<std::vector<double>> states;
  for (int k = 0; k < 400; ++k)
    states.push_back({0.01 * (k % 20), 0.02 * (k % 7), 0.8 + 0.001 * k, 0.1 + 0.0005 * k});
  auto sweep = [&](std::size_t begin, std::size_t step, std::vector<double>& out) {
    FeedbackLaw::Workspace ws = p.law.workspace();
    std::vector<double> u(1);
    for (std::size_t k = begin; k < states.size(); k += step) {
      double t_go;
      p.law.evaluate(0.0, states[k], u, t_go, ws);
      out[k] = u[0] + 1e3 * t_go;
    }
  };
  std::vector<double> serial(states.size()), shared(states.size());
  sweep(0, 1, serial);
  { std::jthread even(sweep, 0, 2, std::ref(shared)), odd(sweep, 1, 2, std::ref(shared)); }
  EXPECT_EQ(serial, shared);
}

TEST(Guidance, LawFileRoundTripsAndIsValidated) {
  const Pipeline& p = pipeline();
  const std::string text = p.law.to_json();
  const FeedbackLaw back = FeedbackLaw::from_json(p.problem, text, "law.json");
  std::vector<double> u1(1), u2(1);
  double g1, g2;
  const std::vector<double> x = {0.1, 0.2, 1.0, 0.3};
  FeedbackLaw::Workspace w1 = p.law.workspace(), w2 = back.workspace();
  p.law.evaluate(0.3, x, u1, g1, w1);
  back.evaluate(0.3, x, u2, g2, w2);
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
    FieldOptions o = field_options(seed::orbit_insertion_field());
    o.extremals = 2;
    o.sites = sites;
    const ExtremalField f = generate_field(p, o);
    std::vector<double> m;
    for (const Extremal& e : f.extremals) {
      EXPECT_TRUE(e.ok()) << to_string(e.status) << ": " << e.detail;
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

namespace {
// Ψ recomputed from the flight's end point, independently of the verdict.
double miss_at_end(const Problem& p, const ClosedLoopResult& r) {
  std::vector<double> psi(p.sizes().terminal);
  p.terminal<double>(r.flight.final_time, r.flight.final_state, {}, psi);
  return max_abs(psi);
}
}  // namespace

TEST(ClosedLoopVerdict, ReachedMissedAndIntegrationFailedAreTold) {
  const Pipeline& p = pipeline();
  const std::vector<double> x0 = {0.1265, 0.0906, 0, 0};  // Table 5.1's first start
  const ClosedLoopResult fb = fly_closed_loop(p.problem, p.law, x0);
  ASSERT_TRUE(fb.integrated()) << fb.flight.message;
  EXPECT_EQ(fb.tolerance, 1e-3);  // the documented default
  EXPECT_DOUBLE_EQ(fb.miss, miss_at_end(p.problem, fb));
  EXPECT_EQ(fb.inequality_violation, 0.0);  // §5.2 has no terminal inequality
  ASSERT_LT(fb.miss, 1e-3);
  EXPECT_EQ(fb.status, FlightStatus::Reached);
  EXPECT_TRUE(fb.reached());
  // The same flight judged against a target it cannot meet: the same miss,
  // a miss verdict, and the integration still finished.
  ClosedLoopOptions strict;
  strict.target_tolerance = fb.miss / 2;
  const ClosedLoopResult tight = fly_closed_loop(p.problem, p.law, x0, strict);
  EXPECT_DOUBLE_EQ(tight.miss, fb.miss);
  EXPECT_EQ(tight.status, FlightStatus::Missed);
  EXPECT_TRUE(tight.integrated());
  EXPECT_FALSE(tight.reached());
  EXPECT_STREQ(to_string(tight.status), "missed");
  // A flight cut off at half its predicted time never reaches t_go = 0.
  ClosedLoopOptions short_flight;
  short_flight.max_time_factor = 0.5;
  const ClosedLoopResult cut = fly_closed_loop(p.problem, p.law, x0, short_flight);
  EXPECT_EQ(cut.status, FlightStatus::IntegrationFailed);
  EXPECT_FALSE(cut.integrated());
  EXPECT_GT(cut.miss, 1e-2);  // measured from where it stopped
  EXPECT_STREQ(to_string(cut.status), "integration-failed");
  ClosedLoopOptions nonsense;
  nonsense.target_tolerance = 0.0;
  EXPECT_THROW(fly_closed_loop(p.problem, p.law, x0, nonsense), Error);
}

namespace {
// §5.2's orbit insertion with one more requirement at the end, a floor
// Y_f ≥ 0.41 that its optimum (Y_f = 0.4) cannot meet: the §5.2 law lands on
// Ψ and violates g by 0.01.
struct OrbitInsertionWithAFloor {
  static constexpr int kStates = 4, kControls = 1, kTerminal = 3, kTerminalInequality = 1;
  ProblemInfo info() const {
    ProblemInfo i = seed::make_orbit_insertion().info();
    i.id = "orbit-insertion-floor";
    i.terminal_inequality_names = {"0.41 - Y"};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using namespace fieldguide::math;
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = 2.0 * cos(u[0]);
    dx[3] = 2.0 * sin(u[0]) - 1.0;
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[1] - 0.4;
    psi[1] = xf[2] - 2.0;
    psi[2] = xf[3];
  }
  template <typename T>
  void terminal_inequality(const T&, std::span<const T> xf, std::span<const T>,
                           std::span<T> g) const {
    g[0] = 0.41 - xf[1];
  }
};
}  // namespace

TEST(ClosedLoopVerdict, ATerminalInequalityViolatedAtTheEndIsAMiss) {
  const Pipeline& p = pipeline();
  const Problem floor{OrbitInsertionWithAFloor{}};
  const std::vector<double> x0 = {0.1265, 0.0906, 0, 0};
  const ClosedLoopResult plain = fly_closed_loop(p.problem, p.law, x0);
  const ClosedLoopResult fb = fly_closed_loop(floor, p.law, x0);
  ASSERT_TRUE(fb.integrated()) << fb.flight.message;
  // The same flight: Ψ met, g violated by 0.41 − Y_f.
  EXPECT_DOUBLE_EQ(fb.miss, plain.miss);
  ASSERT_LT(fb.miss, 1e-3);
  EXPECT_DOUBLE_EQ(fb.inequality_violation, 0.41 - fb.flight.final_state[1]);
  EXPECT_NEAR(fb.inequality_violation, 0.01, 1e-3);
  EXPECT_EQ(fb.status, FlightStatus::Missed);
  EXPECT_EQ(plain.status, FlightStatus::Reached);
}

TEST(LawSelection, SeedFieldMeetsTheTargetAndReportsEveryCandidate) {
  const Pipeline& p = pipeline();
  const LawSelection& s = p.selection;
  EXPECT_EQ(s.status, LawSelectionStatus::Met);
  EXPECT_EQ(s.target, 1e-3);
  EXPECT_EQ(s.validation_starts, 5);
  ASSERT_FALSE(s.candidates.empty());
  double best = kInf;
  for (const LawValidation& v : s.candidates) best = std::min(best, v.score);
  EXPECT_EQ(s.best_score, best);
  EXPECT_LE(s.best_score, s.target);
  // The choice is deterministic: a second selection makes the same one.
  const LawSelection again =
      select_validated_law(p.problem, p.field, selection_options(seed::orbit_insertion_law()));
  const std::vector<LawValidation>& val = again.candidates;
  const FeedbackLaw& law = again.law;
  EXPECT_EQ(val.size(), s.candidates.size());
  EXPECT_EQ(law.model().theta(), s.law.model().theta());
  EXPECT_EQ(law.model().correlation(), s.law.model().correlation());
  // One candidate (one correlation, one degree): nothing is flown, so nothing is claimed.
  LawSelectionOptions single = selection_options(seed::orbit_insertion_law());
  single.correlations = {Correlation::Gaussian};
  single.regressions = {2};
  const LawSelection one = select_validated_law(p.problem, p.field, single);
  EXPECT_EQ(one.status, LawSelectionStatus::NotValidated);
  EXPECT_TRUE(one.candidates.empty());
  EXPECT_EQ(one.best_score, kInf);
  EXPECT_NE(brief_report(one).find("not validated in closed loop"), std::string::npos);
  EXPECT_EQ(brief_report(s).rfind("Feedback law: target met (score ", 0), 0u) << brief_report(s);
}

namespace {
// Rest-to-rest in minimum time, |u| ≤ 1: the optimal control is bang-bang
// (full braking then full thrust, or the reverse) with one switch on the
// curve x = −v|v|/2. A kriging law is smooth, so it blurs the switch.
struct MinimumTimeDoubleIntegrator : fieldguide::testing::DoubleIntegratorMinTime {
  ProblemInfo info() const {
    ProblemInfo i = DoubleIntegratorMinTime::info();
    i.id = "double-integrator-min-time";
    i.field.box = {{0.5, 1.5}, {-0.5, 0.5}};
    return i;
  }
  // Its swarm: bang-bang, one switch.
  static SwarmSolveOptions swarm() {
    SwarmSolveOptions o;
    o.shooting.parameterization.control = ControlKind::BangBang;
    o.shooting.parameterization.max_switches = 1;
    return o;
  }
  // 8 extremals by collocation, 32 sites each.
  static FieldRecipe field() {
    FieldRecipe r;
    r.extremals = 8;
    r.sites_per_extremal = 32;
    r.method = ExtremalMethod::Collocation;
    return r;
  }
};
}  // namespace

TEST(LawSelection, BangBangMinimumTimeMissesTheTargetAndSaysSo) {
  const Problem problem{MinimumTimeDoubleIntegrator{}};
  const ExtremalField field =
      generate_field(problem, field_options(MinimumTimeDoubleIntegrator::field()));
  ASSERT_GE(static_cast<int>(field.extremals.size()) - field.failed(), 5);
  // The field is right: each extremal's t_f is the closed-form minimum time
  // (s = x + v|v|/2 > 0: brake first, t_f = v + 2 sqrt(x + v²/2); else the
  // mirror image), so what follows is the law's failure, not the field's.
  // (Within 0.2 %: a collocation polynomial cannot jump at the switch;
  // measured up to 9.4e-4 relative, never below the true minimum.)
  for (const Extremal& e : field.extremals) {
    if (!e.ok()) continue;
    const double x = e.initial_state[0], v = e.initial_state[1];
    const double tf = x + v * std::abs(v) / 2 > 0 ? v + 2 * std::sqrt(x + v * v / 2)
                                                  : -v + 2 * std::sqrt(-x + v * v / 2);
    EXPECT_NEAR(e.final_time, tf, 2e-3 * tf) << "from (" << x << ", " << v << ")";
    EXPECT_GT(e.final_time, tf - 1e-6)
        << "faster than the minimum time from (" << x << ", " << v << ")";
  }
  const LawSelection s = select_validated_law(problem, field, {});
  EXPECT_EQ(s.status, LawSelectionStatus::NotMet);
  EXPECT_FALSE(s.met());
  EXPECT_STREQ(to_string(s.status), "not-met");
  ASSERT_FALSE(s.candidates.empty());
  double best = kInf;
  for (const LawValidation& v : s.candidates) {
    EXPECT_GT(v.score, s.target) << to_string(v.correlation) << ", d = " << v.regression;
    best = std::min(best, v.score);
  }
  EXPECT_EQ(s.best_score, best);
  std::printf("  bang-bang law: best score %.3g of %zu candidates\n", s.best_score,
              s.candidates.size());
  // Its report says so first, with the score against the target, and lists
  // every candidate with its score.
  const std::string report = full_report(s);
  EXPECT_EQ(report.rfind("Feedback law: TARGET NOT MET (score ", 0), 0u) << report;
  EXPECT_NE(report.find("against 0.001 over 5 validation starts"), std::string::npos) << report;
  std::size_t listed = 0;
  for (std::size_t at = report.find("  candidate   "); at != std::string::npos;
       at = report.find("  candidate   ", at + 1))
    ++listed;
  EXPECT_EQ(listed, s.candidates.size()) << report;
  EXPECT_EQ(full_report(s).rfind(brief_report(s), 0), 0u);
  // The law is still the best there was, for whoever wants it anyway.
  EXPECT_GT(s.law.model().sites(), 0);
  // Flown from random starts, its evaluation says the flights missed.
  LawEvaluationOptions eo;
  eo.trials = 10;
  const LawEvaluation ev = evaluate_law(problem, s.law, OpenLoopReference(problem, {}), eo);
  EXPECT_EQ(ev.status, LawEvaluationStatus::SomeMissed);
  EXPECT_LT(ev.reached, ev.trials);
  EXPECT_GT(ev.worst_miss, ev.tolerance);
  EXPECT_NE(ev.brief_report().find("missed"), std::string::npos) << ev.brief_report();
  // No terminal inequalities here: the target is |Psi| alone, and says so.
  EXPECT_FALSE(ev.judges_inequalities);
  EXPECT_NE(ev.brief_report().find("flights within 1e-03 (max |Psi|); "), std::string::npos)
      << ev.brief_report();
  std::printf("  bang-bang law: %s\n", ev.brief_report().c_str());
}

TEST(LawSelection, ASwitchingFunctionLawSetsTheControlFromTheSignOfDhDu) {
  // The same field; the law predicts ∂H/∂u = λ_v, continuous across the
  // switch, and sets u from its sign. At every site where the extremal's
  // control is at a bound and its ∂H/∂u is clear of the switching layer, the
  // law gives that bound: the sign convention and the costates agree. (Not
  // at the end points: every extremal ends at the origin, where the sites are
  // merged into one whose ∂H/∂u is the mean of theirs.)
  const Problem problem{MinimumTimeDoubleIntegrator{}};
  const ExtremalField field =
      generate_field(problem, field_options(MinimumTimeDoubleIntegrator::field()));
  FeedbackLawOptions o;
  o.responses = {"switching_u", "t_go"};
  const FeedbackLaw law = FeedbackLaw::fit(problem, field, o);
  ASSERT_EQ(law.response_kinds(),
            (std::vector<LawResponse>{LawResponse::Switching, LawResponse::TimeToGo}));
  EXPECT_TRUE(law.has_switching());
  const double layer = law.switching_layers()[0];
  EXPECT_GT(layer, 0.0);
  EXPECT_EQ(law.switching_layers()[1], 0.0);
  FeedbackLaw::Workspace ws = law.workspace();
  int checked = 0, agree = 0;
  for (const Extremal& e : field.extremals) {
    const Trajectory& tr = e.trajectory;
    for (std::size_t i = 0; i + 1 < tr.size(); ++i) {
      double s = 0, u = 0, tgo = 0;
      switching_function(problem, 0, tr.time(i), tr.state(i), tr.control(i), tr.costate(i), {},
                         std::span<double>(&s, 1));
      const double ue = tr.control(i)[0];
      if (std::abs(std::abs(ue) - 1) > 1e-6 || std::abs(s) < 10 * layer) continue;
      ++checked;
      EXPECT_NEAR(s > 0 ? -1.0 : 1.0, ue, 1e-6) << "the extremal's own sign, t = " << tr.time(i);
      law.evaluate(tr.time(i), tr.state(i), std::span<double>(&u, 1), tgo, ws);
      agree += std::abs(u - ue) <= 1e-6;
    }
  }
  std::printf("  switching law: %d of %d saturated sites give the extremal's bound\n", agree,
              checked);
  EXPECT_GT(checked, 100);
  // All but at most 1 %: the law is not an exact interpolant where another
  // extremal's braking arc (on the switching curve, with ∂H/∂u of the other
  // sign) runs close by (measured: 234 of 235; the one site is 0.07 from the
  // curve).
  EXPECT_GE(agree, checked - checked / 100);
  // The law file keeps what the law predicts and its layer.
  const FeedbackLaw back = FeedbackLaw::from_json(problem, law.to_json(), "law.json");
  EXPECT_EQ(back.response_kinds(), law.response_kinds());
  EXPECT_EQ(back.switching_layers(), law.switching_layers());
  nlohmann::json damaged = nlohmann::json::parse(law.to_json());
  damaged["switching_layer"] = {-1.0, 0.0};
  EXPECT_THROW_MSG(FeedbackLaw::from_json(problem, damaged.dump(), "law.json"),
                   "'switching_layer' must be 2 non-negative numbers");
  damaged.erase("switching_layer");
  EXPECT_THROW_MSG(FeedbackLaw::from_json(problem, damaged.dump(), "law.json"),
                   "'switching_layer'");
  // A name that is neither a control, its switching function nor t_go.
  o.responses = {"switching_w", "t_go"};
  EXPECT_THROW_MSG(FeedbackLaw::fit(problem, field, o), "its switching function or t_go");
}

TEST(LawSelection, TheTwoLinkArmsCostatesGiveItsTorquesSign) {
  // Two controls through a nonlinear mass matrix: wherever a torque of the
  // arm's field is at a bound, ∂H/∂u from collocation's costates has the
  // sign that puts it there.
  const Problem arm = seed::make_two_link_arm();
  const ExtremalField field = generate_field(arm, field_options(seed::two_link_arm_field()));
  ASSERT_EQ(field.failed(), 0);
  int saturated = 0, agree = 0;
  for (const Extremal& e : field.extremals) {
    const Trajectory& tr = e.trajectory;
    for (std::size_t i = 0; i < tr.size(); ++i) {
      double s[2];
      switching_function(arm, 0, tr.time(i), tr.state(i), tr.control(i), tr.costate(i), {}, s);
      for (int k = 0; k < 2; ++k) {
        const double u = tr.control(i)[k];
        if (std::abs(std::abs(u) - 1) > 1e-3) continue;
        ++saturated;
        agree += (u > 0) == (s[k] < 0);
      }
    }
  }
  std::printf("  two-link arm: dH/du has the torque's sign at %d of %d saturated sites\n", agree,
              saturated);
  EXPECT_GT(saturated, 2000);
  EXPECT_EQ(agree, saturated);
}

namespace {
// A one-dimensional chase, pursuer control up, evader control ue.
struct Chase {
  static constexpr int kStates = 1, kControls = 2, kTerminal = 1;
  ProblemInfo info() const {
    ProblemInfo i;
    i.id = "chase";
    i.state_names = {"d"};
    i.control_names = {"up", "ue"};
    i.phases = {{"only", {0.1, 10.0}, {{-1.0, 1.0}, {-0.5, 0.5}}, {}}};
    i.initial_state = {1.0};
    i.control_player = {0, 1};
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    dx[0] = u[1] - u[0];
  }
  template <typename T>
  T mayer(const T& tf, std::span<const T>, std::span<const T>) const {
    return tf;
  }
  template <typename T>
  void terminal(const T&, std::span<const T> xf, std::span<const T>, std::span<T> psi) const {
    psi[0] = xf[0];
  }
};
}  // namespace

TEST(LawSelection, ASwitchingFunctionLawNeedsFiniteBoundsAndCostates) {
  struct Unbounded : MinimumTimeDoubleIntegrator {
    ProblemInfo info() const {
      ProblemInfo i = MinimumTimeDoubleIntegrator::info();
      i.phases[0].control_bounds[0] = {-kInf, kInf};
      return i;
    }
    // A bang-bang parameterization needs finite bounds: a spline for this one.
    static SwarmSolveOptions swarm() {
      SwarmSolveOptions o = MinimumTimeDoubleIntegrator::swarm();
      o.shooting.parameterization.control = ControlKind::BSpline;
      return o;
    }
  };
  const Problem unbounded{Unbounded{}};
  ExtremalField field;
  field.problem = unbounded.id();
  FeedbackLawOptions o;
  o.responses = {"switching_u", "t_go"};
  EXPECT_THROW_MSG(FeedbackLaw::fit(unbounded, field, o), "needs finite bounds on 'u'");
  // A field whose trajectories carry no costates cannot give ∂H/∂u.
  const Problem problem{MinimumTimeDoubleIntegrator{}};
  ExtremalField bare = generate_field(problem, field_options(MinimumTimeDoubleIntegrator::field()));
  for (Extremal& e : bare.extremals) {
    Trajectory t(e.trajectory.state_names(), e.trajectory.control_names());
    for (std::size_t i = 0; i < e.trajectory.size(); ++i)
      t.append(0, e.trajectory.time(i), e.trajectory.state(i), e.trajectory.control(i));
    e.trajectory = t;
  }
  EXPECT_THROW_MSG(FeedbackLaw::fit(problem, bare, o), "needs the extremals' costates");
  o.switching_layer = 1.5;
  EXPECT_THROW_MSG(FeedbackLaw::fit(problem, bare, o), "switching_layer must be in [0, 1)");
  // A game's evader maximizes H: its switching function reads the other way
  // round, which nothing tests yet, so it is refused.
  const Problem game{Chase{}};
  ExtremalField chase;
  chase.problem = game.id();
  o.switching_layer = 1e-3;
  o.responses = {"switching_ue", "t_go"};
  EXPECT_THROW_MSG(FeedbackLaw::fit(game, chase, o), "evader's switching function");
}

TEST(LawEvaluation, TheSeedsLawReachesEveryRandomStartAndCountsEveryTrial) {
  // §5.2 orbit insertion (1000 of 1000 in docs/benchmarks.md); 20 starts here.
  const Pipeline& p = pipeline();
  OpenLoopReference reference(p.problem, {});
  reference.use_field(p.field);
  LawEvaluationOptions eo;
  eo.trials = 20;
  int calls = 0;
  eo.on_trial = [&](int i, const LawTrial& t) {
    EXPECT_EQ(i, calls++);
    EXPECT_TRUE(t.completed());
    EXPECT_TRUE(t.open_loop.ok()) << t.open_loop.describe();
  };
  const LawEvaluation ev = evaluate_law(p.problem, p.law, reference, eo);
  EXPECT_EQ(calls, 20);
  EXPECT_EQ(ev.status, LawEvaluationStatus::AllReached) << ev.brief_report();
  EXPECT_EQ(ev.not_completed, 0);
  EXPECT_EQ(ev.without_optimum, 0);
  EXPECT_LE(ev.worst_miss, 1e-3);
  EXPECT_LE(ev.median_cost_gap, ev.worst_cost_gap);
  EXPECT_LT(ev.worst_cost_gap, 1e-3);
  // The starts are the documented ones: uniform in the box, seed 1.
  EXPECT_EQ(random_starts(p.problem, 20, 1), random_starts(p.problem, 20, 1));
  EXPECT_NE(random_starts(p.problem, 20, 1), random_starts(p.problem, 20, 2));
  // A start of the wrong size is refused before anything flies.
  eo.starts = {{0.1, 0.0}};
  EXPECT_THROW(evaluate_law(p.problem, p.law, reference, eo), Error);
}

namespace {
// Exactly equal, NaN equal to NaN (a cost gap without an optimum).
bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

void expect_same_trajectory(const Trajectory& a, const Trajectory& b, const char* what, int i) {
  ASSERT_EQ(a.size(), b.size()) << what << " of trial " << i;
  EXPECT_EQ(a.times(), b.times()) << what << " of trial " << i;
  EXPECT_EQ(a.state_names(), b.state_names()) << what << " of trial " << i;
  EXPECT_EQ(a.has_costates(), b.has_costates()) << what << " of trial " << i;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto xa = a.state(k), xb = b.state(k), ua = a.control(k), ub = b.control(k);
    ASSERT_TRUE(std::equal(xa.begin(), xa.end(), xb.begin()) && a.phase(k) == b.phase(k) &&
                std::equal(ua.begin(), ua.end(), ub.begin()))
        << what << " of trial " << i << ", sample " << k;
  }
}

void expect_same_trial(const LawTrial& a, const LawTrial& b, int i) {
  EXPECT_EQ(a.initial_state, b.initial_state) << i;
  EXPECT_EQ(a.error, b.error) << i;
  EXPECT_EQ(a.flight.status, b.flight.status) << i;
  EXPECT_EQ(a.flight.end, b.flight.end) << i;
  EXPECT_EQ(a.flight.miss, b.flight.miss) << i;
  EXPECT_EQ(a.flight.flight.terminal, b.flight.flight.terminal) << i;
  EXPECT_EQ(a.flight.flight.objective, b.flight.flight.objective) << i;
  EXPECT_EQ(a.flight.flight.stats.steps, b.flight.flight.stats.steps) << i;
  EXPECT_EQ(a.open_loop.status, b.open_loop.status) << i;
  EXPECT_EQ(a.open_loop.detail, b.open_loop.detail) << i;
  EXPECT_EQ(a.open_loop.objective, b.open_loop.objective) << i;
  EXPECT_TRUE(same(a.cost_gap, b.cost_gap)) << i << ": " << a.cost_gap << " vs " << b.cost_gap;
  EXPECT_TRUE(same(a.peak_path, b.peak_path)) << i;
  expect_same_trajectory(a.flight.flight.trajectory, b.flight.flight.trajectory, "flight", i);
  expect_same_trajectory(a.open_loop.trajectory, b.open_loop.trajectory, "optimum", i);
}

void expect_same_statistics(const LawEvaluation& a, const LawEvaluation& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.reached, b.reached);
  EXPECT_EQ(a.not_completed, b.not_completed);
  EXPECT_EQ(a.without_optimum, b.without_optimum);
  EXPECT_EQ(a.worst_miss, b.worst_miss);
  EXPECT_EQ(a.worst_cost_gap, b.worst_cost_gap);
  EXPECT_EQ(a.median_cost_gap, b.median_cost_gap);
}
}  // namespace

TEST(LawEvaluation, TrialsFlownByRemoteWorkersAreTheTrialsFlownHere) {
  // The protocol MPI ranks run (guide under mpirun), with workers on
  // threads: each trial comes back as one line and is the trial flown here,
  // trajectories included, handed to on_trial in order; so are the
  // statistics. One start lies far outside the box, so that not every trial
  // is a clean hit.
  const Pipeline& p = pipeline();
  OpenLoopReference reference(p.problem, {});
  reference.use_field(p.field);
  LawEvaluationOptions eo;
  eo.starts = random_starts(p.problem, 4, 7);
  std::vector<double> far = eo.starts[0];
  for (double& v : far) v *= 1.5;
  eo.starts.push_back(far);
  eo.flight.disturbances = {{0.5, std::vector<double>(far.size(), 0.01)}};
  std::vector<LawTrial> here;
  eo.on_trial = [&](int i, const LawTrial& t) {
    EXPECT_EQ(i, static_cast<int>(here.size()));
    here.push_back(t);
  };
  const LawEvaluation serial = evaluate_law(p.problem, p.law, reference, eo);
  ASSERT_EQ(here.size(), eo.starts.size());
  std::printf("  here: %s\n", serial.brief_report().c_str());
  for (int workers : {1, 3}) {
    std::vector<LawTrial> there;
    LawEvaluationOptions remote = eo;
    remote.on_trial = [&](int i, const LawTrial& t) {
      EXPECT_EQ(i, static_cast<int>(there.size()));
      there.push_back(t);
    };
    LawEvaluation ev;
    {
      fieldguide::testing::LoopbackWorkers pool(workers, [&](TaskSource& source) {
        serve_law_evaluation(p.problem, p.law, reference, eo, source);
      });
      remote.workers = &pool;
      ev = evaluate_law(p.problem, p.law, reference, remote);
    }
    ASSERT_EQ(there.size(), here.size()) << workers << " workers";
    for (std::size_t i = 0; i < here.size(); ++i)
      expect_same_trial(here[i], there[i], static_cast<int>(i));
    expect_same_statistics(ev, serial);
    EXPECT_EQ(ev.brief_report(), serial.brief_report()) << workers << " workers";
  }
}

namespace {
// One worker in the calling thread whose answers are damaged on the way.
class DamagingWorker final : public RemoteWorkers {
 public:
  DamagingWorker(std::function<std::string(int)> fly, std::function<void(std::string&)> damage)
      : fly_(std::move(fly)), damage_(std::move(damage)) {}
  int size() const override { return 1; }
  void assign(int, int task) override { task_ = task; }
  void release(int) override {}
  Result receive() override {
    std::string payload = fly_(task_);
    damage_(payload);
    return {0, task_, payload};
  }

 private:
  std::function<std::string(int)> fly_;
  std::function<void(std::string&)> damage_;
  int task_ = 0;
};

// Flies one trial as a worker would and returns its line.
struct OneTrialSource final : TaskSource {
  explicit OneTrialSource(int task) : task(task) {}
  std::optional<int> next() override {
    if (given) return std::nullopt;
    given = true;
    return task;
  }
  void reply(int, const std::string& p) override { payload = p; }
  int task;
  bool given = false;
  std::string payload;
};
}  // namespace

TEST(LawEvaluation, ADamagedAnswerFromAWorkerIsAnErrorNotATrial) {
  const Pipeline& p = pipeline();
  const OpenLoopReference reference(p.problem, {});
  LawEvaluationOptions eo;
  eo.starts = random_starts(p.problem, 1, 2);
  auto fly = [&](int task) {
    OneTrialSource source(task);
    serve_law_evaluation(p.problem, p.law, reference, eo, source);
    return source.payload;
  };
  const std::vector<std::pair<const char*, std::function<void(std::string&)>>> damages = {
      {"cut in its JSON", [](std::string& s) { s.resize(s.find('\t') / 2); }},
      {"cut in a column", [](std::string& s) { s.resize(s.size() - 5); }},
      {"a column lost", [](std::string& s) { s.resize(s.rfind('\t')); }},
      {"not base64", [](std::string& s) { s[s.find('\t') + 3] = '*'; }},
      {"empty", [](std::string& s) { s.clear(); }}};
  for (const auto& [what, damage] : damages) {
    DamagingWorker worker(fly, damage);
    LawEvaluationOptions remote = eo;
    remote.workers = &worker;
    EXPECT_THROW(evaluate_law(p.problem, p.law, reference, remote), Error) << what;
  }
  // Undamaged, the same worker's answer is a trial.
  DamagingWorker honest(fly, [](std::string&) {});
  LawEvaluationOptions remote = eo;
  remote.workers = &honest;
  EXPECT_EQ(evaluate_law(p.problem, p.law, reference, remote).trials, 1);
  // A worker that flies other trials (here: another hold period, as an
  // older copy of a file on a worker's node would give) is refused.
  LawEvaluationOptions held = eo;
  held.flight.hold_period = 0.01;
  DamagingWorker stale(
      [&](int task) {
        OneTrialSource source(task);
        serve_law_evaluation(p.problem, p.law, reference, held, source);
        return source.payload;
      },
      [](std::string&) {});
  remote.workers = &stale;
  EXPECT_THROW(evaluate_law(p.problem, p.law, reference, remote), Error);
  // A worker asked for a trial the evaluation does not have refuses it.
  OneTrialSource out_of_range(1);
  EXPECT_THROW(serve_law_evaluation(p.problem, p.law, reference, eo, out_of_range), Error);
}

namespace {
std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const std::string& l : lines) out << l << "\n";
}

// Everything a journal keeps of a trial, compared exactly.
void expect_same_record(const LawTrial& a, const LawTrial& b, int i) {
  EXPECT_EQ(a.initial_state, b.initial_state) << i;
  EXPECT_EQ(a.flight.status, b.flight.status) << i;
  EXPECT_EQ(a.flight.miss, b.flight.miss) << i;
  EXPECT_EQ(a.flight.flight.terminal, b.flight.flight.terminal) << i;
  EXPECT_EQ(a.flight.flight.objective, b.flight.flight.objective) << i;
  EXPECT_EQ(a.flight.flight.final_time, b.flight.flight.final_time) << i;
  EXPECT_EQ(a.open_loop.describe(), b.open_loop.describe()) << i;
  EXPECT_EQ(a.open_loop.objective, b.open_loop.objective) << i;
  EXPECT_TRUE(same(a.cost_gap, b.cost_gap)) << i;
  EXPECT_EQ(a.open_loop_continued, b.open_loop_continued) << i;
}

}  // namespace

TEST(LawEvaluation, AJournalResumesAKilledRunWithTheSameTrialsAndStatistics) {
  // A run killed after three trials (its fourth line half-written) resumes
  // from its journal: those three are read back, the rest flown, here or on
  // remote workers, and the statistics are the uninterrupted run's.
  const Pipeline& p = pipeline();
  OpenLoopReference reference(p.problem, {});
  reference.use_field(p.field);
  const fieldguide::testing::TempDir d("law_journal");
  LawEvaluationOptions eo;
  eo.starts = random_starts(p.problem, 6, 5);
  eo.flight.disturbances = {{0.4, std::vector<double>(eo.starts[0].size(), -0.01)}};
  eo.journal = (d / "whole.jsonl").string();
  std::vector<LawTrial> whole;
  eo.on_trial = [&](int, const LawTrial& t) {
    EXPECT_FALSE(t.resumed);
    whole.push_back(t);
  };
  const LawEvaluation uninterrupted = evaluate_law(p.problem, p.law, reference, eo);
  const std::vector<std::string> lines = read_lines(eo.journal);
  ASSERT_EQ(lines.size(), 7u);  // the header and six trials
  ASSERT_FALSE(whole[0].open_loop_continued.empty());
  for (int workers : {0, 2}) {
    const fs::path killed = d / ("killed" + std::to_string(workers) + ".jsonl");
    write_lines(killed, {lines[0], lines[1], lines[2], lines[3], lines[4].substr(0, 40)});
    LawEvaluationOptions again = eo;
    again.journal = killed.string();
    int resumed = 0, i_expected = 0;
    again.on_trial = [&](int i, const LawTrial& t) {
      EXPECT_EQ(i, i_expected++);
      resumed += t.resumed;
      EXPECT_EQ(t.resumed, t.flight.flight.trajectory.empty()) << i;
      expect_same_record(t, whole[i], i);
    };
    std::optional<fieldguide::testing::LoopbackWorkers> pool;
    if (workers > 0) {
      pool.emplace(workers, [&](TaskSource& source) {
        serve_law_evaluation(p.problem, p.law, reference, eo, source);
      });
      again.workers = &*pool;
    }
    const LawEvaluation ev = evaluate_law(p.problem, p.law, reference, again);
    pool.reset();
    EXPECT_EQ(resumed, 3) << workers << " workers";
    EXPECT_EQ(ev.resumed, 3);
    EXPECT_NE(ev.brief_report().find("3 taken from the journal"), std::string::npos);
    expect_same_statistics(ev, uninterrupted);
    EXPECT_EQ(read_lines(killed).size(), 7u);
    if (workers > 0) continue;
    // Run once more: nothing is flown.
    resumed = 0;
    i_expected = 0;
    expect_same_statistics(evaluate_law(p.problem, p.law, reference, again), uninterrupted);
    EXPECT_EQ(resumed, 6);
  }
  // Other trials refuse the journal: another start, another disturbance,
  // another re-solve (no field warm starts).
  LawEvaluationOptions other = eo;
  other.starts[2][0] += 1e-12;
  EXPECT_THROW(evaluate_law(p.problem, p.law, reference, other), Error);
  other = eo;
  other.flight.disturbances[0].fraction = 0.5;
  EXPECT_THROW(evaluate_law(p.problem, p.law, reference, other), Error);
  EXPECT_THROW(evaluate_law(p.problem, p.law, OpenLoopReference(p.problem, {}), eo), Error);
  // A damaged line that is not the last is an error naming it, not a gap.
  const fs::path damaged = d / "damaged.jsonl";
  write_lines(damaged, {lines[0], lines[1], "{\"trial\": 1, \"record\": {}}", lines[3]});
  other = eo;
  other.journal = damaged.string();
  try {
    evaluate_law(p.problem, p.law, reference, other);
    ADD_FAILURE() << "a damaged journal was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("damaged.jsonl:3"), std::string::npos) << e.what();
  }
}

namespace {
// A field file of the hop problem with one extremal's line replaced.
std::string field_text_with(const std::string& path, int line_no, const std::string& line) {
  std::ifstream in(path);
  std::string text, l;
  for (int i = 0; std::getline(in, l); ++i) text += (i == line_no ? line : l) + "\n";
  return text;
}
}  // namespace

TEST(Field, StatusesAreWrittenAsNamesAndOlderFilesAreStillRead) {
  const Problem p{fieldguide::testing::BallisticHop{}};
  const fieldguide::testing::TempDir dir("field_status");
  FieldOptions o = field_options(fieldguide::testing::BallisticHop::field());
  o.path = (dir / "hop.jsonl").string();
  const ExtremalField f = generate_field(p, o);
  ASSERT_EQ(f.failed(), 0);
  std::ifstream in(o.path);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  nlohmann::json j = nlohmann::json::parse(first);
  EXPECT_EQ(j.at("status"), "solved");
  EXPECT_EQ(j.at("ok"), true);
  EXPECT_NE(j.at("detail").get<std::string>().find("NLP"), std::string::npos);
  // A line written before statuses were names: its words become the detail.
  nlohmann::json legacy = j;
  legacy.erase("detail");
  legacy["ok"] = false;
  legacy["status"] = "failed: re-flight disagrees (states 0.02, cost 0.001)";
  ExtremalField back = parse_field(field_text_with(o.path, 1, legacy.dump()), "old.jsonl");
  EXPECT_EQ(back.extremals[0].status, ExtremalStatus::ReflightDisagrees);
  EXPECT_EQ(back.extremals[0].detail, legacy["status"]);
  EXPECT_EQ(back.failed(), 1);
  // An "ok" that contradicts the status is refused with the line.
  nlohmann::json contradiction = j;
  contradiction["status"] = "nlp-failed";
  try {
    parse_field(field_text_with(o.path, 1, contradiction.dump()), "bad.jsonl");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nlp-failed"), std::string::npos) << e.what();
  }
}

TEST(OpenLoopReference, StatusSaysHowFarTheOptimumCanBeTrusted) {
  // The hop back to the ground: t_f* = 2 v0 (simple_problems.hpp).
  const Problem p{fieldguide::testing::BallisticHop{}};
  const std::vector<double> x0 = {0.0, 1.1};
  const OpenLoopOptimum good = OpenLoopReference(p, {}).solve(x0, std::nullopt);
  EXPECT_EQ(good.status, OpenLoopStatus::Accurate) << good.describe();
  EXPECT_NEAR(good.final_time, 2.2, 1e-6);
  // Two NLP iterations: nothing converges, and the optimum says it failed.
  CollocationOptions starved;
  starved.nlp.max_iterations = 2;
  const OpenLoopOptimum bad = OpenLoopReference(p, starved).solve(x0, std::nullopt);
  EXPECT_EQ(bad.status, OpenLoopStatus::Failed);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.describe().rfind("failed (gpm ", 0), 0u) << bad.describe();
}

TEST(LawSelection, AStopRequestEndsTheSelectionInsteadOfFailingACandidate) {
  // A host's stop (Ctrl-C) during the second or a later candidate's fit: the
  // selection ends with KrigingFitStopped rather than scoring that candidate
  // ∞ and returning a choice among the ones it did fit.
  const Problem p = seed::make_orbit_insertion();
  const ExtremalField f = generate_field(p, field_options(seed::orbit_insertion_field()));
  LawSelectionOptions o = selection_options(seed::orbit_insertion_law());
  int polls = 0;
  o.law.kriging.stop_requested = [&polls] { return ++polls > 80; };  // one fit takes about 50
  EXPECT_THROW(select_validated_law(p, f, o), KrigingFitStopped);
  EXPECT_GT(polls, 80);
}

TEST(LawSelection, ARecipeBecomesItsOptionsAndBadOptionsAreRefusedBeforeAnyFit) {
  // Table 5.3's recipe, as the selection and a single fit take it.
  const LawRecipe r = seed::orbit_insertion_law();
  const LawSelectionOptions s = selection_options(r, 1e-8);
  EXPECT_EQ(s.law.inputs, r.inputs);
  EXPECT_EQ(s.law.responses, r.responses);
  EXPECT_EQ(s.law.kriging.correlation, Correlation::Spline);
  EXPECT_EQ(s.law.kriging.regression, 2);
  EXPECT_EQ(s.law.kriging.nugget, 1e-8);
  EXPECT_EQ(s.law.kriging.theta0, std::vector<double>{0.02});
  EXPECT_EQ(s.published_theta, r.published_theta);
  EXPECT_EQ(s.validation_jump, r.validation_jump);
  EXPECT_TRUE(s.correlations.empty() && s.regressions.empty());  // left to the flights
  const KrigingOptions table = published_kriging(r);
  EXPECT_EQ(table.theta0, r.published_theta);
  EXPECT_EQ(table.lower, r.published_theta);
  EXPECT_EQ(table.upper, r.published_theta);
  EXPECT_THROW_MSG(published_kriging(LawRecipe{}), "publishes no theta");
  EXPECT_EQ(seed::law_recipe("hcv-no-fly").validation_jump, 0.0);  // flown undisturbed
  EXPECT_THROW_MSG(seed::law_recipe("nosuch"), "unknown problem id 'nosuch'");
  // Options it cannot use: refused before a field is read or a model fitted.
  const Problem p{fieldguide::testing::BallisticHop{}};
  ExtremalField f;
  f.problem = p.id();
  LawSelectionOptions o;
  o.validation_jump = 1.0;
  EXPECT_THROW_MSG(select_validated_law(p, f, o), "validation_jump must be in [0, 1)");
  o.validation_jump = 0.03;
  o.regressions = {3};
  EXPECT_THROW_MSG(select_validated_law(p, f, o), "every regression must be 0, 1 or 2");
  o.regressions = {};
  o.published_theta = {0.1, -1.0};
  EXPECT_THROW_MSG(select_validated_law(p, f, o), "positive and finite");
  LawRecipe cubic;
  cubic.regression = 3;
  EXPECT_THROW_MSG(law_options(cubic), "regression must be 0, 1 or 2");
}

TEST(Field, ARecipeBecomesItsOptionsAndTheFieldRecordsItsMethod) {
  // §5.3's recipe: 21 extremals of 52 sites by shooting, along the (t, α)
  // curve, 20 % past the box.
  const FieldRecipe r = seed::orbit_transfer_field();
  const FieldOptions o = field_options(r);
  EXPECT_EQ(o.extremals, 21);
  EXPECT_EQ(o.method, ExtremalMethod::Indirect);
  EXPECT_EQ(o.sites, SiteSpacing::ControlArcLength);
  EXPECT_EQ(o.margin, 0.2);
  EXPECT_EQ(o.sites_per_extremal, 52);  // 50 LG nodes and both ends; 52 shooting points
  // Without a recipe the method follows the problem's kind: the transfer,
  // which states optimal_control but is no game, by collocation; a game by
  // shooting, whose saddle point collocation cannot find.
  EXPECT_EQ(extremal_method(seed::make_orbit_transfer()), ExtremalMethod::Collocation);
  EXPECT_EQ(extremal_method(seed::make_ballistic_pursuit()), ExtremalMethod::Indirect);
  EXPECT_EQ(FieldOptions{}.extremals, 20);
  EXPECT_FALSE(FieldOptions{}.method.has_value());
  FieldRecipe bad;
  bad.extremals = 0;
  EXPECT_THROW_MSG(field_options(bad), "extremals must be at least 1");
  bad = {};
  bad.sites_per_extremal = 2;
  EXPECT_THROW_MSG(field_options(bad), "sites_per_extremal must be 0");
  bad = {};
  bad.margin = 1.5;
  EXPECT_THROW_MSG(field_options(bad), "margin must be in [0, 1]");
  EXPECT_THROW_MSG(seed::field_recipe("nosuch"), "unknown problem id 'nosuch'");
  // The field says how it was solved, in memory and in its file: the
  // open-loop optima its law is judged against are solved the same way.
  const Problem hop{fieldguide::testing::BallisticHop{}};
  const fieldguide::testing::TempDir dir("field_method");
  FieldOptions ho = field_options(fieldguide::testing::BallisticHop::field());
  ho.extremals = 2;
  ho.path = (dir / "hop.jsonl").string();
  EXPECT_EQ(generate_field(hop, ho).method, ExtremalMethod::Collocation);
  EXPECT_EQ(read_field(ho.path).method, ExtremalMethod::Collocation);
}
