// The library's hints name its own calls and options (a Python or C++ user
// reads them); the command line adds the flag that sets each one.
#include "command_line_hint.hpp"

#include <array>
#include <utility>

namespace fieldguide::app {

std::string command_line_hint(const std::string& hint) {
  // Library name → what sets it on the command line. Longer names first, so
  // "FieldOptions::shards" is not also read as "FieldOptions::shard".
  static constexpr std::array<std::pair<const char*, const char*>, 10> kFlags{{
      {"solve_gauss_collocation", "--method gpm"},
      {"solve_indirect", "--method indirect"},
      {"semi-direct form", "--method semi-direct"},
      {"solve_game_by_swarm", "--method pso"},
      {"FieldOptions::nominal_guess", "field --guess FILE (a 'solve ID --csv FILE' trajectory)"},
      {"FieldOptions::threads", "--threads"},
      {"FieldOptions::shards", "--shard I/N"},
      {"FieldOptions::shard", "--shard I/N"},
      {"FieldOptions::path", "--out"},
      {"CsvHeader::None", "--no-header (fit, predict)"},
  }};
  std::string flags;
  for (const auto& [name, flag] : kFlags) {
    if (hint.find(name) == std::string::npos || flags.find(flag) != std::string::npos) continue;
    flags += (flags.empty() ? "" : ", ") + std::string(flag);
  }
  return flags.empty() ? hint : hint + " (on the command line: " + flags + ")";
}

}  // namespace fieldguide::app
