#include "fieldguide/app/cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "command_line_hint.hpp"
#include "commands.hpp"
#include "config.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/version.hpp"
#include "reproduce/experiment_configs.hpp"

namespace fieldguide::app {
namespace {

// A file on disk wins; an experiment's config that is not there (outside the
// repository, or installed) is read from the copy compiled in, and says so.
void apply_run_config(CLI::App& command, const std::string& path, std::ostream& err) {
  const ExperimentConfig* builtin = builtin_experiment_config(path);
  std::error_code ec;
  if (!builtin || std::filesystem::exists(path, ec)) return apply_config(command, path);
  err << "fieldguide: no " << path << " here: reading the copy built into this program\n";
  apply_config_text(command, builtin->text, path);
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  return run_cli(argc, argv, out, err, builtin_problems());
}

int run_cli(int argc, const char* const* argv, const ProblemRegistry& problems) {
  return run_cli(argc, argv, std::cout, std::cerr, problems);
}

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
            const ProblemRegistry& problems) {
  CLI::App app{
      "fieldguide: guess-free trajectory optimization (particle swarm), pseudospectral truth\n"
      "solutions, and kriging feedback guidance synthesized from fields of extremals.",
      "fieldguide"};
  app.set_version_flag("--version", "fieldguide " FIELDGUIDE_VERSION_STRING);
  app.require_subcommand(1);
  Action action;
  add_list_command(app, action, problems);
  add_simulate_command(app, action, problems);
  add_replay_command(app, action, problems);
  add_solve_command(app, action, problems);
  add_fit_command(app, action);
  add_predict_command(app, action);
  add_field_command(app, action, problems);
  add_merge_command(app, action);
  add_fit_law_command(app, action, problems);
  add_guide_command(app, action, problems);
  add_export_command(app, action, problems);
  add_reproduce_command(app, action, problems);
  add_suite_command(app, action);
  // With --config, required options may come from the file: CLI11 must not
  // insist on them while parsing; they are checked once the file is applied.
  bool with_config = false;
  for (int i = 1; i < argc; ++i)
    with_config = with_config || std::string_view(argv[i]) == "--config" ||
                  std::string_view(argv[i]).rfind("--config=", 0) == 0;
  std::vector<CLI::Option*> deferred;
  if (with_config)
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      if (sub->get_option_no_throw("--config"))
        for (CLI::Option* o : sub->get_options())
          if (o->get_required()) {
            o->required(false);
            deferred.push_back(o);
          }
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
    for (CLI::App* sub : app.get_subcommands()) {
      const CLI::Option* config = sub->get_option_no_throw("--config");
      if (!config || config->count() == 0) continue;
      const std::string path = config->as<std::string>();
      apply_run_config(*sub, path, err);
      const std::vector<CLI::Option*> own = sub->get_options();
      for (const CLI::Option* o : deferred)
        if (o->count() == 0 && std::find(own.begin(), own.end(), o) != own.end())
          throw Error("'" + o->get_name() +
                      "' is required: give it on the command line or as a key in " + path);
    }
    return action ? action(out, err) : 0;
  } catch (const Error& e) {
    err << "fieldguide: error: " << e.what() << "\n";
    if (!e.hint().empty()) err << "  hint: " << command_line_hint(e.hint()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "fieldguide: internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace fieldguide::app
