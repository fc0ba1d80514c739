// Bang-bang arcs and the swarm's structures, and the arcs' switch times
// optimized as a small NLP (bang_bang_arcs.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "fieldguide/core/error.hpp"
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

// min J(d) s.t. Ψ(d) = 0, g(d) ≤ 0, Σd within the phase's duration bounds,
// d ≥ 0; every value from an exact flight of the arcs, derivatives by
// central differences, one set of flights for the gradient and the Jacobian.
class ArcNlp final : public SparseNlp {
 public:
  ArcNlp(const Problem& problem, const BangBangArcs& arcs, const ArcOptimizationOptions& o)
      : problem_(problem), arcs_(arcs), o_(o) {}
  long flights = 0;

  int num_variables() const override { return static_cast<int>(arcs_.durations.size()); }
  int num_constraints() const override {
    return problem_.sizes().terminal + problem_.sizes().terminal_inequality + 1;
  }
  void bounds(std::vector<double>& xl, std::vector<double>& xu, std::vector<double>& gl,
              std::vector<double>& gu) const override {
    xl.assign(num_variables(), 0.0);
    xu.assign(num_variables(), 1e19);
    const int ne = problem_.sizes().terminal, ni = problem_.sizes().terminal_inequality;
    gl.assign(ne, 0.0);
    gu.assign(ne, 0.0);
    gl.insert(gl.end(), ni, -1e19);
    gu.insert(gu.end(), ni, 0.0);
    const Interval d = problem_.info().phases[0].duration;
    gl.push_back(std::isfinite(d.lower) ? d.lower : -1e19);
    gu.push_back(std::isfinite(d.upper) ? d.upper : 1e19);
  }
  std::vector<double> starting_point() const override { return arcs_.durations; }
  bool objective(const double* x, double& f) override {
    const std::vector<double>& v = values(x);
    f = v[0];
    return std::isfinite(f);
  }
  bool constraints(const double* x, double* g) override {
    const std::vector<double>& v = values(x);
    std::copy(v.begin() + 1, v.end(), g);
    return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
  }
  bool gradient(const double* x, double* grad) override {
    const Derivatives& d = derivatives(x);
    for (int k = 0; k < num_variables(); ++k) grad[k] = d.columns[k][0];
    return d.finite;
  }
  void jacobian_pattern(std::vector<int>& rows, std::vector<int>& cols) const override {
    for (int i = 0; i < num_constraints(); ++i)
      for (int k = 0; k < num_variables(); ++k) rows.push_back(i), cols.push_back(k);
  }
  bool jacobian(const double* x, double* values) override {
    const Derivatives& d = derivatives(x);
    for (int i = 0; i < num_constraints(); ++i)
      for (int k = 0; k < num_variables(); ++k) *values++ = d.columns[k][i + 1];
    return d.finite;
  }
  void hessian_pattern(std::vector<int>&, std::vector<int>&) const override {}
  bool hessian(const double*, double, const double*, double*) override { return false; }

  // [J, Ψ, g, Σd] of the arcs with durations x.
  std::vector<double> flown(const std::vector<double>& x) {
    BangBangArcs a = arcs_;
    a.durations = x;
    ++flights;
    const SimulationResult r = fly_arcs(problem_, a, o_.ode, false);
    std::vector<double> v{r.ok() ? r.objective : std::nan("")};
    const int ne = problem_.sizes().terminal, ni = problem_.sizes().terminal_inequality;
    for (int i = 0; i < ne; ++i) v.push_back(r.ok() ? r.terminal[i] : std::nan(""));
    for (int i = 0; i < ni; ++i) v.push_back(r.ok() ? r.terminal_inequality[i] : std::nan(""));
    v.push_back(a.final_time() - a.start_time);
    return v;
  }

 private:
  struct Derivatives {
    std::vector<std::vector<double>> columns;  // per variable, ∂[J, Ψ, g, Σd]/∂d_k
    bool finite = true;
  };
  const std::vector<double>& values(const double* x) {
    std::vector<double> key(x, x + num_variables());
    auto it = values_.find(key);
    if (it == values_.end()) it = values_.emplace(key, flown(key)).first;
    return it->second;
  }
  const Derivatives& derivatives(const double* x) {
    std::vector<double> key(x, x + num_variables());
    if (key == derivatives_at_) return derivatives_;
    derivatives_ = {};
    for (int k = 0; k < num_variables(); ++k) {
      std::vector<double> plus = key, minus = key;
      const double down = std::min(o_.step, key[k]);  // one-sided at a zero-length arc
      plus[k] += o_.step;
      minus[k] -= down;
      const std::vector<double> a = flown(plus), b = flown(minus);
      std::vector<double> col(a.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        col[i] = (a[i] - b[i]) / (o_.step + down);
        derivatives_.finite = derivatives_.finite && std::isfinite(col[i]);
      }
      derivatives_.columns.push_back(std::move(col));
    }
    derivatives_at_ = key;
    if (values_.size() > 64) values_.clear();  // only the latest few points are asked again
    return derivatives_;
  }
  const Problem& problem_;
  BangBangArcs arcs_;
  ArcOptimizationOptions o_;
  std::map<std::vector<double>, std::vector<double>> values_;
  std::vector<double> derivatives_at_;
  Derivatives derivatives_;
};

}  // namespace

ArcOptimization optimize_switch_times(const Problem& problem, BangBangArcs& arcs,
                                      const ArcOptimizationOptions& options) {
  if (problem.info().phases.size() != 1 || problem.sizes().parameters > 0)
    throw Error("switch times: only single-phase problems without static parameters");
  ArcNlp nlp(problem, arcs, options);
  ArcOptimization out;
  out.objective_before = nlp.flown(arcs.durations)[0];
  out.nlp = solve_with_ipopt(nlp, options.nlp);
  out.flights = nlp.flights;
  if (out.nlp.ok() && static_cast<int>(out.nlp.x.size()) == nlp.num_variables()) {
    arcs.durations = out.nlp.x;
    for (double& d : arcs.durations) d = std::max(0.0, d);
  }
  out.objective = nlp.flown(arcs.durations)[0];
  return out;
}

}  // namespace fieldguide
