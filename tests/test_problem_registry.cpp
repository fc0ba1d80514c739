// The problem registry: a user's own problem gets every fieldguide command
// by being registered, and a bad registration is refused with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fieldguide/app/cli.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/problems/classic_problems.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "tests/simple_problems.hpp"
#include "tests/temp_dir.hpp"

namespace fs = std::filesystem;
using fieldguide::Error;
using fieldguide::Problem;
using fieldguide::app::ProblemRegistry;
using fieldguide::app::RegisteredProblem;
using namespace fieldguide::testing;

namespace {
struct CliRun {
  int code;
  std::string out, err;
};
CliRun run(const ProblemRegistry& problems, std::vector<std::string> args) {
  args.insert(args.begin(), "my-tool");
  std::vector<const char*> argv;
  for (auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code =
      fieldguide::app::run_cli(static_cast<int>(argv.size()), argv.data(), out, err, problems);
  return {code, out.str(), err.str()};
}
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
ProblemRegistry user_problems() {
  ProblemRegistry r;
  // Each with its swarm, which `solve` runs unless told otherwise.
  r.add({.id = "parameter-in-the-dynamics",
         .make = [](const auto&) { return Problem{ParameterInTheDynamics{}}; },
         .swarm = ParameterInTheDynamics::swarm(),
         .swarm_by_default = true});
  r.add({.id = "two-phase-move",
         .title = "a move in two phases",
         .make = [](const auto&) { return Problem{TwoPhaseMove{}}; },
         .group = "tests",
         .swarm = TwoPhaseMove::swarm(),
         .swarm_by_default = true});
  r.add({.id = "hop",
         .make = [](const auto&) { return Problem{BallisticHop{}}; },
         .field = BallisticHop::field(),
         .law = BallisticHop::law()});
  return r;
}
}  // namespace

TEST(ProblemRegistry, RefusesARegistrationItCannotServe) {
  ProblemRegistry r = user_problems();
  EXPECT_THROW(r.add("", [] { return Problem{TwoPhaseMove{}}; }), Error);
  EXPECT_THROW(r.add("hop", [] { return Problem{BallisticHop{}}; }), Error);  // twice
  EXPECT_THROW(r.add("nothing", std::function<Problem()>{}), Error);
  // Registered under another id than its info().id: refused when made, as
  // field and law files record the problem's own id.
  r.add("misnamed", [] { return Problem{BallisticHop{}}; });
  try {
    r.make("misnamed");
    ADD_FAILURE() << "a problem made under another id was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("reports info().id 'hop'"), std::string::npos) << e.what();
  }
  try {
    r.make("nosuch");
    ADD_FAILURE() << "an unknown id was accepted";
  } catch (const Error& e) {
    EXPECT_NE(e.hint().find("parameter-in-the-dynamics, two-phase-move, hop"), std::string::npos)
        << e.hint();
  }
  EXPECT_THROW(r.make("hop", {{"gravity", "2"}}), Error);  // takes no variants
  // A field or law recipe it could not use is refused at registration, naming it.
  RegisteredProblem bad{.id = "cubic-trend",
                        .make = [](const auto&) { return Problem{BallisticHop{}}; }};
  bad.law.regression = 3;
  try {
    r.add(bad);
    ADD_FAILURE() << "a recipe with a cubic trend was registered";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("problem 'cubic-trend': law recipe: regression"),
              std::string::npos)
        << e.what();
  }
  bad.id = "no-extremals";
  bad.law = {};
  bad.field.extremals = 0;
  EXPECT_THROW(r.add(bad), Error);
}

TEST(ProblemRegistry, FitLawStartsFromTheRegisteredLawRecipe) {
  // The recipe travels with the registry entry, not the problem: fit-law's
  // one model (--correlation seed: the recipe's; --regression: no other
  // degree) is the recipe's, with its inputs and responses.
  const TempDir d("registry-recipe");
  fieldguide::LawRecipe recipe;
  recipe.inputs = {"v"};
  recipe.responses = {"t_go"};
  recipe.correlation = fieldguide::Correlation::Exponential;
  ProblemRegistry r;
  r.add({.id = "hop",
         .make = [](const auto&) { return Problem{BallisticHop{}}; },
         .field = BallisticHop::field(),
         .law = recipe});
  const std::string field = (d / "hop.jsonl").string(), law = (d / "law.json").string();
  CliRun c = run(r, {"field", "hop", "--out", field, "--quiet"});
  ASSERT_EQ(c.code, 0) << c.err;
  c = run(r, {"fit-law", field, "--correlation", "seed", "--regression", "1", "--out", law});
  ASSERT_EQ(c.code, 0) << c.err;
  const nlohmann::json j = read_json(law);
  EXPECT_EQ(j["model"]["correlation"], "exponential");
  EXPECT_EQ(j["model"]["regression"], 1);
  EXPECT_EQ(j["model"]["input_names"], nlohmann::json({"v"}));
  EXPECT_EQ(j["model"]["response_names"], nlohmann::json({"t_go"}));
  // The same problem registered without a recipe: every state in, every
  // control and t_go out, Gaussian.
  ProblemRegistry plain;
  plain.add("hop", [] { return Problem{BallisticHop{}}; });
  c = run(plain, {"fit-law", field, "--correlation", "seed", "--regression", "1", "--out", law});
  ASSERT_EQ(c.code, 0) << c.err;
  const nlohmann::json k = read_json(law);
  EXPECT_EQ(k["model"]["correlation"], "gaussian");
  EXPECT_EQ(k["model"]["input_names"], nlohmann::json({"h", "v"}));
  EXPECT_EQ(k["model"]["response_names"], nlohmann::json({"u", "t_go"}));
}

TEST(ProblemRegistry, BuiltinsAreTheSeedsProblemsThenTheClassicSuite) {
  const ProblemRegistry r = fieldguide::app::builtin_problems();
  const auto seed = fieldguide::seed::seed_problems();
  const auto classic = fieldguide::classic::classic_suite();
  ASSERT_EQ(r.entries().size(), seed.size() + classic.size());
  for (std::size_t i = 0; i < seed.size(); ++i) {
    EXPECT_EQ(r.entries()[i].id, seed[i].id);
    EXPECT_EQ(r.entries()[i].group, "seed");
  }
  for (std::size_t i = 0; i < classic.size(); ++i) {
    EXPECT_EQ(r.entries()[seed.size() + i].id, classic[i].id);
    EXPECT_EQ(r.make(classic[i].id).id(), classic[i].id);
  }
  // Variants reach the seed's factory and are checked there.
  EXPECT_EQ(r.make("ackley", {{"dimension", "5"}}).sizes().parameters, 5);
  EXPECT_THROW(r.make("ackley", {{"dimensions", "5"}}), Error);
  EXPECT_NE(r.variants_help().find("aotv heat-rate-limit=true|false"), std::string::npos);
}

TEST(ProblemRegistry, ListShowsTheUsersProblemsOnly) {
  const ProblemRegistry r = user_problems();
  const CliRun c = run(r, {"list"});
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("two-phase-move"), std::string::npos);
  EXPECT_NE(c.out.find("a move in two phases"), std::string::npos);
  EXPECT_EQ(c.out.find("aotv"), std::string::npos);  // not registered here
  const CliRun unknown = run(r, {"solve", "aotv"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown problem id 'aotv'"), std::string::npos) << unknown.err;
}

TEST(ProblemRegistry, AUsersProblemIsSolvedByTheSolveCommand) {
  // Every answer is analytic (simple_problems.hpp).
  const TempDir d("registry-solve");
  const ProblemRegistry r = user_problems();
  // The hop states no swarm setup: the default method is collocation.
  CliRun c = run(r, {"solve", "hop", "--quiet", "--json", (d / "h.json").string()});
  ASSERT_EQ(c.code, 0) << c.err;
  nlohmann::json j = read_json(d / "h.json");
  EXPECT_EQ(j["method"], "gpm");
  EXPECT_NEAR(j["final_time"].get<double>(), 2.2, 1e-7);  // 2 v0
  EXPECT_TRUE(j["verification"]["verified"].get<bool>());

  c = run(r, {"solve", "parameter-in-the-dynamics", "--method", "gpm", "--quiet", "--json",
              (d / "p.json").string()});
  ASSERT_EQ(c.code, 0) << c.err;
  j = read_json(d / "p.json");
  EXPECT_NEAR(j["objective"].get<double>(), 0.5, 1e-7);
  EXPECT_NEAR(j["parameters"][0].get<double>(), 0.5, 1e-7);

  // Guess-free: the swarm over both phases, then collocation from it.
  c = run(r, {"solve", "two-phase-move", "--method", "pso+gpm", "--quiet", "--json",
              (d / "m.json").string()});
  ASSERT_EQ(c.code, 0) << c.err;
  j = read_json(d / "m.json");
  EXPECT_NEAR(j["final_time"].get<double>(), std::sqrt(6.0), 1e-6);
  EXPECT_NEAR(j["objective"].get<double>(), 8.0 / std::sqrt(6.0), 1e-6);
}

TEST(ProblemRegistry, AUsersProblemFliesTheWholeGuidancePipeline) {
  // field → fit-law → guide on the hop (t_f* = 2 v0 from the ground), all
  // through the user's registry: the law file is read back through it.
  const TempDir d("registry-guide");
  const ProblemRegistry r = user_problems();
  const std::string field = (d / "hop.jsonl").string(), law = (d / "law.json").string();
  CliRun c = run(r, {"field", "hop", "--out", field, "--quiet"});
  ASSERT_EQ(c.code, 0) << c.err;
  c = run(r, {"fit-law", field, "--out", law});
  ASSERT_EQ(c.code, 0) << c.err;
  c = run(r, {"guide", "hop", "--model", law, "--trials", "10", "--quiet", "--json",
              (d / "guide.json").string()});
  ASSERT_EQ(c.code, 0) << c.err << c.out;
  const nlohmann::json s = read_json(d / "guide.json")["summary"];
  EXPECT_EQ(s["status"], "all-reached");
  EXPECT_EQ(s["within_1e-3"], 10);
  EXPECT_LT(s["max_cost_gap"].get<double>(), 1e-3);
  // The built-in tool does not know the user's problem, so its law file is
  // refused with the id named, not read as another problem's.
  c = run(fieldguide::app::builtin_problems(), {"guide", "hop", "--model", law});
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("unknown problem id 'hop'"), std::string::npos) << c.err;
}
