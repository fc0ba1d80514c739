// The feedback law in the loop (seed §4.4, chapters 5–6): the true dynamics
// integrated with u = law(t, x), from any initial state, with optional state
// jumps mid-flight; the flight ends when the predicted time-to-go reaches
// zero or the terminal manifold is crossed (free final time), or at the
// fixed final time.
#pragma once

#include <optional>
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

/// What ends a free-final-time flight.
enum class FlightEnd {
  TimeToGo,  ///< the predicted time-to-go reaches zero (the seed's rule)
  /// The problem's terminal event is crossed (e.g. the AOTV climbing back
  /// through h0; ProblemInfo::terminal_event). That constraint is then met
  /// by construction, so judge such flights by the others and the cost.
  Manifold,
};

struct ClosedLoopOptions {
  std::vector<Disturbance> disturbances;
  /// Empty: the problem's choice (Manifold when its terminal_event
  /// ends_flight, else TimeToGo).
  std::optional<FlightEnd> end;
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
  SimulationResult flight;              ///< recorded trajectory, terminal residual, cost
  double predicted_final_time = 0.0;    ///< t0 + t_go(x0)
  FlightEnd end = FlightEnd::TimeToGo;  ///< the rule that applied
  std::vector<double> disturbance_times;
  bool ok() const { return flight.ok(); }
};

ClosedLoopResult fly_closed_loop(const Problem& problem, const FeedbackLaw& law,
                                 std::span<const double> x0, const ClosedLoopOptions& options = {});

/// Flies a fixed open-loop control history from x0 (for contrast with the
/// feedback law: the seed's "nominal program continued" rows), with the same disturbances.
SimulationResult fly_open_loop(const Problem& problem, const Trajectory& program,
                               std::span<const double> x0, const ClosedLoopOptions& options = {});

/// "t_go", "manifold"; flight_end_from_string throws Error naming the choices.
const char* to_string(FlightEnd end);
FlightEnd flight_end_from_string(const std::string& text);

}  // namespace fieldguide

namespace fieldguide {

/// How a candidate model flew the held-out extremals.
struct LawValidation {
  Correlation correlation;
  int regression = 0;  ///< trend degree d
  double score;  ///< mean of max|Ψ| + |J_fb − J*|/(1 + |J*|) over the starts; ∞ if any failed
  bool seed_theta = false;  ///< θ fixed at the seed's θ̂ (no likelihood search)
};

/// Fits the law with the model chosen in closed loop: a law per candidate
/// (correlation × trend degree) is fitted on the whole field and flown from 5
/// starts of a second maximin design of the box, whose open-loop optima are
/// re-solved once (OpenLoopReference); the candidate with the smallest mean
/// max|Ψ| + |J_fb − J*|/(1 + |J*|) wins. (Holding extremals out instead
/// punishes the holes it makes: §5.2's Gaussian law fails there yet flies the
/// full field's Table 5.1 to 7e-4.)
///
/// Why the trend degree is a candidate too: the sites of a field lie on a
/// low-dimensional manifold (n_box + 1 dimensions in the n-dimensional input
/// space), so a quadratic trend is poorly determined across it and the law
/// can swing wildly a hair off the manifold — exactly where a closed-loop
/// flight goes (§5.3 flies with d = 0 and the spline, not the seed's d = 2).
///
/// Candidates default to the problem's correlation, Gaussian, exponential,
/// spline and linear; regressions to the problem's degree, then 0 and 1 —
/// tried only when no model of the problem's degree scores ≤ 1e-3 (the
/// guidance target), so the seed's choice stands wherever it flies. Only the
/// given degree when options.from_problem is false. With one candidate (or
/// fewer than 5 extremals) no validation runs.
FeedbackLaw fit_validated_law(const Problem& problem, const ExtremalField& field,
                              const FeedbackLawOptions& options,
                              std::vector<Correlation> candidates = {},
                              KrigingFitSummary* summary = nullptr,
                              std::vector<LawValidation>* validation = nullptr,
                              std::vector<int> regressions = {});

}  // namespace fieldguide
