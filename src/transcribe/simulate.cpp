#include "fieldguide/transcribe/simulate.hpp"

#include <algorithm>
#include <cmath>

namespace fieldguide {

namespace {

bool any_state_bounds(const ProblemInfo& info) {
  for (const PhaseInfo& ph : info.phases)
    for (const Interval& b : ph.state_bounds)
      if (b.lower > -kInf || b.upper < kInf) return true;
  return false;
}

// Raises each state's recorded excess past its phase's bounds to x's.
void track_bound_excess(const PhaseInfo& phase, std::span<const double> x,
                        std::vector<double>& excess) {
  for (std::size_t i = 0; i < phase.state_bounds.size() && i < x.size(); ++i) {
    const Interval& b = phase.state_bounds[i];
    excess[i] = std::max({excess[i], x[i] - b.upper, b.lower - x[i]});
  }
}

// The junction conditions at the end of `phase` unless it is the last one.
void record_junction(const Problem& problem, int phase, double t, std::span<const double> x,
                     std::span<const double> p, std::vector<double>& out) {
  const ProblemSizes& sz = problem.sizes();
  const int n = sz.junction + sz.junction_inequality;
  if (n == 0 || phase + 1 >= static_cast<int>(problem.info().phases.size())) return;
  std::vector<double> z{t};
  z.insert(z.end(), x.begin(), x.end());
  z.insert(z.end(), p.begin(), p.end());
  out.resize(out.size() + n);
  problem.evaluate_junction<double>(phase, z, std::span<double>(out).last(n));
}

}  // namespace

namespace {

void check_simulate_inputs(const Problem& problem, std::span<const double> phase_end,
                           std::span<const double> x0, std::span<const double> p, double t_start) {
  const ProblemSizes& sz = problem.sizes();
  const ProblemInfo& info = problem.info();
  if (static_cast<int>(x0.size()) != sz.states)
    throw Error("simulate: initial state has " + std::to_string(x0.size()) + " entries, '" +
                info.id + "' has " + std::to_string(sz.states) + " states");
  if (static_cast<int>(p.size()) != sz.parameters)
    throw Error("simulate: '" + info.id + "' needs " + std::to_string(sz.parameters) +
                " parameters, got " + std::to_string(p.size()));
  if (phase_end.empty() || phase_end.size() > info.phases.size())
    throw Error("simulate: '" + info.id + "' has " + std::to_string(info.phases.size()) +
                " phase(s); " + std::to_string(phase_end.size()) + " end times given");
  double t_prev = t_start;
  for (double te : phase_end) {
    if (!std::isfinite(te) || te < t_prev)
      throw Error("simulate: phase end times must be finite and non-decreasing from t0 = " +
                  std::to_string(t_start));
    t_prev = te;
  }
}

// The cost, Ψ and g at the end of a flight that reached it.
void finish(const Problem& problem, double t, std::span<const double> z, std::span<const double> p,
            SimulationResult& res) {
  const ProblemSizes& sz = problem.sizes();
  const int nx = sz.states;
  res.final_time = t;
  res.final_state.assign(z.begin(), z.begin() + nx);
  res.lagrange = z[nx];
  res.objective = problem.mayer<double>(t, res.final_state, p) + res.lagrange;
  res.terminal.assign(sz.terminal, 0.0);
  res.terminal_inequality.assign(sz.terminal_inequality, 0.0);
  problem.terminal<double>(t, res.final_state, p, res.terminal);
  problem.terminal_inequality<double>(t, res.final_state, p, res.terminal_inequality);
  if (!std::isfinite(res.objective)) {
    res.status = OdeStatus::NonFinite;
    res.message = "the objective is not finite at the final state";
  }
}

// One phase from t to t1 on the augmented state z = [x, ∫L] (updated), each
// sample handed to record(phase, t, x).
template <class Record>
OdeResult<double> fly_phase(const Problem& problem, const ControlLaw& control, int phase, double t,
                            double t1, std::vector<double>& z, std::span<const double> p,
                            const SimulationOptions& options, Record& record) {
  const int nx = problem.sizes().states;
  std::vector<double> uu(problem.sizes().controls);
  auto rhs = [&](double tt, std::span<const double> zz, std::span<double> dz) {
    std::span<const double> x = zz.first(nx);
    control(phase, tt, x, uu);
    problem.dynamics<double>(phase, tt, x, uu, p, dz.first(nx));
    dz[nx] = problem.lagrange<double>(phase, tt, x, uu, p);
  };
  record(phase, t, std::span<const double>(z).first(nx));
  std::vector<double> xs(nx + 1);
  double next_out = t + options.output_step;
  auto observer = [&](const DenseStep<double>& step) {
    if (options.output_step > 0.0) {
      while (next_out < step.t1() - 1e-12 * std::abs(step.t1())) {
        step.evaluate(next_out, xs);
        record(phase, next_out, std::span<const double>(xs).first(nx));
        next_out += options.output_step;
      }
    } else {
      record(phase, step.t1(), step.x1.first(nx));
    }
  };
  if (!options.stop_when)
    return integrate_dopri5<double>(rhs, t, t1, std::span<const double>(z), options.ode, observer);
  auto event = [&](double tt, std::span<const double> zz) {
    return options.stop_when(tt, zz.first(nx));
  };
  return integrate_dopri5<double>(rhs, t, t1, std::span<const double>(z), options.ode, observer,
                                  event);
}

}  // namespace

SimulationResult simulate(const Problem& problem, const ControlLaw& control,
                          std::span<const double> phase_end, std::span<const double> x0,
                          std::span<const double> p, const SimulationOptions& options) {
  const ProblemSizes& sz = problem.sizes();
  const ProblemInfo& info = problem.info();
  const int nx = sz.states, nu = sz.controls;
  const double t_start = options.start_time.value_or(info.initial_time);
  check_simulate_inputs(problem, phase_end, x0, p, t_start);
  SimulationResult res;
  if (options.record) res.trajectory = Trajectory(info.state_names, info.control_names);
  // Augmented state [x, ∫L]: the Lagrange term is integrated with the same error control.
  std::vector<double> z(x0.begin(), x0.end());
  z.push_back(0.0);
  std::vector<double> u(nu), c(sz.path, 0.0);
  res.path_max.assign(sz.path, -kInf);
  res.state_bound_excess.assign(nx, 0.0);
  const bool bounded = any_state_bounds(info);
  // Samples feed the trajectory, the path-constraint peaks and the state
  // bounds' excess; a cost-only run of an unconstrained problem needs none of
  // them, so skips the extra control calls.
  const bool sampling = options.record || sz.path > 0 || bounded;
  auto record = [&](int phase, double t, std::span<const double> x) {
    if (!sampling) return;
    if (bounded) track_bound_excess(info.phases[phase], x, res.state_bound_excess);
    // The bounds need x alone: a cost-only run without path constraints (the
    // swarm's fitness) skips the control call.
    if (!options.record && sz.path == 0) return;
    control(phase, t, x, u);
    if (sz.path > 0) {
      problem.path<double>(phase, t, x, u, p, c);
      // A NaN constraint is no evidence it holds: it counts as violated.
      for (int i = 0; i < sz.path; ++i)
        res.path_max[i] = std::isnan(c[i]) ? kInf : std::max(res.path_max[i], c[i]);
    }
    if (options.record) res.trajectory.append(phase, t, x, u);
  };
  double t = t_start;
  for (std::size_t k = 0; k < phase_end.size(); ++k) {
    const int phase = static_cast<int>(k);
    const double t1 = phase_end[k];
    if (t1 == t) {  // a phase of zero length still ends at its junction
      record_junction(problem, phase, t, std::span<const double>(z).first(nx), p, res.junction);
      continue;
    }
    const OdeResult<double> r = fly_phase(problem, control, phase, t, t1, z, p, options, record);
    res.stats.steps += r.stats.steps;
    res.stats.rejected += r.stats.rejected;
    res.stats.evaluations += r.stats.evaluations;
    z = r.x;
    if (r.status == OdeStatus::Event) {
      res.stopped = true;
      if (options.record) record(phase, r.t, std::span<const double>(z).first(nx));
      t = r.t;
      break;
    }
    if (!r.ok()) {
      res.status = r.status;
      res.message = "phase " + std::to_string(k) + " (" + info.phases[k].name + "): " + r.message;
      res.final_time = r.t;
      res.final_state.assign(z.begin(), z.begin() + nx);
      return res;
    }
    if (options.output_step > 0.0) record(phase, t1, std::span<const double>(z).first(nx));
    t = t1;
    record_junction(problem, phase, t, std::span<const double>(z).first(nx), p, res.junction);
  }
  finish(problem, t, z, p, res);
  return res;
}

ControlLaw constant_control(std::vector<double> u) {
  return [u = std::move(u)](int, double, std::span<const double>, std::span<double> out) {
    std::copy(u.begin(), u.end(), out.begin());
  };
}

ControlLaw control_from_trajectory(Trajectory controls) {
  return [traj = std::move(controls)](int, double t, std::span<const double>, std::span<double> u) {
    const std::vector<double> v = traj.control_at(t);
    std::copy(v.begin(), v.end(), u.begin());
  };
}

}  // namespace fieldguide
