#include "fieldguide/transcribe/bang_bang_arcs.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

double BangBangArcs::final_time() const {
  return std::accumulate(durations.begin(), durations.end(), start_time);
}

std::string BangBangArcs::structure(const std::vector<std::string>& names) const {
  auto name = [&names](int c) {
    return c < static_cast<int>(names.size()) ? names[c] : "u" + std::to_string(c + 1);
  };
  std::string s;
  if (controls.empty()) return s;
  const std::vector<double>& first = controls.front();
  for (std::size_t c = 0; c < first.size(); ++c) {
    // The level of control c on the first arc against its other level; a
    // control that never switches is given by its value.
    double other = first[c];
    for (const auto& arc : controls)
      if (arc[c] != first[c]) other = arc[c];
    const std::string level = other == first[c]  ? " = " + std::to_string(first[c])
                              : first[c] > other ? " +"
                                                 : " -";
    s += (c ? ", " : "") + name(static_cast<int>(c)) + level;
  }
  s += " |";
  for (std::size_t k = 0; k < switched.size(); ++k) s += (k ? ", " : " ") + name(switched[k]);
  return s;
}

bool BangBangArcs::same_structure(const BangBangArcs& other) const {
  return switched == other.switched && !controls.empty() && !other.controls.empty() &&
         controls.front() == other.controls.front();
}

namespace {

// Samples off the bounds tolerated around one switch or at either end.
constexpr int kSmear = 2;

struct Crossing {
  double time;
  int control;
  bool operator<(const Crossing& o) const {
    return time < o.time || (time == o.time && control < o.control);
  }
};

// −1 at the lower bound, +1 at the upper, 0 in between.
int side_of(double u, Interval b, double saturation) {
  const double band = saturation * (b.upper - b.lower);
  return u <= b.lower + band ? -1 : u >= b.upper - band ? 1 : 0;
}

// Where u crosses the middle of its bounds between samples i and j (i < j),
// by linear interpolation on the first sample pair that brackets it.
double crossing_time(const Trajectory& tr, int c, std::size_t i, std::size_t j, double mid) {
  for (std::size_t k = i; k < j; ++k) {
    const double a = tr.control(k)[c] - mid, b = tr.control(k + 1)[c] - mid;
    if (a * b <= 0 && a != b) return tr.time(k) + a / (a - b) * (tr.time(k + 1) - tr.time(k));
  }
  return 0.5 * (tr.time(i) + tr.time(j));
}

std::string control_error(const std::string& name, double t) {
  return "bang-bang arcs: control '" + name + "' is off its bounds for more than " +
         std::to_string(kSmear) + " samples in a row near t = " + std::to_string(t);
}

// Control c's switches along the trajectory, and its side on the first arc.
int control_switches(const Trajectory& tr, int c, Interval b, double saturation,
                     const std::string& name, std::vector<Crossing>& out) {
  const double mid = 0.5 * (b.lower + b.upper);
  int first = 0, side = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const int s = side_of(tr.control(i)[c], b, saturation);
    if (s == 0) continue;
    if (side == 0) {
      if (i > kSmear) throw Error(control_error(name, tr.time(i)), "solve it by collocation");
      first = side = s, at = i;
      continue;
    }
    if (i - at - 1 > kSmear)
      throw Error(control_error(name, tr.time(i)), "solve it by collocation");
    if (s != side) out.push_back({crossing_time(tr, c, at, i, mid), c});
    side = s, at = i;
  }
  if (side == 0 || tr.size() - at - 1 > kSmear)
    throw Error(control_error(name, tr.final_time()),
                "a switch-time law is for controls that are bang-bang throughout");
  return first;
}

}  // namespace

BangBangArcs bang_bang_arcs(const Problem& problem, const Trajectory& tr, double saturation) {
  const ProblemInfo& info = problem.info();
  if (info.phases.size() != 1)
    throw Error("bang-bang arcs: only single-phase problems are supported");
  if (tr.size() < 2) throw Error("bang-bang arcs: the trajectory has fewer than two samples");
  const int nu = problem.sizes().controls;
  if (nu == 0) throw Error("bang-bang arcs: the problem has no control");
  std::vector<Crossing> crossings;
  std::vector<double> level(nu);
  for (int c = 0; c < nu; ++c) {
    const Interval b = info.phases[0].control_bounds.at(c);
    if (!std::isfinite(b.lower) || !std::isfinite(b.upper) || !(b.lower < b.upper))
      throw Error("bang-bang arcs: control '" + info.control_names[c] +
                      "' needs finite bounds lower < upper",
                  "bound the control in the problem's phase");
    level[c] = control_switches(tr, c, b, saturation, info.control_names[c], crossings) < 0
                   ? b.lower
                   : b.upper;
  }
  std::sort(crossings.begin(), crossings.end());
  BangBangArcs arcs;
  arcs.start_time = tr.initial_time();
  const auto x0 = tr.state(0);
  arcs.initial_state.assign(x0.begin(), x0.end());
  double t = arcs.start_time;
  for (const Crossing& k : crossings) {
    arcs.controls.push_back(level);
    arcs.durations.push_back(std::max(0.0, k.time - t));
    arcs.switched.push_back(k.control);
    const Interval b = info.phases[0].control_bounds[k.control];
    level[k.control] = level[k.control] == b.lower ? b.upper : b.lower;
    t = std::max(t, k.time);
  }
  arcs.controls.push_back(level);
  arcs.durations.push_back(std::max(0.0, tr.final_time() - t));
  return arcs;
}

SimulationResult fly_arcs(const Problem& problem, const BangBangArcs& arcs, const OdeOptions& ode,
                          bool record) {
  const ProblemInfo& info = problem.info();
  SimulationResult total;
  total.trajectory = Trajectory(info.state_names, info.control_names);
  std::vector<double> x = arcs.initial_state;
  double t = arcs.start_time, lagrange = 0.0;
  SimulationResult last;
  for (std::size_t k = 0; k < arcs.durations.size(); ++k) {
    // Nothing to fly below the round-off limit of t (an integrator cannot
    // take a step that short).
    if (arcs.durations[k] <=
        64 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t)))
      continue;
    SimulationOptions so;
    so.ode = ode;
    so.start_time = t;
    so.record = record;
    last = simulate(problem, constant_control(arcs.controls[k]),
                    std::vector<double>{t + arcs.durations[k]}, x, {}, so);
    for (std::size_t i = 0; i < last.trajectory.size(); ++i)
      total.trajectory.append(0, last.trajectory.time(i), last.trajectory.state(i),
                              last.trajectory.control(i));
    total.stats.steps += last.stats.steps;
    total.stats.evaluations += last.stats.evaluations;
    lagrange += last.lagrange;
    if (!last.ok()) break;
    x = last.final_state;
    t = last.final_time;
  }
  if (last.final_state.empty()) {  // no arc of positive length
    total.status = OdeStatus::StepLimit;
    total.message = "bang-bang arcs: no arc has a positive length";
    return total;
  }
  Trajectory flown = std::move(total.trajectory);
  const OdeStats stats = total.stats;
  total = std::move(last);
  total.trajectory = std::move(flown);
  total.stats = stats;
  total.objective += lagrange - total.lagrange;
  total.lagrange = lagrange;
  return total;
}

namespace {

// What solve_switch_times drives to zero: Ψ, then the distance from a fixed
// final time. NaN entries when the flight fails.
Eigen::VectorXd residual_of(const Problem& problem, const BangBangArcs& arcs,
                            const OdeOptions& ode) {
  const Interval duration = problem.info().phases[0].duration;
  const int m = problem.sizes().terminal;
  Eigen::VectorXd r(m + (duration.is_fixed() ? 1 : 0));
  const SimulationResult f = fly_arcs(problem, arcs, ode, false);
  if (!f.ok()) return Eigen::VectorXd::Constant(r.size(), std::nan(""));
  for (int i = 0; i < m; ++i) r(i) = f.terminal[i];
  if (duration.is_fixed()) r(m) = arcs.final_time() - arcs.start_time - duration.lower;
  return r;
}

Eigen::MatrixXd jacobian_of(const Problem& problem, const BangBangArcs& arcs,
                            const SwitchTimeOptions& o, Eigen::Index rows) {
  const Eigen::Index n = static_cast<Eigen::Index>(arcs.durations.size());
  Eigen::MatrixXd J(rows, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    BangBangArcs plus = arcs, minus = arcs;
    // One-sided at a zero-length arc: it cannot be shortened.
    const double down = std::min(o.step, arcs.durations[k]);
    plus.durations[k] += o.step;
    minus.durations[k] -= down;
    J.col(k) =
        (residual_of(problem, plus, o.ode) - residual_of(problem, minus, o.ode)) / (o.step + down);
  }
  return J;
}

double worst(const Eigen::VectorXd& r) {
  return r.hasNaN() ? kInf : r.cwiseAbs().maxCoeff();
}

// The largest terminal inequality violation of the arcs as flown.
double inequality_violation(const Problem& problem, const BangBangArcs& arcs,
                            const OdeOptions& ode) {
  double g = 0.0;
  for (double v : fly_arcs(problem, arcs, ode, false).terminal_inequality) g = std::max(g, v);
  return g;
}

}  // namespace

SwitchTimeSolve solve_switch_times(const Problem& problem, BangBangArcs& arcs,
                                   const SwitchTimeOptions& o) {
  if (arcs.durations.empty() || arcs.controls.size() != arcs.durations.size())
    throw Error("switch times: the arcs are empty or inconsistent");
  SwitchTimeSolve out;
  Eigen::VectorXd r = residual_of(problem, arcs, o.ode);
  for (; out.iterations < o.max_iterations && !(worst(r) <= o.tolerance); ++out.iterations) {
    if (r.hasNaN()) break;
    const Eigen::MatrixXd J = jacobian_of(problem, arcs, o, r.size());
    const Eigen::VectorXd step = -J.completeOrthogonalDecomposition().solve(r);
    // Backtrack until the residual falls and no duration turns negative.
    double alpha = 1.0;
    BangBangArcs trial = arcs;
    Eigen::VectorXd rt;
    for (int halving = 0; halving < 30; ++halving, alpha *= 0.5) {
      trial = arcs;
      bool negative = false;
      for (std::size_t k = 0; k < arcs.durations.size(); ++k) {
        trial.durations[k] += alpha * step(static_cast<Eigen::Index>(k));
        negative = negative || trial.durations[k] < 0.0;
      }
      if (negative) continue;
      rt = residual_of(problem, trial, o.ode);
      if (worst(rt) < worst(r)) break;
    }
    if (!(rt.size() == r.size() && worst(rt) < worst(r))) {
      out.message = "no step reduces the residual (the structure may be wrong for this start)";
      break;
    }
    arcs = std::move(trial);
    r = rt;
  }
  out.residual = std::max(worst(r), inequality_violation(problem, arcs, o.ode));
  out.converged = out.residual <= o.tolerance;
  if (!out.converged && out.message.empty())
    out.message = r.hasNaN() ? "the arcs could not be flown"
                             : "the residual is still " + std::to_string(out.residual) + " after " +
                                   std::to_string(out.iterations) + " iterations";
  return out;
}

}  // namespace fieldguide
