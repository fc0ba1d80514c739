// The re-flight check of a collocation solution: its controls flown through
// the true dynamics by an adaptive integrator, compared with its states over
// the whole horizon and with its cost. A coarse mesh can satisfy its own
// discretized equations while the continuous system does something else;
// this is where that shows.
#include <algorithm>
#include <cmath>

#include "fieldguide/transcribe/gauss_collocation.hpp"

namespace fieldguide {
namespace {

struct Reflight {
  double state_error = kInf;      // max over samples and states, relative to 1 + |x|
  double objective = 0.0;         // re-flown J
  double objective_error = kInf;  // relative to 1 + |J_nlp|
  double worst() const { return std::max(state_error, objective_error); }
};

Reflight fly(const Problem& problem, const CollocationSolution& sol, const ControlLaw& law) {
  const ProblemInfo& info = problem.info();
  Reflight out;
  // An unconverged NLP may leave phases of negative length: no re-flight.
  if (sol.phase_end.empty() || !std::is_sorted(sol.phase_end.begin(), sol.phase_end.end()) ||
      sol.phase_end.front() < info.initial_time || sol.trajectory.empty())
    return out;
  SimulationOptions so;
  so.ode = {1e-10, 1e-12};
  // Dense output at 2000 points is exact (DOPRI5's interpolant), so the
  // comparison does not depend on the integrator's step sizes.
  so.output_step = std::max(1e-12, (sol.phase_end.back() - info.initial_time) / 2000.0);
  const auto x0 = sol.trajectory.state(0);
  const SimulationResult r = simulate(problem, law, sol.phase_end, x0, sol.parameters, so);
  if (!r.ok()) return out;
  out.state_error = 0.0;
  auto compare = [&](std::span<const double> flown, const std::vector<double>& nlp) {
    for (std::size_t i = 0; i < nlp.size(); ++i)
      out.state_error =
          std::max(out.state_error, std::abs(flown[i] - nlp[i]) / (1.0 + std::abs(nlp[i])));
  };
  for (std::size_t i = 0; i < r.trajectory.size(); ++i)
    compare(r.trajectory.state(i),
            sol.polynomial.state_at(r.trajectory.phase(i), r.trajectory.time(i)));
  const auto xf = sol.trajectory.state(sol.trajectory.size() - 1);
  compare(r.final_state, std::vector<double>(xf.begin(), xf.end()));
  if (!std::isfinite(out.state_error)) out.state_error = kInf;
  // The added endpoint costs are functions of the end state compared above;
  // the re-flight recomputes the problem's own J.
  const double nlp_objective = sol.objective - sol.added_cost;
  out.objective = r.objective;
  out.objective_error = std::abs(r.objective - nlp_objective) / (1.0 + std::abs(nlp_objective));
  if (!std::isfinite(out.objective_error)) out.objective_error = kInf;
  return out;
}

}  // namespace

void verify_by_reflight(const Problem& problem, CollocationSolution& sol, double tolerance) {
  ControlLaw law = sol.polynomial.control_law();
  Reflight best = fly(problem, sol, law);
  if (!(best.worst() <= tolerance)) {
    // Discontinuous (bang-bang) controls ring in a polynomial that spans a
    // switch: also try the piecewise-linear interpolant of the samples.
    ControlLaw linear = control_from_trajectory(sol.trajectory);
    const Reflight other = fly(problem, sol, linear);
    if (other.worst() < best.worst()) best = other, law = linear;
  }
  sol.verification_error = best.state_error;
  sol.verified_objective = best.objective;
  sol.objective_error = best.objective_error;
  sol.verification_tolerance = tolerance;
  sol.verified = best.worst() <= tolerance;
  sol.control_law = law;
}

}  // namespace fieldguide
