// Control structures the swarm searches over and their categorical genes
// (docs/methods.md §2): the interval rules that map a continuous coordinate to
// a spline degree, a burn count, a bang-bang start level or a switch count,
// and the decoding of a decision vector [α | m | s] into an open-loop law.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/numerics/bspline.hpp"
#include "fieldguide/transcribe/shooting_parameterization.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide {

/// Eq. (2.44): [−2, −1) → 1, [−1, 0) → 2, [0, 1] → 3 (the last interval closed,
/// since the swarm clamps particles onto the bound); values outside clamp.
int spline_degree_from_gene(double m);
/// Eq. (3.30): [−1, 0) → 2 burns, [0, 1] → 3 burns.
int burn_count_from_gene(double nb);
/// Eq. (3.45): [−1, 0) → −1, [0, 1] → +1.
int bang_start_from_gene(double s);
/// Eq. (3.46): [−1, 0) → 1, [0, 1) → 2, [1, 2] → 3 switches.
int switch_count_from_gene(double ns);

/// The B-spline basis of a given degree with P coefficients for a problem:
/// Ghosh's (2013) printed knot vector for that degree if it has one, otherwise
/// equally spaced breakpoints (L = P − p) on [0, 1].
BSplineBasis spline_basis_for(const ShootingParameterization& shooting, int degree);

/// The structure a decision vector selects, as data (for reports and for
/// handing a swarm solution to collocation).
struct ControlStructure {
  ControlKind kind = ControlKind::None;
  /// Spline degree per control (BSpline) or per flown burn (BurnCoast).
  std::vector<int> degrees;
  int burns = 0;                                  ///< BurnCoast: 2 or 3
  std::vector<int> start_levels;                  ///< BangBang: ±1 per control
  std::vector<std::vector<double>> switch_times;  ///< BangBang: sorted, per control
};

/// An open-loop control program: law, phase end times, and the structure.
struct OpenLoopProgram {
  ControlLaw law;
  std::vector<double> phase_end;
  std::string structure;  ///< in words, e.g. "3 burns; burn 1 linear, burn 2 cubic, burn 3 linear"
  ControlStructure chosen;
  std::vector<double> parameters;  ///< the static parameters chosen (empty without)
};

/// How many time genes a B-spline or bang-bang decision has: one phase has
/// one (its final time) when its duration is free; several phases have one
/// duration per phase whose duration is not fixed.
int time_gene_count(const Problem& problem);
/// The end time of every phase from the time genes (a negative duration
/// flies as zero). Throws Error when the count is not time_gene_count.
std::vector<double> phase_ends_from_genes(const Problem& problem, std::span<const double> genes);

/// Decodes a decision vector in the parameterization's ControlKind (BSpline,
/// BurnCoast, BangBang) with the layout documented in docs/cli.md: B-spline coefficients
/// per phase, then the categorical genes, the time genes, and last the static
/// parameters. Throws Error on a length mismatch or a problem without a
/// control parameterization.
OpenLoopProgram decode_decision(const Problem& problem, const ShootingParameterization& shooting,
                                const std::vector<double>& decision);

/// Name of a spline degree: "linear", "quadratic", "cubic", or "degree p".
std::string degree_name(int p);

}  // namespace fieldguide
