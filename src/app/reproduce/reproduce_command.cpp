// `fieldguide reproduce`: runs the seed's experiments and writes report.json
// and index.html (tables of seed | ours | relative difference, and figures).
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <thread>

#include "commands.hpp"
#include "config.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "reproduce_support.hpp"

namespace fieldguide::app {

namespace {

struct ReproduceArgs {
  std::string config;  // --config: a TOML run file (applied after parsing)
  std::vector<std::string> ids;
  std::string out = "out/report";
  bool full = false, quiet = false, list = false;
  int threads = 2;
};

std::vector<ExperimentEntry> all_experiments() {
  std::vector<ExperimentEntry> all = open_loop_experiments();
  for (auto& e : guidance_experiments()) all.push_back(std::move(e));
  return all;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M UTC", &tm);
  return b;
}

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* cmd = app.add_subcommand(
      "reproduce",
      "Run the seed dissertation's experiments and write DIR/report.json and DIR/index.html:\n"
      "for each table, rows of seed value | ours | relative difference, and the seed's kinds\n"
      "of figures (PNG and SVG by gnuplot). The quick set (default) runs one swarm per\n"
      "problem; --full runs the seed's best of 10 and Monte Carlo closed-loop flights.");
  cmd->add_option("ids", a->ids,
                  "Experiments to run (e.g. 3.2 5.2; 'all' or none: every one; see --list).");
  cmd->add_option("--out", a->out, "Report folder (created; figures go in it too).")
      ->capture_default_str();
  cmd->add_flag("--full", a->full,
                "The seed's full settings: best, median and worst of 10 swarms, pso+gpm from\n"
                "10 swarms, and Monte Carlo closed-loop flights (1000 for 5.2, 100 otherwise).");
  cmd->add_option("--threads", a->threads, "Swarm threads (results do not depend on it).")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--list", a->list, "List the experiments and exit.");
  cmd->add_flag("--quiet", a->quiet, "No progress.");
  add_config_option(*cmd, a->config);
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream& err) {
      const std::vector<ExperimentEntry> all = all_experiments();
      if (a->list) {
        for (const auto& e : all) out << std::left << std::setw(8) << e.id << e.title << "\n";
        return 0;
      }
      std::vector<const ExperimentEntry*> chosen;
      for (const auto& id : a->ids) {
        if (id == "all") {
          chosen.clear();
          break;
        }
        const auto it =
            std::find_if(all.begin(), all.end(), [&](const auto& e) { return e.id == id; });
        if (it == all.end()) {
          std::string known;
          for (const auto& e : all) known += (known.empty() ? "" : ", ") + e.id;
          throw Error("unknown experiment '" + id + "'", "known: " + known);
        }
        chosen.push_back(&*it);
      }
      if (chosen.empty())
        for (const auto& e : all) chosen.push_back(&e);

      const std::filesystem::path dir(a->out);
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec || !std::filesystem::is_directory(dir))
        throw Error("cannot create the report folder '" + a->out + "': " + ec.message(),
                    "choose another --out");
      if (!gnuplot_available())
        err << "fieldguide: warning: gnuplot (with the pngcairo and svg terminals) is not "
               "available;\n  the report will have tables only (install gnuplot-nox)\n";

      Report report;
      report.generated = utc_now();
      report.mode = a->full ? "full" : "quick";
      report.machine = std::to_string(std::thread::hardware_concurrency()) + " hardware threads, " +
                       std::to_string(a->threads) + " swarm threads, g++ " + __VERSION__;
      ReproduceContext ctx{dir, problems, a->full, a->threads, err, progress_mode(err, a->quiet)};
      int failed = 0;
      for (std::size_t i = 0; i < chosen.size(); ++i) {
        const ExperimentEntry& entry = *chosen[i];
        if (!a->quiet)
          err << "[" << i + 1 << "/" << chosen.size() << "] " << entry.id << " " << entry.title
              << "\n";
        const auto t0 = std::chrono::steady_clock::now();
        Experiment e;
        try {
          e = entry.run(ctx);
        } catch (const std::exception& ex) {
          e.id = entry.id;
          e.title = entry.title;
          e.status = ExperimentStatus::Failed;
          e.reason = ex.what();
        }
        judge(e);
        e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        failed += e.status == ExperimentStatus::Failed;
        int missing = 0;
        for (const auto& f : e.figures) missing += !f.file.ok;
        out << std::left << std::setw(8) << e.id << std::setw(56) << e.title << std::right
            << std::fixed << std::setprecision(1) << std::setw(7) << e.seconds << " s  "
            << e.status_text()
            << (missing ? "  (" + std::to_string(missing) + " figures missing)" : "") << "\n"
            << std::defaultfloat;
        report.experiments.push_back(std::move(e));
        // Written after every experiment, so an interrupted run keeps what it finished.
        write_file_atomic((dir / "report.json").string(), report_json(report).dump(2) + "\n");
        write_file_atomic((dir / "index.html").string(), report_html(report));
      }
      out << "report: " << (dir / "index.html").string() << " and "
          << (dir / "report.json").string() << "\n";
      return failed ? 1 : 0;
    };
  });
}

}  // namespace fieldguide::app
