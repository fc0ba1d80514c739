#include "extremal_solvers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "fieldguide/core/error.hpp"
#include "fieldguide/transcribe/gauss_collocation.hpp"
#include "fieldguide/transcribe/indirect_shooting.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"

namespace fieldguide::detail {
namespace {

int default_nodes(const FieldOptions& o) {
  if (o.sites_per_extremal > 2) return o.sites_per_extremal - 2;
  return o.collocation.start ? o.collocation.start->nodes : 20;
}

// The control polynomial of `s` flown through the dynamics, sampled 8 times
// as densely as the nodes, then as many sites evenly along its curve, with
// costates interpolated from the nodes' estimates: a flown trajectory,
// consistent between sites, not the node values. Empty when the flight fails.
std::optional<Trajectory> arc_length_sites(const Problem& problem, const CollocationSolution& s,
                                           const Extremal& e) {
  SimulationOptions so;
  so.ode = {1e-10, 1e-12};
  so.output_step = (e.final_time - problem.info().initial_time) /
                   (8.0 * static_cast<double>(s.trajectory.size()));
  const SimulationResult r =
      simulate(problem, s.control_law, s.phase_end, e.initial_state, s.parameters, so);
  if (!r.ok()) return std::nullopt;
  const Trajectory sites =
      resample_by_control_arc_length(r.trajectory, static_cast<int>(s.trajectory.size()));
  Trajectory with(sites.state_names(), sites.control_names(), true);
  for (std::size_t i = 0; i < sites.size(); ++i)
    with.append(sites.phase(i), sites.time(i), sites.state(i), sites.control(i),
                s.trajectory.costate_at(sites.time(i)));
  return with;
}

// Gauss collocation: every extremal from the nominal's solution, then from
// the nearest solved extremal before it in design order, then the naive start.
class CollocationExtremals final : public ExtremalSolver {
 public:
  CollocationExtremals(const Problem& problem, const FieldOptions& options, bool by_arc)
      : problem_(problem),
        copt_(options.collocation),
        coarse_(options.collocation),
        by_arc_(by_arc) {
    if (copt_.nodes.empty()) copt_.nodes = {default_nodes(options)};
    if (coarse_.nodes.empty() && coarse_.start) coarse_.nodes = {coarse_.start->nodes};
    solve_nominal_problem(options.nominal_guess, options.nominal_fallback);
  }
  bool from_nominal(Extremal& e) override { return try_start(e, "nominal", nominal_.trajectory); }
  void retry(Extremal& e, const std::vector<Extremal>& field) override {
    // The nominal first (above): continuation from neighbour to neighbour
    // drifts into other families of local optima (§5.4: seven of 21
    // extremals north of no-fly zone 1, each costlier than its southern twin
    // from the nominal start); then the nearest solved extremal earlier in
    // design order, in the box's normalized coordinates; then the naive start.
    const Extremal* nearest = nullptr;
    double best = kInf;
    for (const Extremal& x : field) {
      if (!x.ok() || x.index >= e.index || x.trajectory.empty()) continue;
      double d = 0.0;
      for (std::size_t k = 0; k < e.sample.size(); ++k) {
        const Interval& b = problem_.info().field.box[k];
        const double w = b.upper > b.lower ? b.upper - b.lower : 1.0;
        d += std::pow((e.sample[k] - x.sample[k]) / w, 2);
      }
      if (d < best) best = d, nearest = &x;
    }
    if (nearest && try_start(e, "neighbour", nearest->trajectory)) return;
    try_start(e, "naive", std::nullopt);
  }
  bool thread_safe() const override { return false; }  // IPOPT with Debian's MUMPS

 private:
  // The nominal first on the problem's own mesh, then on the field's from
  // it: a start good on a coarse mesh can wander to another local optimum on
  // a fine one (§5.4 from the naive start: 7.73 at 40 nodes, a loop costing
  // 14.3 at the field's 64).
  CollocationSolution solve_nominal(const std::optional<Trajectory>& start) const {
    std::optional<Trajectory> from = start;
    bool from_coarse = false;
    if (!coarse_.nodes.empty() && coarse_.nodes != copt_.nodes) {
      const CollocationSolution c = solve_gauss_collocation(problem_, from, coarse_);
      if (c.ok() && c.verified) from = c.trajectory, from_coarse = true;
    }
    CollocationSolution s = solve_gauss_collocation(problem_, from, copt_);
    if (!s.ok() && from_coarse) s = solve_gauss_collocation(problem_, start, copt_);
    return s;
  }
  void solve_nominal_problem(const std::optional<Trajectory>& guess,
                             const std::optional<ShootingDecision>& fallback) {
    nominal_ = solve_nominal(guess);
    // Without a guess, a known swarm decision flown through the dynamics
    // (the AOTV's: collocation alone fails on it from a naive start).
    if (!nominal_.ok() && !guess && fallback) {
      const OpenLoopProgram program =
          decode_decision(problem_, fallback->parameterization, fallback->decision);
      const SimulationResult flown = simulate(problem_, program.law, program.phase_end,
                                              problem_.info().initial_state, program.parameters);
      if (flown.ok()) {
        CollocationSolution s = solve_nominal(flown.trajectory);
        if (s.ok()) nominal_ = std::move(s);
      }
    }
    if (!nominal_.ok())
      throw Error("field: the nominal problem did not converge (" + nominal_.nlp.message + ")",
                  "start it from a guide trajectory (FieldOptions::nominal_guess, e.g. the "
                  "trajectory of solve_guess_free), or give more nodes");
  }
  // One start; true when it converged and re-flew (then e holds the extremal).
  bool try_start(Extremal& e, const char* name, const std::optional<Trajectory>& guess) const {
    CollocationOptions o = copt_;
    o.initial_state = e.initial_state;
    const CollocationSolution s = solve_gauss_collocation(problem_, guess, o);
    e.start = name;
    // A converged NLP whose re-flight disagrees is a failed extremal, and
    // says so: its status must not read as a success.
    e.detail = std::string("NLP ") + to_string(s.nlp.status);
    if (!s.ok()) {
      e.status = ExtremalStatus::NlpFailed;
      return false;
    }
    if (!s.verified) {
      char why[96];
      std::snprintf(why, sizeof why, "re-flight states %.2g, cost %.2g", s.verification_error,
                    s.objective_error);
      e.status = ExtremalStatus::ReflightDisagrees;
      e.detail = why;
      return false;
    }
    e.status = ExtremalStatus::Solved;
    e.objective = s.objective;
    e.final_time = s.phase_end.back();
    e.trajectory = s.trajectory;
    if (by_arc_ && s.control_law)
      if (std::optional<Trajectory> sites = arc_length_sites(problem_, s, e))
        e.trajectory = std::move(*sites);
    return true;
  }

  Problem problem_;
  CollocationOptions copt_, coarse_;
  bool by_arc_;
  CollocationSolution nominal_;
};

// Indirect shooting: every extremal from the nominal's unknowns, then from
// those of the last success before it in design order.
class ShootingExtremals final : public ExtremalSolver {
 public:
  ShootingExtremals(const Problem& problem, const FieldOptions& options, bool by_arc, int extremals)
      : problem_(problem), options_(options.indirect), by_arc_(by_arc), found_(extremals) {
    if (options.sites_per_extremal > 2 && options_.output_points == 0)
      options_.output_points = options.sites_per_extremal;
    sites_ = options_.output_points > 0 ? options_.output_points : 201;
    CollocationOptions copt = options.collocation;
    if (copt.nodes.empty()) copt.nodes = {default_nodes(options)};
    const IndirectSolution s = solve_indirect(
        problem, starting_guess(problem, options.shooting_guess, copt, options.nominal_guess),
        options_);
    if (!s.ok())
      throw Error("field: the nominal extremal was not found by shooting (" + s.failure() + ")",
                  "give the field a shooting guess (FieldOptions::shooting_guess) or solve it by "
                  "collocation");
    nominal_ = last_ = s.as_guess();
  }
  bool from_nominal(Extremal& e) override {
    return shoot(e, nominal_, "nominal", &found_.at(static_cast<std::size_t>(e.index)));
  }
  void accepted(const Extremal& e) override { last_ = *found_.at(e.index); }
  nlohmann::json carried(int index) const override {
    const std::optional<IndirectGuess>& g = found_.at(static_cast<std::size_t>(index));
    if (!g) return nullptr;
    return {{"costate", g->costate},
            {"multipliers", g->multipliers},
            {"final_time", g->final_time},
            {"phase_end", g->phase_end},
            {"junction_multipliers", g->junction_multipliers}};
  }
  void carry(int index, const nlohmann::json& state) override {
    if (state.is_null()) return;
    found_.at(static_cast<std::size_t>(index)) =
        IndirectGuess{state.at("costate").get<std::vector<double>>(),
                      state.at("multipliers").get<std::vector<double>>(),
                      state.at("final_time").get<double>(), std::nullopt,
                      // absent from a checkpoint of a one-phase field
                      state.value("phase_end", std::vector<double>{}),
                      state.value("junction_multipliers", std::vector<double>{})};
  }
  void retry(Extremal& e, const std::vector<Extremal>&) override {
    std::optional<IndirectGuess> found;
    if (shoot(e, last_, "neighbour", &found)) last_ = *found;
  }
  bool thread_safe() const override { return true; }

 private:
  // One start; true when it converged (then e holds the extremal).
  bool shoot(Extremal& e, const IndirectGuess& guess, const char* name,
             std::optional<IndirectGuess>* unknowns) const {
    IndirectOptions o = options_;
    o.initial_state = e.initial_state;
    // Arc-length sites are picked from a trajectory sampled 8 times as densely.
    if (by_arc_) o.output_points = 8 * sites_;
    const IndirectSolution r = solve_indirect(problem_, guess, o);
    e.detail = r.ok() ? std::string("shooting converged") : "shooting: " + r.failure();
    e.start = name;
    if (!r.ok()) {
      e.status = ExtremalStatus::ShootingFailed;
      return false;
    }
    e.status = ExtremalStatus::Solved;
    e.objective = r.objective;
    e.final_time = r.final_time;
    e.trajectory = by_arc_ ? resample_by_control_arc_length(r.trajectory, sites_) : r.trajectory;
    *unknowns = r.as_guess();
    return true;
  }

  Problem problem_;
  IndirectOptions options_;
  bool by_arc_;
  int sites_ = 201;
  IndirectGuess nominal_, last_;
  std::vector<std::optional<IndirectGuess>> found_;  // per extremal, from the nominal pass
};

}  // namespace

std::unique_ptr<ExtremalSolver> make_extremal_solver(const Problem& problem,
                                                     const FieldOptions& options,
                                                     ExtremalMethod method, SiteSpacing sites,
                                                     int extremals) {
  const bool by_arc = sites == SiteSpacing::ControlArcLength;
  if (method == ExtremalMethod::Collocation)
    return std::make_unique<CollocationExtremals>(problem, options, by_arc);
  return std::make_unique<ShootingExtremals>(problem, options, by_arc, extremals);
}

Trajectory resample_by_control_arc_length(const Trajectory& dense, int n) {
  const std::size_t m = dense.size();
  if (m <= static_cast<std::size_t>(n) || n < 2) return dense;
  const int nu = dense.num_controls();
  std::vector<double> range(nu, 0.0);
  for (int k = 0; k < nu; ++k) {
    double lo = kInf, hi = -kInf;
    for (std::size_t i = 0; i < m; ++i) {
      lo = std::min(lo, dense.control(i)[k]);
      hi = std::max(hi, dense.control(i)[k]);
    }
    range[k] = hi - lo;
  }
  const double span = dense.final_time() - dense.initial_time();
  std::vector<double> s(m, 0.0);
  for (std::size_t i = 1; i < m; ++i) {
    double d2 = span > 0 ? std::pow((dense.time(i) - dense.time(i - 1)) / span, 2) : 0.0;
    for (int k = 0; k < nu; ++k)
      if (range[k] > 1e-12)
        d2 += std::pow((dense.control(i)[k] - dense.control(i - 1)[k]) / range[k], 2);
    s[i] = s[i - 1] + std::sqrt(d2);
  }
  Trajectory out(dense.state_names(), dense.control_names(), dense.has_costates());
  std::size_t last = 0;
  out.append(dense.phase(0), dense.time(0), dense.state(0), dense.control(0), dense.costate(0));
  for (int j = 1; j < n; ++j) {
    const double target = s.back() * j / (n - 1);
    std::size_t i = std::lower_bound(s.begin() + last + 1, s.end(), target) - s.begin();
    if (i >= m) i = m - 1;
    if (i > last + 1 && target - s[i - 1] < s[i] - target) --i;
    // Leave room for the samples still to come, and end on the last one.
    i = std::min(i, m - static_cast<std::size_t>(n - j));
    if (j == n - 1) i = m - 1;
    out.append(dense.phase(i), dense.time(i), dense.state(i), dense.control(i), dense.costate(i));
    last = i;
  }
  return out;
}

}  // namespace fieldguide::detail
