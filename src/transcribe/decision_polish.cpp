#include "fieldguide/transcribe/decision_polish.hpp"

#include <algorithm>
#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/optimize/difference_nlp.hpp"
#include "fieldguide/transcribe/shooting.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace fieldguide {

void DecisionPolishOptions::validate() const {
  nlp.validate();
  if (!(relative_step > 0.0 && relative_step < 0.1))
    throw Error("decision polish: relative_step must be in (0, 0.1), not " +
                std::to_string(relative_step));
}

namespace {

// The continuous genes' positions: every gene but the structure genes.
std::vector<int> free_genes(const Problem& problem, const ShootingParameterization& shooting,
                            std::size_t length) {
  std::vector<bool> fixed(length, false);
  for (const GeneSlot& g : categorical_genes(problem, shooting)) fixed.at(g.index) = true;
  std::vector<int> free;
  for (std::size_t k = 0; k < length; ++k)
    if (!fixed[k]) free.push_back(static_cast<int>(k));
  return free;
}

// [J, Ψ, g] of the decision flown (NaN where the flight fails).
std::vector<double> decision_values(const Problem& problem,
                                    const ShootingParameterization& shooting,
                                    const std::vector<double>& decision,
                                    const DecisionPolishOptions& o) {
  OpenLoopProgram program = decode_decision(problem, shooting, decision);
  if (o.clamp_controls) program.law = saturated(problem, std::move(program.law));
  SimulationOptions sim;
  sim.ode = o.ode;
  sim.record = false;
  const SimulationResult r = simulate(problem, program.law, program.phase_end,
                                      problem.info().initial_state, program.parameters, sim);
  const int ne = problem.sizes().terminal, ni = problem.sizes().terminal_inequality;
  std::vector<double> v(1 + ne + ni, std::nan(""));
  if (!r.ok()) return v;
  v[0] = r.objective;
  std::copy(r.terminal.begin(), r.terminal.end(), v.begin() + 1);
  std::copy(r.terminal_inequality.begin(), r.terminal_inequality.end(), v.begin() + 1 + ne);
  return v;
}

DifferenceNlpSetup decision_nlp_setup(const Problem& problem, const std::vector<Interval>& box,
                                      const std::vector<int>& free,
                                      const std::vector<double>& decision, double relative_step) {
  DifferenceNlpSetup s;
  for (int k : free) {
    const Interval b = box[k];
    s.start.push_back(std::clamp(decision[k], b.lower, b.upper));
    s.lower.push_back(b.lower);
    s.upper.push_back(b.upper);
    s.step.push_back(relative_step * std::max(b.upper - b.lower, 1e-12));
  }
  const int ne = problem.sizes().terminal, ni = problem.sizes().terminal_inequality;
  s.constraint_lower.assign(ne, 0.0);
  s.constraint_upper.assign(ne, 0.0);
  s.constraint_lower.insert(s.constraint_lower.end(), ni, -1e19);
  s.constraint_upper.insert(s.constraint_upper.end(), ni, 0.0);
  return s;
}

}  // namespace

std::string decision_polish_refusal(const Problem& problem) {
  if (problem.is_static()) return "'" + problem.id() + "' has no flight";
  if (problem.sizes().path > 0 || problem.info().has_state_bounds())
    return "path constraints and state bounds are not handled by the polish yet";
  if (problem.sizes().junction + problem.sizes().junction_inequality > 0)
    return "junction conditions are not handled by the polish yet";
  return {};
}

DecisionPolish polish_decision(const Problem& problem, const ShootingParameterization& shooting,
                               const std::vector<double>& decision,
                               const DecisionPolishOptions& options) {
  options.validate();
  if (const std::string why = decision_polish_refusal(problem); !why.empty())
    throw Error("decision polish: " + why,
                "refine the swarm's answer by collocation instead (solve_guess_free)");
  const std::vector<Interval> box = shooting_bounds(problem, shooting);
  if (decision.size() != box.size())
    throw Error("decision polish: the decision has " + std::to_string(decision.size()) +
                " genes, the parameterization " + std::to_string(box.size()));
  const std::vector<int> free = free_genes(problem, shooting, decision.size());
  auto full = [&decision, &free](const std::vector<double>& x) {
    std::vector<double> d = decision;
    for (std::size_t i = 0; i < free.size(); ++i) d[free[i]] = x[i];
    return d;
  };
  DifferenceNlp nlp(
      [&](const std::vector<double>& x) {
        return decision_values(problem, shooting, full(x), options);
      },
      decision_nlp_setup(problem, box, free, decision, options.relative_step));
  DecisionPolish out;
  out.decision = decision;
  out.objective_before = nlp.evaluate(nlp.starting_point())[0];
  out.nlp = solve_with_ipopt(nlp, options.nlp);
  if (out.nlp.ok() && out.nlp.x.size() == free.size()) out.decision = full(out.nlp.x);
  out.objective = decision_values(problem, shooting, out.decision, options)[0];
  out.flights = nlp.evaluations() + 1;
  return out;
}

}  // namespace fieldguide
