// The user-facing layer: run configs (TOML), progress output, and the
// reproduction report (JSON, HTML, figures) checked against the seed's
// printed figures and our own independent numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fieldguide/app/cli.hpp"
#include "fieldguide/core/error.hpp"
#include "src/app/progress.hpp"
#include "src/app/reproduce/experiment_configs.hpp"
#include "src/app/reproduce/report.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using fieldguide::testing::TempDir;

namespace {
struct CliRun {
  int code;
  std::string out, err;
};
CliRun run(std::vector<std::string> args) {
  args.insert(args.begin(), "fieldguide");
  std::vector<const char*> argv;
  for (auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = fieldguide::app::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(Config, FileSetsOptionsAndTheCommandLineWins) {
  const TempDir d("config");
  write(d / "run.toml",
        "# a reduced swarm on 3.2\n"
        "id = \"max-energy-orbit\"\n"
        "method = \"pso\"\n"
        "swarm = 30\n"
        "iterations = 10\n"
        "seed = 7\n"
        "quiet = true\n"
        "[field]\n"
        "extremals = 5\n");
  CliRun r =
      run({"solve", "--config", (d / "run.toml").string(), "--json", (d / "a.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = read_json(d / "a.json");
  EXPECT_EQ(j["problem"], "max-energy-orbit");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["swarm"]["swarm_size"], 30);
  EXPECT_EQ(j["swarm"]["iterations"], 10);
  EXPECT_TRUE(r.err.empty()) << "quiet = true silences progress: " << r.err;
  // The command line overrides the file.
  r = run({"solve", "--config", (d / "run.toml").string(), "--swarm", "20", "--json",
           (d / "b.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  j = read_json(d / "b.json");
  EXPECT_EQ(j["swarm"]["swarm_size"], 20);
  EXPECT_EQ(j["seed"], 7);
  // The same file and seed give the same answer as the equivalent command line.
  r = run({"solve", "max-energy-orbit", "--swarm", "20", "--iterations", "10", "--seed", "7",
           "--quiet", "--json", (d / "c.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_json(d / "c.json")["decision"], j["decision"]);
}

TEST(Config, VariantTableAndArrays) {
  const TempDir d("variant");
  write(d / "run.toml",
        "id = \"b727-climb\"\nmethod = \"pso\"\nswarm = 10\niterations = 2\nquiet = true\n"
        "variant = { lift = \"quadratic\" }\npenalty-stages = [10, 20, 100, 300.5]\n");
  const CliRun r =
      run({"solve", "--config", (d / "run.toml").string(), "--json", (d / "a.json").string()});
  // Ten particles for two iterations may miss the constraints (exit 1); the
  // file's settings are what is checked here.
  ASSERT_LE(r.code, 1) << r.err;
  const nlohmann::json j = read_json(d / "a.json");
  EXPECT_EQ(j["variants"][0], "lift=quadratic");
  EXPECT_EQ(j["swarm"]["penalty_stages"][3], 300.5);
}

TEST(Config, BadFilesNameFileLineAndKeyAndWriteNothing) {
  const TempDir d("bad");
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {"id = \"max-energy-orbit\"\nswarms = 40\n", "run.toml:2:1: unknown key 'swarms'"},
      {"id = \"max-energy-orbit\"\nswarm = \"forty\"\n",
       "run.toml:2:9: key 'swarm' must be an integer"},
      {"id = \"max-energy-orbit\"\nquiet = 1\n", "run.toml:2:9: key 'quiet' must be true or false"},
      {"id = \"max-energy-orbit\"\nmethod = \"psx\"\n", "run.toml:2:1: key 'method'"},
      {"id = \"max-energy-orbit\"\nswarm = [1, 2]\n", "run.toml:2:1: key 'swarm' takes one value"},
      {"id = \"max-energy-orbit\"\n\nswarm = 40 40\n", "run.toml:3:12: TOML syntax error"},
      {"id = \"max-energy-orbit\"\n[feld]\nx = 1\n", "run.toml:2:2: unknown table [feld]"},
      {"id = \"max-energy-orbit\"\n[field]\nextremal = 3\n",
       "run.toml:3:1: unknown key 'extremal' for 'fieldguide field'"},
      {"method = \"pso\"\n", "'id' is required"},
      {"id = \"max-energy-orbit\"\n[!]\n", "run.toml:2:2: TOML syntax error"},  // asserted in Debug
  };
  for (const Case& c : cases) {
    write(d / "run.toml", c.text);
    fs::remove(d / "out.json");
    const CliRun r =
        run({"solve", "--config", (d / "run.toml").string(), "--json", (d / "out.json").string()});
    EXPECT_EQ(r.code, 2) << c.text;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "out.json")) << c.text;
  }
  const CliRun r = run({"solve", "--config", (d / "missing.toml").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot read the config"), std::string::npos) << r.err;
}

TEST(Config, NonAsciiInStringsAndCommentsOnly) {
  // UTF-8 in any string or comment is fine; anywhere else it is an error
  // naming the line and quoting the character. toml++ 3.3 never sees the
  // code points it cannot classify (Greek letters among them): they reach
  // undefined behaviour in its whitespace test.
  const TempDir d("utf8");
  const std::string theta = "\xce\xb8", varpi = "\xcf\x96";
  write(d / "run.toml",
        "# r\xc3\xa9"
        "duit, " +
            theta +
            "\nid = \"max-energy-orbit\" # \xc3\xa9\nmethod = \"pso\"\n"
            "swarm = 10\niterations = 2\nquiet = true\ncsv = \"" +
            (d / ("caf\xc3\xa9" + theta + ".csv")).string() + "\"\njson = '" +
            (d / (varpi + ".json")).string() + "'\n");
  CliRun r = run({"solve", "--config", (d / "run.toml").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / ("caf\xc3\xa9" + theta + ".csv")));
  EXPECT_TRUE(fs::exists(d / (varpi + ".json")));
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {"id = 1\"orbit\xc4\xbd\"\n", "run.toml:1:"},
      {"id = [1\"\xc4\xbd\"]\n", "run.toml:1:"},
      {"x\xc3\xa9 = 1\n", "run.toml:1:"},
      {"swarm = 1" + theta + "\n", "run.toml:1:10: TOML syntax error: " /* names the digit */},
      {"swarm = 1" + theta + "\n", "saw '" + theta + "'"},
      {"ihelpdarm=47thod=\"p" + varpi + "ons\n", "run.toml:1:11: TOML syntax error"},
      {"\"" + theta + "\" = 1\n", "run.toml:1:1: unknown key '" + theta + "'"},
      {"id = \"max-energy-orbit\"\nmethod = \"\"\"\\\n    " + theta + "\"\"\"\n",
       "key 'method': " /* the value reached the option, restored */},
  };
  for (const Case& c : cases) {
    write(d / "run.toml", c.text);
    r = run({"solve", "--config", (d / "run.toml").string()});
    EXPECT_EQ(r.code, 2) << c.text;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("\xf4\x8f\xbf\xbd"), std::string::npos) << r.err;  // no placeholder
  }
  // The reader's own placeholder, U+10FFFD, written by the user: the message
  // quotes it back once (CI's fuzzer found the restore loop re-inserting it
  // forever).
  write(d / "run.toml", "swarm = 1\xf4\x8f\xbf\xbd\n");
  r = run({"solve", "--config", (d / "run.toml").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("run.toml:1:10: TOML syntax error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("saw '\xf4\x8f\xbf\xbd'"), std::string::npos) << r.err;
}

TEST(Progress, PlainLinesWhenNotATerminalAndNothingWhenQuiet) {
  using namespace fieldguide::app;
  std::ostringstream lines, quiet;
  EXPECT_EQ(progress_mode(lines, false), ProgressMode::Lines);
  EXPECT_EQ(progress_mode(lines, true), ProgressMode::Quiet);
  {
    Progress p(lines, ProgressMode::Lines, "swarm", 200);
    for (int i = 1; i <= 200; ++i) p.update(i, "best F 1");
    p.finish("best F 0.5");
  }
  const std::string text = lines.str();
  const auto count = std::count(text.begin(), text.end(), '\n');
  EXPECT_GE(count, 10);  // about every tenth of the work
  EXPECT_LE(count, 12);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("swarm 200/200  best F 0.5  done in"), std::string::npos) << text;
  {
    Progress p(quiet, ProgressMode::Quiet, "swarm", 10);
    for (int i = 1; i <= 10; ++i) p.update(i);
    p.finish();
  }
  EXPECT_TRUE(quiet.str().empty());
  std::ostringstream bar;
  {
    Progress p(bar, ProgressMode::Bar, "extremal", 4);
    p.update(1);
    p.finish();
  }
  EXPECT_NE(bar.str().find("\r\x1b[K  extremal ["), std::string::npos);
  EXPECT_EQ(bar.str().back(), '\n');
}

TEST(Reproduce, RowsAreJudgedAgainstTheirToleranceAndTheExperimentSaysWhichDiffer) {
  using namespace fieldguide::app;
  ReportRow close{"J", 0.3955, 0.39553};             // 7.6e-5 relative
  ReportRow off{"J, collocation", 0.3955, 0.39949};  // 1.0e-2 relative
  ReportRow unprinted{"t_f", NAN, 20.47};
  ReportRow bound{"max C", 0.0, -0.05};
  bound.at_most = 0.0;  // ≤ 0 holds
  ReportRow miss{"max |Psi|", 2e-4, 3e-3};
  miss.at_most = 1e-3;  // worse than both the seed and the target
  ReportRow structure{"structure", NAN, NAN, "3 burns", "2 burns"};
  ReportRow shown{"M (kB)", 5.0, 9.0};
  shown.tolerance = NAN;
  EXPECT_EQ(close.verdict(), RowVerdict::Reproduced);
  EXPECT_EQ(off.verdict(), RowVerdict::Differs);
  EXPECT_EQ(unprinted.verdict(), RowVerdict::NotCompared);
  EXPECT_EQ(bound.verdict(), RowVerdict::Reproduced);
  EXPECT_EQ(miss.verdict(), RowVerdict::Differs);
  EXPECT_EQ(structure.verdict(), RowVerdict::Differs);
  EXPECT_EQ(shown.verdict(), RowVerdict::NotCompared);
  Experiment e;
  e.tables.push_back({"table", {close, unprinted, bound, shown}});
  judge(e);
  EXPECT_EQ(e.status, ExperimentStatus::Reproduced);
  EXPECT_EQ(e.status_text(), "reproduced");
  e.tables.push_back({"more", {off, structure}});
  judge(e);
  EXPECT_EQ(e.status, ExperimentStatus::Differs);
  EXPECT_NE(e.reason.find("J, collocation 0.39949 against 0.3955 (relative 0.01 > 0.001)"),
            std::string::npos)
      << e.reason;
  EXPECT_NE(e.reason.find("structure '2 burns' against '3 burns'"), std::string::npos) << e.reason;
  e.status = ExperimentStatus::Failed;
  e.reason = "threw";
  judge(e);  // a failure stays one
  EXPECT_EQ(e.status_text(), "failed: threw");
}

TEST(Reproduce, ReportHasTheSeedsTablesOurNumbersAndFigures) {
  const TempDir d("reproduce");
  const CliRun r = run({"reproduce", "replay", "5.5", "--out", d.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const nlohmann::json j = read_json(d / "report.json");
  ASSERT_EQ(j["experiments"].size(), 2u);
  EXPECT_EQ(j["mode"], "quick");
  // An experiment differs exactly when one of its rows does, and says which.
  for (const auto& e : j["experiments"]) {
    int differing = 0;
    for (const auto& t : e["tables"])
      for (const auto& row : t["rows"]) differing += row["verdict"] == "differs";
    EXPECT_EQ(e["status"], differing ? "differs" : "reproduced") << e["id"];
    EXPECT_EQ(e["reason"].get<std::string>().empty(), differing == 0) << e["id"];
  }
  // Replay: the printed decisions reproduce the spec's [V] re-simulations;
  // the two that cannot (the two-link arm's printed switching times, the
  // AOTV's unprinted knots: problems.md) are what makes it differ.
  const nlohmann::json& replay = j["experiments"][0];
  EXPECT_EQ(replay["status"], "differs");
  const std::string why = replay["reason"];
  EXPECT_NE(why.find("two-link-arm"), std::string::npos) << why;
  EXPECT_NE(why.find("aotv"), std::string::npos) << why;
  for (const char* exact : {"max-energy-orbit", "solar-sail", "multiburn-transfer"})
    EXPECT_EQ(why.find(exact), std::string::npos) << why;
  int checked = 0;
  for (const auto& row : replay["tables"][0]["rows"]) {
    const std::string q = row["quantity"];
    if (q.rfind("max-energy-orbit", 0) == 0 || q.rfind("solar-sail", 0) == 0 ||
        q.rfind("multiburn-transfer", 0) == 0) {
      EXPECT_LT(row["relative_difference"].get<double>(), 1e-5) << q;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3);
  // 5.5: Table 5.10's p, and Table 5.9's flights within the guidance target.
  const nlohmann::json& game = j["experiments"][1];
  EXPECT_EQ(game["id"], "5.5");
  // Measured: Table 5.9's disturbed flights (+2 % in position at 0.3, 0.5,
  // 0.7 t_f) miss by up to 3.0e-2 (ending on t_go) and 2.7e-3 (ending at
  // capture) where the seed's met 3e-4 and 1.9e-3, so the experiment differs.
  EXPECT_EQ(game["status"], "differs");
  bool saw_p = false;
  int flights = 0;
  for (const auto& t : game["tables"])
    for (const auto& row : t["rows"]) {
      const std::string q = row["quantity"];
      // The seed's model is fitted as printed, never flown before: the report says so.
      if (q == "closed-loop validation") EXPECT_EQ(row["ours"], "not-validated");
      if (q == "p (sites)") {
        saw_p = true;
        EXPECT_EQ(row["seed"], 702);
        EXPECT_EQ(row["ours"], 702);
      }
      if (q.find("max |Psi|") != std::string::npos && q.rfind("E at", 0) == 0) {
        EXPECT_LT(row["ours"].get<double>(), 5e-4) << q;
        ++flights;
      }
    }
  EXPECT_TRUE(saw_p);
  EXPECT_EQ(flights, 4);
  // Figures: PNG and SVG files exist and the page references every one.
  const std::string html = slurp(d / "index.html");
  int figures = 0;
  for (const auto& e : j["experiments"])
    for (const auto& f : e["figures"]) {
      ASSERT_TRUE(f["ok"].get<bool>()) << f["message"];
      const std::string png = slurp(d / f["png"].get<std::string>());
      ASSERT_GT(png.size(), 1000u);
      EXPECT_EQ(png.substr(1, 3), "PNG");
      EXPECT_NE(slurp(d / f["svg"].get<std::string>()).find("<svg"), std::string::npos);
      EXPECT_NE(html.find("src=\"" + f["png"].get<std::string>() + "\""), std::string::npos);
      ++figures;
    }
  EXPECT_GE(figures, 5);
  for (const auto& e : j["experiments"])
    for (const auto& t : e["tables"])
      EXPECT_NE(html.find(t["caption"].get<std::string>()), std::string::npos);
}

// A command line's words as a shell splits them (spaces; '...' quotes),
// without the leading "fieldguide".
std::vector<std::string> words_of(const std::string& line) {
  std::vector<std::string> w;
  std::string cur;
  bool quoted = false, any = false;
  for (char c : line) {
    if (c == '\'') {
      quoted = !quoted;
      any = true;
    } else if (c == ' ' && !quoted) {
      if (any) w.push_back(cur);
      cur.clear();
      any = false;
    } else {
      cur += c;
      any = true;
    }
  }
  if (any) w.push_back(cur);
  if (!w.empty() && w.front() == "fieldguide") w.erase(w.begin());
  return w;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The promise: the command a report prints for a row is the run
// that produced its number. The field and fit-law chain, rerun into another
// folder, writes the same field and law files; each guide row's command,
// rerun with --json, gives the row's value to the last bit.
TEST(Reproduce, EachRowsCommandGivesItsNumber) {
  const TempDir d("reproduce-commands"), again("reproduce-again");
  const CliRun r = run({"reproduce", "5.5", "--out", d.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const nlohmann::json e = read_json(d / "report.json")["experiments"][0];
  const std::string folder = (d / "5.5").string();
  const std::string chain = replaced(e["command"], folder, again.string());
  int steps = 0;
  for (std::size_t from = 0; from != std::string::npos; ++steps) {
    const std::size_t to = chain.find(" && ", from);
    std::vector<std::string> w =
        words_of(chain.substr(from, to == std::string::npos ? to : to - from));
    if (w.front() != "fit-law") w.push_back("--quiet");  // fit-law prints no progress
    const CliRun step = run(w);
    ASSERT_EQ(step.code, 0) << chain << "\n" << step.err;
    from = to == std::string::npos ? to : to + 4;
  }
  EXPECT_EQ(steps, 2) << chain;
  EXPECT_EQ(slurp(again / "field.jsonl"), slurp(fs::path(folder) / "field.jsonl"));
  EXPECT_EQ(slurp(again / "law.json"), slurp(fs::path(folder) / "law.json"));

  std::map<std::string, nlohmann::json> flown;  // guide command -> its first trial
  int checked = 0;
  for (const auto& t : e["tables"])
    for (const auto& row : t["rows"]) {
      const std::string command = row["command"];
      if (command.rfind("fieldguide guide ", 0) != 0) continue;
      if (!flown.count(command)) {
        const fs::path json = again / ("guide" + std::to_string(flown.size()) + ".json");
        std::vector<std::string> w = words_of(command);
        for (const char* extra : {"--json", json.c_str(), "--quiet"}) w.push_back(extra);
        const CliRun g = run(w);
        ASSERT_LE(g.code, 1) << command << "\n" << g.err;  // 1: the flight missed
        flown[command] = read_json(json)["trials"][0];
      }
      const nlohmann::json& trial = flown[command];
      const std::string q = row["quantity"];
      const std::vector<double> psi = trial["terminal_residual"];
      double value = NAN;
      if (q.find("max |Psi|") != std::string::npos) {
        value = 0;
        for (double p : psi) value = std::max(value, std::abs(p));
      } else if (q.find("|J_fb - J*|") != std::string::npos) {
        value = trial["cost_gap"];
      } else if (const std::size_t k = q.find("|Psi_"); k != std::string::npos) {
        value = std::abs(psi.at(std::stoul(q.substr(k + 5)) - 1));
      }
      ASSERT_TRUE(std::isfinite(value)) << q;
      EXPECT_EQ(row["ours"].get<double>(), value) << q << "\n" << command;
      ++checked;
    }
  // Table 5.9: 4 starts x (|Psi|, gap); 3 disturbances x 2 ends x 2 residuals.
  // Every other row is the model table's, whose command is the chain.
  for (const auto& t : e["tables"])
    for (const auto& row : t["rows"]) EXPECT_FALSE(row["command"].is_null()) << row["quantity"];
  EXPECT_EQ(checked, 8 + 12);
  EXPECT_EQ(flown.size(), 4u + 6u);
}

// The same for an open-loop experiment: its table's solve command, rerun
// with --json, gives the swarm's and collocation's J to the last bit; the
// indirect check, which no command runs, has no command and says so.
TEST(Reproduce, OpenLoopRowsCommandGivesItsNumber) {
  const TempDir d("reproduce-solve");
  const CliRun r = run({"reproduce", "3.2", "--out", d.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const nlohmann::json e = read_json(d / "report.json")["experiments"][0];
  const nlohmann::json& rows = e["tables"][0]["rows"];
  const std::string command = e["tables"][0]["command"];
  EXPECT_EQ(command, e["command"]);
  // The command names the experiment's run config as the repository has it.
  EXPECT_EQ(command.rfind("fieldguide solve --config experiments/3.2.toml", 0), 0u) << command;
  const fs::path experiments = fs::path(FIELDGUIDE_TEST_DATA) / ".." / ".." / "experiments";
  const std::string json = (d / "solve.json").string();
  std::vector<std::string> w =
      words_of(replaced(command, "experiments/", experiments.string() + "/"));
  for (const std::string& extra : {std::string("--json"), json, std::string("--quiet")})
    w.push_back(extra);
  const CliRun solve = run(w);
  ASSERT_EQ(solve.code, 0) << command << "\n" << solve.err;
  const nlohmann::json j = read_json(json);
  int checked = 0, library = 0;
  for (const auto& row : rows) {
    const std::string q = row["quantity"];
    if (row["command"].is_null()) {
      ++library;
      EXPECT_NE(row["note"].get<std::string>().find("no command gives it"), std::string::npos);
      continue;
    }
    EXPECT_EQ(row["command"], command) << q;
    if (q == "J, swarm") {
      EXPECT_EQ(row["ours"].get<double>(), j["swarm"]["objective"].get<double>());
      ++checked;
    } else if (q.rfind("J1, truth", 0) == 0) {
      EXPECT_EQ(row["ours"].get<double>(), j["objective"].get<double>());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
  EXPECT_EQ(library, 1);  // J, indirect shooting
}

// §5.4's nominal also runs from its config: the command its rows print gives
// J and tau_f to the last bit.
TEST(Reproduce, NominalCruiseRowsCommandGivesItsNumber) {
  const TempDir d("reproduce-hcv");
  const CliRun r = run({"reproduce", "5.4", "--out", d.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const nlohmann::json e = read_json(d / "report.json")["experiments"][0];
  EXPECT_EQ(e["command"], "fieldguide solve --config experiments/5.4.toml");
  const fs::path experiments = fs::path(FIELDGUIDE_TEST_DATA) / ".." / ".." / "experiments";
  const std::string json = (d / "solve.json").string();
  const CliRun solve =
      run({"solve", "--config", (experiments / "5.4.toml").string(), "--json", json, "--quiet"});
  ASSERT_EQ(solve.code, 0) << solve.err;
  const nlohmann::json j = read_json(json);
  const nlohmann::json& rows = e["tables"][0]["rows"];
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0]["command"], e["command"]);
  EXPECT_EQ(rows[0]["ours"].get<double>(), j["objective"].get<double>());
  EXPECT_EQ(rows[1]["ours"].get<double>(), j["final_time"].get<double>());
}

// The experiments run from experiments/ID.toml: each file there is what the
// build compiled in, and it reads as solve, field and fit-law read it (5.5
// and 6d: the models and the variant they set; 3.2 and 3.4 their solves).
TEST(Reproduce, ExperimentsRunFromTheirRunConfigs) {
  const fieldguide::app::ProblemRegistry problems = fieldguide::app::builtin_problems();
  const fs::path folder = fs::path(FIELDGUIDE_TEST_DATA) / ".." / ".." / "experiments";
  const auto& configs = fieldguide::app::experiment_configs();
  ASSERT_EQ(configs.size(), 15u);  // 8 open-loop, 7 feedback experiments
  for (const auto& c : configs) {
    EXPECT_EQ(slurp(folder / c.file), c.text) << c.file << " differs from the compiled-in copy";
    const std::string id = c.file.substr(0, c.file.size() - 5);
    const auto flags = fieldguide::app::experiment_flags(id, problems);
    EXPECT_EQ(flags.file, "experiments/" + c.file);
    EXPECT_TRUE(problems.contains(flags.field.id.empty() ? flags.solve.id : flags.field.id))
        << c.file;
  }
  const auto game = fieldguide::app::experiment_flags("5.5", problems);
  EXPECT_EQ(game.field.id, "ballistic-pursuit");
  EXPECT_EQ(game.law.correlation, "spline");
  EXPECT_EQ(game.law.regression, 0);
  const auto margins = fieldguide::app::experiment_flags("6d", problems);
  EXPECT_EQ(margins.field.variants,
            (std::vector<std::string>{"exit-gamma-min=0.01", "heat-rate-max=270"}));
  EXPECT_EQ(margins.law.correlation, "exponential");
  const auto swarm_only = fieldguide::app::experiment_flags("3.4", problems);
  EXPECT_EQ(swarm_only.solve.id, "b727-climb");
  EXPECT_EQ(swarm_only.solve.method, "pso");
  const auto transfer = fieldguide::app::experiment_flags("3.2", problems);
  EXPECT_EQ(transfer.solve.method, "pso+gpm");
  EXPECT_EQ(transfer.solve.max_nlp_iterations, 300);
  EXPECT_TRUE(transfer.field.id.empty());
  EXPECT_THROW(fieldguide::app::experiment_flags("9.9", problems), fieldguide::Error);
}

TEST(Reproduce, UnknownExperimentIsAClearError) {
  const TempDir unknown("unknown");
  const CliRun r = run({"reproduce", "9.9", "--out", unknown.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown experiment '9.9'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("known: replay, 3.2"), std::string::npos) << r.err;
}
