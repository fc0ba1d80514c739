// The printed decisions' replays: which figure each is checked against, and
// why some cannot match exactly.
#include "fieldguide/problems/published_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fieldguide/core/error.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/shooting.hpp"

namespace fieldguide::seed {
namespace {

struct Check {
  const char* id;
  const char* quantity;
  const char* key;  ///< published_figure key
  double (*ours)(const fieldguide::SimulationResult&);
};

const std::vector<Check>& checks() {
  static const std::vector<Check> all = {
      {"max-energy-orbit", "J1 = final energy", "J1_published_simulated",
       [](const fieldguide::SimulationResult& r) { return -r.objective; }},
      {"solar-sail", "r(t_f)", "rf_published_simulated",
       [](const fieldguide::SimulationResult& r) { return r.final_state[0]; }},
      {"multiburn-transfer", "delta-V", "J_published_simulated",
       [](const fieldguide::SimulationResult& r) { return r.objective; }},
      // t_f is an input of the bang-bang decision; the residual is the real
      // check (the printed switching times are rounded to 4 digits).
      {"two-link-arm", "Psi1 = x1(t_f)", "psi1_pso",
       [](const fieldguide::SimulationResult& r) { return r.terminal[0]; }},
      {"aotv", "v_s(tau_f)", "vf_pso",
       [](const fieldguide::SimulationResult& r) { return r.final_state[2]; }},
  };
  return all;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

std::vector<std::string> replayable_problems() {
  std::vector<std::string> ids;
  for (const Check& c : checks()) ids.emplace_back(c.id);
  return ids;
}

Replay replay_published(const std::string& id) {
  const auto check =
      std::find_if(checks().begin(), checks().end(), [&](const Check& c) { return id == c.id; });
  const std::optional<fieldguide::ShootingDecision> decision = published_decision(id);
  if (check == checks().end() || !decision) {
    std::string known;
    for (const Check& c : checks()) known.append(known.empty() ? "" : ", ").append(c.id);
    throw fieldguide::Error("'" + id + "' has no printed decision vector to replay",
                            "replayable: " + known);
  }
  const fieldguide::Problem problem = make_seed_problem(id);
  Replay r;
  r.id = id;
  r.quantity = check->quantity;
  r.key = check->key;
  r.program = fieldguide::decode_decision(problem, decision->parameterization, decision->decision);
  fieldguide::SimulationOptions opt;
  opt.ode.rtol = 1e-10;
  opt.ode.atol = 1e-12;
  r.flight = fieldguide::simulate(problem, r.program.law, r.program.phase_end,
                                  problem.info().initial_state, r.program.parameters, opt);
  if (const auto figure = published_figure(id, r.key)) r.published = figure->value;
  if (r.flight.ok()) r.ours = check->ours(r.flight);
  r.relative_difference = std::abs(r.ours - r.published) / std::abs(r.published);
  if (const std::optional<fieldguide::SwarmSolveOptions> swarm = swarm_options(id))
    r.fitness_last_iteration = fieldguide::shooting_fitness(
        problem, decision->decision, swarm->swarm.iterations, swarm->shooting);
  return r;
}

std::vector<std::string> replay_notes() {
  return {
      "two-link-arm: the printed switching times are rounded to 4 digits; the spec's own "
      "re-simulation also gives Psi1 = -0.0042 (problems.md §3.6).",
      "aotv: the seed does not print the swarm's knot vector, so Table 6.3 cannot be "
      "replayed faithfully; uniform breakpoints are used (problems.md §6a)."};
}

std::string replay_report_header() {
  char line[160];
  std::snprintf(line, sizeof line, "%-20s %-12s %14s %14s %10s %10s %12s  %s\n", "problem",
                "quantity", "seed", "ours", "rel.diff", "max|Psi|", "F(n_iter)", "structure");
  return line;
}

std::string brief_report(const Replay& r) {
  char line[512];
  std::snprintf(line, sizeof line, "%-20s %-12s %14.6g %14.6g %10.2e %10.2e %12.6g  %s\n",
                r.id.c_str(), r.quantity.c_str(), r.published, r.ours, r.relative_difference,
                max_abs(r.flight.terminal), r.fitness_last_iteration, r.program.structure.c_str());
  std::string s = line;
  if (!r.flight.ok())
    s.append("  ").append(r.id).append(": ").append(r.flight.message).append("\n");
  return s;
}

}  // namespace fieldguide::seed
