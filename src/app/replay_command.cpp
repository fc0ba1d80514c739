#include <cmath>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/shooting.hpp"
#include "fieldguide/transcribe/structure.hpp"
#include "output.hpp"
#include "replay_checks.hpp"

namespace fieldguide::app {

namespace {
struct ReplayArgs {
  std::vector<std::string> ids;
  std::string json, csv_dir;
};

}  // namespace

void add_replay_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Fly the seed dissertation's printed optimal decision vectors through our dynamics and\n"
      "compare with the seed's figures. With no id, every problem with a printed solution.");
  cmd->add_option("ids", a->ids, "Problem ids (default: all with a printed solution).");
  cmd->add_option("--json", a->json, "Write the results as JSON here.");
  cmd->add_option("--csv-dir", a->csv_dir, "Write each replayed trajectory as ID.csv here.");
  cmd->callback([&action, &problems, a] {
    action = [&problems, a](std::ostream& out, std::ostream&) {
      std::vector<std::string> ids = a->ids;
      if (ids.empty())
        for (const RegisteredProblem& e : problems.entries())
          if (e.group == "seed" && seed::published_decision(e.id)) ids.push_back(e.id);
      nlohmann::json runs = nlohmann::json::array();
      char line[512];
      std::snprintf(line, sizeof line, "%-20s %-12s %14s %14s %10s %10s %12s  %s\n", "problem",
                    "quantity", "seed", "ours", "rel.diff", "max|Psi|", "F(n_iter)", "structure");
      out << line;
      for (const auto& id : ids) {
        const Problem problem = problems.make(id);
        const ReplayOutcome outcome = replay_published(problem);
        const OpenLoopProgram& prog = outcome.program;
        const SimulationResult& r = outcome.flight;
        nlohmann::json j = simulation_json(problem, r);
        j["structure"] = prog.structure;
        // The penalized fitness (Eq. 2.50) this decision has at the seed's last
        // swarm iteration: what the swarm compared it with.
        const std::optional<SwarmSolveOptions> swarm = seed::swarm_options(id);
        const std::optional<ShootingDecision> published = seed::published_decision(id);
        const double fitness = swarm && published
                                   ? shooting_fitness(problem, published->decision,
                                                      swarm->swarm.iterations, swarm->shooting)
                                   : NAN;
        j["fitness_last_iteration"] = fitness;
        for (const ReplayCheck& c : replay_checks()) {
          if (id != c.id) continue;
          const auto figure = seed::published_figure(id, c.reference);
          const double seed_value = figure ? figure->value : NAN;
          const double ours = r.ok() ? c.ours(r) : NAN;
          const double rel = std::abs(ours - seed_value) / std::abs(seed_value);
          std::snprintf(line, sizeof line, "%-20s %-12s %14.6g %14.6g %10.2e %10.2e %12.6g  %s\n",
                        id.c_str(), c.what, seed_value, ours, rel, max_abs(r.terminal), fitness,
                        prog.structure.c_str());
          out << line;
          j["check"] = {{"quantity", c.what},
                        {"reference", c.reference},
                        {"seed", seed_value},
                        {"ours", ours},
                        {"relative_difference", rel}};
        }
        if (!r.ok()) out << "  " << id << ": " << r.message << "\n";
        if (!a->csv_dir.empty()) {
          std::filesystem::create_directories(a->csv_dir);
          write_file_atomic(std::filesystem::path(a->csv_dir) / (id + ".csv"),
                            trajectory_to_csv(r.trajectory));
        }
        runs.push_back(j);
      }
      out << "notes:\n";
      for (const auto& n : replay_notes()) out << "  " << n << "\n";
      if (!a->json.empty()) write_json(a->json, {{"command", "replay"}, {"runs", runs}});
      return 0;
    };
  });
}

}  // namespace fieldguide::app
