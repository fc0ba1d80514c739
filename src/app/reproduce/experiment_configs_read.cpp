#include <algorithm>

#include "config.hpp"
#include "fieldguide/core/error.hpp"
#include "reproduce/experiment_configs.hpp"

namespace fieldguide::app {

const ExperimentConfig* builtin_experiment_config(const std::string& path) {
  for (const ExperimentConfig& c : experiment_configs())
    if (path == "experiments/" + c.file) return &c;
  return nullptr;
}

ExperimentFlags experiment_flags(const std::string& id, const ProblemRegistry& problems) {
  const std::vector<ExperimentConfig>& all = experiment_configs();
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const ExperimentConfig& c) { return c.file == id + ".toml"; });
  if (it == all.end())
    throw Error("experiment '" + id + "' has no run config", "add experiments/" + id + ".toml");
  ExperimentFlags flags;
  flags.file = "experiments/" + it->file;
  // The commands' own flags, so that a key reads as on their command lines;
  // guide is there for a config's [guide] table, checked like the others.
  CLI::App app("reproduce");
  GuideArgs guide;
  add_solve_flags(*app.add_subcommand("solve"), flags.solve, problems);
  add_field_flags(*app.add_subcommand("field"), flags.field, problems);
  add_fit_law_flags(*app.add_subcommand("fit-law"), flags.law);
  add_guide_flags(*app.add_subcommand("guide"), guide);
  for (const char* command : {"solve", "field", "fit-law"})
    apply_config_text(*app.get_subcommand(command), it->text, flags.file);
  if (flags.solve.id.empty() && flags.field.id.empty())
    throw Error(flags.file + ": no problem: [solve] or [field] needs id = \"PROBLEM\"");
  return flags;
}

}  // namespace fieldguide::app
