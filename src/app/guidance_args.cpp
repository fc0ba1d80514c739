#include "guidance_args.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "config.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "output.hpp"

namespace fieldguide::app {

Disturbance parse_disturbance(const std::string& text, int nx) {
  // FRACTION:r1,r2,...  (relative jumps per state)
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw Error("--disturb '" + text + "' is not FRACTION:r1,r2,...",
                "e.g. 0.6:0.05,0.05,0.1,0.1 for +5 % position and +10 % velocity at 0.6 t_f");
  Disturbance d;
  try {
    d.fraction = std::stod(text.substr(0, colon));
    std::stringstream ss(text.substr(colon + 1));
    std::string c;
    while (std::getline(ss, c, ',')) d.relative.push_back(std::stod(c));
  } catch (const std::exception&) {
    throw Error("--disturb '" + text + "': not numbers");
  }
  if (static_cast<int>(d.relative.size()) != nx)
    throw Error("--disturb '" + text + "' gives " + std::to_string(d.relative.size()) +
                " relative jumps; the problem has " + std::to_string(nx) + " states");
  return d;
}

// A law file's problem id and variant, read before the law itself so the
// problem can be built as the law was fitted.
std::pair<std::string, std::string> law_problem(const std::string& path, const std::string& text) {
  std::string id, variant;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.is_object() && j.contains("problem") && j["problem"].is_string())
      id = j["problem"].get<std::string>();
    if (j.is_object() && j.contains("variant") && j["variant"].is_string())
      variant = j["variant"].get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not a valid feedback law: " + e.what(),
                "the file may be truncated; fit the law again");
  }
  if (id.empty()) throw Error(path + ": not a fieldguide feedback-law file (no problem)");
  return {id, variant};
}

// The law selection the fit-law flags ask for, from the problem's recipe.
LawSelectionOptions selection_from_flags(const LawArgs& a, const RegisteredProblem& entry) {
  const LawRecipe& recipe = entry.law;
  LawSelectionOptions o = selection_options(recipe, a.nugget);
  o.shooting_guess = entry.field.shooting_guess;
  o.collocation_start = entry.field.collocation_start;
  if (!a.form.empty()) o.law.form = law_form_from_string(a.form);
  // A kriging law asked of a switch-time recipe takes the kriging defaults
  // (every control and t_go), not the switch-time law's t_go alone.
  if (o.law.form != recipe.form) o.law.responses.clear();
  if (!a.responses.empty()) o.law.responses = a.responses;
  o.law.switching_layer = a.switching_layer;
  if (a.correlation == "seed")
    o.correlations = {recipe.correlation};
  else if (a.correlation != "auto")
    o.correlations = {correlation_from_string(a.correlation)};
  KrigingOptions& k = o.law.kriging;
  if (!o.correlations.empty()) k.correlation = o.correlations[0];
  const bool theta_given = a.theta0 > 0 || a.lower > 0 || a.upper > 0;
  const bool exact = a.correlation == "seed" && !recipe.published_theta.empty() && !theta_given;
  // The source's model exactly: its correlation, degree and θ̂, no search.
  if (exact) k = published_kriging(recipe, a.nugget);
  if (a.regression >= 0) k.regression = a.regression;
  if (a.theta0 > 0) k.theta0 = {a.theta0};
  if (a.lower > 0) k.lower = {a.lower};
  if (a.upper > 0) k.upper = {a.upper};
  if (exact || a.regression >= 0 || theta_given || a.nugget >= 0) {
    // A model the flags fix is flown as given: no other degree, no
    // published model beside it.
    o.regressions = {k.regression};
    o.published_theta.clear();
  }
  return o;
}

namespace {

// The guide command's starts: --trials random states in the box (seeded),
// else the one --initial-state (default: the nominal).
std::vector<std::vector<double>> guide_starts(const GuideArgs& a, const Problem& problem) {
  if (a.trials > 0) return random_starts(problem, a.trials, a.seed);
  if (!a.initial_state.empty() &&
      static_cast<int>(a.initial_state.size()) != problem.sizes().states)
    throw Error("--initial-state needs " + std::to_string(problem.sizes().states) + " values");
  return {a.initial_state.empty() ? problem.info().initial_state : a.initial_state};
}

}  // namespace

// The field's options from the command line (progress and workers aside),
// starting from the problem's recipe.
FieldOptions field_from_flags(const FieldArgs& a, const Problem& problem,
                              const FieldRecipe& recipe) {
  FieldOptions o = field_options(recipe);
  o.threads = a.threads;
  if (!a.method.empty()) o.method = extremal_method_from_string(a.method);
  if (!a.guess.empty())
    o.nominal_guess = trajectory_from_csv(read_csv(a.guess), problem.info().state_names,
                                          problem.info().control_names);
  if (a.extremals > 0) o.extremals = a.extremals;
  o.seed = a.seed;
  o.exchange_sweeps = a.sweeps;
  if (a.margin >= 0) o.margin = a.margin;
  if (a.sites == "time") o.sites = SiteSpacing::Time;
  if (a.sites == "arc-length") o.sites = SiteSpacing::ControlArcLength;
  if (a.nodes) o.collocation.nodes = {a.nodes};
  if (!a.shard.empty()) {
    const std::size_t slash = a.shard.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no '/'");
      std::size_t used = 0;
      o.shard = std::stoi(a.shard.substr(0, slash), &used);
      if (used != slash) throw std::invalid_argument("not a number");
      o.shards = std::stoi(a.shard.substr(slash + 1), &used);
      if (used != a.shard.size() - slash - 1) throw std::invalid_argument("not a number");
    } catch (const std::exception&) {
      throw Error("field: --shard '" + a.shard + "' is not I/N", "e.g. --shard 0/4 ... 3/4");
    }
  }
  o.path = a.out;
  return o;
}

GuideSetup guide_setup(const GuideArgs& a, const ProblemRegistry& problems) {
  const std::string law_text = read_text_file(a.model);
  const auto [law_id, law_variant] = law_problem(a.model, law_text);
  if (law_id != a.id)
    throw Error(a.model + ": the law is for '" + law_id + "', not '" + a.id + "'");
  // The law records the variant its field was built with.
  const Problem problem = problems.make(a.id, variants_from_text(law_variant));
  LawEvaluationOptions eo;
  eo.flight.hold_period = a.hold;
  if (a.end != "problem") eo.flight.end = flight_end_from_string(a.end);
  for (const auto& d : a.disturb)
    eo.flight.disturbances.push_back(parse_disturbance(d, problem.sizes().states));
  eo.starts = guide_starts(a, problem);
  eo.journal = a.journal;
  CollocationOptions ol;
  if (a.nodes) ol.nodes = {a.nodes};
  std::optional<ExtremalField> field;
  if (!a.field.empty()) {
    field = read_field(a.field);
    if (field->problem != problem.id())
      throw Error(a.field + ": the field is of '" + field->problem + "', not '" + problem.id() +
                  "'");
  }
  // The optima are re-solved as the field was solved, else as the recipe says.
  const FieldRecipe& recipe = problems.find(a.id)->field;
  ol.start = recipe.collocation_start;
  const std::optional<ExtremalMethod> method = field ? std::optional(field->method) : recipe.method;
  GuideSetup s{problem, FeedbackLaw::from_json(problem, law_text, a.model),
               OpenLoopReference(problem, ol, method, recipe.shooting_guess), eo};
  if (field) s.reference.use_field(*field);
  return s;
}

namespace {

// A flag with one value, quoted when the shell would split it.
std::string flag(const std::string& name, const std::string& value) {
  const bool plain = value.find_first_of(" \t'\"$&;|<>*?()") == std::string::npos;
  return " --" + name + " " + (plain && !value.empty() ? value : "'" + value + "'");
}

}  // namespace

std::string disturbance_text(const Disturbance& d) {
  std::string t = shortest_text(d.fraction);
  for (std::size_t i = 0; i < d.relative.size(); ++i) {
    t += i ? ',' : ':';
    t += shortest_text(d.relative[i]);
  }
  return t;
}

std::string command_line(const FieldArgs& a) {
  const FieldArgs d;
  std::string c = "fieldguide field " + a.id;
  for (const auto& v : a.variants) c += flag("variant", v);
  if (a.extremals) c += flag("extremals", std::to_string(a.extremals));
  if (a.seed != d.seed) c += flag("seed", std::to_string(a.seed));
  if (a.nodes) c += flag("nodes", std::to_string(a.nodes));
  if (a.sweeps) c += flag("exchange-sweeps", std::to_string(a.sweeps));
  if (a.margin >= 0) c += flag("margin", shortest_text(a.margin));
  if (a.sites != d.sites) c += flag("sites", a.sites);
  if (!a.guess.empty()) c += flag("guess", a.guess);
  if (!a.method.empty()) c += flag("method", a.method);
  if (!a.shard.empty()) c += flag("shard", a.shard);
  if (a.threads != d.threads) c += flag("threads", std::to_string(a.threads));
  return c + flag("out", a.out);
}

std::string command_line(const LawArgs& a) {
  const LawArgs d;
  std::string c = "fieldguide fit-law " + a.field + flag("out", a.out);
  if (a.correlation != d.correlation) c += flag("correlation", a.correlation);
  if (a.regression >= 0) c += flag("regression", std::to_string(a.regression));
  if (!a.form.empty()) c += flag("form", a.form);
  if (!a.responses.empty()) {
    std::string r;
    for (const auto& s : a.responses) r += (r.empty() ? "" : ",") + s;
    c += flag("responses", r);
  }
  if (a.switching_layer != d.switching_layer)
    c += flag("switching-layer", shortest_text(a.switching_layer));
  if (a.theta0 > 0) c += flag("theta0", shortest_text(a.theta0));
  if (a.lower > 0) c += flag("lower", shortest_text(a.lower));
  if (a.upper > 0) c += flag("upper", shortest_text(a.upper));
  if (a.nugget >= 0) c += flag("nugget", shortest_text(a.nugget));
  if (a.force) c += " --force";
  return c;
}

std::string command_line(const GuideArgs& a) {
  const GuideArgs d;
  std::string c = "fieldguide guide " + a.id + flag("model", a.model);
  if (!a.field.empty()) c += flag("field", a.field);
  if (!a.initial_state.empty()) {
    c += " --initial-state";
    for (double x : a.initial_state) {
      c += ' ';
      c += shortest_text(x);
    }
  }
  if (a.trials > 0) c += flag("trials", std::to_string(a.trials));
  if (a.trials > 0 && a.seed != d.seed) c += flag("seed", std::to_string(a.seed));
  for (const auto& x : a.disturb) c += flag("disturb", x);
  if (a.hold != d.hold) c += flag("hold-period", shortest_text(a.hold));
  if (a.end != d.end) c += flag("end", a.end);
  if (a.nodes) c += flag("nodes", std::to_string(a.nodes));
  if (!a.journal.empty()) c += flag("journal", a.journal);
  return c;
}

void add_field_flags(CLI::App& cmd, FieldArgs& a, const ProblemRegistry& problems) {
  cmd.add_option("id", a.id, "Problem id.")->required();
  cmd.add_option("--extremals", a.extremals,
                 "Number of samples (default: the problem's recipe, else 20).");
  cmd.add_option("--seed", a.seed, "LHS seed.")->capture_default_str();
  cmd.add_option("--nodes", a.nodes,
                 "LG nodes per extremal (default: the recipe's sites per extremal − 2).");
  cmd.add_option("--exchange-sweeps", a.sweeps,
                 "Improve the best-of-100 maximin design by coordinate exchanges.")
      ->capture_default_str();
  cmd.add_option("--margin", a.margin,
                 "Sample extremals this fraction of each side's width past the box (default:\n"
                 "the recipe's, 0 except hcv-no-fly's and orbit-transfer's 0.2): a law is weakest\n"
                 "at its field's edge.")
      ->check(CLI::Range(0.0, 1.0));
  cmd.add_option(
         "--sites", a.sites,
         "Where an extremal's sites go: time (shooting: evenly in time; collocation:\n"
         "its LG nodes), arc-length (evenly along the curve of t and the controls, more\n"
         "where the control turns fast; collocation: along its flown control\n"
         "polynomial), or problem (the problem's choice: arc-length for orbit-transfer) [A].")
      ->capture_default_str()
      ->check(CLI::IsMember({"problem", "arc-length", "time"}));
  cmd.add_option("--guess", a.guess,
                 "Trajectory CSV to start the nominal solve from (e.g. a 'solve --method\n"
                 "pso+gpm' --csv); default: collocation's naive start.");
  cmd.add_option("--method", a.method,
                 "gpm (collocation) or indirect (shooting continued from the nominal's\n"
                 "costates); default: the problem's recipe, else indirect for a game and gpm\n"
                 "otherwise.")
      ->check(CLI::IsMember({"gpm", "indirect"}));
  cmd.add_option("--variant", a.variants,
                 "KEY=VALUE: build the problem with one of its alternative readings (the field\n"
                 "file records it, and fit-law, guide and export rebuild the same problem). " +
                     problems.variants_help())
      ->expected(1)
      ->take_all();
  cmd.add_option("--out", a.out, "Field file (JSON lines).")->required();
  cmd.add_option("--threads", a.threads,
                 "Extremals solved at once (the field is the same for any count): threads for\n"
                 "shooting, worker processes for collocation (IPOPT with MUMPS is not\n"
                 "thread-safe).")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd.add_option("--shard", a.shard,
                 "I/N: solve only slice I of N (the extremals whose index is I mod N), for a\n"
                 "scheduler's job array; 'fieldguide merge' joins the N slice files.");
  cmd.add_flag("--quiet", a.quiet, "No progress lines.");
  add_config_option(cmd, a.config);
}

void add_fit_law_flags(CLI::App& cmd, LawArgs& a) {
  cmd.add_option("field", a.field, "Field file from 'fieldguide field'.")->required();
  cmd.add_option("--out", a.out, "Law file to write (JSON).")->required();
  cmd.add_option("--correlation", a.correlation,
                 "auto, seed (the recipe's model: its correlation and, where published, its\n"
                 "theta with no search), or a model name (gaussian, exponential, ...).")
      ->capture_default_str();
  cmd.add_option("--regression", a.regression, "Trend degree (default: the recipe's).");
  cmd.add_option("--form", a.form,
                 "kriging (one model of the responses) or switch-times (bang-bang controls:\n"
                 "each extremal read as arcs at the control bounds, its switch times solved\n"
                 "exactly, one model per arc of the time left to its switch; every extremal\n"
                 "must switch the same controls in the same order). Default: the recipe's.")
      ->check(CLI::IsMember({"kriging", "switch-times"}));
  cmd.add_option("--responses", a.responses,
                 "What the law predicts (default: the recipe's, else every control and\n"
                 "t_go): control names, t_go, and switching_<control> for a bang-bang control,\n"
                 "whose switching function dH/du (from the extremals' costates) is predicted\n"
                 "and the control set from its sign.")
      ->delimiter(',');
  cmd.add_option("--switching-layer", a.switching_layer,
                 "Width of a switching_<control> response's switch, relative to its largest\n"
                 "|dH/du| on the field: inside it the control moves linearly between its\n"
                 "bounds (0: a pure sign, which the integrator crosses slowly).")
      ->capture_default_str();
  cmd.add_option("--theta0", a.theta0,
                 "Start of the maximum-likelihood search for theta (default 0.02).");
  cmd.add_option("--lower", a.lower, "Lower bound of every theta (default 1e-4).");
  cmd.add_option("--upper", a.upper, "Upper bound of every theta (default 1).");
  cmd.add_option("--nugget", a.nugget,
                 "Added to the correlation matrix's diagonal (default: DACE's (10 + p) eps);\n"
                 "a larger one regularizes fields with nearly coincident sites.");
  cmd.add_option("--json", a.json, "Write the model information (p, d, k, nu, theta, ...).");
  cmd.add_flag("--force", a.force,
               "Write the law even when no candidate meets the closed-loop target (the exit\n"
               "code is 1 either way).");
  add_config_option(cmd, a.config);
}

void add_guide_flags(CLI::App& cmd, GuideArgs& a) {
  cmd.add_option("id", a.id, "Problem id.")->required();
  cmd.add_option("--model", a.model, "Law file from 'fieldguide fit-law'.")->required();
  cmd.add_option("--initial-state", a.initial_state,
                 "One initial state (all states); default: the nominal x0.")
      ->expected(-1);
  cmd.add_option("--trials", a.trials,
                 "Random initial states drawn uniformly in the box (replaces --initial-state).");
  cmd.add_option("--seed", a.seed, "Seed of the random trials.")->capture_default_str();
  cmd.add_option("--disturb", a.disturb,
                 "FRACTION:r1,...,rn: at FRACTION of the predicted flight, x_i += r_i x_i.\n"
                 "Repeatable, in time order.")
      ->take_all();
  cmd.add_option("--hold-period", a.hold, "Zero-order hold of the control (0 = continuous).")
      ->capture_default_str();
  cmd.add_option("--end", a.end,
                 "What ends a free-final-time flight: t_go (the predicted time-to-go reaches\n"
                 "zero, the seed's rule), manifold (the problem's terminal event is crossed,\n"
                 "e.g. the AOTV climbing back through h0: that residual is then zero by\n"
                 "construction, so judge by the others and the cost), or problem (manifold\n"
                 "where the problem says its event ends flights, as the AOTV with\n"
                 "exit-gamma-min does; else t_go).")
      ->check(CLI::IsMember({"problem", "t_go", "manifold"}))
      ->capture_default_str();
  cmd.add_option("--nodes", a.nodes, "LG nodes of the open-loop re-solves.");
  cmd.add_option("--field", a.field,
                 "The law's field file: its extremal nearest each start also warm-starts the\n"
                 "open-loop re-solve (besides the feedback flight), so a poor flight cannot\n"
                 "send collocation to a worse local optimum.");
  cmd.add_option("--json", a.json, "Write model info, one row per trial and a summary.");
  cmd.add_option("--csv", a.csv, "Write the first trial's closed-loop trajectory.");
  cmd.add_option("--journal", a.journal,
                 "Record each finished trial in this file as it finishes; rerunning the same\n"
                 "command with it (after a kill, say) flies only the trials not yet recorded,\n"
                 "with the same rows and statistics. A journal of other trials (another law,\n"
                 "seed, start, disturbance or re-solve setting) is refused.");
  cmd.add_flag("--quiet", a.quiet, "No progress lines.");
  add_config_option(cmd, a.config);
}

}  // namespace fieldguide::app
