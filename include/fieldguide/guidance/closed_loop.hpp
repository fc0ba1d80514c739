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
/// (Ghosh's (2013) 5.2 test: +5 % position, +10 % velocity at 0.6 t_f).
struct Disturbance {
  double fraction = 0.5;
  std::vector<double> relative;
};

/// What ends a free-final-time flight.
enum class FlightEnd {
  TimeToGo,  ///< the predicted time-to-go reaches zero (Ghosh's (2013) rule)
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
/// feedback law: Ghosh's (2013) "nominal program continued" rows), with the same disturbances.
SimulationResult fly_open_loop(const Problem& problem, const Trajectory& program,
                               std::span<const double> x0, const ClosedLoopOptions& options = {});

/// "t_go", "manifold"; flight_end_from_string throws Error naming the choices.
const char* to_string(FlightEnd end);
/// "reached", "missed", "integration-failed".
const char* to_string(FlightStatus status);
FlightEnd flight_end_from_string(const std::string& text);

}  // namespace fieldguide
