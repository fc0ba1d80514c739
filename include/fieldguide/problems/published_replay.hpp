// The dissertation's printed optimal decision vectors flown through our
// dynamics, each against the printed figure it should give (the spec's [V]
// checks). `fieldguide replay` prints these rows and `reproduce replay`
// tabulates them.
#pragma once

#include <string>
#include <vector>

#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace fieldguide::seed {

/// One printed decision flown, and the quantity compared.
struct Replay {
  std::string id;                    ///< the seed problem
  std::string quantity;              ///< what is compared, e.g. "r(t_f)"
  std::string key;                   ///< its published_figure key
  double published = NAN;            ///< the printed figure
  double ours = NAN;                 ///< the same quantity from our flight; NaN when it failed
  double relative_difference = NAN;  ///< |ours − published| / |published|
  /// The penalized fitness (Eq. 2.50) the decision has at the seed's last
  /// swarm iteration: what the swarm compared it with; NaN without a swarm.
  double fitness_last_iteration = NAN;
  fieldguide::OpenLoopProgram program;  ///< the decoded decision
  fieldguide::SimulationResult flight;  ///< flown at rtol 1e-10, atol 1e-12
};

/// The seed problems with a printed decision and a figure to check it
/// against, in the dissertation's order.
std::vector<std::string> replayable_problems();

/// Decodes seed problem `id`'s printed decision and flies it. Throws
/// fieldguide::Error when `id` is not among replayable_problems(). A failed
/// flight is returned, not thrown: `flight.message` says why, `ours` is NaN.
Replay replay_published(const std::string& id);

/// Why some replays cannot match exactly (rounded or missing printed data).
std::vector<std::string> replay_notes();

/// The table's column headings, one line ending in '\n'.
std::string replay_report_header();

/// The replay as the table shows it, one line ending in '\n'; a failed
/// flight adds a line with its message.
std::string brief_report(const Replay& replay);

}  // namespace fieldguide::seed
