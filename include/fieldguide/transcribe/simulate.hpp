// Forward simulation of a problem under a given control law: the explicit
// propagation at the heart of direct shooting, also used to check published
// solutions and to fly feedback laws.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fieldguide/core/problem.hpp"
#include "fieldguide/core/trajectory.hpp"
#include "fieldguide/numerics/ode.hpp"

namespace fieldguide {

/// u = control(phase, t, x) written into u. Open-loop laws ignore x.
using ControlLaw =
    std::function<void(int phase, double t, std::span<const double> x, std::span<double> u)>;

/// Integrator settings and output sampling of simulate().
struct SimulationOptions {
  OdeOptions ode;
  /// Spacing of recorded samples; 0 records every accepted integrator step.
  double output_step = 0.0;
  /// Record the trajectory (off for cost-only evaluations).
  bool record = true;
  /// Start time (default: the problem's initial time); phase_end stays absolute.
  std::optional<double> start_time;
  /// Stop early where this function of (t, x) falls to zero (e.g. a feedback
  /// law's predicted time-to-go); the run then ends there with success.
  std::function<double(double t, std::span<const double> x)> stop_when;
};

/// How the flight ended, the objective, the terminal residuals, path peaks,
/// state-bound excess and the sampled trajectory. Peaks and excess are taken
/// at the samples: every accepted integrator step unless output_step is set.
struct SimulationResult {
  OdeStatus status = OdeStatus::Success;
  std::string message;  ///< empty on success
  double final_time = 0.0;
  std::vector<double> final_state;
  double objective = 0.0;                   ///< Mayer + Lagrange integral (the minimized J)
  double lagrange = 0.0;                    ///< the integral part alone
  std::vector<double> terminal;             ///< Ψ at the end
  std::vector<double> terminal_inequality;  ///< g at the end
  /// At the end of each flown phase but the problem's last: the junction
  /// equalities, then the junction inequalities (kJunction + kJunctionInequality
  /// values per junction, in phase order).
  std::vector<double> junction;
  std::vector<double> path_max;  ///< largest C_i over the recorded samples
  /// Per state, the largest distance past its phase's state_bounds over the
  /// samples (0: within them at every sample, or unbounded).
  std::vector<double> state_bound_excess;
  bool stopped = false;  ///< stop_when ended the run
  OdeStats stats;
  Trajectory trajectory;
  bool ok() const { return status == OdeStatus::Success; }
};

/// Integrates the problem's dynamics from x0 through its phases; phase k
/// ends at phase_end[k] (absolute times, non-decreasing, starting after
/// info().initial_time). Phases of zero length are skipped. Parameters p are
/// the static parameters (empty if the problem has none).
SimulationResult simulate(const Problem& problem, const ControlLaw& control,
                          std::span<const double> phase_end, std::span<const double> x0,
                          std::span<const double> p = {}, const SimulationOptions& options = {});

/// Open-loop law from a sampled control history (linear within a phase,
/// jumps where two samples share a time).
ControlLaw control_from_trajectory(Trajectory controls);

/// The same controls u at every phase, time and state (a held or bang-bang arc).
ControlLaw constant_control(std::vector<double> u);

}  // namespace fieldguide
