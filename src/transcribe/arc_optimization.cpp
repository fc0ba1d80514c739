// Bang-bang arcs and the swarm's structures, and the arcs' switch times
// optimized as a small NLP (bang_bang_arcs.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "fieldguide/core/error.hpp"
#include "fieldguide/optimize/difference_nlp.hpp"
#include "fieldguide/transcribe/bang_bang_arcs.hpp"

namespace fieldguide {

namespace {

// Per control, its start level (±1) and its switch times.
struct Switching {
  std::vector<int> start;
  std::vector<std::vector<double>> times;
};

// The arcs' switches per control, with a control switching twice at one
// instant (an arc between shorter than `negligible`) not switching, one at
// t0 starting at the other level and one at t_f not switching.
Switching switching_of(const Problem& problem, const BangBangArcs& arcs, double negligible) {
  const Interval* b = problem.info().phases.at(0).control_bounds.data();
  const int nu = static_cast<int>(arcs.controls.front().size());
  Switching s{std::vector<int>(nu), std::vector<std::vector<double>>(nu)};
  for (int c = 0; c < nu; ++c) s.start[c] = arcs.controls.front()[c] == b[c].upper ? 1 : -1;
  const double t0 = arcs.start_time, tf = arcs.final_time();
  double t = t0;
  for (std::size_t k = 0; k < arcs.switched.size(); ++k) {
    t += arcs.durations[k];
    std::vector<double>& ts = s.times[arcs.switched[k]];
    if (!ts.empty() && t - ts.back() < negligible)
      ts.pop_back();  // on and straight back off: no switch
    else
      ts.push_back(t);
  }
  for (int c = 0; c < nu; ++c) {
    std::vector<double>& ts = s.times[c];
    while (!ts.empty() && ts.front() - t0 < negligible) {
      s.start[c] = -s.start[c];
      ts.erase(ts.begin());
    }
    while (!ts.empty() && tf - ts.back() < negligible) ts.pop_back();
  }
  return s;
}

// Arcs from start levels and switch times (the merged, sorted switches).
BangBangArcs arcs_of(const Problem& problem, const Switching& s, double t0, std::vector<double> x0,
                     double tf) {
  const Interval* b = problem.info().phases.at(0).control_bounds.data();
  const int nu = static_cast<int>(s.start.size());
  std::vector<std::pair<double, int>> all;
  for (int c = 0; c < nu; ++c)
    for (double t : s.times[c])
      if (t < tf) all.push_back({std::max(t, t0), c});
  std::sort(all.begin(), all.end());
  BangBangArcs arcs;
  arcs.start_time = t0;
  arcs.initial_state = std::move(x0);
  std::vector<double> level(nu);
  for (int c = 0; c < nu; ++c) level[c] = s.start[c] > 0 ? b[c].upper : b[c].lower;
  double t = t0;
  for (const auto& [ts, c] : all) {
    arcs.controls.push_back(level);
    arcs.durations.push_back(ts - t);
    arcs.switched.push_back(c);
    level[c] = level[c] == b[c].upper ? b[c].lower : b[c].upper;
    t = ts;
  }
  arcs.controls.push_back(level);
  arcs.durations.push_back(tf - t);
  return arcs;
}

}  // namespace

BangBangArcs arcs_from_structure(const Problem& problem, const ControlStructure& structure,
                                 double final_time) {
  if (structure.kind != ControlKind::BangBang)
    throw Error("bang-bang arcs: the structure is not bang-bang");
  const ProblemInfo& info = problem.info();
  return arcs_of(problem, {structure.start_levels, structure.switch_times}, info.initial_time,
                 info.initial_state, final_time);
}

BangBangArcs without_negligible_arcs(const Problem& problem, const BangBangArcs& arcs,
                                     double negligible) {
  return arcs_of(problem, switching_of(problem, arcs, negligible), arcs.start_time,
                 arcs.initial_state, arcs.final_time());
}

OpenLoopProgram program_from_arcs(const Problem& problem, const BangBangArcs& arcs,
                                  double negligible) {
  const Switching s = switching_of(problem, arcs, negligible);
  const std::vector<Interval> bounds = problem.info().phases.at(0).control_bounds;
  OpenLoopProgram prog;
  prog.phase_end = {arcs.final_time()};
  prog.chosen.kind = ControlKind::BangBang;
  prog.chosen.start_levels = s.start;
  prog.chosen.switch_times = s.times;
  for (std::size_t c = 0; c < s.start.size(); ++c) {
    const std::size_t count = s.times[c].size();
    prog.structure += (c ? "; " : "") + problem.info().control_names[c] + " starts " +
                      (s.start[c] > 0 ? "+1" : "-1") + ", " + std::to_string(count) + " switch" +
                      (count == 1 ? "" : "es");
  }
  auto sw = std::make_shared<const Switching>(s);
  prog.law = [sw, bounds](int, double t, std::span<const double>, std::span<double> u) {
    for (std::size_t c = 0; c < sw->start.size(); ++c) {
      int level = sw->start[c];
      for (double ts : sw->times[c])
        if (t >= ts) level = -level;
      u[c] = level > 0 ? bounds[c].upper : bounds[c].lower;
    }
  };
  return prog;
}

namespace {

// [J, Ψ, g, Σd] of the arcs with durations d: what the switch-time NLP
// (min J s.t. Ψ = 0, g ≤ 0, Σd within the phase's duration bounds, d ≥ 0)
// reads, from one exact flight of the arcs.
std::vector<double> arc_values(const Problem& problem, BangBangArcs arcs,
                               const std::vector<double>& d, const OdeOptions& ode) {
  arcs.durations = d;
  const SimulationResult r = fly_arcs(problem, arcs, ode, false);
  std::vector<double> v{r.ok() ? r.objective : std::nan("")};
  const int ne = problem.sizes().terminal, ni = problem.sizes().terminal_inequality;
  for (int i = 0; i < ne; ++i) v.push_back(r.ok() ? r.terminal[i] : std::nan(""));
  for (int i = 0; i < ni; ++i) v.push_back(r.ok() ? r.terminal_inequality[i] : std::nan(""));
  v.push_back(arcs.final_time() - arcs.start_time);
  return v;
}

DifferenceNlpSetup arc_nlp_setup(const Problem& problem, const BangBangArcs& arcs, double step) {
  DifferenceNlpSetup s;
  const std::size_t n = arcs.durations.size();
  s.start = arcs.durations;
  s.lower.assign(n, 0.0);
  s.upper.assign(n, 1e19);
  s.step.assign(n, step);
  const int ne = problem.sizes().terminal, ni = problem.sizes().terminal_inequality;
  s.constraint_lower.assign(ne, 0.0);
  s.constraint_upper.assign(ne, 0.0);
  s.constraint_lower.insert(s.constraint_lower.end(), ni, -1e19);
  s.constraint_upper.insert(s.constraint_upper.end(), ni, 0.0);
  const Interval d = problem.info().phases[0].duration;
  s.constraint_lower.push_back(std::isfinite(d.lower) ? d.lower : -1e19);
  s.constraint_upper.push_back(std::isfinite(d.upper) ? d.upper : 1e19);
  return s;
}

}  // namespace

ArcOptimization optimize_switch_times(const Problem& problem, BangBangArcs& arcs,
                                      const ArcOptimizationOptions& options) {
  if (problem.info().phases.size() != 1 || problem.sizes().parameters > 0)
    throw Error("switch times: only single-phase problems without static parameters");
  DifferenceNlp nlp(
      [&](const std::vector<double>& d) { return arc_values(problem, arcs, d, options.ode); },
      arc_nlp_setup(problem, arcs, options.step));
  ArcOptimization out;
  out.objective_before = nlp.evaluate(arcs.durations)[0];
  out.nlp = solve_with_ipopt(nlp, options.nlp);
  out.flights = nlp.evaluations();
  if (out.nlp.ok() && static_cast<int>(out.nlp.x.size()) == nlp.num_variables()) {
    arcs.durations = out.nlp.x;
    for (double& d : arcs.durations) d = std::max(0.0, d);
  }
  out.objective = nlp.evaluate(arcs.durations)[0];
  return out;
}

}  // namespace fieldguide
