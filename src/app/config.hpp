// Internal: run configs. A TOML file sets any option of a command:
//
//     # run.toml
//     id = "multiburn-transfer"     # the positional argument
//     method = "pso+gpm"
//     restarts = 10
//     variant = { exhaust-velocity = "1.5" }
//     [field]                       # keys for another command, checked too
//     extremals = 21
//
// Top-level keys belong to the command given on the command line; a table
// named after a command holds that command's keys. Keys are the long option
// names without dashes ('_' and '-' are the same). Options given on the
// command line win over the file.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace fieldguide::app {

/// Adds `--config FILE` to the command.
void add_config_option(CLI::App& command, std::string& path);

/// Applies the file to `command` (after parsing). Throws Error naming the
/// file, line, column and key for syntax errors, unknown keys, wrong types
/// and invalid values; nothing is applied then.
void apply_config(CLI::App& command, const std::string& path);

/// The same for TOML text; `source` names it in messages.
void apply_config_text(CLI::App& command, const std::string& text, const std::string& source);

}  // namespace fieldguide::app
