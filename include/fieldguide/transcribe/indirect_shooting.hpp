// Indirect shooting: the two-point boundary-value problem of the minimum
// principle, solved by shooting on the unknown initial costates, terminal
// multipliers ν and (when free) the final time.
//
// Several phases are shot phase after phase, with the states continuous and
// a new shooting node at every junction. A junction's equalities
// c_j(t_j, x(t_j)) = 0 (Problem::junction) make the costates jump,
// λ(t_j⁺) = λ(t_j⁻) − ∂c_j/∂xᵀ ν_j, and every free phase end t_j gives the
// condition ∂J/∂t_j = 0, where moving t_j moves every later end up to the
// next free one, and each end contributes H(t_j⁻) − H(t_j⁺) + ν_jᵀ∂c_j/∂t
// (at t_f: H(t_f) + ∂Φ/∂t_f + νᵀ∂Ψ/∂t_f) — Bryson & Ho §3.5.
//
// The user writes only what a direct method needs plus u*(t, x, λ)
// (Problem::optimal_control). The costate equations λ' = −∂H/∂x with
// H = L + λᵀf, the transversality conditions λ(t_f) = ∂Φ/∂x + νᵀ∂Ψ/∂x and,
// for a free final time, H(t_f) + ∂Φ/∂t_f + νᵀ∂Ψ/∂t_f = 0 are derived here by
// forward-mode dual numbers from the same templated functions — no
// hand-written costate equations to get wrong (Bryson & Ho, ch. 2 and 9).
//
// Games use the same conditions: each player's optimal_control minimizes or
// maximizes the common Hamiltonian, and the value is the Mayer cost
// (Isaacs; the saddle-point conditions of Ghosh 2013, §5.6).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/numerics/ode.hpp"
#include "fieldguide/numerics/root_finding.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_guess.hpp"

namespace fieldguide {

/// Indirect shooting settings: unknowns' start, multiple-shooting segments,
/// root-finder options and output sampling.
struct IndirectOptions {
  std::vector<double> initial_state;  ///< default: the problem's nominal x0
  /// Tight tolerances: the shooting Jacobian is taken by central differences
  /// and must not be swamped by integration error.
  OdeOptions ode{1e-12, 1e-12};
  RootOptions root;
  /// Shooting segments per phase (1 = simple shooting of each phase). More
  /// segments tame sensitive problems: the unknowns then include states and
  /// costates at the interior nodes, with continuity conditions.
  int segments = 1;
  int output_points = 0;  ///< equally spaced samples in the solution trajectory (0: 201)
  void validate(const Problem& problem) const;  ///< throws Error naming the option
};

/// The shooting result: the unknowns (λ0, t_f, ...), the root summary and
/// the state–costate trajectory.
struct IndirectSolution {
  RootSummary root;  ///< status, residual norm, iterations, evaluations, all unknowns
  int unknowns = 0;
  std::vector<double> costate;      ///< λ(t0)
  std::vector<double> multipliers;  ///< ν
  double final_time = 0.0;
  std::vector<double> phase_end;             ///< each phase's end time (the last is t_f)
  std::vector<double> junction_multipliers;  ///< ν_j of each junction's equalities, in order
  /// How far the phase durations fall outside their bounds (0: within).
  /// Shooting treats a free duration as unconstrained, so an extremal that
  /// needs one at its bound is not the problem's answer.
  double duration_violation = 0.0;
  double objective = 0.0;                 ///< Mayer + Lagrange cost of the extremal
  std::vector<double> terminal_residual;  ///< Ψ at t_f
  /// max |H(t) − H(start of its phase)| along the extremal for an autonomous
  /// problem (H is constant along each phase there: a check independent of
  /// the boundary conditions); −1 otherwise.
  double hamiltonian_drift = -1.0;
  Trajectory trajectory;  ///< states, controls u*, costates
  double wall_seconds = 0.0;
  /// What the status was judged against: max |F| ≤ tolerance (the root
  /// finder's), over `segments` shooting segments per phase.
  double tolerance = 0.0;
  int segments = 1;
  /// The extremal was flown to t_f from the root (false: its integration
  /// failed there, and the trajectory, Ψ and objective are not the answer's).
  bool flown = true;
  /// How far the extremal breaks a state or control bound or a path
  /// constraint beyond max(1e-8, the root tolerance) (0: it keeps them all),
  /// checked at every output sample and at the middle and end of every
  /// integrator step, and which one, in which phase, when. Shooting does not
  /// enforce them: an extremal that keeps them (inactive constraints, a u*
  /// that saturates itself) is the problem's answer, one that breaks them is not.
  double constraint_violation = 0.0;
  std::string violated_constraint;
  /// Converged, flown, every phase duration within its bounds, and every
  /// state and control bound and path constraint kept.
  bool ok() const {
    return root.ok() && flown && duration_violation <= 0.0 && constraint_violation <= 0.0;
  }
  /// Why ok() is false, in words with what to try (empty when ok).
  std::string failure() const;
  /// The converged unknowns as a start for a neighbouring problem (continuation).
  IndirectGuess as_guess() const;
};

/// Solves the TPBVP of `problem` from `guess`. Throws Error when the problem
/// cannot be treated (no optimal_control, static parameters, terminal or
/// junction inequalities) or the options are bad; a numerical failure is
/// reported in root.status, an extremal that breaks a state bound or path
/// constraint (which shooting does not enforce) in constraint_violation.
IndirectSolution solve_indirect(const Problem& problem, const IndirectGuess& guess,
                                const IndirectOptions& options = {});

/// Shooting unknowns from a trajectory with costates (a collocation
/// solution): λ(t0), t_f and ν from the least-squares fit of the
/// transversality condition to λ(t_f); with several phases also the phase
/// ends and each junction's ν_j, fitted to the costates' jump there.
IndirectGuess indirect_guess_from(const Problem& problem, const Trajectory& solution);

/// The usual start: `stated` when the caller has one, otherwise the
/// costates of a collocation solve (from collocation_guess), whose
/// trajectory also seeds multiple shooting. A game's costates collocation
/// cannot supply: without `stated` they come from the max–min swarm's
/// checked saddle point (solve_game_by_swarm with its defaults and
/// collocation's stop request; seconds of work), and Error is thrown,
/// saying why, when it has none.
IndirectGuess starting_guess(const Problem& problem, const std::optional<IndirectGuess>& stated,
                             const CollocationOptions& collocation = {},
                             const std::optional<Trajectory>& collocation_guess = std::nullopt);

/// The Hamiltonian H = L + λᵀf of `phase` at one point, with u = u*(t, x, λ).
double hamiltonian(const Problem& problem, double t, std::span<const double> x,
                   std::span<const double> lambda, int phase = 0);
/// λ' = −∂H/∂x of `phase` at one point, with u = u*(t, x, λ) (what the
/// shooting integrates).
std::vector<double> costate_derivative(const Problem& problem, double t, std::span<const double> x,
                                       std::span<const double> lambda, int phase = 0);

}  // namespace fieldguide
