// Fuzzes the TOML run-config loader against the real commands' options.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fieldguide/core/error.hpp"
#include "src/app/commands.hpp"
#include "src/app/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CLI::App app("fuzz");
  fieldguide::app::Action action;
  fieldguide::app::add_solve_command(app, action);
  fieldguide::app::add_field_command(app, action);
  fieldguide::app::add_fit_law_command(app, action);
  fieldguide::app::add_guide_command(app, action);
  fieldguide::app::add_reproduce_command(app, action);
  CLI::App* solve = app.get_subcommand("solve");
  try {
    fieldguide::app::apply_config_text(
        *solve, std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
  } catch (const fieldguide::Error&) {
    // A clear error is the expected outcome for bad input.
  }
  return 0;
}
