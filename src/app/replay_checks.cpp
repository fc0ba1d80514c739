#include "replay_checks.hpp"

#include "fieldguide/core/error.hpp"
#include "fieldguide/problems/seed_problems.hpp"

namespace fieldguide::app {

const std::vector<ReplayCheck>& replay_checks() {
  static const std::vector<ReplayCheck> checks = {
      {"max-energy-orbit", "J1 = final energy", "J1_published_simulated",
       [](const SimulationResult& r) { return -r.objective; }},
      {"solar-sail", "r(t_f)", "rf_published_simulated",
       [](const SimulationResult& r) { return r.final_state[0]; }},
      {"multiburn-transfer", "delta-V", "J_published_simulated",
       [](const SimulationResult& r) { return r.objective; }},
      // t_f is an input of the bang-bang decision; the residual is the real
      // check (the printed switching times are rounded to 4 digits).
      {"two-link-arm", "Psi1 = x1(t_f)", "psi1_pso",
       [](const SimulationResult& r) { return r.terminal[0]; }},
      {"aotv", "v_s(tau_f)", "vf_pso", [](const SimulationResult& r) { return r.final_state[2]; }},
  };
  return checks;
}

std::vector<std::string> replay_notes() {
  return {
      "two-link-arm: the printed switching times are rounded to 4 digits; the spec's own "
      "re-simulation also gives Psi1 = -0.0042 (problems.md §3.6).",
      "aotv: the seed does not print the swarm's knot vector, so Table 6.3 cannot be "
      "replayed faithfully; uniform breakpoints are used (problems.md §6a)."};
}

ReplayOutcome replay_published(const Problem& problem) {
  const std::optional<ShootingDecision> published = seed::published_decision(problem.id());
  if (!published) throw Error("'" + problem.id() + "' has no published decision vector to replay");
  ReplayOutcome o;
  o.program = decode_decision(problem, published->parameterization, published->decision);
  SimulationOptions opt;
  opt.ode.rtol = 1e-10;
  opt.ode.atol = 1e-12;
  o.flight = simulate(problem, o.program.law, o.program.phase_end, problem.info().initial_state,
                      o.program.parameters, opt);
  return o;
}

}  // namespace fieldguide::app
