// `fieldguide replay`: the dissertation's printed decision vectors flown
// through our dynamics, as the problems library replays them.
#include <filesystem>

#include "commands.hpp"
#include "fieldguide/problems/published_replay.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "output.hpp"

namespace fieldguide::app {
namespace {

struct ReplayArgs {
  std::vector<std::string> ids;
  std::string json, csv_dir;
};

nlohmann::json replay_json(const seed::Replay& r) {
  nlohmann::json j = simulation_json(seed::make_seed_problem(r.id), r.flight);
  j["structure"] = r.program.structure;
  j["fitness_last_iteration"] = r.fitness_last_iteration;
  j["check"] = {{"quantity", r.quantity},
                {"reference", r.key},
                {"seed", r.published},
                {"ours", r.ours},
                {"relative_difference", r.relative_difference}};
  return j;
}

int run_replay(const ReplayArgs& a, std::ostream& out) {
  const std::vector<std::string> ids = a.ids.empty() ? seed::replayable_problems() : a.ids;
  std::vector<seed::Replay> replays;  // all first: a bad id is the whole answer
  for (const std::string& id : ids) replays.push_back(seed::replay_published(id));
  nlohmann::json runs = nlohmann::json::array();
  out << seed::replay_report_header();
  for (const seed::Replay& r : replays) {
    out << seed::brief_report(r);
    if (!a.csv_dir.empty()) {
      std::filesystem::create_directories(a.csv_dir);
      write_file_atomic(std::filesystem::path(a.csv_dir) / (r.id + ".csv"),
                        trajectory_to_csv(r.flight.trajectory));
    }
    runs.push_back(replay_json(r));
  }
  out << "notes:\n";
  for (const auto& n : seed::replay_notes()) out << "  " << n << "\n";
  if (!a.json.empty()) write_json(a.json, {{"command", "replay"}, {"runs", runs}});
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app, Action& action, const ProblemRegistry&) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Fly the seed dissertation's printed optimal decision vectors through our dynamics and\n"
      "compare with the seed's figures. With no id, every problem with a printed solution.");
  cmd->add_option("ids", a->ids, "Problem ids (default: all with a printed solution).");
  cmd->add_option("--json", a->json, "Write the results as JSON here.");
  cmd->add_option("--csv-dir", a->csv_dir, "Write each replayed trajectory as ID.csv here.");
  cmd->callback([&action, a] {
    action = [a](std::ostream& out, std::ostream&) { return run_replay(*a, out); };
  });
}

}  // namespace fieldguide::app
