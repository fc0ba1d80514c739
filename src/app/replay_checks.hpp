// Internal: the seed's printed decision vectors flown through our dynamics
// and the seed figure each flight is compared with (the spec's [V] checks);
// shared by `replay` and `reproduce`.
#pragma once

#include <string>
#include <vector>

#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace fieldguide::app {

struct ReplayCheck {
  const char* id;
  const char* what;
  const char* reference;  ///< seed::published_figure key
  double (*ours)(const SimulationResult&);
};

/// One check per problem with a printed decision vector.
const std::vector<ReplayCheck>& replay_checks();

/// Why some replays cannot match exactly (rounded or missing printed data).
std::vector<std::string> replay_notes();

struct ReplayOutcome {
  OpenLoopProgram program;
  SimulationResult flight;
};

/// Decodes the problem's printed decision (seed::published_decision) and
/// flies it at rtol 1e-10, atol 1e-12. Throws Error when it has none.
ReplayOutcome replay_published(const Problem& problem);

}  // namespace fieldguide::app
