// Problems in a shared library, loaded at run time: how the Python module
// (fieldguide.load_problems) gets a user's C++ problems, whose exact
// derivatives come from templates and so must be compiled.
//
// In the plugin's source, one line per plugin:
//
//     #include "fieldguide/app/problem_plugin.hpp"
//     #include "my_problem.hpp"
//
//     FIELDGUIDE_PROBLEM_PLUGIN(registry) {
//       registry.add("my-problem", [] { return fieldguide::Problem{MyProblem{}}; });
//     }
//
// and in its CMakeLists.txt, after find_package(fieldguide):
//
//     fieldguide_add_problem_plugin(myproblems my_plugin.cpp)
//
// The plugin carries its own copy of the library code its problems use, so
// it must be built against the same fieldguide version as the host (checked
// when loading) with the same compile flags (the installed package's).
#pragma once

#include <string>
#include <vector>

#include "fieldguide/app/problem_registry.hpp"
#include "fieldguide/version.hpp"

namespace fieldguide::app {

/// Loads the plugin at `path` and adds its problems to `registry` (group
/// "user" unless the plugin says otherwise); returns their ids in the order
/// added. The library stays loaded for the life of the process: the problems'
/// code lives in it. Throws Error (with a hint) when the file cannot be
/// opened, is not a fieldguide plugin, was built for another fieldguide
/// version, or registers an id `registry` already has (then nothing is added).
std::vector<std::string> load_problem_plugin(ProblemRegistry& registry, const std::string& path);

}  // namespace fieldguide::app

/// What a plugin exports: its fieldguide version and its registration function.
#define FIELDGUIDE_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

/// Defines the plugin's entry point; the block that follows adds problems to
/// `registry` (a fieldguide::app::ProblemRegistry&).
#define FIELDGUIDE_PROBLEM_PLUGIN(registry)                                  \
  FIELDGUIDE_PLUGIN_EXPORT const char* fieldguide_problem_plugin_version() { \
    return FIELDGUIDE_VERSION_STRING;                                        \
  }                                                                          \
  FIELDGUIDE_PLUGIN_EXPORT void fieldguide_register_problems(                \
      ::fieldguide::app::ProblemRegistry& registry)
