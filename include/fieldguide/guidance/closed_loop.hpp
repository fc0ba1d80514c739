// The feedback law in the loop (Ghosh 2013, §4.4 and chapters 5–6): the true dynamics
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
/// (the dissertation's 5.2 test: +5 % position, +10 % velocity at 0.6 t_f).
struct Disturbance {
  double fraction = 0.5;
  std::vector<double> relative;
};

/// What ends a free-final-time flight.
enum class FlightEnd {
  TimeToGo,  ///< the predicted time-to-go reaches zero (the dissertation's rule)
  /// The problem's terminal event is crossed (e.g. the AOTV climbing back
  /// through h0; ProblemInfo::terminal_event). That constraint is then met
  /// by construction, so judge such flights by the others and the cost.
  Manifold,
};

/// The project's guidance target: a flight counts as on target when every
/// |Ψ_i| and every terminal inequality violation max(g_j, 0) is at most this
/// (the Monte Carlo requirement: ≥ 99.9 % of 1000 random starts within it).
/// Also the score a validated law must reach (select_validated_law).
inline constexpr double kGuidanceTarget = 1e-3;

/// How a closed-loop flight ended, judged against its own target.
enum class FlightStatus {
  Reached,            ///< integrated to its end, every residual within the tolerance
  Missed,             ///< integrated to its end, but outside the tolerance
  IntegrationFailed,  ///< the integration stopped early or never reached its end rule
};

struct ClosedLoopOptions {
  std::vector<Disturbance> disturbances;
  /// A flight whose max |Ψ| and max(g, 0) at the end are both at most this
  /// is Reached, else Missed (in the units of the terminal functions, as the
  /// problem writes them). Default: the guidance target, 1e-3.
  double target_tolerance = kGuidanceTarget;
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

/// A flight and its verdict. There is deliberately no ok(): "the integration
/// finished" and "the target was reached" are different answers, and a
/// caller must say which one it means.
struct ClosedLoopResult {
  SimulationResult flight;              ///< recorded trajectory, terminal residual, cost
  double predicted_final_time = 0.0;    ///< t0 + t_go(x0)
  FlightEnd end = FlightEnd::TimeToGo;  ///< the rule that applied
  std::vector<double> disturbance_times;
  FlightStatus status = FlightStatus::IntegrationFailed;
  double miss = 0.0;                   ///< max |Ψ_i| at the end (0 without terminal constraints)
  double inequality_violation = 0.0;   ///< max(g_j, 0) at the end (0 without inequalities)
  double tolerance = kGuidanceTarget;  ///< what status was judged against
  /// The integration finished by its end rule (the old meaning of ok()).
  bool integrated() const { return flight.ok(); }
  /// Integrated and within the tolerance.
  bool reached() const { return status == FlightStatus::Reached; }
};

ClosedLoopResult fly_closed_loop(const Problem& problem, const FeedbackLaw& law,
                                 std::span<const double> x0, const ClosedLoopOptions& options = {});

/// Flies a fixed open-loop control history from x0 (for contrast with the
/// feedback law: the dissertation's "nominal program continued" rows), with the same disturbances.
SimulationResult fly_open_loop(const Problem& problem, const Trajectory& program,
                               std::span<const double> x0, const ClosedLoopOptions& options = {});

/// "t_go", "manifold"; flight_end_from_string throws Error naming the choices.
const char* to_string(FlightEnd end);
/// "reached", "missed", "integration-failed".
const char* to_string(FlightStatus status);
FlightEnd flight_end_from_string(const std::string& text);

}  // namespace fieldguide

namespace fieldguide {

/// How a candidate model flew the held-out extremals.
struct LawValidation {
  Correlation correlation;
  int regression = 0;  ///< trend degree d
  double score;  ///< mean of max|Ψ| + |J_fb − J*|/(1 + |J*|) over the starts; ∞ if any failed
  bool seed_theta = false;  ///< θ fixed at the dissertation's θ̂ (no likelihood search)
};

/// Fits the law with the model chosen in closed loop: a law per candidate
/// (correlation × trend degree) is fitted on the whole field and flown from 5
/// starts of a second maximin design of the box, whose open-loop optima are
/// re-solved once (OpenLoopReference); the candidate with the smallest mean
/// max|Ψ| + |J_fb − J*|/(1 + |J*|) wins. (Holding extremals out instead
/// punishes the holes it makes rather than the law: docs/benchmarks.md.)
///
/// Why the trend degree is a candidate too: the sites of a field lie on a
/// low-dimensional manifold (n_box + 1 dimensions in the n-dimensional input
/// space), so a quadratic trend is poorly determined across it and the law
/// can swing wildly a hair off the manifold — exactly where a closed-loop
/// flight goes (docs/benchmarks.md: the orbit transfer's law flies with d = 0).
///
/// Candidates default to the problem's correlation, Gaussian, exponential,
/// spline and linear; regressions to the problem's degree, then 0 and 1 —
/// tried only when no model of the problem's degree scores ≤ 1e-3 (the
/// guidance target), so the dissertation's choice stands wherever it flies. Only the
/// given degree when options.from_problem is false. With one candidate (or
/// fewer than 5 extremals) no validation runs.
///
/// The result says whether the choice met the target: there is no variant
/// that returns the law alone, because that is how a failed law passes
/// silently.

/// Whether the law chosen in closed loop flew its validation starts well enough.
enum class LawSelectionStatus {
  Met,     ///< the chosen candidate's score is at most the target
  NotMet,  ///< every candidate was flown and none scored at most the target
  /// No flights were made (one candidate, fewer than 5 extremals, or no
  /// validation start could be solved open loop): nothing is known either way.
  NotValidated,
};

/// "met", "not-met", "not-validated".
const char* to_string(LawSelectionStatus status);

/// The chosen law and the evidence for it.
struct LawSelection {
  FeedbackLaw law;  ///< the best-scoring candidate, fitted on the whole field
  LawSelectionStatus status = LawSelectionStatus::NotValidated;
  std::vector<LawValidation> candidates;  ///< every candidate flown, in the order tried
  double target = kGuidanceTarget;        ///< the score a candidate had to reach
  double best_score = kInf;               ///< the chosen candidate's (∞: none flew)
  int validation_starts = 0;              ///< starts each candidate was flown from
  KrigingFitSummary summary;              ///< of the chosen law's fit
  bool met() const { return status == LawSelectionStatus::Met; }
};

LawSelection select_validated_law(const Problem& problem, const ExtremalField& field,
                                  const FeedbackLawOptions& options,
                                  std::vector<Correlation> candidates = {},
                                  std::vector<int> regressions = {});

}  // namespace fieldguide
