#include "fieldguide/guidance/feedback_law.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/interval.hpp"
#include "fieldguide/transcribe/switching_function.hpp"
#include "setting_checks.hpp"

namespace fieldguide {

namespace {
int index_of(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}
}  // namespace

KrigingOptions law_kriging_defaults(const LawRecipe& recipe, double nugget) {
  recipe.validate();
  KrigingOptions k;
  k.correlation = recipe.correlation;
  k.regression = recipe.regression;
  k.theta0 = {0.02};
  k.lower = {1e-4};
  k.upper = {1.0};
  k.duplicates = DuplicatePolicy::Merge;
  k.merge_tolerance = 1e-9;
  k.nugget = nugget;
  return k;
}

KrigingOptions published_kriging(const LawRecipe& recipe, double nugget) {
  if (recipe.published_theta.empty())
    throw Error("feedback law: the law recipe publishes no theta for its kriging model",
                "fit theta by maximum likelihood (law_kriging_defaults)");
  KrigingOptions k = law_kriging_defaults(recipe, nugget);
  k.theta0 = k.lower = k.upper = recipe.published_theta;
  return k;
}

FeedbackLawOptions law_options(const LawRecipe& recipe, double nugget) {
  FeedbackLawOptions o;
  o.form = recipe.form;
  o.inputs = recipe.inputs;
  o.responses = recipe.responses;
  o.kriging = law_kriging_defaults(recipe, nugget);
  return o;
}

namespace {

// The control a response names, and what it predicts of it; −1 for t_go.
std::pair<int, LawResponse> response_target(const ProblemInfo& info, const std::string& name,
                                            const std::string& problem) {
  if (name == "t_go") return {-1, LawResponse::TimeToGo};
  const std::string prefix = kSwitchingPrefix;
  const bool switching = name.starts_with(prefix) && index_of(info.control_names, name) < 0;
  const int c = index_of(info.control_names, switching ? name.substr(prefix.size()) : name);
  if (c < 0)
    throw Error("feedback law: response '" + name + "' is not a control of '" + problem +
                    "', its switching function or t_go",
                "responses are control names, " + prefix + "<control> or t_go");
  if (!switching) return {c, LawResponse::Control};
  const Interval b = info.phases.at(0).control_bounds.at(c);
  if (!std::isfinite(b.lower) || !std::isfinite(b.upper))
    throw Error("feedback law: response '" + name + "' needs finite bounds on '" +
                    info.control_names[c] + "' (the control is set to one or the other)",
                "predict the control itself, or bound it in the problem");
  if (c < static_cast<int>(info.control_player.size()) && info.control_player[c] == 1)
    throw Error("feedback law: response '" + name +
                    "' is the evader's switching function; a "
                    "law of a maximizing player's switching function is not supported yet",
                "predict the evader's control itself");
  return {c, LawResponse::Switching};
}

}  // namespace

void FeedbackLaw::bind(const Problem& problem) {
  const ProblemInfo& info = problem.info();
  problem_id_ = problem.id();
  problem_variant_ = info.variant;
  input_state_.clear();
  response_ctrl_.clear();
  response_kind_.clear();
  t_go_index_ = -1;
  for (const auto& n : model_.input_names) {
    const int k = n == "t" ? -1 : index_of(info.state_names, n);
    if (n != "t" && k < 0)
      throw Error("feedback law: input '" + n + "' is not a state of '" + problem.id() + "'");
    input_state_.push_back(k);
  }
  for (std::size_t j = 0; j < model_.response_names.size(); ++j) {
    const auto [c, kind] = response_target(info, model_.response_names[j], problem.id());
    if (kind == LawResponse::TimeToGo) t_go_index_ = static_cast<int>(j);
    response_ctrl_.push_back(c);
    response_kind_.push_back(kind);
  }
  switching_layer_.resize(response_kind_.size(), 0.0);
  bounds_ = info.phases.at(0).control_bounds;
  state_count_ = static_cast<int>(info.state_names.size());
  control_count_ = static_cast<int>(info.control_names.size());
}

namespace {
bool any_switching(const std::vector<LawResponse>& kinds) {
  return std::find(kinds.begin(), kinds.end(), LawResponse::Switching) != kinds.end();
}
}  // namespace

bool FeedbackLaw::has_switching() const {
  return any_switching(response_kind_);
}

FeedbackLaw::Workspace FeedbackLaw::workspace() const {
  Workspace ws{model_.workspace(), std::vector<double>(model_.dims(), 0.0),
               std::vector<double>(model_.responses(), 0.0), 0, {}};
  for (const Arc& a : arcs_) ws.arcs.push_back(a.time_to_switch.workspace());
  return ws;
}

namespace {

struct Sites {
  Eigen::MatrixXd S, Y;
};

// What gather needs to know of the law being fitted.
struct SiteColumns {
  const std::vector<int>& in_state;
  const std::vector<int>& out_ctrl;
  const std::vector<LawResponse>& kinds;
};

// ∂H/∂u at every sample of an extremal (a row per sample); throws Error when
// its trajectory has no costates.
Eigen::MatrixXd switching_samples(const Problem& problem, const Extremal& x) {
  const Trajectory& tr = x.trajectory;
  if (!tr.has_costates())
    throw Error(
        "feedback law: a switching-function response needs the extremals' costates, "
        "and extremal " +
            std::to_string(x.index) + " has none",
        "solve the field by collocation or indirect shooting (both return costates)");
  const int nu = problem.sizes().controls;
  Eigen::MatrixXd s(tr.size(), nu);
  std::vector<double> row(nu);
  for (std::size_t i = 0; i < tr.size(); ++i) {
    switching_function(problem, tr.phase(i), tr.time(i), tr.state(i), tr.control(i), tr.costate(i),
                       {}, row);
    for (int k = 0; k < nu; ++k) s(i, k) = row[k];
  }
  return s;
}

// Sites of the successful extremals selected by `use(index in field)`.
Sites gather(const Problem& problem, const ExtremalField& field, const SiteColumns& columns,
             const std::function<bool(int)>& use) {
  const bool switching = any_switching(columns.kinds);
  int rows = 0;
  for (std::size_t e = 0; e < field.extremals.size(); ++e)
    if (field.extremals[e].ok() && use(static_cast<int>(e)))
      rows += static_cast<int>(field.extremals[e].trajectory.size());
  Sites s{Eigen::MatrixXd(rows, columns.in_state.size()),
          Eigen::MatrixXd(rows, columns.out_ctrl.size())};
  int r = 0;
  for (std::size_t e = 0; e < field.extremals.size(); ++e) {
    const Extremal& x = field.extremals[e];
    if (!x.ok() || !use(static_cast<int>(e))) continue;
    const Trajectory& tr = x.trajectory;
    const Eigen::MatrixXd sw = switching ? switching_samples(problem, x) : Eigen::MatrixXd();
    for (std::size_t i = 0; i < tr.size(); ++i, ++r) {
      for (std::size_t k = 0; k < columns.in_state.size(); ++k)
        s.S(r, k) = columns.in_state[k] < 0 ? tr.time(i) : tr.state(i)[columns.in_state[k]];
      for (std::size_t j = 0; j < columns.out_ctrl.size(); ++j) {
        const int c = columns.out_ctrl[j];
        s.Y(r, j) = columns.kinds[j] == LawResponse::TimeToGo  ? x.final_time - tr.time(i)
                    : columns.kinds[j] == LawResponse::Control ? tr.control(i)[c]
                                                               : sw(i, c);
      }
    }
  }
  return s;
}

// Per response, the absolute switching layer: `relative` × the largest |∂H/∂u|
// among the sites (0 for other responses).
std::vector<double> layers_from_sites(const Sites& sites, const std::vector<LawResponse>& kinds,
                                      double relative) {
  std::vector<double> w(kinds.size(), 0.0);
  for (std::size_t j = 0; j < kinds.size(); ++j)
    if (kinds[j] == LawResponse::Switching)
      w[j] = relative * sites.Y.col(static_cast<Eigen::Index>(j)).cwiseAbs().maxCoeff();
  return w;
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
  detail::check_form_responses(options.form, options.responses, "feedback law: responses");
  if (options.form == LawForm::SwitchTimes)
    return fit_switch_times(problem, field, options, summary);
  std::vector<std::string> inputs = options.inputs, responses = options.responses;
  const bool free_tf = !info.phases.back().duration.is_fixed();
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
  if (law.has_switching() && problem.sizes().parameters > 0)
    throw Error(
        "feedback law: a switching-function response on a problem with static "
        "parameters is not supported (the field keeps no parameter values)");
  if (!(options.switching_layer >= 0 && options.switching_layer < 1))
    throw Error("feedback law: switching_layer must be in [0, 1), not " +
                std::to_string(options.switching_layer));
  const Sites sites =
      gather(problem, field, {law.input_state_, law.response_ctrl_, law.response_kind_}, use);
  if (sites.S.rows() == 0) throw Error("feedback law: the field has no successful extremal");
  const std::vector<double> layers =
      layers_from_sites(sites, law.response_kind_, options.switching_layer);
  KrigingModel m = KrigingModel::fit(sites.S, sites.Y, options.kriging, summary);
  m.input_names = inputs;
  m.response_names = responses;
  law.model_ = std::move(m);
  law.bind(problem);
  law.switching_layer_ = layers;
  return law;
}

namespace {

// The control a switching function s asks for: the bound that minimizes H,
// linear inside ±layer. The C export (c_export.cpp) writes the same
// arithmetic in the same order.
double control_from_switching(double s, double layer, Interval b) {
  double r = layer > 0 ? s / layer : (s > 0 ? 1.0 : s < 0 ? -1.0 : 0.0);
  if (r > 1.0) r = 1.0;
  if (r < -1.0) r = -1.0;
  const double mid = 0.5 * (b.lower + b.upper), half = 0.5 * (b.upper - b.lower);
  return mid - half * r;
}

}  // namespace

void FeedbackLaw::read_inputs(double t, std::span<const double> x, Workspace& ws) const {
  for (std::size_t k = 0; k < input_state_.size(); ++k)
    ws.inputs[k] = input_state_[k] < 0 ? t : x[input_state_[k]];
}

void FeedbackLaw::evaluate(double t, std::span<const double> x, std::span<double> u, double& t_go,
                           Workspace& ws) const {
  read_inputs(t, x, ws);
  model_.predict(ws.inputs, ws.outputs, ws.kriging);
  t_go = std::nan("");
  if (form_ == LawForm::SwitchTimes) {
    const Arc& arc = arcs_[std::clamp<std::size_t>(ws.arc, 0, arcs_.size() - 1)];
    std::copy(arc.control.begin(), arc.control.end(), u.begin());
  }
  for (std::size_t j = 0; j < response_ctrl_.size(); ++j) {
    const int c = response_ctrl_[j];
    const double v = ws.outputs[j];
    switch (response_kind_[j]) {
      case LawResponse::TimeToGo: t_go = v; break;
      case LawResponse::Switching:
        u[c] = control_from_switching(v, switching_layer_[j], bounds_[c]);
        break;
      case LawResponse::Control:
        u[c] = c < static_cast<int>(bounds_.size())
                   ? std::clamp(v, bounds_[c].lower, bounds_[c].upper)
                   : v;
        break;
    }
  }
}

double FeedbackLaw::time_to_switch(double t, std::span<const double> x, Workspace& ws) const {
  if (form_ != LawForm::SwitchTimes || ws.arc < 0 || ws.arc >= static_cast<int>(arcs_.size()))
    throw Error("feedback law: time_to_switch needs a switch-time law and an arc of it");
  read_inputs(t, x, ws);
  double out = 0.0;
  arcs_[ws.arc].time_to_switch.predict(ws.inputs, std::span<double>(&out, 1), ws.arcs[ws.arc]);
  return out;
}

std::string FeedbackLaw::to_json() const {
  nlohmann::json j = {{"format", "fieldguide-feedback-law"},
                      {"version", 1},
                      {"problem", problem_id_},
                      {"model", nlohmann::json::parse(model_.to_json())}};
  if (!problem_variant_.empty()) j["variant"] = problem_variant_;
  if (has_switching()) j["switching_layer"] = switching_layer_;
  if (form_ == LawForm::SwitchTimes) {
    j["form"] = to_string(form_);
    nlohmann::json arcs = nlohmann::json::array();
    for (const Arc& a : arcs_)
      arcs.push_back(
          {{"control", a.control}, {"model", nlohmann::json::parse(a.time_to_switch.to_json())}});
    j["arcs"] = arcs;
  }
  return j.dump();
}

namespace {

// A law file's switching layers: one finite, non-negative width per response,
// zero for the responses that are not switching functions.
std::vector<double> switching_layers_of(const nlohmann::json& j, const FeedbackLaw& law,
                                        const std::string& source) {
  const auto it = j.find("switching_layer");
  const std::size_t n = law.response_kinds().size();
  const auto bad = [&] {
    return Error(source + ": 'switching_layer' must be " + std::to_string(n) +
                     " non-negative numbers, one per response",
                 "the file may be damaged; fit the law again");
  };
  if (it == j.end() || !it->is_array() || it->size() != n) throw bad();
  std::vector<double> w;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& v = (*it)[k];
    if (!v.is_number() || !(v.get<double>() >= 0) || !std::isfinite(v.get<double>())) throw bad();
    if (law.response_kinds()[k] != LawResponse::Switching && v.get<double>() != 0) throw bad();
    w.push_back(v.get<double>());
  }
  return w;
}

}  // namespace

namespace {

// A switch-time law file's arcs: each with one control value per control and
// a one-response model over the law's `dims` inputs.
std::vector<FeedbackLaw::Arc> arcs_of(const nlohmann::json& j, const std::string& source,
                                      const std::vector<Interval>& bounds, int dims) {
  const int controls = static_cast<int>(bounds.size());
  const auto bad = [&source](const std::string& what) {
    return Error(source + ": " + what, "the file may be damaged; fit the law again");
  };
  const auto it = j.find("arcs");
  if (it == j.end() || !it->is_array() || it->empty())
    throw bad("a switch-time law needs a non-empty 'arcs' list");
  std::vector<FeedbackLaw::Arc> arcs;
  for (const auto& a : *it) {
    if (!a.is_object() || !a.contains("control") || !a.contains("model") ||
        !a.at("control").is_array() || a.at("control").size() != std::size_t(controls))
      throw bad("every arc needs 'control' (" + std::to_string(controls) + " numbers) and 'model'");
    FeedbackLaw::Arc arc;
    for (const auto& v : a.at("control")) {
      const std::size_t c = arc.control.size();
      if (!v.is_number() || !bounds[c].contains(v.get<double>()) || !std::isfinite(v.get<double>()))
        throw bad("an arc's control values must be finite numbers within the controls' bounds");
      arc.control.push_back(v.get<double>());
    }
    arc.time_to_switch = KrigingModel::from_json(a.at("model").dump(), source);
    if (arc.time_to_switch.dims() != dims || arc.time_to_switch.responses() != 1)
      throw bad("an arc's model must read the law's " + std::to_string(dims) +
                " inputs and predict one value");
    arcs.push_back(std::move(arc));
  }
  return arcs;
}

}  // namespace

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
  if (law.has_switching()) law.switching_layer_ = switching_layers_of(j, law, source);
  if (j.contains("form") && text_of("form") != to_string(LawForm::Kriging)) {
    if (text_of("form") != to_string(LawForm::SwitchTimes))
      throw Error(source + ": unknown law form " + j.at("form").dump(),
                  "use kriging or switch-times");
    law.arcs_ = arcs_of(j, source, law.bounds_, law.model_.dims());
    law.form_ = LawForm::SwitchTimes;
    if (!law.has_time_to_go() || law.model_.responses() != 1)
      throw Error(source + ": a switch-time law's model predicts t_go alone",
                  "the file may be damaged; fit the law again");
  }
  return law;
}

}  // namespace fieldguide
