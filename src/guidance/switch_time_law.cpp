// Fitting a switch-time law (LawForm::SwitchTimes): every extremal of the
// field read as bang-bang arcs, its switch times solved exactly, its arcs
// sampled, and one kriging model per arc of the time left to that arc's end.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/feedback_law.hpp"

namespace fieldguide {

namespace {

// The extremals' arcs with their switch times solved, one structure for all;
// those whose solve failed are named in `warnings` and left out.
std::vector<BangBangArcs> solved_arcs(const Problem& problem, const ExtremalField& field,
                                      const FeedbackLawOptions& options,
                                      std::vector<std::string>& warnings) {
  const std::vector<std::string>& names = problem.info().control_names;
  std::vector<BangBangArcs> solved;
  BangBangArcs first;
  int first_index = -1;
  for (std::size_t e = 0; e < field.extremals.size(); ++e) {
    const Extremal& x = field.extremals[e];
    if (!x.ok() || (options.only_extremal && !options.only_extremal(static_cast<int>(e)))) continue;
    BangBangArcs arcs;
    try {
      arcs = bang_bang_arcs(problem, x.trajectory);
    } catch (const Error& err) {
      throw Error("feedback law: extremal " + std::to_string(x.index) + ": " + err.what(),
                  "a switch-time law needs bang-bang controls; fit a kriging law instead");
    }
    if (first_index < 0) {
      first = arcs, first_index = x.index;
    } else if (!arcs.same_structure(first)) {
      throw Error("feedback law: extremal " + std::to_string(first_index) + " switches as '" +
                      first.structure(names) + "' and extremal " + std::to_string(x.index) +
                      " as '" + arcs.structure(names) +
                      "': a switch-time law needs every extremal to switch the same way",
                  "shrink the uncertainty box so that one structure covers it, or fit a "
                  "kriging law (switching_<control> responses)");
    }
    const SwitchTimeSolve st = solve_switch_times(problem, arcs, options.switch_times);
    if (!st.converged) {
      warnings.push_back("extremal " + std::to_string(x.index) +
                         ": its switch times were not solved (" + st.message +
                         "); left out of the law");
      continue;
    }
    solved.push_back(std::move(arcs));
  }
  if (solved.empty())
    throw Error("feedback law: no extremal's switch times could be solved" +
                    (warnings.empty() ? std::string(" (the field has no successful extremal)")
                                      : ": " + warnings.front()),
                "check the field's extremals, or fit a kriging law");
  return solved;
}

// The sites of one law: per arc, the inputs and the time left to the arc's
// end; over all arcs, the inputs and the time-to-go.
struct ArcSites {
  std::vector<Eigen::MatrixXd> inputs, to_switch;
  Eigen::MatrixXd all_inputs, to_go;
};

void put_inputs(const std::vector<int>& in_state, double t, std::span<const double> x,
                Eigen::MatrixXd& m, Eigen::Index row) {
  for (std::size_t k = 0; k < in_state.size(); ++k)
    m(row, static_cast<Eigen::Index>(k)) = in_state[k] < 0 ? t : x[in_state[k]];
}

// Samples every arc of every solved extremal at `n` equally spaced times from
// its start to its end, flying each arc piece by piece from its start.
ArcSites sample_arcs(const Problem& problem, const std::vector<BangBangArcs>& solved,
                     const std::vector<int>& in_state, int n, const OdeOptions& ode) {
  const Eigen::Index arcs = static_cast<Eigen::Index>(solved.front().durations.size());
  const Eigen::Index dims = static_cast<Eigen::Index>(in_state.size());
  const Eigen::Index per_arc = static_cast<Eigen::Index>(solved.size()) * n;
  ArcSites s{std::vector<Eigen::MatrixXd>(arcs, Eigen::MatrixXd(per_arc, dims)),
             std::vector<Eigen::MatrixXd>(arcs, Eigen::MatrixXd(per_arc, 1)),
             Eigen::MatrixXd(per_arc * arcs, dims), Eigen::MatrixXd(per_arc * arcs, 1)};
  for (std::size_t e = 0; e < solved.size(); ++e) {
    const BangBangArcs& a = solved[e];
    std::vector<double> x = a.initial_state;
    double t = a.start_time;
    const double tf = a.final_time();
    for (Eigen::Index k = 0; k < arcs; ++k) {
      const ControlLaw hold = constant_control(a.controls[k]);
      const double t_begin = t, t_end = t + a.durations[k];
      for (int i = 0; i < n; ++i) {
        const double ti = t_begin + a.durations[k] * i / (n - 1);
        if (i > 0 && ti > t) {
          SimulationOptions so;
          so.ode = ode;
          so.start_time = t;
          so.record = false;
          const SimulationResult r = simulate(problem, hold, std::vector<double>{ti}, x, {}, so);
          if (!r.ok()) throw Error("feedback law: an arc could not be flown: " + r.message);
          x = r.final_state, t = ti;
        }
        const Eigen::Index row = static_cast<Eigen::Index>(e) * n + i;
        put_inputs(in_state, t, x, s.inputs[k], row);
        s.to_switch[k](row, 0) = t_end - t;
        put_inputs(in_state, t, x, s.all_inputs, k * per_arc + row);
        s.to_go(k * per_arc + row, 0) = tf - t;
      }
    }
  }
  return s;
}

}  // namespace

FeedbackLaw FeedbackLaw::fit_switch_times(const Problem& problem, const ExtremalField& field,
                                          const FeedbackLawOptions& options,
                                          KrigingFitSummary* summary) {
  const ProblemInfo& info = problem.info();
  if (info.phases.size() != 1)
    throw Error("feedback law: a switch-time law supports single-phase problems only");
  if (problem.sizes().parameters > 0)
    throw Error(
        "feedback law: a switch-time law on a problem with static parameters is not "
        "supported (the field keeps no parameter values)");
  if (options.sites_per_arc < 2)
    throw Error("feedback law: sites_per_arc must be at least 2, not " +
                std::to_string(options.sites_per_arc));
  FeedbackLaw law;
  law.model_.input_names = options.inputs;
  if (law.model_.input_names.empty()) {
    law.model_.input_names = info.state_names;
    if (!info.autonomous) law.model_.input_names.push_back("t");
  }
  law.model_.response_names = {"t_go"};
  law.bind(problem);  // validates the names before the (long) fit
  std::vector<std::string> warnings;
  const std::vector<BangBangArcs> solved = solved_arcs(problem, field, options, warnings);
  const ArcSites sites = sample_arcs(problem, solved, law.input_state_, options.sites_per_arc,
                                     options.switch_times.ode);
  for (std::size_t k = 0; k < sites.inputs.size(); ++k) {
    KrigingFitSummary arc_summary;
    Arc arc{solved.front().controls[k],
            KrigingModel::fit(sites.inputs[k], sites.to_switch[k], options.kriging, &arc_summary)};
    arc.time_to_switch.input_names = law.model_.input_names;
    arc.time_to_switch.response_names = {"t_switch"};
    for (const std::string& w : arc_summary.warnings)
      warnings.push_back("arc " + std::to_string(k + 1) + ": " + w);
    law.arcs_.push_back(std::move(arc));
  }
  std::vector<std::string> names = law.model_.input_names;
  law.model_ = KrigingModel::fit(sites.all_inputs, sites.to_go, options.kriging, summary);
  law.model_.input_names = std::move(names);
  law.model_.response_names = {"t_go"};
  law.bind(problem);
  law.form_ = LawForm::SwitchTimes;
  if (summary) summary->warnings.insert(summary->warnings.end(), warnings.begin(), warnings.end());
  return law;
}

}  // namespace fieldguide
