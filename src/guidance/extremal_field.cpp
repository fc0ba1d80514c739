#include "fieldguide/guidance/extremal_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "extremal_solvers.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/guidance/remote_workers.hpp"
#include "fieldguide/surrogate/latin_hypercube.hpp"
#include "task_executor.hpp"

namespace fieldguide {

const char* to_string(ExtremalStatus status) {
  switch (status) {
    case ExtremalStatus::Solved: return "solved";
    case ExtremalStatus::ReflightDisagrees: return "reflight-disagrees";
    case ExtremalStatus::NlpFailed: return "nlp-failed";
    case ExtremalStatus::ShootingFailed: return "shooting-failed";
    case ExtremalStatus::NotSolved: return "not-solved";
  }
  return "unknown";
}

std::optional<ExtremalStatus> extremal_status_from_string(const std::string& text) {
  for (ExtremalStatus s :
       {ExtremalStatus::Solved, ExtremalStatus::ReflightDisagrees, ExtremalStatus::NlpFailed,
        ExtremalStatus::ShootingFailed, ExtremalStatus::NotSolved})
    if (text == to_string(s)) return s;
  return std::nullopt;
}

int ExtremalField::failed() const {
  int n = 0;
  for (const auto& e : extremals) n += e.ok() ? 0 : 1;
  return n;
}

namespace {

nlohmann::json to_json(const Extremal& e) {
  nlohmann::json t = nlohmann::json::array();
  const Trajectory& tr = e.trajectory;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    nlohmann::json row = {tr.phase(i), tr.time(i)};
    for (double v : tr.state(i)) row.push_back(v);
    for (double v : tr.control(i)) row.push_back(v);
    if (tr.has_costates())
      for (double v : tr.costate(i)) row.push_back(v);
    t.push_back(row);
  }
  return {{"index", e.index},
          {"sample", e.sample},
          {"initial_state", e.initial_state},
          {"ok", e.ok()},
          {"status", to_string(e.status)},
          {"detail", e.detail},
          {"start", e.start},
          {"objective", e.objective},
          {"final_time", e.final_time},
          {"samples", t}};
}

// The status of a field file's line. Files written before the status was an
// enum hold the solver's words under "status" and a separate "ok"; their
// words become the detail.
void read_extremal_status(const nlohmann::json& j, Extremal& e) {
  const bool ok = j.at("ok").get<bool>();
  const std::string text = j.at("status").get<std::string>();
  e.detail = j.value("detail", std::string());
  if (const auto s = extremal_status_from_string(text)) {
    e.status = *s;
    if (ok != e.ok())
      throw Error("extremal " + std::to_string(e.index) + ": \"ok\" is " + (ok ? "true" : "false") +
                  " but its status is '" + text + "'");
    return;
  }
  e.detail = text;
  e.status = ok                                            ? ExtremalStatus::Solved
             : text.find("shooting") != std::string::npos  ? ExtremalStatus::ShootingFailed
             : text.find("re-flight") != std::string::npos ? ExtremalStatus::ReflightDisagrees
                                                           : ExtremalStatus::NlpFailed;
}

Extremal from_json(const nlohmann::json& j, const std::vector<std::string>& xs,
                   const std::vector<std::string>& us) {
  Extremal e;
  e.index = json_integer(j, "index", 0, 1 << 24);
  e.sample = j.at("sample").get<std::vector<double>>();
  e.initial_state = j.at("initial_state").get<std::vector<double>>();
  read_extremal_status(j, e);
  e.start = j.at("start").get<std::string>();
  e.objective = j.at("objective").get<double>();
  e.final_time = j.at("final_time").get<double>();
  e.trajectory = Trajectory(xs, us, true);
  const std::size_t nx = xs.size(), nu = us.size();
  for (const auto& row : j.at("samples")) {
    const auto v = row.get<std::vector<double>>();
    if (v.size() != 2 + 2 * nx + nu) throw Error("a trajectory sample has the wrong width");
    if (!(v[0] >= 0 && v[0] <= 1000) || v[0] != std::floor(v[0]))
      throw Error("a trajectory sample's phase is not a whole number in [0, 1000]");
    e.trajectory.append(static_cast<int>(v[0]), v[1], std::span(v).subspan(2, nx),
                        std::span(v).subspan(2 + nx, nu), std::span(v).subspan(2 + nx + nu, nx));
  }
  return e;
}

ExtremalMethod field_method(const Problem& p, const FieldOptions& o) {
  const ExtremalMethod m = o.method.value_or(extremal_method(p));
  if (m == ExtremalMethod::Indirect && !p.has_optimal_control())
    throw Error("field: indirect extremals need optimal_control(t, x, λ) in '" + p.id() + "'",
                "solve them by collocation (FieldOptions::method = Collocation)");
  return m;
}

nlohmann::json header(const Problem& p, const FieldOptions& o, int n) {
  nlohmann::json h = {{"format", "fieldguide-field"},
                      {"version", 1},
                      {"problem", p.id()},
                      {"method", to_string(field_method(p, o))},
                      {"extremals", n},
                      {"seed", o.seed},
                      {"candidates", o.candidates},
                      {"exchange_sweeps", o.exchange_sweeps},
                      {"state_names", p.info().state_names},
                      {"control_names", p.info().control_names}};
  // Only when used, so files of the seed's box keep their header.
  if (o.margin > 0) h["margin"] = o.margin;
  if (o.sites == SiteSpacing::ControlArcLength) h["sites"] = "control-arc-length";
  if (!p.info().variant.empty()) h["variant"] = p.info().variant;
  if (o.shards > 1) h["shard"] = {o.shard, o.shards};
  return h;
}

// Extremal i of the design, ready to solve: its index, sample and x0.
void prepare(Extremal& e, const Problem& problem, const std::vector<std::vector<double>>& samples,
             int i) {
  e.index = i;
  e.sample = samples[i];
  e.initial_state = problem.initial_state_from(samples[i]);
}

// Which extremals this run solves: all, or one slice of a job array.
bool in_slice(const FieldOptions& o, int index) {
  return index % o.shards == o.shard;
}

}  // namespace

ExtremalMethod extremal_method(const Problem& problem) {
  // A game's semi-direct extremals are solved by indirect shooting too (the
  // same saddle point, tests/test_indirect.cpp).
  return problem.info().is_game() && problem.has_optimal_control() ? ExtremalMethod::Indirect
                                                                   : ExtremalMethod::Collocation;
}

void FieldOptions::validate() const {
  if (extremals < 1)
    throw Error("field: extremals must be at least 1, not " + std::to_string(extremals));
  if (sites_per_extremal < 0 || sites_per_extremal == 1 || sites_per_extremal == 2)
    throw Error("field: sites_per_extremal must be 0 (the solver's own) or at least 3, not " +
                std::to_string(sites_per_extremal));
  if (!(margin >= 0.0 && margin <= 1.0))
    throw Error("field: the box margin must be in [0, 1] (a fraction of each side's width), not " +
                std::to_string(margin));
  if (collocation.start) collocation.start->validate();
}

FieldOptions field_options(const FieldRecipe& recipe) {
  FieldOptions o;
  o.extremals = recipe.extremals;
  o.method = recipe.method;
  o.sites = recipe.sites;
  o.margin = recipe.margin;
  o.sites_per_extremal = recipe.sites_per_extremal;
  o.nominal_fallback = recipe.nominal_fallback;
  o.shooting_guess = recipe.shooting_guess;
  o.collocation.start = recipe.collocation_start;
  o.validate();
  return o;
}

std::vector<std::vector<double>> field_samples(const Problem& problem, const FieldOptions& o) {
  const ProblemInfo& info = problem.info();
  const int n = o.extremals;
  if (info.field.box.empty())
    throw Error("problem '" + problem.id() + "' has no uncertainty box for a field of extremals");
  o.validate();
  const double margin = o.margin;
  // Sample only the box's non-degenerate directions; fixed ones keep their value.
  std::vector<int> free_dims;
  for (std::size_t k = 0; k < info.field.box.size(); ++k)
    if (info.field.box[k].upper > info.field.box[k].lower) free_dims.push_back(static_cast<int>(k));
  LhsOptions lo;
  lo.points = n;
  lo.dims = std::max<int>(1, static_cast<int>(free_dims.size()));
  lo.seed = o.seed;
  lo.candidates = o.candidates;
  lo.exchange_sweeps = o.exchange_sweeps;
  const Design d = maximin_latin_hypercube(lo);
  std::vector<std::vector<double>> out(n);
  for (int i = 0; i < n; ++i) {
    for (const Interval& b : info.field.box) out[i].push_back(b.lower);
    for (std::size_t f = 0; f < free_dims.size(); ++f) {
      const Interval& b = info.field.box[free_dims[f]];
      const double w = b.upper - b.lower, lo_edge = b.lower - margin * w;
      out[i][free_dims[f]] = lo_edge + d.at(i, static_cast<int>(f)) * (1.0 + 2.0 * margin) * w;
    }
  }
  return out;
}

ExtremalField read_field(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error("cannot read the field file '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  return parse_field(text.str(), path);
}

ExtremalField parse_field(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  ExtremalField f;
  int lineno = 0;
  std::vector<std::string> xs, us;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {  // syntax, or a number out of range
      if (in.peek() == EOF) break;                // the half-written last line of a killed run
      throw Error(path + ":" + std::to_string(lineno) + ": not a JSON line",
                  "the field file is damaged; remove this line to resume from the rest");
    }
    try {
      if (lineno == 1) {
        const auto format = j.find("format");
        if (format == j.end() || *format != "fieldguide-field" ||
            json_integer(j, "version", 0, 1 << 30) != 1)
          throw Error(path + ": not a fieldguide field file (format/version)");
        f.problem = j.at("problem").get<std::string>();
        f.variant = j.value("variant", std::string());
        f.method = extremal_method_from_string(j.value("method", std::string("gpm")));
        xs = j.at("state_names").get<std::vector<std::string>>();
        us = j.at("control_names").get<std::vector<std::string>>();
        continue;
      }
      f.extremals.push_back(from_json(j, xs, us));
    } catch (const Error& e) {
      throw Error(path + ":" + std::to_string(lineno) + ": " + e.what(), e.hint());
    } catch (const std::exception& e) {
      throw Error(path + ":" + std::to_string(lineno) + ": " + e.what(),
                  "the field file is damaged");
    }
  }
  if (lineno == 0) throw Error(path + ": empty field file");
  return f;
}

namespace {

// The field file: the header line, then one line per finished extremal,
// appended and flushed as each finishes; empty path: no file.
class FieldFile {
 public:
  FieldFile(std::string path, nlohmann::json header)
      : path_(std::move(path)), header_(std::move(header)) {}

  // What an earlier run of the same settings finished, by design index (the
  // header must match), after rewriting the file without a torn last line;
  // a new file gets its header.
  std::vector<std::optional<Extremal>> resume(int n) const {
    std::vector<std::optional<Extremal>> done(n);
    if (path_.empty()) return done;
    if (!std::filesystem::exists(path_) || std::filesystem::file_size(path_) == 0) {
      write_file_atomic(path_, header_.dump() + "\n");
      return done;
    }
    check_header();
    for (Extremal& e : read_field(path_).extremals)
      if (e.index >= 0 && e.index < n && !done[e.index]) done[e.index] = std::move(e);
    std::vector<Extremal> finished;
    for (const std::optional<Extremal>& e : done)
      if (e) finished.push_back(*e);
    rewrite(finished);
    return done;
  }
  void append(const Extremal& e) const {
    if (!path_.empty()) append_line(path_, to_json(e).dump());
  }
  // Header and extremals in design order: the same file for any worker count
  // and after any number of resumes.
  void rewrite(const std::vector<Extremal>& extremals) const {
    if (path_.empty()) return;
    std::string text = header_.dump() + "\n";
    for (const Extremal& e : extremals) text += to_json(e).dump() + "\n";
    write_file_atomic(path_, text);
  }

 private:
  void check_header() const {
    std::ifstream in(path_);
    std::string first;
    std::getline(in, first);
    nlohmann::json h;
    try {
      h = nlohmann::json::parse(first);
    } catch (const std::exception&) {
      throw Error(path_ + ":1: not a field file header", "remove the file to start over");
    }
    if (h != header_)
      throw Error(path_ + " was made for other settings (problem, count or seed)",
                  "give another FieldOptions::path, or delete the file to start over");
  }
  std::string path_;
  nlohmann::json header_;
};

// Every pending extremal from the nominal's start, in parallel when asked;
// each success is recorded as it arrives. Returns every attempt by index.
std::vector<Extremal> solve_from_nominal(const Problem& problem, const FieldOptions& options,
                                         detail::ExtremalSolver& solver,
                                         const std::vector<int>& pending,
                                         const std::vector<std::vector<double>>& samples,
                                         const std::function<void(const Extremal&)>& record) {
  std::vector<Extremal> first(samples.size());
  using detail::Executor;
  const Executor executor = options.threads < 2 || pending.size() < 2 ? Executor::Serial
                            : solver.thread_safe()                    ? Executor::Threads
                                                                      : Executor::Processes;
  auto work = [&](int i) {
    Extremal& e = first[i];
    prepare(e, problem, samples, i);
    solver.from_nominal(e);
    return executor == Executor::Processes ? to_json(e).dump() : std::string();
  };
  std::vector<bool> reported(samples.size(), false);
  auto done = [&](int i, const std::string& payload) {
    if (reported[i]) throw Error("field worker: extremal reported twice");
    reported[i] = true;
    if (!payload.empty()) {
      nlohmann::json j = nlohmann::json::parse(payload);
      if (options.workers) {  // a remote worker's: the extremal and what its solver keeps
        solver.carry(i, j.at("carried"));
        j = j.at("extremal");
      }
      first[i] = from_json(j, problem.info().state_names, problem.info().control_names);
      if (first[i].index != i) throw Error("field worker: extremal index out of range");
    }
    if (first[i].ok()) record(first[i]);
  };
  try {
    if (options.workers)
      detail::run_remote(pending, *options.workers, done);
    else
      detail::run_tasks(pending, options.threads, executor, work, done);
  } catch (const Error& e) {
    if (options.workers || executor != Executor::Processes) throw;
    throw Error(std::string("field: ") + e.what() + " while solving its extremals",
                "run the field on one thread (FieldOptions::threads = 1) to see the failure");
  }
  for (int i : pending)  // a worker that ended without reporting all of its share has thrown
    if (!reported[i]) throw Error("field worker: extremal " + std::to_string(i) + " missing");
  return first;
}

}  // namespace

ExtremalField generate_field(const Problem& problem, const FieldOptions& options) {
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
    throw Error("field: slice " + std::to_string(options.shard) + " of " +
                    std::to_string(options.shards) + " does not exist",
                "give FieldOptions::shard I and FieldOptions::shards N with 0 <= I < N");
  const std::vector<std::vector<double>> samples = field_samples(problem, options);
  const int n = static_cast<int>(samples.size());
  ExtremalField field;
  field.problem = problem.id();
  field.variant = problem.info().variant;
  field.method = field_method(problem, options);
  field.extremals.resize(n);
  int total = 0;  // what this run answers for: the field, or its slice
  for (int i = 0; i < n; ++i) {
    field.extremals[i].index = i;
    total += in_slice(options, i);
  }
  const FieldFile file(options.path, header(problem, options, n));
  std::vector<int> pending;
  {
    std::vector<std::optional<Extremal>> resumed = file.resume(n);
    for (int i = 0; i < n; ++i) {
      if (!in_slice(options, i)) continue;
      if (!resumed[i]) {
        pending.push_back(i);
        continue;
      }
      field.extremals[i] = std::move(*resumed[i]);
      ++field.resumed;
    }
  }
  const std::unique_ptr<detail::ExtremalSolver> solver = detail::make_extremal_solver(
      problem, options, field_method(problem, options), options.sites, n);
  int finished = field.resumed;
  // Lines are appended as extremals finish (a kill loses at most the ones
  // being solved), so possibly out of design order; the file is rewritten in
  // design order at the end.
  auto record = [&](const Extremal& e) {
    file.append(e);
    field.extremals[e.index] = e;
    ++finished;
    if (options.progress) options.progress(finished, total, field.extremals[e.index]);
  };
  std::vector<Extremal> first =
      solve_from_nominal(problem, options, *solver, pending, samples, record);
  // Then, in design order, the other starts of each that failed: they may
  // depend on the extremals solved before them, so the field is the same for
  // any number of workers.
  for (int i : pending) {
    if (first[i].ok()) {
      solver->accepted(first[i]);
      continue;
    }
    solver->retry(first[i], field.extremals);
    record(first[i]);
  }
  if (options.shards > 1)  // a slice holds its own extremals only
    std::erase_if(field.extremals, [&](const Extremal& e) { return !in_slice(options, e.index); });
  if (!pending.empty()) file.rewrite(field.extremals);
  return field;
}

void serve_field(const Problem& problem, const FieldOptions& options, TaskSource& source) {
  const std::vector<std::vector<double>> samples = field_samples(problem, options);
  const int n = static_cast<int>(samples.size());
  // The nominal is solved here as on the coordinator (deterministic), so
  // each extremal starts from the same point wherever it is solved.
  const std::unique_ptr<detail::ExtremalSolver> solver = detail::make_extremal_solver(
      problem, options, field_method(problem, options), options.sites, n);
  while (const std::optional<int> task = source.next()) {
    if (*task < 0 || *task >= n)
      throw Error("field worker: task " + std::to_string(*task) + " is not an extremal of a " +
                  std::to_string(n) + "-extremal field");
    Extremal e;
    prepare(e, problem, samples, *task);
    solver->from_nominal(e);
    const nlohmann::json payload = {{"extremal", to_json(e)}, {"carried", solver->carried(*task)}};
    source.reply(*task, payload.dump());
  }
}

}  // namespace fieldguide
