// The command-line tool driven in-process: exit codes, messages and outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "fieldguide/app/cli.hpp"
#include "fieldguide/app/problem_registry.hpp"
#include "fieldguide/transcribe/semi_direct.hpp"
#include "simple_problems.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using fieldguide::testing::TempDir;

namespace {
struct CliRun {
  int code;
  std::string out, err;
};
// The tool on `args`, with the built-in problems or with `registry`'s.
CliRun run(std::vector<std::string> args,
           const fieldguide::app::ProblemRegistry* registry = nullptr) {
  args.insert(args.begin(), "fieldguide");
  std::vector<const char*> argv;
  for (auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int argc = static_cast<int>(argv.size());
  const int code = registry ? fieldguide::app::run_cli(argc, argv.data(), out, err, *registry)
                            : fieldguide::app::run_cli(argc, argv.data(), out, err);
  return {code, out.str(), err.str()};
}
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(Cli, ListShowsEveryProblem) {
  const CliRun r = run({"list"});
  EXPECT_EQ(r.code, 0);
  for (const char* id : {"ackley", "max-energy-orbit", "aotv", "orbital-pursuit"})
    EXPECT_NE(r.out.find(id), std::string::npos) << id;
}

TEST(Cli, HelpExplainsEveryOption) {
  const CliRun r = run({"simulate", "--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--controls", "--final-time", "--initial-state", "--rtol", "--atol",
                          "--output-step", "--csv", "--json"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(Cli, SimulateSolarSailWithConstantControl) {
  const TempDir d("sim");
  {
    std::ofstream c(d / "u.csv");
    c << "t,alpha\n0,0.6\n7.7413,0.6\n";
  }
  const CliRun r =
      run({"simulate", "solar-sail", "--controls", (d / "u.csv").string(), "--json",
           (d / "out.json").string(), "--csv", (d / "traj.csv").string(), "--output-step", "0.5"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(d / "out.json");
  EXPECT_EQ(j["problem"], "solar-sail");
  EXPECT_EQ(j["status"], "success");
  EXPECT_NEAR(j["final_time"].get<double>(), 7.7413, 1e-12);
  EXPECT_EQ(j["terminal_residual"].size(), 2u);
  std::ifstream t(d / "traj.csv");
  std::string header;
  std::getline(t, header);
  EXPECT_EQ(header, "phase,t,r,theta,v_r,v_t,alpha");
}

TEST(Cli, SwarmJsonWritesAPenalizedFitnessOnlyWhereThePenaltyScoredOne) {
  // Under the penalty the best particle has an F (stored and re-scored at
  // the last weight); the ε-level rule scores none, so there the keys are
  // null and the best's objective and violation stand apart.
  const TempDir d("eps");
  for (const char* rule : {"penalty", "epsilon"}) {
    const fs::path out = d / (std::string(rule) + ".json");
    const CliRun r =
        run({"solve", "ackley-constrained", "--method", "pso", "--swarm", "20", "--iterations",
             "10", "--constraints", rule, "--quiet", "--json", out.string()});
    ASSERT_NE(r.code, 2) << r.err;
    const auto j = read_json(out);
    if (std::string(rule) == "penalty") {
      EXPECT_TRUE(j["fitness_last_iteration"].is_number());
      EXPECT_TRUE(j["penalized_cost"].is_number());
      EXPECT_FALSE(j.contains("epsilon_best"));
    } else {
      EXPECT_TRUE(j["fitness_last_iteration"].is_null());
      EXPECT_TRUE(j["penalized_cost"].is_null());
      EXPECT_DOUBLE_EQ(j["epsilon_best"]["objective"].get<double>(),
                       j["objective_minimized"].get<double>());
      EXPECT_GE(j["epsilon_best"]["violation"].get<double>(), 0.0);
    }
  }
}

TEST(Cli, SuiteSaysWhereAGuessFreeAnswerStarted) {
  // A guess-free row names its start: a swarm answer, or the naive start
  // with the reason the swarm refused the problem.
  const TempDir d("suite");
  const CliRun r =
      run({"suite", "--filter", "brachistochrone", "--json", (d / "suite.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(d / "suite.json");
  const std::string status = j["problems"][0]["guess_free"]["status"].get<std::string>();
  EXPECT_NE(status.find("; from "), std::string::npos) << status;
  if (status.find("refused") != std::string::npos)
    EXPECT_NE(status.find("coefficients_per_control"), std::string::npos) << status;
}

TEST(Cli, BadInputGivesOneClearLineAndExitCode2) {
  const TempDir d("bad");
  {
    std::ofstream c(d / "u.csv");
    c << "t,alpha\n0,0.6\n1,oops\n";
  }
  CliRun r = run({"simulate", "solar-sail", "--controls", (d / "u.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("u.csv:3: column 'alpha': 'oops' is not a number"), std::string::npos)
      << r.err;
  r = run({"simulate", "no-such", "--controls", (d / "u.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown problem id 'no-such'"), std::string::npos);
  EXPECT_NE(r.err.find("hint: known ids"), std::string::npos);
  r = run({"simulate", "solar-sail"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--controls"), std::string::npos);
  r = run({"frobnicate"});
  EXPECT_EQ(r.code, 2);
}

TEST(Cli, TheSwarmsAndTheLawsChoicesAreCheckedBeforeAnythingRuns) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"solve", "two-link-arm", "--method", "pso", "--constraints", "deb"},
           {"solve", "two-link-arm", "--method", "pso", "--polish", "newton"},
           {"fit-law", "field.jsonl", "--out", "law.json", "--form", "arcs"}}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args[args.size() - 2];
    EXPECT_NE(r.err.find(args[args.size() - 2]), std::string::npos) << r.err;
  }
}

TEST(Cli, NumericalFailureIsExitCode1WithAMessage) {
  const TempDir d("fail");
  {
    // The orbit-transfer mass m0 − |ṁ| t reaches zero at t = 13.36: flying past
    // it makes the thrust acceleration infinite.
    std::ofstream c(d / "u.csv");
    c << "t,alpha\n0,0\n20,0\n";
  }
  const CliRun r = run({"simulate", "orbit-transfer", "--controls", (d / "u.csv").string(),
                        "--final-time", "20", "--json", (d / "out.json").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("simulation failed"), std::string::npos) << r.err;
  const std::string status = read_json(d / "out.json")["status"];
  EXPECT_TRUE(status == "non_finite" || status == "step_underflow") << status;
}

TEST(Cli, ReplayReproducesThePublishedSolutions) {
  const TempDir d("replay");
  const CliRun r = run(
      {"replay", "max-energy-orbit", "multiburn-transfer", "--json", (d / "replay.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(d / "replay.json");
  ASSERT_EQ(j["runs"].size(), 2u);
  for (const auto& run : j["runs"])
    EXPECT_LT(run["check"]["relative_difference"].get<double>(), 1e-5) << run["problem"];
  EXPECT_EQ(j["runs"][1]["structure"], "3 burns; burn 1 linear, burn 2 cubic, burn 3 linear");
}

TEST(Cli, SolveBySwarmWritesTheDocumentedJson) {
  const TempDir d("solve_pso");
  const CliRun r = run({"solve", "two-link-arm", "--method", "pso", "--swarm", "30", "--iterations",
                        "5", "--seed", "3", "--threads", "2", "--quiet", "--json",
                        (d / "s.json").string(), "--csv", (d / "s.csv").string()});
  // 150 evaluations do not reach the target: exit 1, the violated constraint
  // named, and the JSON and CSV written all the same.
  ASSERT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("the swarm's best flight misses a constraint: terminal constraint"),
            std::string::npos)
      << r.err;
  const auto j = read_json(d / "s.json");
  for (const char* key :
       {"problem", "method", "objective", "final_time", "terminal_residual", "structure",
        "decision", "evaluations", "iterations", "wall_seconds", "seed", "status", "history",
        "worst_violation", "violation", "path_violation", "feasibility_tolerance"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_GT(j["worst_violation"].get<double>(), j["feasibility_tolerance"].get<double>());
  EXPECT_TRUE(fs::exists(d / "s.csv"));
  EXPECT_EQ(j["evaluations"], 150);
  EXPECT_EQ(j["structure"]["kind"], "bang-bang");
  EXPECT_EQ(j["history"]["best_cost"].size(), 5u);
  EXPECT_EQ(j["history"]["genes"][0].size(), 4u);  // start and switch count of both controls
  EXPECT_EQ(j["decision"].size(), 11u);
  EXPECT_TRUE(fs::exists(d / "s.csv"));
}

TEST(Cli, SolveByCollocationReportsNlpAndCostates) {
  const TempDir d("solve_gpm");
  const CliRun r = run({"solve", "two-link-arm", "--method", "gpm", "--nodes", "20", "--quiet",
                        "--json", (d / "g.json").string(), "--csv", (d / "g.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(d / "g.json");
  EXPECT_EQ(j["status"], "converged");
  for (const char* key : {"iterations", "status", "constraint_violation", "dual_infeasibility"})
    EXPECT_TRUE(j["nlp"].contains(key)) << key;
  EXPECT_NEAR(j["final_time"].get<double>(), 2.985, 2e-3);
  std::ifstream t(d / "g.csv");
  std::string header;
  std::getline(t, header);
  EXPECT_NE(header.find("lambda_x1"), std::string::npos) << header;
  // The trajectory CSV is a valid warm start for another solve.
  const CliRun again = run({"solve", "two-link-arm", "--method", "gpm", "--nodes", "30", "--guess",
                            (d / "g.csv").string(), "--quiet"});
  EXPECT_EQ(again.code, 0) << again.err;
}

TEST(Cli, SolveRejectsBadVariantsAndGuesses) {
  CliRun r = run({"solve", "b727-climb", "--variant", "lift=cubic"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("lift=cubic"), std::string::npos) << r.err;
  r = run({"solve", "solar-sail", "--variant", "nonsense"});
  EXPECT_EQ(r.code, 2);
  r = run({"solve", "solar-sail", "--method", "gpm", "--guess", "/no/such/file.csv"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/no/such/file.csv"), std::string::npos) << r.err;
  r = run({"solve", "solar-sail", "--method", "shooting"});
  EXPECT_EQ(r.code, 2);
}

TEST(Cli, AGameIsRefusedByTheMinimizingMethods) {
  for (const char* method : {"gpm", "pso+gpm"}) {
    const CliRun r = run({"solve", "orbital-pursuit", "--method", method, "--quiet"});
    EXPECT_NE(r.code, 0) << method;
    EXPECT_NE(r.err.find("is a game"), std::string::npos) << method << ": " << r.err;
  }
}

TEST(Cli, NlpIterationLimitExitsWithCode1AndAHint) {
  const CliRun r =
      run({"solve", "two-link-arm", "--method", "gpm", "--max-nlp-iterations", "2", "--quiet"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("hint:"), std::string::npos) << r.err;
}

TEST(Cli, GuessFreePipelineFindsTheThreeBurnOptimum) {
  // §3.5 from bounds alone: reduced swarms (3 × 100 × 40) hand their best
  // particle per structure to collocation; the seed's truth is three burns,
  // J = 0.3955 at t_f = 19.45 (Table 3.8).
  const TempDir d("pipeline");
  // The seed's fixed mesh (20 nodes per phase) keeps the ten collocation
  // solves short; refinement is tested on its own.
  const CliRun r = run({"solve", "multiburn-transfer", "--method", "pso+gpm", "--restarts", "3",
                        "--swarm", "100", "--iterations", "40", "--threads", "2", "--nodes", "20",
                        "--quiet", "--json", (d / "p.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(d / "p.json");
  EXPECT_NEAR(j["objective"].get<double>(), 0.3955, 1e-4);
  EXPECT_NEAR(j["final_time"].get<double>(), 19.45, 0.01);
  const auto ends = j["phase_end"].get<std::vector<double>>();
  ASSERT_EQ(ends.size(), 5u);
  EXPECT_GT(ends[2] - ends[1], 0.5);  // the middle burn is flown: three burns
  EXPECT_TRUE(j["verification"]["verified"].get<bool>());
}

TEST(Cli, SolveIndirectWritesShootingKeysAndBothPlayersOfAGame) {
  const TempDir d("indirect");
  // A one-player problem: costates from collocation, then shooting.
  CliRun r = run({"solve", "orbit-transfer", "--method", "indirect", "--quiet", "--json",
                  (d / "ot.json").string(), "--csv", (d / "ot.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = read_json(d / "ot.json");
  EXPECT_EQ(j["method"], "indirect");
  EXPECT_EQ(j["shooting"]["unknowns"], 7);  // λ(0), ν, t_f
  EXPECT_LT(j["shooting"]["residual"].get<double>(), 1e-9);
  EXPECT_NEAR(j["final_time"].get<double>(), 3.3155, 2e-4);  // Bryson & Ho
  std::ifstream csv(d / "ot.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("lambda_r"), std::string::npos) << header;
  // A game: both players' controls in the JSON.
  r = run({"solve", "orbital-pursuit", "--method", "indirect", "--quiet", "--json",
           (d / "game.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  j = read_json(d / "game.json");
  ASSERT_EQ(j["players"].size(), 2u);
  EXPECT_EQ(j["players"][0]["controls"][0], "alpha_P");
  EXPECT_EQ(j["players"][1]["controls"][0], "alpha_E");
  EXPECT_EQ(j["value"], j["final_time"]);
  // Multiple shooting (interior nodes from the collocation trajectory) finds
  // the same §3.2 extremal as simple shooting: J_COV = −0.09512.
  r = run({"solve", "max-energy-orbit", "--method", "indirect", "--quiet", "--json",
           (d / "me1.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  r = run({"solve", "max-energy-orbit", "--method", "indirect", "--quiet", "--shooting-segments",
           "4", "--json", (d / "me4.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json m1 = read_json(d / "me1.json"), m4 = read_json(d / "me4.json");
  EXPECT_EQ(m4["shooting"]["unknowns"], 4 + 3 * 8);
  EXPECT_NEAR(m4["objective"].get<double>(), m1["objective"].get<double>(), 1e-9);
  EXPECT_NEAR(m1["objective"].get<double>(), -0.09512, 5e-6);
}

TEST(Cli, SemiDirectGameAndMethodsAProblemCannotTake) {
  const TempDir d("semidirect");
  CliRun r = run({"solve", "ballistic-pursuit", "--method", "semi-direct", "--quiet", "--json",
                  (d / "s.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = read_json(d / "s.json");
  r = run({"solve", "ballistic-pursuit", "--method", "indirect", "--quiet", "--json",
           (d / "i.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(s["final_time"].get<double>(), read_json(d / "i.json")["final_time"].get<double>(),
              1e-7);
  // No control law u*(t, x, λ): a clear error naming what is missing, exit 2.
  r = run({"solve", "solar-sail", "--method", "indirect"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("optimal_control"), std::string::npos) << r.err;
  // The library's hint names its call; the command line adds the flag.
  EXPECT_NE(r.err.find("solve_gauss_collocation) (on the command line: --method gpm)"),
            std::string::npos)
      << r.err;
  r = run({"solve", "orbit-transfer", "--method", "semi-direct"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("semi-direct"), std::string::npos) << r.err;
}

TEST(Cli, CsvWithoutAHeaderIsRefusedOrReadWithNoHeader) {
  // y = x² at six sites, written without a header row.
  const TempDir d("noheader");
  {
    std::ofstream c(d / "sites.csv");
    for (double x : {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}) c << x << "," << x * x << "\n";
    std::ofstream p(d / "points.csv");
    p << "0.5\n0.9\n";
  }
  const std::string sites = (d / "sites.csv").string(), model = (d / "m.json").string();
  // Read as a header, "0,0" would name the columns and lose a site: refused.
  CliRun r = run({"fit", sites, "--out", model, "--regression", "0"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("sites.csv:1: the first row is all numbers"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--no-header"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(model));
  r = run({"fit", sites, "--no-header", "--out", model, "--regression", "0"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("6 sites, 1 inputs, 1 responses"), std::string::npos) << r.out;
  const nlohmann::json m = read_json(model);
  EXPECT_EQ(m["input_names"], (std::vector<std::string>{"x1"}));
  EXPECT_EQ(m["response_names"], (std::vector<std::string>{"y1"}));
  // predict: the same rule; without a header the columns are the inputs in order.
  r = run({"predict", model, (d / "points.csv").string()});
  EXPECT_EQ(r.code, 2);
  r = run({"predict", model, (d / "points.csv").string(), "--no-header"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_EQ(header, "x1,y1");
  // Kriging interpolates smoothly between the sites: near x² (both points predicted).
  EXPECT_NEAR(std::stod(first.substr(first.find(',') + 1)), 0.25, 0.02) << r.out;
  EXPECT_NEAR(std::stod(second.substr(second.find(',') + 1)), 0.81, 0.02) << r.out;
}

TEST(Cli, FitLawExitsOneAndWritesNoLawWhenNoModelMeetsTheTarget) {
  // Five extremals for §5.2's box (the seed uses 21): every candidate model
  // misses the closed-loop target 1e-3 on the validation starts.
  const TempDir d("fitlaw_sparse");
  const std::string field = (d / "f.jsonl").string(), law = (d / "l.json").string(),
                    info = (d / "i.json").string();
  ASSERT_EQ(run({"field", "orbit-insertion", "--extremals", "5", "--out", field, "--quiet"}).code,
            0);
  CliRun r = run({"fit-law", field, "--out", law, "--json", info});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_FALSE(fs::exists(law));  // a law on disk would read as one that works
  EXPECT_NE(r.err.find("no candidate met the closed-loop target: best score"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("against 1e-3"), std::string::npos) << r.err;
  for (const char* advice :
       {"more extremals", "--margin", "--correlation", "--form switch-times", "--force"})
    EXPECT_NE(r.err.find(advice), std::string::npos) << advice << "\n" << r.err;
  const nlohmann::json j = read_json(info);
  EXPECT_EQ(j["validation_status"], "not-met");
  EXPECT_EQ(j["validation_target"], 1e-3);
  // A score is null when that candidate's law never flew a start to the end;
  // best_score is null when none did (which candidates fly depends on rounding
  // at five extremals: under the sanitizers every one failed).
  std::optional<double> best;
  for (const auto& v : j["validation"])
    if (v["score"].is_number()) best = std::min(best.value_or(1e300), v["score"].get<double>());
  if (best) {
    EXPECT_EQ(j["best_score"].get<double>(), *best);
    EXPECT_GT(*best, 1e-3);
  } else {
    EXPECT_TRUE(j["best_score"].is_null()) << j["best_score"];
  }
  // Asked for, the law is written; the exit code still says it missed.
  r = run({"fit-law", field, "--out", law, "--force"});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(fs::exists(law));
  EXPECT_NE(r.err.find("written anyway (--force)"), std::string::npos) << r.err;
}

TEST(Cli, FitLawOnTheSeedsFieldMeetsTheTarget) {
  const TempDir d("fitlaw_seed");
  const std::string field = (d / "f.jsonl").string(), law = (d / "l.json").string(),
                    info = (d / "i.json").string();
  ASSERT_EQ(run({"field", "orbit-insertion", "--out", field, "--quiet"}).code, 0);
  const CliRun r = run({"fit-law", field, "--out", law, "--json", info});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(law));
  const nlohmann::json j = read_json(info);
  EXPECT_EQ(j["validation_status"], "met");
  EXPECT_LE(j["best_score"].get<double>(), 1e-3);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

// The commands reproduce prints name experiments/ID.toml: where no such file
// is (outside the repository, or installed), the copy compiled in is read and
// the command says so; any other missing config is still an error.
TEST(Cli, AnExperimentsConfigReadsWhereTheFileIsNot) {
  const TempDir d("builtin-config");
  const fs::path before = fs::current_path();
  fs::current_path(d.path());  // a folder with no experiments/ in it
  const CliRun r = run({"solve", "--config", "experiments/3.4.toml", "--swarm", "6", "--iterations",
                        "3", "--quiet", "--json", "out.json"});
  const CliRun missing = run({"solve", "--config", "experiments/9.9.toml", "--quiet"});
  const bool written = fs::exists("out.json");
  const nlohmann::json j = written ? read_json("out.json") : nlohmann::json();
  fs::current_path(before);
  EXPECT_EQ(r.code, 1) << r.err;  // so small a swarm misses psi_f, and says so
  EXPECT_NE(r.err.find("no experiments/3.4.toml here: reading the copy built into this program"),
            std::string::npos)
      << r.err;
  ASSERT_TRUE(written);
  EXPECT_EQ(j["problem"], "b727-climb");  // the file's id and method
  EXPECT_EQ(j["method"], "pso");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot read the config 'experiments/9.9.toml'"), std::string::npos)
      << missing.err;
}

// A game by its derived semi-direct form: the saddle point and its check in
// the JSON, exit 0; a problem with no semi-direct form is refused by name.
// A §5.5 trajectory file as the game methods write it: states, both
// players' controls, then the costates.
namespace {
void expect_game_trajectory_csv(const fs::path& path) {
  std::ifstream csv(path);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("phase,t,x_P,y_P,x_E,y_E,w_P,w_E,lambda_x_P", 0), 0u) << header;
}
}  // namespace

TEST(Cli, SemiDirectSolvesAGameAndChecksItsSaddlePoint) {
  const TempDir d("semi-direct");
  const CliRun r = run({"solve", "ballistic-pursuit", "--method", "semi-direct", "--quiet",
                        "--json", (d / "s.json").string(), "--csv", (d / "s.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const auto j = read_json(d / "s.json");
  EXPECT_EQ(j["status"], "saddle point");
  EXPECT_TRUE(j["saddle_point_check"]["passed"].get<bool>());
  EXPECT_LE(j["saddle_point_check"]["gap"].get<double>(), 1e-5);
  EXPECT_NEAR(j["value"].get<double>(), j["final_time"].get<double>(), 1e-12);  // J = t_f
  EXPECT_NE(r.out.find("Saddle-point check: passed"), std::string::npos) << r.out;
  expect_game_trajectory_csv(d / "s.csv");
  const CliRun none = run({"solve", "max-energy-orbit", "--method", "semi-direct", "--quiet"});
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("has no semi-direct form"), std::string::npos) << none.err;
}

// `solve GAME --method pso`: the max-min swarm from the bounds, shot and
// checked; the same value as shooting from the problem's stated guess.
TEST(Cli, AGameByTheSwarmIsShotFromItsBoundsAndChecked) {
  const TempDir d("game-swarm");
  const CliRun r =
      run({"solve", "ballistic-pursuit", "--method", "pso", "--swarm", "8", "--iterations", "10",
           "--quiet", "--json", (d / "s.json").string(), "--csv", (d / "s.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const CliRun ind = run({"solve", "ballistic-pursuit", "--method", "indirect", "--quiet", "--json",
                          (d / "i.json").string()});
  ASSERT_EQ(ind.code, 0) << ind.err;
  const auto j = read_json(d / "s.json");
  const double value = read_json(d / "i.json")["value"].get<double>();
  EXPECT_EQ(j["status"], "saddle point");
  EXPECT_NEAR(j["value"].get<double>(), value, 1e-8);
  EXPECT_TRUE(j["saddle_point_check"]["passed"].get<bool>());
  EXPECT_LE(j["swarm"]["value_against_refined_response"].get<double>(), value + 1e-6);
  EXPECT_EQ(j["swarm"]["searched_player"], 1);
  EXPECT_NE(r.out.find("Max-min swarm: saddle point"), std::string::npos) << r.out;
  expect_game_trajectory_csv(d / "s.csv");
  // The minimizing swarm's refusal now names this method.
  const CliRun guess_free = run({"solve", "ballistic-pursuit", "--method", "pso+gpm", "--quiet"});
  EXPECT_NE(guess_free.err.find("--method pso"), std::string::npos) << guess_free.err;
}

// A user's game with a semi-direct form and no shooting guess: `solve
// --method indirect` starts from the semi-direct form's checked saddle point
// and shoots to the exact value √2.
TEST(Cli, AGameWithoutAGuessIsShotFromItsSemiDirectSaddlePoint) {
  using fieldguide::testing::SimpleMotionPursuit;
  fieldguide::app::ProblemRegistry registry;
  fieldguide::app::RegisteredProblem entry;
  entry.id = "simple-motion-pursuit";
  entry.make = [](const fieldguide::app::ProblemVariants&) {
    return fieldguide::Problem{SimpleMotionPursuit{}};
  };
  entry.semi_direct = [](const fieldguide::SemiDirectOptions& o) {
    return fieldguide::semi_direct_form(SimpleMotionPursuit{}, o);
  };
  registry.add(entry);
  const TempDir d("indirect-from-semi-direct");
  const CliRun r = run({"solve", "simple-motion-pursuit", "--method", "indirect", "--quiet",
                        "--json", (d / "s.json").string()},
                       &registry);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("the semi-direct form's checked saddle point"), std::string::npos) << r.out;
  const auto j = read_json(d / "s.json");
  EXPECT_NEAR(j["objective"].get<double>(), std::sqrt(2.0), 1e-9);
  EXPECT_EQ(j["collocation_start"]["status"], "saddle point");
}

// A user's game with neither a guess nor a semi-direct form: `solve --method
// indirect` starts from the max-min swarm under the swarm flags, and shoots
// to the exact √2; the swarm refuses more than one thread, by flag.
TEST(Cli, AGameWithoutAGuessOrFormIsShotFromTheSwarmsSaddlePoint) {
  using fieldguide::testing::SimpleMotionPursuit;
  fieldguide::app::ProblemRegistry registry;
  fieldguide::app::RegisteredProblem entry;
  entry.id = "simple-motion-pursuit";
  entry.make = [](const fieldguide::app::ProblemVariants&) {
    return fieldguide::Problem{SimpleMotionPursuit{}};
  };
  registry.add(entry);
  const TempDir d("indirect-from-swarm");
  auto solve = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {
        "solve",  "simple-motion-pursuit", "--quiet", "--swarm", "8", "--iterations", "10",
        "--json", (d / "s.json").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args, &registry);
  };
  const CliRun r = solve({"--method", "indirect"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("the max-min swarm's checked saddle point"), std::string::npos) << r.out;
  EXPECT_NEAR(read_json(d / "s.json")["objective"].get<double>(), std::sqrt(2.0), 1e-9);
  const CliRun threads = solve({"--method", "pso", "--threads", "2"});
  EXPECT_EQ(threads.code, 2) << threads.err;
  EXPECT_NE(threads.err.find("--threads"), std::string::npos) << threads.err;
}

TEST(Cli, APhasedProblemIsShotThroughItsJunctionFromCollocationsCostates) {
  // Two free legs through a waypoint: t_1 = √6, t_f = 2√6, J = 16/√6.
  fieldguide::app::ProblemRegistry registry;
  fieldguide::app::RegisteredProblem entry;
  entry.id = "waypoint";
  entry.make = [](const fieldguide::app::ProblemVariants&) {
    fieldguide::testing::Waypoint w;
    w.time_cost = true;
    w.leg = {0.5, 5.0};
    return fieldguide::Problem{w};
  };
  registry.add(entry);
  // The same with legs of at most 2: the stationary √6 lies outside.
  fieldguide::app::RegisteredProblem short_legs = entry;
  short_legs.id = "waypoint";
  fieldguide::app::ProblemRegistry short_registry;
  short_legs.make = [](const fieldguide::app::ProblemVariants&) {
    fieldguide::testing::Waypoint w;
    w.time_cost = true;
    w.leg = {0.5, 2.0};
    return fieldguide::Problem{w};
  };
  short_registry.add(short_legs);
  const TempDir d("indirect-phases");
  auto solve = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"solve", "waypoint", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args, &registry);
  };
  const double leg = std::sqrt(6.0);
  const CliRun c = solve({"--method", "gpm", "--csv", (d / "c.csv").string()});
  ASSERT_EQ(c.code, 0) << c.err;
  const CliRun s = solve({"--method", "indirect", "--guess", (d / "c.csv").string(), "--json",
                          (d / "s.json").string()});
  ASSERT_EQ(s.code, 0) << s.err << s.out;
  EXPECT_NE(s.out.find("collocation started from"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("phase ends"), std::string::npos) << s.out;
  const nlohmann::json j = read_json(d / "s.json");
  EXPECT_NEAR(j["objective"].get<double>(), 16.0 / leg, 1e-9);
  EXPECT_NEAR(j["phase_end"][0].get<double>(), leg, 1e-9);
  EXPECT_NEAR(j["final_time"].get<double>(), 2.0 * leg, 1e-9);
  EXPECT_NEAR(j["junction_multipliers"][0].get<double>(), -48.0 / (leg * leg * leg), 1e-8);
  EXPECT_EQ(j["duration_violation"].get<double>(), 0.0);
  // A hand guess of the ends alone, simple shooting from zero costates.
  const CliRun h = solve(
      {"--method", "indirect", "--phase-end-guess", "2,4", "--json", (d / "h.json").string()});
  ASSERT_EQ(h.code, 0) << h.err << h.out;
  EXPECT_NEAR(read_json(d / "h.json")["phase_end"][0].get<double>(), leg, 1e-9);
  EXPECT_TRUE(read_json(d / "h.json")["ok"].get<bool>());
  // A hand guess replaces the collocation --guess would start: both is refused.
  const CliRun both = solve(
      {"--method", "indirect", "--phase-end-guess", "2,4", "--guess", (d / "c.csv").string()});
  EXPECT_EQ(both.code, 2) << both.err;
  EXPECT_NE(both.err.find("give one or the other"), std::string::npos) << both.err;
  // Legs that need more than their bound: exit 1, the JSON says why.
  const CliRun out_of_bounds =
      run({"solve", "waypoint", "--quiet", "--method", "indirect", "--phase-end-guess", "2,4",
           "--shooting-segments", "3", "--json", (d / "o.json").string()},
          &short_registry);
  EXPECT_EQ(out_of_bounds.code, 1) << out_of_bounds.err;
  EXPECT_NE(out_of_bounds.err.find("--method gpm"), std::string::npos) << out_of_bounds.err;
  const nlohmann::json o = read_json(d / "o.json");
  EXPECT_FALSE(o["ok"].get<bool>());
  EXPECT_NEAR(o["duration_violation"].get<double>(), leg - 2.0, 1e-8);
  EXPECT_NE(o["message"].get<std::string>().find("outside its bounds"), std::string::npos);
}
