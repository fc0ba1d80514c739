// The fieldguide command-line tool as a function, so tests drive it in-process.
#pragma once

#include <ostream>

namespace fieldguide::app {

/// Runs the CLI with the given arguments; returns the process exit code
/// (0 success, 1 a numerical failure was reported, 2 bad input).
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace fieldguide::app
