// What a collocation solution itself says about its accuracy: a relative
// error estimate per mesh segment, and where its controls jump.
#pragma once

#include <span>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/transcribe/collocation_polynomial.hpp"
#include "fieldguide/transcribe/transcription_terms.hpp"

namespace fieldguide {

/// Relative error estimate of each segment (Patterson, Hager and Rao 2015,
/// §3). At M = N + 1 Legendre–Gauss points σ_l of a segment with N nodes, and
/// at its end, the state polynomial X(σ_l) is compared with
///   X̂(σ_l) = X(−1) + (t1 − t0)/2 ∫_{−1}^{σ_l} f(X, U) dτ,
/// the integral taken exactly for the degree-(M − 1) interpolant of f at the
/// σ_l; the end compares with the quadrature state X_F. The error of state i
/// is divided by 1 + max |X_i| over the segment's points, and the segment's
/// estimate is the largest over states and points, and over the path
/// constraints' violations max(0, C) at the σ_l (collocation enforces C ≤ 0
/// at the nodes only), and likewise the added node constraints' distances
/// from their bounds. Cost: M dynamics and path evaluations and O(M³)
/// arithmetic per segment.
std::vector<double> estimate_segment_errors(const Problem& problem,
                                            const CollocationPolynomial& solution,
                                            std::span<const double> parameters,
                                            const TranscriptionAdditions& additions = {});

/// A jump of a control found in a solution: its estimated time, and the
/// LG nodes on either side of it (it lies between them) with the segments
/// they belong to. A jump whose nodes lie in consecutive segments sits on the
/// break between them: the mesh resolves it.
struct ControlJump {
  double time = 0.0;
  double earliest = 0.0, latest = 0.0;
  int segment_before = 0, segment_after = 0;
  bool on_break() const { return segment_after == segment_before + 1; }
};

/// The jumps of the bounded controls of a solution (one list per phase, by
/// time): between LG nodes at opposite bounds (a bang-bang switch, possibly
/// smeared over up to three interior nodes; located where the node values
/// cross the middle of the bounds), or between a run of at least two nodes at
/// a bound and a run of at least four nodes away from it (the entry to or
/// exit from a constrained arc; located half-way between the runs). A control
/// counts as at a bound within 1e-3 of its range.
std::vector<std::vector<ControlJump>> locate_control_jumps(const CollocationPolynomial& solution);

}  // namespace fieldguide
