#include "fieldguide/guidance/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

namespace {

// End-point quantities of a flight assembled from legs.
void finish(const Problem& problem, double t, const std::vector<double>& x, double lagrange,
            SimulationResult& total) {
  total.final_time = t;
  total.final_state = x;
  total.lagrange = lagrange;
  total.objective = problem.mayer<double>(t, x, {}) + lagrange;
  total.terminal.assign(problem.sizes().terminal, 0.0);
  total.terminal_inequality.assign(problem.sizes().terminal_inequality, 0.0);
  problem.terminal<double>(t, x, {}, total.terminal);
  problem.terminal_inequality<double>(t, x, {}, total.terminal_inequality);
}

// Appends a leg's record and work to the flight so far.
void append_leg(const SimulationResult& r, SimulationResult& total, double& lagrange) {
  for (std::size_t i = 0; i < r.trajectory.size(); ++i)
    total.trajectory.append(0, r.trajectory.time(i), r.trajectory.state(i),
                            r.trajectory.control(i));
  lagrange += r.lagrange;
  total.stats.steps += r.stats.steps;
  total.stats.evaluations += r.stats.evaluations;
  if (total.path_max.empty()) total.path_max = r.path_max;
  for (std::size_t i = 0; i < r.path_max.size(); ++i)
    total.path_max[i] = std::max(total.path_max[i], r.path_max[i]);
}

// Integrates in legs between disturbances, concatenating the legs' records
// and accumulating the running cost.
SimulationResult fly(const Problem& problem, const ControlLaw& law, std::span<const double> x0,
                     double t_end, const std::vector<double>& jump_times,
                     const std::vector<Disturbance>& jumps, const ClosedLoopOptions& options,
                     const std::function<double(double, std::span<const double>)>& stop) {
  const ProblemInfo& info = problem.info();
  double t = info.initial_time;
  std::vector<double> x(x0.begin(), x0.end());
  SimulationResult total;
  total.trajectory = Trajectory(info.state_names, info.control_names);
  double lagrange = 0.0;
  for (std::size_t leg = 0; leg <= jump_times.size(); ++leg) {
    const double leg_end = leg < jump_times.size() ? std::min(jump_times[leg], t_end) : t_end;
    SimulationOptions so;
    so.ode = options.ode;
    so.start_time = t;
    so.stop_when = stop;
    SimulationResult r = simulate(problem, law, std::vector<double>{leg_end}, x, {}, so);
    append_leg(r, total, lagrange);
    x = r.final_state;
    t = r.final_time;
    if (!r.ok()) {
      total.status = r.status;
      total.message = r.message;
      break;
    }
    if (r.stopped || leg == jump_times.size() || t >= t_end) {
      total.stopped = r.stopped;
      break;
    }
    const Disturbance& d = jumps[leg];
    for (std::size_t i = 0; i < x.size() && i < d.relative.size(); ++i)
      x[i] += d.relative[i] * x[i];
  }
  finish(problem, t, x, lagrange, total);
  return total;
}

// The terminal event as a stop function: armed once the flight is on the
// near side (direction·Ψ_k < 0), it then falls through zero where Ψ_k
// crosses in `direction`; a flight that starts on the manifold (the AOTV
// enters at h0) is not stopped by leaving it.
using StopFunction = std::function<double(double, std::span<const double>)>;
StopFunction manifold_stop(const Problem& problem) {
  const TerminalEvent ev = problem.info().terminal_event;
  auto armed = std::make_shared<bool>(false);
  auto psi = std::make_shared<std::vector<double>>(problem.sizes().terminal);
  return [&problem, ev, armed, psi](double t, std::span<const double> x) {
    problem.terminal<double>(t, x, {}, *psi);
    const double s = ev.direction * (*psi)[ev.constraint];
    if (s < 0.0) *armed = true;
    return *armed ? -s : 1.0;
  };
}

std::vector<double> times_of(const std::vector<Disturbance>& d, double t0, double tf) {
  std::vector<double> t;
  for (const Disturbance& j : d) {
    if (!(j.fraction > 0 && j.fraction < 1))
      throw Error("closed loop: a disturbance fraction must be in (0, 1)");
    t.push_back(t0 + j.fraction * (tf - t0));
  }
  if (!std::is_sorted(t.begin(), t.end()))
    throw Error("closed loop: disturbances must be given in time order");
  return t;
}

SimulationResult hold_flight(const Problem& problem, const FeedbackLaw& law,
                             std::span<const double> x0, double t_end,
                             const std::vector<double>& jump_times,
                             const ClosedLoopOptions& options, bool free_tf,
                             const StopFunction& manifold) {
  const ProblemInfo& info = problem.info();
  const int nu = problem.sizes().controls;
  double t = info.initial_time;
  std::vector<double> x(x0.begin(), x0.end()), u(nu);
  SimulationResult total;
  total.trajectory = Trajectory(info.state_names, info.control_names);
  std::size_t next_jump = 0;
  double lagrange = 0.0;
  FeedbackLaw::Workspace ws = law.workspace();
  while (t < t_end - 1e-12) {
    double tgo;
    law.evaluate(t, x, u, tgo, ws);
    double t1 = std::min(t_end, t + options.hold_period);
    bool last = false;
    if (free_tf && !manifold) {
      if (!(tgo > 1e-12)) {
        total.stopped = true;
        break;
      }
      if (t + tgo <= t1) t1 = t + tgo, last = true;  // the last, shorter hold interval
    }
    if (next_jump < jump_times.size() && jump_times[next_jump] < t1)
      t1 = jump_times[next_jump], last = false;
    SimulationOptions so;
    so.ode = options.ode;
    so.start_time = t;
    so.stop_when = manifold;
    const ControlLaw frozen = constant_control(u);
    const SimulationResult r = simulate(problem, frozen, std::vector<double>{t1}, x, {}, so);
    append_leg(r, total, lagrange);
    if (!r.ok()) {
      total.status = r.status;
      total.message = r.message;
      break;
    }
    x = r.final_state;
    t = r.stopped ? r.final_time : t1;
    if (r.stopped) {
      total.stopped = true;
      break;
    }
    if (next_jump < jump_times.size() && std::abs(t - jump_times[next_jump]) < 1e-12) {
      const Disturbance& d = options.disturbances[next_jump++];
      for (std::size_t i = 0; i < x.size() && i < d.relative.size(); ++i)
        x[i] += d.relative[i] * x[i];
    }
    if (last) {
      total.stopped = true;
      break;
    }
  }
  finish(problem, t, x, lagrange, total);
  if (free_tf && !total.stopped && total.ok()) {
    total.status = OdeStatus::StepLimit;
    total.message = manifold ? "the flight never crossed the terminal manifold"
                             : "the predicted time-to-go never reached zero";
  }
  return total;
}

// Where a flight is, and what is left of its disturbances.
struct FlightState {
  double t;
  std::vector<double> x;
  std::size_t next_jump = 0;
  double lagrange = 0.0;
};

// Flies the held controls `level` from s until `stop` falls to zero (null:
// until t_end), through the disturbances due on the way. False when the
// integration failed or reached t_end without stopping.
bool fly_held(const Problem& problem, const std::vector<double>& level, const StopFunction& stop,
              double t_end, double max_step, const std::vector<double>& jump_times,
              const ClosedLoopOptions& options, FlightState& s, SimulationResult& total) {
  const ControlLaw hold = constant_control(level);
  while (true) {
    const bool jump_next = s.next_jump < jump_times.size() && jump_times[s.next_jump] < t_end;
    const double leg_end = jump_next ? jump_times[s.next_jump] : t_end;
    SimulationOptions so;
    so.ode = options.ode;
    // The stop is looked for at step ends only, and under a constant control
    // the steps can be long enough to step over the zero and on to where an
    // extrapolated prediction turns positive again.
    so.ode.max_step = std::min(so.ode.max_step, max_step);
    so.start_time = s.t;
    so.stop_when = stop;
    const SimulationResult r = simulate(problem, hold, std::vector<double>{leg_end}, s.x, {}, so);
    append_leg(r, total, s.lagrange);
    s.x = r.final_state;
    s.t = r.final_time;
    if (!r.ok()) {
      total.status = r.status;
      total.message = r.message;
      return false;
    }
    if (r.stopped) return true;
    if (!jump_next) return false;
    const Disturbance& d = options.disturbances[s.next_jump++];
    for (std::size_t i = 0; i < s.x.size() && i < d.relative.size(); ++i)
      s.x[i] += d.relative[i] * s.x[i];
  }
}

// A switch-time law's flight: each arc's controls held until its predicted
// time-to-switch falls to zero (an arc already over when reached is passed
// by), the last one until its own prediction, the manifold or the fixed
// final time ends the flight.
SimulationResult arc_flight(const Problem& problem, const FeedbackLaw& law,
                            std::span<const double> x0, double t_end,
                            const std::vector<double>& jump_times, const ClosedLoopOptions& options,
                            bool free_tf, const StopFunction& manifold) {
  const ProblemInfo& info = problem.info();
  FlightState s{info.initial_time, std::vector<double>(x0.begin(), x0.end())};
  SimulationResult total;
  total.trajectory = Trajectory(info.state_names, info.control_names);
  FeedbackLaw::Workspace ws = law.workspace();
  const int arcs = static_cast<int>(law.arcs().size());
  bool ended = false;
  const double max_step = (t_end - info.initial_time) / 100;  // 2 % of the predicted flight
  const StopFunction switch_stop = [&law, &ws](double t, std::span<const double> x) {
    return law.time_to_switch(t, x, ws);
  };
  for (int k = 0; k < arcs; ++k) {
    ws.arc = k;
    const bool last = k + 1 == arcs;
    // The fixed final time ends the last arc; a manifold crossing ends it
    // where the problem says the flight is over.
    StopFunction stop = !last ? switch_stop : manifold ? manifold : free_tf ? switch_stop : nullptr;
    const bool predicted = stop && !(last && manifold);
    if (predicted && !(switch_stop(s.t, s.x) > 0.0)) {
      ended = last;  // the arc is over before it began
      continue;
    }
    const bool stopped = fly_held(problem, law.arcs()[k].control, stop, t_end, max_step, jump_times,
                                  options, s, total);
    if (stopped && !last) continue;
    // The end of the flight: stopped by its rule, or at a fixed final time
    // reached in any arc; anything else is a failure.
    ended = total.ok() && (stopped || !free_tf);
    break;
  }
  finish(problem, s.t, s.x, s.lagrange, total);
  total.stopped = ended && free_tf;
  if (total.ok() && !ended) {
    total.status = OdeStatus::StepLimit;
    total.message = manifold ? "the flight never crossed the terminal manifold"
                             : "a predicted time-to-switch never reached zero";
  }
  return total;
}

// The verdict on a finished flight: its miss, its inequality violation and
// whether both are within the tolerance. A flight that did not integrate to
// its end rule is IntegrationFailed whatever its residuals say: its end
// point is wherever the integrator gave up.
void judge(ClosedLoopResult& out, double tolerance) {
  out.tolerance = tolerance;
  out.miss = 0.0;
  for (double v : out.flight.terminal) out.miss = std::max(out.miss, std::abs(v));
  out.inequality_violation = 0.0;
  for (double g : out.flight.terminal_inequality)
    out.inequality_violation = std::max(out.inequality_violation, g);
  // NaN residuals fail every comparison and so count as a miss.
  const bool within = out.miss <= tolerance && out.inequality_violation <= tolerance;
  out.status = !out.integrated() ? FlightStatus::IntegrationFailed
               : within          ? FlightStatus::Reached
                                 : FlightStatus::Missed;
}

}  // namespace

ClosedLoopResult fly_closed_loop(const Problem& problem, const FeedbackLaw& law,
                                 std::span<const double> x0, const ClosedLoopOptions& options) {
  const ProblemInfo& info = problem.info();
  if (info.phases.size() != 1) throw Error("closed loop: only single-phase problems are supported");
  if (!(options.target_tolerance > 0.0 && std::isfinite(options.target_tolerance)))
    throw Error("closed loop: target_tolerance must be a positive number, not " +
                    std::to_string(options.target_tolerance),
                "the guidance target is 1e-3");
  const double t0 = info.initial_time;
  std::vector<double> u(problem.sizes().controls);
  double tgo0 = 0;
  FeedbackLaw::Workspace ws = law.workspace();  // the control and the stop rule take turns
  law.evaluate(t0, x0, u, tgo0, ws);
  ClosedLoopResult out;
  const Interval& dur = info.phases[0].duration;
  const bool free_tf = !dur.is_fixed();
  if (free_tf && !law.has_time_to_go())
    throw Error("closed loop: the final time is free but the law predicts no time-to-go",
                "fit the law with a t_go response");
  out.predicted_final_time = free_tf ? t0 + tgo0 : t0 + dur.lower;
  if (!(out.predicted_final_time > t0))
    throw Error("closed loop: the law predicts no flight time from this state (t_go = " +
                    std::to_string(tgo0) + ")",
                "the initial state is probably far outside the field the law was fitted on");
  out.disturbance_times = times_of(options.disturbances, t0, out.predicted_final_time);
  ControlLaw cl = [&law, &ws](int, double t, std::span<const double> x, std::span<double> uu) {
    double tgo;
    law.evaluate(t, x, uu, tgo, ws);
  };
  out.end = options.end.value_or(info.terminal_event.ends_flight ? FlightEnd::Manifold
                                                                 : FlightEnd::TimeToGo);
  if (out.end == FlightEnd::Manifold && !info.terminal_event.defined())
    throw Error("closed loop: '" + problem.id() + "' declares no terminal event to end on",
                "end the flight on the predicted time-to-go (t_go)");
  if (!free_tf) out.end = FlightEnd::TimeToGo;  // the fixed final time ends it
  StopFunction stop, manifold;
  if (free_tf && out.end == FlightEnd::Manifold) {
    stop = manifold = manifold_stop(problem);
  } else if (free_tf) {
    stop = [&law, &u, &ws](double t, std::span<const double> x) {
      double tgo;
      law.evaluate(t, x, u, tgo, ws);
      return tgo;
    };
  }
  const double t_end = free_tf ? t0 + options.max_time_factor * (out.predicted_final_time - t0)
                               : out.predicted_final_time;
  if (law.form() == LawForm::SwitchTimes) {
    if (options.hold_period > 0)
      throw Error(
          "closed loop: a switch-time law is flown continuously; a hold period is not "
          "supported",
          "fly it with hold_period = 0");
    out.flight =
        arc_flight(problem, law, x0, t_end, out.disturbance_times, options, free_tf, manifold);
    judge(out, options.target_tolerance);
    return out;
  }
  if (options.hold_period > 0) {
    // Zero-order hold: integrate hold interval by hold interval with the
    // control frozen at the interval's start; stop when t_go ≤ 0 there (or
    // where the manifold is crossed).
    out.flight =
        hold_flight(problem, law, x0, t_end, out.disturbance_times, options, free_tf, manifold);
    judge(out, options.target_tolerance);
    return out;
  }
  out.flight =
      fly(problem, cl, x0, t_end, out.disturbance_times, options.disturbances, options, stop);
  if (free_tf && out.flight.ok() && !out.flight.stopped) {
    out.flight.status = OdeStatus::StepLimit;
    out.flight.message = std::string(manifold ? "the flight never crossed the terminal manifold"
                                              : "the predicted time-to-go never reached zero") +
                         " within " + std::to_string(options.max_time_factor) +
                         " x the predicted flight time";
  }
  judge(out, options.target_tolerance);
  return out;
}

const char* to_string(FlightEnd end) {
  switch (end) {
    case FlightEnd::TimeToGo: return "t_go";
    case FlightEnd::Manifold: return "manifold";
  }
  return "?";
}

const char* to_string(FlightStatus status) {
  switch (status) {
    case FlightStatus::Reached: return "reached";
    case FlightStatus::Missed: return "missed";
    case FlightStatus::IntegrationFailed: return "integration-failed";
  }
  return "?";
}

FlightEnd flight_end_from_string(const std::string& text) {
  for (FlightEnd e : {FlightEnd::TimeToGo, FlightEnd::Manifold})
    if (text == to_string(e)) return e;
  throw Error("unknown flight end '" + text + "'", "use t_go or manifold");
}

SimulationResult fly_open_loop(const Problem& problem, const Trajectory& program,
                               std::span<const double> x0, const ClosedLoopOptions& options) {
  const double t0 = problem.info().initial_time, tf = program.final_time();
  return fly(problem, control_from_trajectory(program), x0, tf,
             times_of(options.disturbances, t0, tf), options.disturbances, options, nullptr);
}

}  // namespace fieldguide
