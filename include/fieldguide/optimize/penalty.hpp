// Dynamic multi-stage exterior penalty (Parsopoulos & Vrahatis form, Eqs.
// 2.50–2.51): F(r) = J(r) + h(j) Σ θ(q_i) q_i^γ(q_i), q_i = max(0, g_i(r)),
// h(j) = √j at swarm iteration j ≥ 1. Equalities g = 0 enter as the pair
// g ≤ 0, −g ≤ 0, i.e. with violation |g|.
#pragma once

#include <array>
#include <span>

namespace fieldguide {

/// Settings of the multi-stage exterior penalty (Eqs. 2.50–2.51); h(j) = √j
/// and the γ powers are fixed as the spec states.
struct PenaltyOptions {
  /// θ stages υ1 < υ2 < υ3 < υ4 for q < 0.001, q ≤ 0.1, q ≤ 1, q > 1.
  std::array<double, 4> stages = {10.0, 20.0, 100.0, 300.0};
  /// Validates strict increase; throws fieldguide::Error otherwise.
  void validate() const;
};

/// The penalty term for violations q_i ≥ 0 at iteration j (1-based).
double multistage_penalty(std::span<const double> violations, int iteration,
                          const PenaltyOptions& options = {});

/// Violations of inequalities g ≤ 0 (max(0, g)) and equalities h = 0 (|h|),
/// concatenated; a NaN passes through, so multistage_penalty counts it as violated.
void constraint_violations(std::span<const double> inequalities, std::span<const double> equalities,
                           std::span<double> out);

}  // namespace fieldguide
