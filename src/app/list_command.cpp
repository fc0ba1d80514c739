#include <iomanip>

#include "commands.hpp"
#include "output.hpp"
#include "problems/seed_problems.hpp"

namespace fieldguide::app {

void add_list_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("list", "List the built-in problems (ids and one-line titles).");
  auto json_path = std::make_shared<std::string>();
  cmd->add_option("--json", *json_path, "Also write the list as JSON to this file.");
  cmd->callback([&action, json_path] {
    action = [json_path](std::ostream& out, std::ostream&) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& e : seed::seed_problems()) {
        out << std::left << std::setw(20) << e.id << " " << e.title << "\n";
        const Problem p = e.make();
        j.push_back({{"id", e.id},
                     {"title", e.title},
                     {"source", p.info().source},
                     {"states", p.info().state_names},
                     {"controls", p.info().control_names},
                     {"game", p.info().is_game()}});
      }
      if (!json_path->empty()) write_json(*json_path, j);
      return 0;
    };
  });
}

}  // namespace fieldguide::app
