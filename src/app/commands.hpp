// Internal: one function per subcommand, registered on the CLI11 app.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

#include "fieldguide/app/problem_registry.hpp"
#include "fieldguide/transcribe/naive_start.hpp"

namespace fieldguide::app {

/// A subcommand's action, run after parsing; returns the exit code.
using Action = std::function<int(std::ostream& out, std::ostream& err)>;

void add_list_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_simulate_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_replay_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_solve_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_fit_command(CLI::App& app, Action& action);
void add_predict_command(CLI::App& app, Action& action);
void add_field_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_merge_command(CLI::App& app, Action& action);
void add_fit_law_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_guide_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_export_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_reproduce_command(CLI::App& app, Action& action, const ProblemRegistry& problems);
void add_suite_command(CLI::App& app, Action& action);

/// `--naive-start interpolated|constant`, shared by solve and suite.
void add_naive_start_option(CLI::App& command, NaiveStart& start);

}  // namespace fieldguide::app
