// A closed-loop flight a source publishes about a problem's feedback law:
// where it started, any state jump on the way, and what the law and the
// open-loop program achieved. Kept beside the problem with its other
// published figures (published_figure.hpp), so a report or a test compares
// against the printed values from one place.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fieldguide/guidance/closed_loop.hpp"

namespace fieldguide {

struct PublishedFlight {
  std::string where;                  ///< e.g. "Table 5.1"
  std::string label;                  ///< the start as the source prints it
  std::vector<double> initial_state;  ///< every state, in the problem's units
  /// Jumps on the way (a disturbance test); empty: an undisturbed flight.
  std::vector<Disturbance> disturbances;
  /// Printed |Ψ_i| at the end of the feedback flight, in the problem's units
  /// (converted where the source prints other units: the problem says how).
  std::vector<double> terminal_miss;
  /// Printed |J_fb − J*| in the problem's reported units; NaN: not printed.
  double cost_gap = NAN;
  /// Printed path peak of the feedback flight (e.g. a heat rate); NaN: none.
  double path_peak = NAN;
  /// The open-loop program flown over the same start (and jumps): printed
  /// |Ψ_i| and path peak; empty / NaN: not printed.
  std::vector<double> program_miss;
  double program_peak = NAN;
};

/// An undisturbed flight with its printed misses and cost gap.
inline PublishedFlight published_flight(std::string where, std::string label,
                                        std::vector<double> initial_state,
                                        std::vector<double> terminal_miss, double cost_gap) {
  PublishedFlight f;
  f.where = std::move(where);
  f.label = std::move(label);
  f.initial_state = std::move(initial_state);
  f.terminal_miss = std::move(terminal_miss);
  f.cost_gap = cost_gap;
  return f;
}

}  // namespace fieldguide
