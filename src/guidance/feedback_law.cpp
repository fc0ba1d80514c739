#include "fieldguide/guidance/feedback_law.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/interval.hpp"

namespace fieldguide {

namespace {
int index_of(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}
}  // namespace

KrigingOptions law_kriging_defaults(const Problem& problem, double nugget) {
  const ProblemInfo& info = problem.info();
  KrigingOptions k;
  if (!info.kriging.correlation.empty())
    k.correlation = correlation_from_string(info.kriging.correlation);
  k.regression = info.kriging.regression;
  k.theta0 = {0.02};
  k.lower = {1e-4};
  k.upper = {1.0};
  k.duplicates = DuplicatePolicy::Merge;
  k.merge_tolerance = 1e-9;
  k.nugget = nugget;
  return k;
}

KrigingOptions seed_table_kriging(const Problem& problem, double nugget) {
  const std::vector<double>& theta = problem.info().kriging.theta_seed;
  if (theta.empty())
    throw Error("feedback law: '" + problem.id() + "' prints no theta for its kriging model",
                "fit theta by maximum likelihood (fit-law --correlation auto or a model name)");
  KrigingOptions k = law_kriging_defaults(problem, nugget);
  k.theta0 = k.lower = k.upper = theta;
  return k;
}

void FeedbackLaw::bind(const Problem& problem) {
  const ProblemInfo& info = problem.info();
  problem_id_ = problem.id();
  problem_variant_ = info.variant;
  input_state_.clear();
  response_ctrl_.clear();
  t_go_index_ = -1;
  for (const auto& n : model_.input_names) {
    const int k = n == "t" ? -1 : index_of(info.state_names, n);
    if (n != "t" && k < 0)
      throw Error("feedback law: input '" + n + "' is not a state of '" + problem.id() + "'");
    input_state_.push_back(k);
  }
  for (std::size_t j = 0; j < model_.response_names.size(); ++j) {
    const std::string& n = model_.response_names[j];
    if (n == "t_go") {
      t_go_index_ = static_cast<int>(j);
      response_ctrl_.push_back(-1);
      continue;
    }
    const int c = index_of(info.control_names, n);
    if (c < 0)
      throw Error("feedback law: response '" + n + "' is not a control of '" + problem.id() + "'");
    response_ctrl_.push_back(c);
  }
  bounds_ = info.phases.at(0).control_bounds;
  state_count_ = static_cast<int>(info.state_names.size());
  control_count_ = static_cast<int>(info.control_names.size());
}

FeedbackLaw::Workspace FeedbackLaw::workspace() const {
  return {model_.workspace(), std::vector<double>(model_.dims(), 0.0),
          std::vector<double>(model_.responses(), 0.0)};
}

namespace {

struct Sites {
  Eigen::MatrixXd S, Y;
};

// Sites of the successful extremals selected by `use(index in field)`.
Sites gather(const ExtremalField& field, const std::vector<int>& in_state,
             const std::vector<int>& out_ctrl, const std::function<bool(int)>& use) {
  int rows = 0;
  for (std::size_t e = 0; e < field.extremals.size(); ++e)
    if (field.extremals[e].ok() && use(static_cast<int>(e)))
      rows += static_cast<int>(field.extremals[e].trajectory.size());
  Sites s{Eigen::MatrixXd(rows, in_state.size()), Eigen::MatrixXd(rows, out_ctrl.size())};
  int r = 0;
  for (std::size_t e = 0; e < field.extremals.size(); ++e) {
    const Extremal& x = field.extremals[e];
    if (!x.ok() || !use(static_cast<int>(e))) continue;
    const Trajectory& tr = x.trajectory;
    for (std::size_t i = 0; i < tr.size(); ++i, ++r) {
      for (std::size_t k = 0; k < in_state.size(); ++k)
        s.S(r, k) = in_state[k] < 0 ? tr.time(i) : tr.state(i)[in_state[k]];
      for (std::size_t j = 0; j < out_ctrl.size(); ++j)
        s.Y(r, j) = out_ctrl[j] < 0 ? x.final_time - tr.time(i) : tr.control(i)[out_ctrl[j]];
    }
  }
  return s;
}

}  // namespace

FeedbackLaw FeedbackLaw::fit(const Problem& problem, const ExtremalField& field,
                             const FeedbackLawOptions& options, KrigingFitSummary* summary) {
  const ProblemInfo& info = problem.info();
  if (field.problem != problem.id())
    throw Error("feedback law: the field is of '" + field.problem + "', not '" + problem.id() +
                "'");
  if (field.variant != info.variant)
    throw Error("feedback law: the field is of variant '" + field.variant + "' of '" +
                    field.problem + "', not '" + info.variant + "'",
                "build the problem with the variant the field records");
  std::vector<std::string> inputs = options.inputs, responses = options.responses;
  const bool free_tf = !info.phases.back().duration.is_fixed();
  if (inputs.empty()) inputs = info.kriging.inputs;
  if (responses.empty()) responses = info.kriging.responses;
  if (inputs.empty()) {
    inputs = info.state_names;
    if (!info.autonomous) inputs.push_back("t");
  }
  if (responses.empty()) {
    responses = info.control_names;
    if (free_tf) responses.push_back("t_go");
  }
  FeedbackLaw law;
  law.model_.input_names = inputs;
  law.model_.response_names = responses;
  law.bind(problem);  // validates the names before the (long) fit
  const std::function<bool(int)> use =
      options.only_extremal ? options.only_extremal : [](int) { return true; };
  const Sites sites = gather(field, law.input_state_, law.response_ctrl_, use);
  if (sites.S.rows() == 0) throw Error("feedback law: the field has no successful extremal");
  KrigingOptions ko = options.from_problem ? law_kriging_defaults(problem) : options.kriging;
  ko.stop_requested = options.kriging.stop_requested;  // kept whatever settings are chosen
  KrigingModel m = KrigingModel::fit(sites.S, sites.Y, ko, summary);
  m.input_names = inputs;
  m.response_names = responses;
  law.model_ = std::move(m);
  law.bind(problem);
  return law;
}

void FeedbackLaw::evaluate(double t, std::span<const double> x, std::span<double> u, double& t_go,
                           Workspace& ws) const {
  for (std::size_t k = 0; k < input_state_.size(); ++k)
    ws.inputs[k] = input_state_[k] < 0 ? t : x[input_state_[k]];
  model_.predict(ws.inputs, ws.outputs, ws.kriging);
  t_go = std::nan("");
  for (std::size_t j = 0; j < response_ctrl_.size(); ++j) {
    const int c = response_ctrl_[j];
    if (c < 0) {
      t_go = ws.outputs[j];
      continue;
    }
    double v = ws.outputs[j];
    if (c < static_cast<int>(bounds_.size())) v = std::clamp(v, bounds_[c].lower, bounds_[c].upper);
    u[c] = v;
  }
}

std::string FeedbackLaw::to_json() const {
  nlohmann::json j = {{"format", "fieldguide-feedback-law"},
                      {"version", 1},
                      {"problem", problem_id_},
                      {"model", nlohmann::json::parse(model_.to_json())}};
  if (!problem_variant_.empty()) j["variant"] = problem_variant_;
  return j.dump();
}

FeedbackLaw FeedbackLaw::from_json(const Problem& problem, const std::string& text,
                                   const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // syntax, or a number out of range
    throw Error(source + ": not a valid feedback law: " + e.what(),
                "the file may be truncated; fit the law again");
  }
  // Fields of the wrong JSON type are as bad as missing ones.
  auto text_of = [&j](const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  const auto version = j.is_object() ? j.find("version") : j.end();
  if (!j.is_object() || text_of("format") != "fieldguide-feedback-law" || version == j.end() ||
      !version->is_number_integer() || version->get<long long>() != 1 || !j.contains("model"))
    throw Error(source + ": not a fieldguide feedback-law file (format/version)");
  if (text_of("problem") != problem.id())
    throw Error(source + ": the law is for '" + text_of("problem") + "', not '" + problem.id() +
                "'");
  if (text_of("variant") != problem.info().variant)
    throw Error(source + ": the law is for variant '" + text_of("variant") + "' of '" +
                    problem.id() + "', not '" + problem.info().variant + "'",
                "build the problem with the variant the law records");
  FeedbackLaw law;
  law.model_ = KrigingModel::from_json(j.at("model").dump(), source);
  law.bind(problem);
  return law;
}

}  // namespace fieldguide
