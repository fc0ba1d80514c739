#include "fieldguide/app/cli.hpp"

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "fieldguide/core/error.hpp"

namespace fieldguide::app {

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "fieldguide: guess-free trajectory optimization (particle swarm), pseudospectral truth\n"
      "solutions, and kriging feedback guidance synthesized from fields of extremals.",
      "fieldguide"};
  app.set_version_flag("--version", "fieldguide 0.1.0");
  app.require_subcommand(1);
  Action action;
  add_list_command(app, action);
  add_simulate_command(app, action);
  add_replay_command(app, action);
  add_solve_command(app, action);
  add_fit_command(app, action);
  add_predict_command(app, action);
  add_field_command(app, action);
  add_fit_law_command(app, action);
  add_guide_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "fieldguide: error: " << e.what() << "\n"
        << "  run 'fieldguide --help' (or 'fieldguide COMMAND --help') for the options\n";
    return 2;
  }
  try {
    return action ? action(out, err) : 0;
  } catch (const Error& e) {
    err << "fieldguide: error: " << e.what() << "\n";
    if (!e.hint().empty()) err << "  hint: " << e.hint() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "fieldguide: internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace fieldguide::app
