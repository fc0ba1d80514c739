// Internal: the run configs of the feedback experiments (experiments/*.toml,
// compiled in by the build), and the flags of field and fit-law read from one
// of them exactly as `fieldguide field --config FILE` and `fieldguide fit-law
// --config FILE` read it.
#pragma once

#include <string>
#include <vector>

#include "../guidance_args.hpp"  // relative: tests include this header too
#include "../solve_args.hpp"
#include "fieldguide/app/problem_registry.hpp"

namespace fieldguide::app {

struct ExperimentConfig {
  std::string file;  ///< e.g. "5.5.toml"
  std::string text;  ///< the TOML as in the repository
};

/// Every experiments/*.toml, by file name.
const std::vector<ExperimentConfig>& experiment_configs();

/// The compiled-in text of `path` when it names one of them as the commands
/// reproduce prints do ("experiments/ID.toml"), else nothing: so that those
/// commands work from any directory, also from the installed package.
const ExperimentConfig* builtin_experiment_config(const std::string& path);

/// The solve, field and fit-law flags of experiment `id`'s config
/// (experiments/ID.toml): an open-loop experiment's [solve] table, a
/// feedback experiment's [field] and [fit-law]; a command the file has no
/// table for keeps its defaults (an empty id). Throws Error when there is no
/// such file, or as apply_config does for a bad key or value (naming the
/// file, line and key).
struct ExperimentFlags {
  std::string file;  ///< "experiments/ID.toml", as a command line names it
  SolveArgs solve;
  FieldArgs field;
  LawArgs law;
};
ExperimentFlags experiment_flags(const std::string& id, const ProblemRegistry& problems);

}  // namespace fieldguide::app
