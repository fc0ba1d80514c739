// The fieldguide command-line tool as a function, so tests drive it
// in-process and a user's own program gets every command for its problems.
#pragma once

#include <ostream>

#include "fieldguide/app/problem_registry.hpp"

namespace fieldguide::app {

/// Runs the CLI with the given arguments over the built-in problems
/// (builtin_problems()); returns the process exit code (0 success, 1 a
/// numerical failure was reported, 2 bad input, 3 an internal error).
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

/// The same over `problems`: every command that takes a problem id looks it
/// up there (see problem_registry.hpp for a one-line main).
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
            const ProblemRegistry& problems);
/// Writes to std::cout and std::cerr.
int run_cli(int argc, const char* const* argv, const ProblemRegistry& problems);

}  // namespace fieldguide::app
