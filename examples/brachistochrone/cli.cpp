// Every fieldguide command for the brachistochrone: this program is the
// fieldguide tool with one problem registered (docs/tutorial.md, section 8),
// e.g. `brachistochrone_cli solve brachistochrone --method pso+gpm`.
#include "fieldguide/app/cli.hpp"

#include "brachistochrone.hpp"

int main(int argc, char** argv) {
  fieldguide::app::ProblemRegistry problems;
  // With its law recipe, which fit-law and guide then use.
  problems.add({.id = "brachistochrone",
                .make = [](const auto&) { return fieldguide::Problem{Brachistochrone{}}; },
                .field = brachistochrone_field(),
                .law = brachistochrone_law(),
                .swarm = brachistochrone_swarm()});
  return fieldguide::app::run_cli(argc, argv, problems);
}
