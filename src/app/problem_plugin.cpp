#include "fieldguide/app/problem_plugin.hpp"

#include <dlfcn.h>

#include "fieldguide/core/error.hpp"

namespace fieldguide::app {
namespace {

using VersionFunction = const char* (*)();
using RegisterFunction = void (*)(ProblemRegistry&);

std::string last_dl_error() {
  const char* e = ::dlerror();
  return e ? e : "unknown error";
}

}  // namespace

std::vector<std::string> load_problem_plugin(ProblemRegistry& registry, const std::string& path) {
  // RTLD_LOCAL: the plugin's copy of the library does not interpose on ours.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw Error("cannot load problem plugin '" + path + "': " + last_dl_error(),
                "give the path of a library built with fieldguide_add_problem_plugin");
  const auto version =
      reinterpret_cast<VersionFunction>(::dlsym(handle, "fieldguide_problem_plugin_version"));
  const auto add =
      reinterpret_cast<RegisterFunction>(::dlsym(handle, "fieldguide_register_problems"));
  if (!version || !add)
    throw Error("'" + path +
                    "' is not a fieldguide problem plugin (no FIELDGUIDE_PROBLEM_PLUGIN "
                    "entry point)",
                "define the problems with FIELDGUIDE_PROBLEM_PLUGIN(registry) { ... }");
  if (std::string(version()) != FIELDGUIDE_VERSION_STRING)
    throw Error("problem plugin '" + path + "' was built for fieldguide " + version() +
                    ", this is " + FIELDGUIDE_VERSION_STRING,
                "rebuild the plugin against this fieldguide");
  // Registered into a scratch registry first, so a clash adds nothing.
  ProblemRegistry loaded;
  add(loaded);
  for (const RegisteredProblem& e : loaded.entries())
    if (registry.contains(e.id))
      throw Error("problem plugin '" + path + "' registers '" + e.id + "', which is already known",
                  "give the plugin's problem another id, or load it into a registry without it");
  std::vector<std::string> ids;
  for (const RegisteredProblem& e : loaded.entries()) {
    registry.add(e);
    ids.push_back(e.id);
  }
  return ids;  // the handle is kept open on purpose: the problems' code lives there
}

}  // namespace fieldguide::app
