// The brachistochrone as a problem plugin: `fieldguide.load_problems(
// "libbrachistochrone_problems.so")` in Python, then every fieldguide call
// works on it (docs/python.md).
#include "brachistochrone.hpp"
#include "fieldguide/app/problem_plugin.hpp"

FIELDGUIDE_PROBLEM_PLUGIN(registry) {
  registry.add({.id = "brachistochrone",
                .make = [](const auto&) { return fieldguide::Problem{Brachistochrone{}}; },
                .field = brachistochrone_field(),
                .law = brachistochrone_law(),
                .swarm = brachistochrone_swarm()});
}
