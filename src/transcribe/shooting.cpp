#include "fieldguide/transcribe/shooting.hpp"

#include <algorithm>
#include <cmath>

#include "fieldguide/core/error.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace fieldguide {

namespace {

// A bang-bang control sits at one of its bounds, so both must be finite
// numbers: the swarm's decoder would otherwise fly ±∞ (or invent ±1).
void check_bang_bang_bounds(const ProblemInfo& info, const ProblemSizes& s, const std::string& id) {
  const std::string hint =
      "give every phase's control_bounds a finite interval per control: a bang-bang control "
      "takes one of its two bounds";
  for (std::size_t k = 0; k < info.phases.size(); ++k) {
    const PhaseInfo& ph = info.phases[k];
    const std::string phase =
        "phase " + std::to_string(k) + (ph.name.empty() ? "" : " '" + ph.name + "'");
    for (int c = 0; c < s.controls; ++c) {
      // Names are filled in (u1, u2, ...) before a Problem validates; a
      // caller of validate() may not have done so.
      std::string control = std::to_string(c + 1);
      control.insert(0, 1, 'u');
      if (std::size_t(c) < info.control_names.size() && !info.control_names[c].empty())
        control = info.control_names[c];
      if (ph.control_bounds.empty())
        throw Error(
            "problem '" + id + "': bang-bang control '" + control + "' has no bounds in " + phase,
            hint);
      const Interval& b = ph.control_bounds[c];
      if (!std::isfinite(b.lower) || !std::isfinite(b.upper))
        throw Error("problem '" + id + "': bang-bang control '" + control + "' in " + phase +
                        " has a bound that is not a finite number [" + std::to_string(b.lower) +
                        ", " + std::to_string(b.upper) + "]",
                    hint);
    }
  }
}

}  // namespace

void ShootingParameterization::validate(const Problem& problem) const {
  const ProblemInfo& info = problem.info();
  const std::string where = "problem '" + problem.id() + "': the shooting's state_domain";
  const std::string hint = "give state_domain one interval per state, or none";
  if (!state_domain.empty() && static_cast<int>(state_domain.size()) != problem.sizes().states)
    throw Error(where + " has " + std::to_string(state_domain.size()) + " entries, expected " +
                    std::to_string(problem.sizes().states),
                hint);
  for (std::size_t i = 0; i < state_domain.size(); ++i) {
    if (!(state_domain[i].lower <= state_domain[i].upper))
      throw Error(where + "[" + std::to_string(i) + "] is not an interval (lower > upper or NaN)",
                  hint);
    if (i < info.initial_state.size() && !state_domain[i].contains(info.initial_state[i]))
      throw Error("problem '" + problem.id() + "': initial_state[" + std::to_string(i) +
                      "] lies outside the shooting's state_domain",
                  "widen state_domain to contain the initial state");
  }
  if (control == ControlKind::BangBang) check_bang_bang_bounds(info, problem.sizes(), problem.id());
}

namespace {
Interval need(const Interval& b, const std::string& what, const Problem& p) {
  if (!b.is_bounded())
    throw Error("problem '" + p.id() + "': the swarm needs finite bounds for " + what,
                "set the shooting parameterization's coefficient_bounds and time_search, the "
                "phase durations or the parameter bounds");
  return b;
}

// Bounds of the time genes (structure.hpp: time_gene_count): the final time
// of one phase over time_search, or each free phase's duration over its bounds.
void append_time_genes(const Problem& problem, const ShootingParameterization& s,
                       std::vector<Interval>& b) {
  const ProblemInfo& info = problem.info();
  if (info.phases.size() == 1) {
    if (time_gene_count(problem) == 1) b.push_back(need(s.time_search, "the final time", problem));
    return;
  }
  for (const PhaseInfo& ph : info.phases)
    if (!ph.duration.is_fixed())
      b.push_back(need(ph.duration, "the duration of phase '" + ph.name + "'", problem));
}

// Where bang-bang switches are searched: switch_search, time_search, or the
// whole horizon when every phase's duration is bounded.
Interval switch_range(const Problem& problem, const ShootingParameterization& s) {
  const ProblemInfo& info = problem.info();
  if (s.switch_search.is_bounded()) return s.switch_search;
  if (s.time_search.is_bounded()) return s.time_search;
  double horizon = 0.0;
  for (const PhaseInfo& ph : info.phases) horizon += ph.duration.upper;
  return need({info.initial_time, info.initial_time + horizon}, "switching times", problem);
}

// A B-spline needs more coefficients than its degree, for every degree the
// gene can pick: caught here rather than part way into the swarm.
void check_spline_coefficients(const Problem& problem, const ShootingParameterization& s) {
  const int highest = s.fixed_degree > 0 ? s.fixed_degree : 3;
  if (s.coefficients_per_control <= highest)
    throw Error("problem '" + problem.id() + "': coefficients_per_control is " +
                    std::to_string(s.coefficients_per_control) + ", but a degree-" +
                    std::to_string(highest) + " spline needs at least " +
                    std::to_string(highest + 1),
                s.fixed_degree > 0 ? "raise coefficients_per_control"
                                   : "raise coefficients_per_control to 4 or more, or fix the "
                                     "degree with fixed_degree");
}

void append_spline_genes(const Problem& problem, const ShootingParameterization& s,
                         std::vector<Interval>& b) {
  const int nu = problem.sizes().controls;
  check_spline_coefficients(problem, s);
  for (int k = 0; k < nu; ++k)
    if (static_cast<int>(s.coefficient_bounds.size()) <= k)
      throw Error(
          "problem '" + problem.id() + "': no coefficient bounds for control " + std::to_string(k),
          "set the parameterization's coefficient_bounds, one interval per control");
  for (std::size_t phase = 0; phase < problem.info().phases.size(); ++phase)
    for (int k = 0; k < nu; ++k)
      for (int i = 0; i < s.coefficients_per_control; ++i)
        b.push_back(need(s.coefficient_bounds[k], "spline coefficients", problem));
  if (s.fixed_degree == 0)
    for (int k = 0; k < nu; ++k) b.push_back(s.degree_gene);
  append_time_genes(problem, s, b);
}

void append_burn_coast_genes(const Problem& problem, const ShootingParameterization& s,
                             std::vector<Interval>& b) {
  // The structure flies burn, coast, burn, coast, burn: five phases, one control.
  if (problem.info().phases.size() != 5 || problem.sizes().controls != 1)
    throw Error("problem '" + problem.id() +
                    "': the burn/coast structure needs five phases (burn, coast, burn, coast, "
                    "burn) and one control",
                "use ControlKind::BSpline or BangBang for other problems");
  if (s.coefficient_bounds.empty())
    throw Error("problem '" + problem.id() + "': no coefficient bounds for the burns",
                "set the parameterization's coefficient_bounds");
  check_spline_coefficients(problem, s);
  for (int i = 0; i < 3 * s.coefficients_per_control; ++i)
    b.push_back(need(s.coefficient_bounds[0], "spline coefficients", problem));
  b.push_back({-1.0, 1.0});  // burn-count gene (Eq. 3.30)
  for (int k = 0; k < 3; ++k) b.push_back(s.degree_gene);
  for (int k = 0; k < 5; ++k) b.push_back(need(s.time_search, "switching times", problem));
}

void append_bang_bang_genes(const Problem& problem, const ShootingParameterization& s,
                            std::vector<Interval>& b) {
  const int nu = problem.sizes().controls;
  if (s.max_switches < 1)
    throw Error("problem '" + problem.id() + "': a bang-bang structure needs max_switches >= 1",
                "set the parameterization's max_switches");
  for (int k = 0; k < nu; ++k) {
    b.push_back({-1.0, 1.0});  // start level (Eq. 3.45)
    b.push_back({-1.0, 2.0});  // switch count (Eq. 3.46)
  }
  const Interval switches = switch_range(problem, s);
  for (int i = 0; i < nu * s.max_switches; ++i) b.push_back(switches);
  append_time_genes(problem, s, b);
}

}  // namespace

std::vector<Interval> shooting_bounds(const Problem& problem, const ShootingParameterization& s) {
  s.validate(problem);
  const ProblemInfo& info = problem.info();
  std::vector<Interval> b;
  switch (s.control) {
    case ControlKind::None:
      if (!problem.is_static())
        throw Error("problem '" + problem.id() + "' has no swarm parameterization of its controls",
                    "give the shooting a parameterization (ShootingOptions::parameterization: "
                    "control and its bounds), or solve it by collocation");
      break;
    case ControlKind::BSpline: append_spline_genes(problem, s, b); break;
    case ControlKind::BurnCoast: append_burn_coast_genes(problem, s, b); break;
    case ControlKind::BangBang: append_bang_bang_genes(problem, s, b); break;
  }
  // The static parameters close every layout (decode_decision).
  for (std::size_t l = 0; l < static_cast<std::size_t>(problem.sizes().parameters); ++l)
    b.push_back(need(
        l < info.parameter_bounds.size() ? info.parameter_bounds[l] : Interval::free(),
        "parameter '" +
            (l < info.parameter_names.size() ? info.parameter_names[l] : std::to_string(l)) + "'",
        problem));
  return b;
}

std::vector<GeneSlot> categorical_genes(const Problem& problem, const ShootingParameterization& s) {
  const int nu = problem.sizes().controls, P = s.coefficients_per_control;
  const auto& names = problem.info().control_names;
  std::vector<GeneSlot> g;
  switch (s.control) {
    case ControlKind::None: break;
    case ControlKind::BSpline:
      if (s.fixed_degree == 0) {
        // After every phase's coefficients (decode_bspline's layout).
        const int coefficients = static_cast<int>(problem.info().phases.size()) * nu * P;
        for (int k = 0; k < nu; ++k) g.push_back({coefficients + k, "degree " + names[k]});
      }
      break;
    case ControlKind::BurnCoast:
      g.push_back({3 * P, "burn count"});
      for (int b = 0; b < 3; ++b)
        g.push_back({3 * P + 1 + b, "degree burn " + std::to_string(b + 1)});
      break;
    case ControlKind::BangBang:
      for (int k = 0; k < nu; ++k) {
        g.push_back({2 * k, "start " + names[k]});
        g.push_back({2 * k + 1, "switches " + names[k]});
      }
      break;
  }
  return g;
}

ControlLaw saturated(const Problem& problem, ControlLaw law) {
  std::vector<std::vector<Interval>> bounds;
  for (const PhaseInfo& ph : problem.info().phases) bounds.push_back(ph.control_bounds);
  return [bounds = std::move(bounds), law = std::move(law)](
             int phase, double t, std::span<const double> x, std::span<double> u) {
    law(phase, t, x, u);
    const auto& b = bounds[std::min<std::size_t>(phase, bounds.size() - 1)];
    for (std::size_t k = 0; k < b.size() && k < u.size(); ++k)
      u[k] = std::clamp(u[k], b[k].lower, b[k].upper);
  };
}

std::vector<double> junction_violations(const Problem& problem, const SimulationResult& flight) {
  const int ne = problem.sizes().junction, n = ne + problem.sizes().junction_inequality;
  std::vector<double> v;
  for (std::size_t k = 0; k < flight.junction.size(); ++k) {
    const double c = flight.junction[k];
    const bool equality = static_cast<int>(k % n) < ne;
    // NaN counts as violated (std::max would drop it).
    v.push_back(std::isnan(c) ? kInf : equality ? std::abs(c) : std::max(0.0, c));
  }
  return v;
}

std::vector<double> path_and_bound_violations(const SimulationResult& flight) {
  std::vector<double> v;
  v.reserve(flight.path_max.size() + flight.state_bound_excess.size());
  // NaN counts as violated (std::max would drop it).
  for (double c : flight.path_max) v.push_back(std::isnan(c) ? kInf : std::max(0.0, c));
  for (double e : flight.state_bound_excess) v.push_back(std::isnan(e) ? kInf : std::max(0.0, e));
  return v;
}

namespace {

// The flight's objective and its violations q_i (terminal, junction, and as
// the options say path and bound); false when the flight failed or left the
// state domain.
bool objective_and_violations(const Problem& problem, std::span<const double> decision,
                              const ShootingOptions& options, double& objective,
                              std::vector<double>& q) {
  const ProblemSizes& sz = problem.sizes();
  q.assign(sz.terminal + sz.terminal_inequality, 0.0);
  if (problem.is_static()) {
    std::vector<double> g(sz.terminal_inequality), h(sz.terminal);
    problem.terminal_inequality<double>(0.0, {}, decision, g);
    problem.terminal<double>(0.0, {}, decision, h);
    constraint_violations(g, h, q);
    objective = problem.mayer<double>(0.0, {}, decision);
    return true;
  }
  const OpenLoopProgram prog = decode_decision(
      problem, options.parameterization, std::vector<double>(decision.begin(), decision.end()));
  SimulationOptions sim;
  sim.ode = options.ode;
  sim.record = false;
  const std::vector<Interval>& domain = options.parameterization.state_domain;
  if (!domain.empty())
    sim.stop_when = [&domain](double, std::span<const double> x) {
      // Signed distance to the nearest side: continuous, so the crossing is located.
      double inside = kInf;
      for (std::size_t i = 0; i < domain.size(); ++i)
        inside = std::min({inside, x[i] - domain[i].lower, domain[i].upper - x[i]});
      return inside;
    };
  const SimulationResult r =
      simulate(problem, options.clamp_controls ? saturated(problem, prog.law) : prog.law,
               prog.phase_end, problem.info().initial_state, prog.parameters, sim);
  if (!r.ok() || r.stopped) return false;  // stopped: the flight left the state domain
  constraint_violations(r.terminal_inequality, r.terminal, q);
  // Junction conditions are boundary conditions like the terminal ones.
  const std::vector<double> junctions = junction_violations(problem, r);
  q.insert(q.end(), junctions.begin(), junctions.end());
  if (options.path_constraints == PathConstraintHandling::Penalized) {
    const std::vector<double> along = path_and_bound_violations(r);
    q.insert(q.end(), along.begin(), along.end());
  }
  objective = r.objective;
  return true;
}

}  // namespace

const char* to_string(SwarmConstraints c) {
  switch (c) {
    case SwarmConstraints::Penalty: return "penalty";
    case SwarmConstraints::EpsilonLevel: return "epsilon";
  }
  return "?";
}

SwarmConstraints swarm_constraints_from_string(const std::string& text) {
  for (SwarmConstraints c : {SwarmConstraints::Penalty, SwarmConstraints::EpsilonLevel})
    if (text == to_string(c)) return c;
  throw Error("unknown swarm constraint handling '" + text + "'", "use penalty or epsilon");
}

double shooting_fitness(const Problem& problem, std::span<const double> decision, int iteration,
                        const ShootingOptions& options) {
  double objective = 0.0;
  std::vector<double> q;
  if (!objective_and_violations(problem, decision, options, objective, q)) return kInf;
  return objective + multistage_penalty(q, iteration, options.penalty);
}

PsoScore shooting_score(const Problem& problem, std::span<const double> decision,
                        const ShootingOptions& options) {
  double objective = 0.0;
  std::vector<double> q;
  if (!objective_and_violations(problem, decision, options, objective, q)) return {kInf, kInf};
  double worst = 0.0;
  // NaN counts as violated (std::max would drop it).
  for (double v : q) worst = std::isnan(v) ? kInf : std::max(worst, v);
  return {objective, worst};
}

}  // namespace fieldguide
