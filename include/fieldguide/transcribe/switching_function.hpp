// The switching function of a control: ∂H/∂u, H = L + λᵀf. Where a control
// enters H linearly (bang-bang, minimum time), the minimum principle puts it
// at its lower bound where this is positive and at its upper bound where it
// is negative; the function itself is continuous along an extremal even
// where the control jumps, which is why a feedback law can interpolate it
// (guidance/feedback_law.hpp) when it cannot interpolate the control.
#pragma once

#include <span>

#include "fieldguide/core/problem.hpp"

namespace fieldguide {

/// ∂H/∂u_k for every control k at one point of phase `phase`, with the
/// costates λ in the convention of collocation's estimates and indirect
/// shooting (u* minimizes H; a game's evader, control_player 1, maximizes
/// it, so its sign reads the other way round). Exact (forward-mode dual numbers through the user's
/// dynamics and Lagrange term). Throws Error for arguments of the wrong sizes.
void switching_function(const Problem& problem, int phase, double t, std::span<const double> x,
                        std::span<const double> u, std::span<const double> lambda,
                        std::span<const double> parameters, std::span<double> out);

}  // namespace fieldguide
