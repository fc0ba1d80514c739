#include <iomanip>

#include "commands.hpp"
#include "output.hpp"

namespace fieldguide::app {

void add_list_command(CLI::App& app, Action& action, const ProblemRegistry& problems) {
  auto* cmd = app.add_subcommand(
      "list", "List the problems every command can name: ids, where each comes from, titles.");
  auto json_path = std::make_shared<std::string>();
  cmd->add_option("--json", *json_path, "Also write the list as JSON to this file.");
  cmd->callback([&action, &problems, json_path] {
    action = [&problems, json_path](std::ostream& out, std::ostream&) {
      nlohmann::json j = nlohmann::json::array();
      for (const RegisteredProblem& e : problems.entries()) {
        const Problem p = problems.make(e.id);
        const std::string title = e.title.empty() ? p.info().title : e.title;
        out << std::left << std::setw(28) << e.id << " " << std::setw(8) << e.group << " " << title
            << "\n";
        j.push_back({{"id", e.id},
                     {"group", e.group},
                     {"title", title},
                     {"source", p.info().source},
                     {"states", p.info().state_names},
                     {"controls", p.info().control_names},
                     {"variants", e.variants},
                     {"game", p.info().is_game()}});
      }
      if (!json_path->empty()) write_json(*json_path, j);
      return 0;
    };
  });
}

}  // namespace fieldguide::app
