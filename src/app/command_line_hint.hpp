// What an Error's hint means on the command line.
#pragma once

#include <string>

namespace fieldguide::app {

/// The hint with the flags that set the library options it names appended,
/// e.g. "... (solve_gauss_collocation) (on the command line: --method gpm)";
/// a hint naming none is returned as it is.
std::string command_line_hint(const std::string& hint);

}  // namespace fieldguide::app
