#include "fieldguide/transcribe/swarm_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fieldguide/core/error.hpp"
#include "fieldguide/transcribe/bang_bang_arcs.hpp"
#include "fieldguide/transcribe/decision_polish.hpp"

namespace fieldguide {

std::vector<std::vector<double>> best_per_structure(const Problem& problem,
                                                    const ShootingParameterization& shooting,
                                                    const PsoSummary& swarm, int count) {
  std::vector<std::size_t> order(swarm.personal_best_costs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // As the swarm ranked them at its end: within the final ε by cost, else by
  // violation (a scalar swarm's violations are all 0).
  const auto& v = swarm.personal_best_violations;
  const double eps = swarm.final_epsilon;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (v.size() == order.size() && !(v[a] <= eps && v[b] <= eps) && v[a] != v[b])
      return v[a] < v[b];
    return swarm.personal_best_costs[a] < swarm.personal_best_costs[b];
  });
  std::vector<std::string> seen;
  std::vector<std::vector<double>> out;
  for (std::size_t i : order) {
    if (static_cast<int>(out.size()) >= count) break;
    const std::vector<double>& d = swarm.personal_best_decisions[i];
    const std::string key =
        problem.is_static() ? "" : decode_decision(problem, shooting, d).structure;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    out.push_back(d);
  }
  return out;
}

const char* to_string(SwarmStatus status) {
  switch (status) {
    case SwarmStatus::Converged: return "converged";
    case SwarmStatus::Infeasible: return "infeasible";
    case SwarmStatus::Failed: return "failed";
  }
  return "unknown";
}

bool swarm_preferred(const SwarmSolution& a, const SwarmSolution& b) {
  // The enumerators are declared best first.
  if (a.status != b.status) return a.status < b.status;
  return a.objective < b.objective;
}

namespace {

// A name for constraint k of a kind, from the problem's names when it has them.
std::string constraint_name(const std::vector<std::string>& names, std::size_t k,
                            const char* kind) {
  return std::string(kind) + " '" + (k < names.size() ? names[k] : std::to_string(k)) + "'";
}

// A violation in three significant digits: std::to_string's fixed six
// decimals print a 1e-7 miss as "0.000000", which reads as met.
std::string amount(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Fills worst_violation and violation from the residuals: terminal equalities
// |Ψ|, violated inequalities, then path peaks and state-bound excess.
void name_worst_violation(const Problem& problem, SwarmSolution& sol) {
  const ProblemInfo& info = problem.info();
  const std::size_t n_terminal = static_cast<std::size_t>(problem.sizes().terminal);
  const std::size_t n_path = static_cast<std::size_t>(problem.sizes().path);
  sol.worst_violation = 0.0;
  sol.violation.clear();
  auto consider = [&](double v, const std::string& what) {
    if (std::isnan(v)) v = kInf;  // a NaN residual is no evidence the constraint holds
    if (v > sol.worst_violation) sol.worst_violation = v, sol.violation = what;
  };
  for (std::size_t k = 0; k < sol.terminal_residual.size(); ++k) {
    const double v = std::abs(sol.terminal_residual[k]);
    const std::string name = k < n_terminal
                                 ? constraint_name(info.terminal_names, k, "terminal constraint")
                                 : constraint_name(info.terminal_inequality_names, k - n_terminal,
                                                   "terminal inequality");
    consider(v, name + " off by " + amount(v));
  }
  const int ne = problem.sizes().junction;
  const int nj = ne + problem.sizes().junction_inequality;
  for (std::size_t k = 0; k < sol.junction_violation.size(); ++k) {
    const int r = static_cast<int>(k % nj);
    const std::size_t phase = k / nj;
    const std::string name =
        r < ne ? constraint_name(info.junction_names, r, "junction constraint")
               : constraint_name(info.junction_inequality_names, r - ne, "junction inequality");
    consider(sol.junction_violation[k], name + " at the end of phase '" + info.phases[phase].name +
                                            "' off by " + amount(sol.junction_violation[k]));
  }
  for (std::size_t k = 0; k < sol.path_violation.size(); ++k) {
    const double v = sol.path_violation[k];
    const std::string name = k < n_path
                                 ? constraint_name(info.path_names, k, "path constraint")
                                 : constraint_name(info.state_names, k - n_path, "bound of state");
    consider(v, name + " exceeded by " + amount(v));
  }
}

}  // namespace

const char* to_string(SwarmPolish polish) {
  switch (polish) {
    case SwarmPolish::None: return "none";
    case SwarmPolish::SwitchTimes: return "switch-times";
    case SwarmPolish::Decision: return "decision";
  }
  return "?";
}

SwarmPolish swarm_polish_from_string(const std::string& text) {
  for (SwarmPolish p : {SwarmPolish::None, SwarmPolish::SwitchTimes, SwarmPolish::Decision})
    if (text == to_string(p)) return p;
  throw Error("unknown swarm polish '" + text + "'", "use none, switch-times or decision");
}

namespace {

// Why the switch-time polish cannot apply to this problem (empty: it can).
std::string polish_refusal(const Problem& problem, const OpenLoopProgram& program) {
  const ProblemInfo& info = problem.info();
  if (program.chosen.kind != ControlKind::BangBang) return "the control is not bang-bang";
  if (info.phases.size() != 1 || problem.sizes().parameters > 0)
    return "only single-phase problems without static parameters are polished";
  if (problem.sizes().path > 0 || info.has_state_bounds())
    return "path constraints and state bounds are not handled by the polish yet";
  return {};
}

// SwarmPolish::SwitchTimes on the decoded best decision: replaces
// sol.program when the polished arcs meet the constraints.
void polish_switch_times(const Problem& problem, const SwarmSolveOptions& o, SwarmSolution& sol) {
  sol.polish.message = polish_refusal(problem, sol.program);
  if (!sol.polish.message.empty()) return;
  sol.polish.tried = true;
  sol.polish.structure_before = sol.program.structure;
  SimulationOptions sim;
  sim.ode = o.replay_ode;
  sim.record = false;
  const SimulationResult raw = simulate(problem, sol.program.law, sol.program.phase_end,
                                        problem.info().initial_state, {}, sim);
  sol.polish.objective_before = raw.objective;
  BangBangArcs arcs = arcs_from_structure(problem, sol.program.chosen, sol.program.phase_end[0]);
  const ArcOptimization opt = optimize_switch_times(problem, arcs);
  sol.polish.flights = opt.flights;
  if (!opt.nlp.ok()) {
    sol.polish.message = "the switch-time NLP did not converge (" + opt.nlp.message + ")";
    return;
  }
  arcs = without_negligible_arcs(problem, arcs);
  SwitchTimeOptions root_options;
  root_options.tolerance = std::min(root_options.tolerance, o.feasibility_tolerance);
  const SwitchTimeSolve root = solve_switch_times(problem, arcs, root_options);
  if (!root.converged) {
    sol.polish.message = "the optimized switch times miss the constraints (" + root.message + ")";
    return;
  }
  // Kept even where J rises: the swarm's flight met the constraints only to
  // the feasibility tolerance, and what that slack bought is not a saving.
  sol.program = program_from_arcs(problem, arcs);
  sol.polish.applied = true;
}

// SwarmPolish::Decision on the best decision: replaces sol.program when the
// polished decision's flight meets every constraint.
void polish_decision_genes(const Problem& problem, const SwarmSolveOptions& o, SwarmSolution& sol) {
  sol.polish.message = sol.program.chosen.kind == ControlKind::BangBang
                           ? "a bang-bang decision is polished by its switch times (switch-times)"
                           : decision_polish_refusal(problem);
  if (!sol.polish.message.empty()) return;
  sol.polish.tried = true;
  sol.polish.structure_before = sol.program.structure;
  DecisionPolishOptions po;
  po.clamp_controls = o.shooting.clamp_controls;
  const ShootingParameterization& shooting = o.shooting.parameterization;
  const DecisionPolish r = polish_decision(problem, shooting, sol.swarm.best_decision, po);
  sol.polish.objective_before = r.objective_before;
  sol.polish.flights = r.flights;
  if (!r.nlp.ok()) {
    sol.polish.message = "the decision NLP did not converge (" + r.nlp.message + ")";
    return;
  }
  OpenLoopProgram polished = decode_decision(problem, shooting, r.decision);
  if (o.shooting.clamp_controls) polished.law = saturated(problem, std::move(polished.law));
  SimulationOptions sim;
  sim.ode = o.replay_ode;
  sim.record = false;
  const SimulationResult f = simulate(problem, polished.law, polished.phase_end,
                                      problem.info().initial_state, polished.parameters, sim);
  double worst = f.ok() ? 0.0 : kInf;
  for (double v : f.terminal) worst = std::max(worst, std::abs(v));
  for (double v : f.terminal_inequality) worst = std::max(worst, v);
  if (!(worst <= o.feasibility_tolerance)) {
    sol.polish.message =
        "the polished decision misses the constraints (worst " + std::to_string(worst) + ")";
    return;
  }
  // Kept even where J rises, as the switch-time polish: the swarm's flight
  // met the constraints only to the feasibility tolerance.
  sol.program = std::move(polished);
  sol.polish.decision = r.decision;
  sol.polish.applied = true;
}

}  // namespace

SwarmSolution solve_by_swarm(const Problem& problem, const SwarmSolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // One swarm minimizing the common cost would answer a different question
  // (both players minimizing), not the game's saddle point.
  if (problem.info().is_game())
    throw Error("swarm: '" + problem.id() +
                    "' is a game, whose saddle point a minimizing swarm "
                    "cannot find",
                "search it by the max-min swarm (solve_game_by_swarm, game_swarm.hpp), solve it by "
                "indirect shooting (solve_indirect), or by collocation of its semi-direct form "
                "(solve_semi_direct, semi_direct.hpp)");
  const std::vector<Interval> bounds = shooting_bounds(problem, options.shooting.parameterization);
  SwarmSolution sol;
  PsoOptions po = options.swarm;
  // A niche per control structure: the structure genes' reading in words.
  if (po.topology == PsoTopology::Niches && !po.niche)
    po.niche = [&](std::span<const double> d) {
      return problem.is_static() ? std::string()
                                 : decode_decision(problem, options.shooting.parameterization,
                                                   std::vector<double>(d.begin(), d.end()))
                                       .structure;
    };
  if (options.shooting.constraints == SwarmConstraints::EpsilonLevel) {
    po.epsilon.final_level = options.feasibility_tolerance;  // what `converged` holds it to
    sol.swarm = minimize_pso([&](std::span<const double> d,
                                 int) { return shooting_score(problem, d, options.shooting); },
                             bounds, po);
  } else {
    sol.swarm =
        minimize_pso([&](std::span<const double> d,
                         int j) { return shooting_fitness(problem, d, j, options.shooting); },
                     bounds, po);
  }
  const std::vector<double>& d = sol.swarm.best_decision;
  const ProblemSizes& sz = problem.sizes();
  std::vector<double> g(sz.terminal_inequality), h(sz.terminal);
  bool flown = true;
  if (problem.is_static()) {
    problem.terminal_inequality<double>(0.0, {}, d, g);
    problem.terminal<double>(0.0, {}, d, h);
    sol.objective = problem.mayer<double>(0.0, {}, d);
  } else {
    sol.program = decode_decision(problem, options.shooting.parameterization, d);
    if (options.shooting.clamp_controls)
      sol.program.law = saturated(problem, std::move(sol.program.law));
    if (options.polish == SwarmPolish::SwitchTimes) polish_switch_times(problem, options, sol);
    if (options.polish == SwarmPolish::Decision) polish_decision_genes(problem, options, sol);
    SimulationOptions sim;
    sim.ode = options.replay_ode;
    sol.flight = simulate(problem, sol.program.law, sol.program.phase_end,
                          problem.info().initial_state, sol.program.parameters, sim);
    flown = sol.flight.ok();
    if (flown) {
      g = sol.flight.terminal_inequality;
      h = sol.flight.terminal;
      sol.objective = sol.flight.objective;
      sol.path_violation = path_and_bound_violations(sol.flight);
      sol.junction_violation = junction_violations(problem, sol.flight);
    }
  }
  sol.terminal_residual = h;
  // NaN passes through (std::max would make it 0, i.e. met); it then counts as violated.
  for (double v : g) sol.terminal_residual.push_back(std::isnan(v) ? v : std::max(0.0, v));
  name_worst_violation(problem, sol);
  sol.feasibility_tolerance = options.feasibility_tolerance;
  sol.status = !flown                                                 ? SwarmStatus::Failed
               : sol.worst_violation <= options.feasibility_tolerance ? SwarmStatus::Converged
                                                                      : SwarmStatus::Infeasible;
  sol.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sol;
}

}  // namespace fieldguide
