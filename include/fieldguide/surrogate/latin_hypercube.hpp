// Latin hypercube designs (docs/methods.md §5, Eqs. 4.49–4.53): n points in d
// dimensions, one point in each of the n equal strata of every dimension.
// Maximin selection keeps the design whose smallest pairwise distance is
// largest, either as Ghosh (2013) does (best of P random designs) or by an
// exchange search that swaps coordinates between points (better for large n).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "fieldguide/core/interval.hpp"

namespace fieldguide {

/// Row-major n × d design in the unit cube.
struct Design {
  int points = 0, dims = 0;
  std::vector<double> x;
  double at(int i, int k) const { return x[i * dims + k]; }
  double& at(int i, int k) { return x[i * dims + k]; }
};

/// Where a point sits inside its stratum [A]: at random (Eq. 4.50) or at the centre.
enum class StratumPosition { Random, Centre };

/// A design of `points` samples in [0, 1]^dims: the best maximin design of
/// `candidates` random ones from `seed`, then optional exchange sweeps.
struct LhsOptions {
  int points = 10;
  int dims = 2;
  std::uint64_t seed = 1;
  StratumPosition position = StratumPosition::Random;
  int candidates = 100;     ///< P random designs for best-of-P maximin (Eq. 4.53)
  int exchange_sweeps = 0;  ///< > 0: improve the best-of-P design by coordinate exchanges
  void validate() const;    ///< throws Error naming the bad option
};

/// One random Latin hypercube.
Design latin_hypercube(const LhsOptions& options);
/// Best of `candidates` random designs by the maximin criterion, then
/// optionally improved by `exchange_sweeps` sweeps of pairwise coordinate
/// swaps that keep the Latin property and never lower the minimum distance.
Design maximin_latin_hypercube(const LhsOptions& options);

/// Smallest Euclidean distance between two points of the design.
double min_distance(const Design& design);

/// Maps a unit-cube design onto a box (one interval per dimension), row-major.
std::vector<double> scale_to_box(const Design& design, std::span<const Interval> box);

}  // namespace fieldguide
