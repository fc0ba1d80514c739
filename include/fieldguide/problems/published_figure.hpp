// A figure a problem's source publishes about it: its optimum, a table's
// value. Kept beside the problem (the seed's *_figures(), the classic
// problems' *_optimum()), not in its ProblemInfo: what a problem is does not
// depend on what was printed about it, and tests and reports read the
// figures from there.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fieldguide {

struct PublishedFigure {
  std::string key;    ///< e.g. "J_pso"
  double value = 0;   ///< as printed
  std::string where;  ///< e.g. "Table 3.2"
};

/// The figure of `key` among `figures`, or nullopt.
inline std::optional<PublishedFigure> find_figure(const std::vector<PublishedFigure>& figures,
                                                  const std::string& key) {
  for (const PublishedFigure& f : figures)
    if (f.key == key) return f;
  return std::nullopt;
}

}  // namespace fieldguide
