// The feedback law in the loop (seed §4.4, chapters 5–6): the true dynamics
// integrated with u = law(t, x), from any initial state, with optional state
// jumps mid-flight; the flight ends when the predicted time-to-go reaches
// zero (free final time) or at the fixed final time.
#pragma once

#include <vector>

#include "fieldguide/guidance/feedback_law.hpp"
#include "fieldguide/transcribe/simulate.hpp"

namespace fieldguide {

/// A state jump at a fraction of the nominal flight time: x_i += relative_i · x_i
/// (the seed's 5.2 test: +5 % position, +10 % velocity at 0.6 t_f).
struct Disturbance {
  double fraction = 0.5;
  std::vector<double> relative;
};

struct ClosedLoopOptions {
  std::vector<Disturbance> disturbances;
  /// 0: the law is evaluated continuously; > 0: zero-order hold: the control
  /// is computed at multiples of this period and held in between.
  double hold_period = 0.0;
  /// The law is smooth only to its kriging conditioning, so very tight
  /// tolerances buy nothing but steps.
  OdeOptions ode = {1e-7, 1e-9};
  /// Give up after this multiple of the first predicted flight time.
  double max_time_factor = 2.0;
};

struct ClosedLoopResult {
  SimulationResult flight;            ///< recorded trajectory, terminal residual, cost
  double predicted_final_time = 0.0;  ///< t0 + t_go(x0)
  std::vector<double> disturbance_times;
  bool ok() const { return flight.ok(); }
};

ClosedLoopResult fly_closed_loop(const Problem& problem, const FeedbackLaw& law,
                                 std::span<const double> x0, const ClosedLoopOptions& options = {});

/// Flies a fixed open-loop control history from x0 (for contrast with the
/// feedback law: the seed's "nominal program continued" rows), with the same disturbances.
SimulationResult fly_open_loop(const Problem& problem, const Trajectory& program,
                               std::span<const double> x0, const ClosedLoopOptions& options = {});

}  // namespace fieldguide

namespace fieldguide {

/// How a candidate correlation flew the held-out extremals.
struct LawValidation {
  Correlation correlation;
  double score;  ///< mean of max|Ψ| + |J_fb − J*|/(1 + |J*|) over held-out starts; ∞ if any failed
};

/// Fits the law with the correlation chosen in closed loop: every fifth
/// extremal is held out, a law per candidate is fitted on the rest and flown
/// from the held-out initial states, and the best candidate is refitted on the
/// whole field. Candidates default to the problem's correlation, Gaussian and
/// exponential; with one candidate (or fewer than 5 extremals) no validation runs.
FeedbackLaw fit_validated_law(const Problem& problem, const ExtremalField& field,
                              const FeedbackLawOptions& options,
                              std::vector<Correlation> candidates = {},
                              KrigingFitSummary* summary = nullptr,
                              std::vector<LawValidation>* validation = nullptr);

}  // namespace fieldguide
