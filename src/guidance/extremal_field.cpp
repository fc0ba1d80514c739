#include "fieldguide/guidance/extremal_field.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/surrogate/latin_hypercube.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "fieldguide/transcribe/structure.hpp"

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

double box_margin(const Problem& p, const FieldOptions& o) {
  return o.margin < 0 ? p.info().field.margin : o.margin;
}

SiteSpacing site_spacing(const Problem& p, const FieldOptions& o) {
  if (o.sites) return *o.sites;
  return p.info().field.sites_by_control_arc_length ? SiteSpacing::ControlArcLength
                                                    : SiteSpacing::Time;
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
  if (const double margin = box_margin(p, o); margin > 0) h["margin"] = margin;
  if (site_spacing(p, o) == SiteSpacing::ControlArcLength) h["sites"] = "control-arc-length";
  if (!p.info().variant.empty()) h["variant"] = p.info().variant;
  return h;
}

// `n` samples of a densely sampled extremal, evenly spaced in arc length of
// (t / duration, u_k / range_k), always keeping both ends.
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

// Appends one line and flushes it to the disk before returning.
void append_line(const std::string& path, const std::string& line) {
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw Error("cannot append to the field file '" + path + "'");
  const bool ok = std::fwrite(line.data(), 1, line.size(), f) == line.size() &&
                  std::fputc('\n', f) != EOF && std::fflush(f) == 0;
  std::fclose(f);
  if (!ok) throw Error("cannot write the field file '" + path + "' (disk full?)");
}

int default_nodes(const Problem& p) {
  const ProblemInfo& info = p.info();
  if (info.field.nodes_per_extremal > 2) return info.field.nodes_per_extremal - 2;
  return info.collocation_nodes > 0 ? info.collocation_nodes : 20;
}

// Runs solve(i) for each index in `workers` forked processes, handing each
// result line to on_line (in this process) as it arrives through a pipe. A
// worker that dies or throws is reported as an Error after all have ended.
void solve_in_processes(const std::vector<int>& indices, int workers,
                        const std::function<std::string(int)>& solve,
                        const std::function<void(const std::string&)>& on_line) {
  workers = std::min<int>(workers, static_cast<int>(indices.size()));
  std::fflush(nullptr);  // no buffered output is written twice
  struct Worker {
    pid_t pid = -1;
    int fd = -1;
    std::string buffer;
  };
  std::vector<Worker> pool(workers);
  for (int w = 0; w < workers; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) throw Error("field: cannot create a pipe for a worker process");
    const pid_t pid = ::fork();
    if (pid < 0) throw Error("field: cannot start a worker process", "use --threads 1");
    if (pid == 0) {
      ::close(fds[0]);
      int code = 0;
      try {
        for (std::size_t k = w; k < indices.size(); k += workers) {
          const std::string line = solve(indices[k]) + "\n";
          for (std::size_t off = 0; off < line.size();) {
            const ssize_t m = ::write(fds[1], line.data() + off, line.size() - off);
            if (m <= 0) ::_exit(3);
            off += static_cast<std::size_t>(m);
          }
        }
      } catch (const std::exception& e) {
        const std::string line = std::string("!") + e.what() + "\n";
        [[maybe_unused]] const ssize_t m = ::write(fds[1], line.data(), line.size());
        code = 2;
      }
      ::close(fds[1]);
      ::_exit(code);  // no destructors or atexit handlers of the parent's state
    }
    ::close(fds[1]);
    pool[w] = {pid, fds[0], {}};
  }
  std::string error;
  std::vector<pollfd> polls;
  for (;;) {
    polls.clear();
    for (const Worker& w : pool)
      if (w.fd >= 0) polls.push_back({w.fd, POLLIN, 0});
    if (polls.empty()) break;
    if (::poll(polls.data(), polls.size(), -1) < 0) {
      if (errno == EINTR) continue;
      error = "field: waiting for the worker processes failed";
      break;
    }
    for (Worker& w : pool) {
      if (w.fd < 0) continue;
      const auto it =
          std::find_if(polls.begin(), polls.end(), [&](const pollfd& p) { return p.fd == w.fd; });
      if (it == polls.end() || !(it->revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char chunk[65536];
      const ssize_t m = ::read(w.fd, chunk, sizeof chunk);
      if (m < 0 && errno == EINTR) continue;
      if (m <= 0) {
        ::close(w.fd);
        w.fd = -1;
        continue;
      }
      w.buffer.append(chunk, static_cast<std::size_t>(m));
      for (std::size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
        const std::string line = w.buffer.substr(0, nl);
        w.buffer.erase(0, nl + 1);
        if (!line.empty() && line[0] == '!') {
          if (error.empty()) error = "field worker: " + line.substr(1);
        } else if (error.empty()) {
          try {
            on_line(line);
          } catch (const std::exception& e) {
            error = e.what();
          }
        }
      }
    }
  }
  for (Worker& w : pool) {
    if (w.fd >= 0) ::close(w.fd);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!error.empty() || (WIFEXITED(status) && WEXITSTATUS(status) == 0)) continue;
    error =
        WIFSIGNALED(status)
            ? "field: a worker process was killed by signal " + std::to_string(WTERMSIG(status)) +
                  " (" + ::strsignal(WTERMSIG(status)) + ") while solving its extremals"
            : "field: a worker process ended with exit code " + std::to_string(WEXITSTATUS(status));
  }
  if (!error.empty()) throw Error(error, "run the field with --threads 1 to see the failure");
}

}  // namespace

ExtremalMethod extremal_method(const Problem& problem) {
  // The seed's collocation variants (Chebyshev, GPM) are all solved by our
  // Gauss collocation; its indirect and a game's semi-direct extremals by
  // indirect shooting (the same saddle point, tests/test_indirect.cpp).
  const std::string& seed = problem.info().field.method;
  return (seed == "indirect" || seed == "semi-direct") && problem.has_optimal_control()
             ? ExtremalMethod::Indirect
             : ExtremalMethod::Collocation;
}

const char* to_string(ExtremalMethod method) {
  return method == ExtremalMethod::Indirect ? "indirect" : "gpm";
}

ExtremalMethod extremal_method_from_string(const std::string& text) {
  if (text == "gpm") return ExtremalMethod::Collocation;
  if (text == "indirect") return ExtremalMethod::Indirect;
  throw Error("unknown extremal method '" + text + "'", "use gpm or indirect");
}

std::vector<std::vector<double>> field_samples(const Problem& problem, const FieldOptions& o) {
  const ProblemInfo& info = problem.info();
  const int n = o.extremals > 0 ? o.extremals : info.field.extremals;
  if (info.field.box.empty())
    throw Error("problem '" + problem.id() + "' has no uncertainty box for a field of extremals");
  const double margin = box_margin(problem, o);
  if (!(margin >= 0.0 && margin <= 1.0))
    throw Error("field: the box margin must be in [0, 1] (a fraction of each side's width)");
  if (n < 1)
    throw Error("field: problem '" + problem.id() + "' states no number of extremals",
                "give one with --extremals N (FieldOptions::extremals)");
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

ExtremalField generate_field(const Problem& problem, const FieldOptions& options) {
  const std::vector<std::vector<double>> samples = field_samples(problem, options);
  const int n = static_cast<int>(samples.size());
  CollocationOptions copt = options.collocation;
  if (copt.nodes.empty()) copt.nodes = {default_nodes(problem)};

  ExtremalField field;
  field.problem = problem.id();
  field.variant = problem.info().variant;
  field.extremals.resize(n);
  std::vector<bool> done(n, false);
  const nlohmann::json head = header(problem, options, n);
  if (!options.path.empty()) {
    if (std::filesystem::exists(options.path) && std::filesystem::file_size(options.path) > 0) {
      std::ifstream in(options.path);
      std::string first;
      std::getline(in, first);
      nlohmann::json h;
      try {
        h = nlohmann::json::parse(first);
      } catch (const std::exception&) {
        throw Error(options.path + ":1: not a field file header", "remove the file to start over");
      }
      if (h != head)
        throw Error(options.path + " was made for other settings (problem, count or seed)",
                    "use another --out, or delete the file to start over");
      for (Extremal& e : read_field(options.path).extremals) {
        if (e.index < 0 || e.index >= n || done[e.index]) continue;
        done[e.index] = true;
        ++field.resumed;
        field.extremals[e.index] = std::move(e);
      }
      // Rewrite without a torn last line so later appends start cleanly.
      std::string text = head.dump() + "\n";
      for (int i = 0; i < n; ++i)
        if (done[i]) text += to_json(field.extremals[i]).dump() + "\n";
      write_file_atomic(options.path, text);
    } else {
      write_file_atomic(options.path, head.dump() + "\n");
    }
  }

  // Each extremal is tried from several starts in a fixed order, so the
  // field does not depend on timing: the nominal's, then (shooting) the last
  // success before it or (collocation) the nearest success before it in
  // design order and the naive start.
  std::function<void(Extremal&)> solve_one, retry;
  std::function<bool(Extremal&, const char*, const std::optional<Trajectory>&)> try_start;
  std::function<bool(Extremal&, const IndirectGuess&, const char*, std::optional<IndirectGuess>*)>
      shoot;
  std::optional<CollocationSolution> nominal;
  std::optional<IndirectGuess> nominal_unknowns, last_unknowns;
  IndirectOptions iopt = options.indirect;
  if (field_method(problem, options) == ExtremalMethod::Collocation) {
    // The nominal first on the problem's own mesh, then on the field's from
    // it: a start good on a coarse mesh can wander to another local optimum on
    // a fine one (§5.4 from the naive start: 7.73 at 40 nodes, a loop costing
    // 14.3 at the field's 64).
    CollocationOptions coarse = options.collocation;
    if (coarse.nodes.empty() && problem.info().collocation_nodes > 0)
      coarse.nodes = {problem.info().collocation_nodes};
    auto solve_nominal = [&](const std::optional<Trajectory>& start) {
      std::optional<Trajectory> from = start;
      bool from_coarse = false;
      if (!coarse.nodes.empty() && coarse.nodes != copt.nodes) {
        const CollocationSolution c = solve_gauss_collocation(problem, from, coarse);
        if (c.ok() && c.verified) from = c.trajectory, from_coarse = true;
      }
      CollocationSolution s = solve_gauss_collocation(problem, from, copt);
      if (!s.ok() && from_coarse) s = solve_gauss_collocation(problem, start, copt);
      return s;
    };
    nominal = solve_nominal(options.nominal_guess);
    // Without a guess, the problem's published swarm solution flown through
    // the dynamics is the seed's own start (chapter 6: GPM alone fails on the
    // AOTV from a naive start).
    const std::vector<double>& published = problem.info().shooting.published_decision;
    if (!nominal->ok() && !options.nominal_guess && !published.empty()) {
      const OpenLoopProgram program = decode_decision(problem, published);
      const SimulationResult flown = simulate(problem, program.law, program.phase_end,
                                              problem.info().initial_state, program.parameters);
      if (flown.ok()) {
        CollocationSolution s = solve_nominal(flown.trajectory);
        if (s.ok()) nominal = std::move(s);
      }
    }
    if (!nominal->ok())
      throw Error("field: the nominal problem did not converge (" + nominal->nlp.message + ")",
                  "start it from a guide trajectory: --guess from 'fieldguide solve " +
                      problem.id() + " --method pso+gpm --csv FILE', or give more nodes");
    // One start; true when it converged and re-flew (then e holds the extremal).
    const bool by_arc = site_spacing(problem, options) == SiteSpacing::ControlArcLength;
    try_start = [&problem, copt, by_arc](Extremal& e, const char* name,
                                         const std::optional<Trajectory>& guess) {
      CollocationOptions o = copt;
      o.initial_state = e.initial_state;
      const CollocationSolution s = solve_gauss_collocation(problem, guess, o);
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
      if (by_arc && s.control_law) {
        // The control polynomial flown through the dynamics, sampled 8 times
        // as densely as the nodes, then as many sites evenly along its curve:
        // a flown trajectory, consistent between sites, not the node values.
        SimulationOptions so;
        so.ode = {1e-10, 1e-12};
        so.output_step = (e.final_time - problem.info().initial_time) /
                         (8.0 * static_cast<double>(s.trajectory.size()));
        const SimulationResult r =
            simulate(problem, s.control_law, s.phase_end, e.initial_state, s.parameters, so);
        if (r.ok()) {
          const Trajectory sites =
              resample_by_control_arc_length(r.trajectory, static_cast<int>(s.trajectory.size()));
          // Costates interpolated from the nodes' estimates (the file keeps them).
          Trajectory with(sites.state_names(), sites.control_names(), true);
          for (std::size_t i = 0; i < sites.size(); ++i)
            with.append(sites.phase(i), sites.time(i), sites.state(i), sites.control(i),
                        s.trajectory.costate_at(sites.time(i)));
          e.trajectory = std::move(with);
        }
      }
      return true;
    };
    // The nominal first: continuation from neighbour to neighbour drifts into
    // other families of local optima (§5.4: seven of 21 extremals north of
    // no-fly zone 1, each costlier than its southern twin from the nominal
    // start); then the nearest solved extremal earlier in design order (in
    // the box's normalized coordinates: the same choice for any number of
    // workers), then the naive start.
    retry = [&](Extremal& e) {
      const Extremal* nearest = nullptr;
      double best = kInf;
      for (const Extremal& x : field.extremals) {
        if (!x.ok() || x.index >= e.index || x.trajectory.empty()) continue;
        double d = 0.0;
        for (std::size_t k = 0; k < e.sample.size(); ++k) {
          const Interval& b = problem.info().field.box[k];
          const double w = b.upper > b.lower ? b.upper - b.lower : 1.0;
          d += std::pow((e.sample[k] - x.sample[k]) / w, 2);
        }
        if (d < best) best = d, nearest = &x;
      }
      if (nearest && try_start(e, "neighbour", nearest->trajectory)) return;
      try_start(e, "naive", std::nullopt);
    };
    solve_one = [&](Extremal& e) {
      if (!try_start(e, "nominal", nominal->trajectory)) retry(e);
    };
  } else {
    if (problem.info().field.nodes_per_extremal > 1 && iopt.output_points == 0)
      iopt.output_points = problem.info().field.nodes_per_extremal;
    const int sites = iopt.output_points > 0 ? iopt.output_points : 201;
    const bool by_arc = site_spacing(problem, options) == SiteSpacing::ControlArcLength;
    const IndirectSolution s =
        solve_indirect(problem, starting_guess(problem, copt, options.nominal_guess), iopt);
    if (!s.ok())
      throw Error(
          "field: the nominal extremal did not converge by shooting (" + s.root.message + ")",
          "give the problem a shooting guess (info().indirect) or use --method gpm");
    nominal_unknowns = last_unknowns = s.as_guess();
    // One start; true when it converged (then e holds the extremal).
    shoot = [&problem, iopt, by_arc, sites](Extremal& e, const IndirectGuess& guess,
                                            const char* name,
                                            std::optional<IndirectGuess>* unknowns) {
      IndirectOptions o = iopt;
      o.initial_state = e.initial_state;
      // Arc-length sites are picked from a trajectory sampled 8 times as densely.
      if (by_arc) o.output_points = 8 * sites;
      const IndirectSolution r = solve_indirect(problem, guess, o);
      e.detail = std::string("shooting ") + to_string(r.root.status);
      e.start = name;
      if (!r.ok()) {
        e.status = ExtremalStatus::ShootingFailed;
        return false;
      }
      e.status = ExtremalStatus::Solved;
      e.objective = r.objective;
      e.final_time = r.final_time;
      e.trajectory = by_arc ? resample_by_control_arc_length(r.trajectory, sites) : r.trajectory;
      if (unknowns) *unknowns = r.as_guess();
      return true;
    };
    solve_one = [&](Extremal& e) {
      if (shoot(e, *nominal_unknowns, "nominal", &last_unknowns)) return;
      shoot(e, *last_unknowns, "neighbour", &last_unknowns);
    };
  }
  int finished = field.resumed;
  std::mutex mutex;  // guards the file, `finished` and the progress callback
  auto record = [&](Extremal&& e) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!options.path.empty()) append_line(options.path, to_json(e).dump());
    const int i = e.index;
    field.extremals[i] = std::move(e);
    ++finished;
    if (options.progress) options.progress(finished, n, field.extremals[i]);
  };
  auto fresh = [&](int i) {
    Extremal e;
    e.index = i;
    e.sample = samples[i];
    e.initial_state = problem.initial_state_from(samples[i]);
    return e;
  };
  std::vector<int> pending;
  for (int i = 0; i < n; ++i)
    if (!done[i]) pending.push_back(i);
  // Lines are appended as extremals finish (a kill loses at most the one
  // being solved). A parallel or resumed run may append out of design order;
  // it then rewrites the file in design order, so the file is the same for
  // any thread count and after any number of resumes.
  const bool parallel = options.threads > 1 && pending.size() >= 2;
  auto rewrite_in_order = [&] {
    if (options.path.empty() || (field.resumed == 0 && !parallel)) return;
    std::string text = head.dump() + "\n";
    for (const Extremal& e : field.extremals) text += to_json(e).dump() + "\n";
    write_file_atomic(options.path, text);
  };
  if (!parallel) {
    for (int i : pending) {
      Extremal e = fresh(i);
      solve_one(e);
      record(std::move(e));
    }
    rewrite_in_order();
    return field;
  }
  if (!shoot) {
    // Collocation in worker processes (IPOPT with MUMPS is not thread-safe;
    // processes share nothing), with the same field as one worker: every
    // pending extremal first from the nominal in parallel, then in design
    // order each that failed from its other starts, as the sequential loop.
    std::vector<Extremal> first(n);
    std::vector<bool> reported(n, false);
    const auto& xs = problem.info().state_names;
    const auto& us = problem.info().control_names;
    solve_in_processes(
        pending, options.threads,
        [&](int i) {
          Extremal e = fresh(i);
          try_start(e, "nominal", nominal->trajectory);
          return to_json(e).dump();
        },
        [&](const std::string& line) {
          Extremal e = from_json(nlohmann::json::parse(line), xs, us);
          const int i = e.index;
          if (i < 0 || i >= n) throw Error("field worker: extremal index out of range");
          if (reported[i]) throw Error("field worker: extremal reported twice");
          reported[i] = true;
          if (e.ok()) record(Extremal(e));
          first[i] = std::move(e);
        });
    for (int i : pending) {
      // A worker that ended without reporting all of its share has thrown.
      if (!reported[i]) throw Error("field worker: extremal " + std::to_string(i) + " missing");
      if (first[i].ok()) continue;
      Extremal e = std::move(first[i]);
      retry(e);
      record(std::move(e));
    }
    rewrite_in_order();
    return field;
  }
  // Shooting in parallel, with the same field as one thread: every pending
  // extremal first from the nominal's unknowns (independent of each other);
  // then, in design order, each that failed from its predecessor's — the
  // last success before it — exactly as the sequential loop would.
  std::vector<Extremal> first(n);
  std::vector<std::optional<IndirectGuess>> found(n);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;  // the first exception of any worker, rethrown here
  {
    std::vector<std::jthread> pool;
    const int workers = std::min<int>(options.threads, static_cast<int>(pending.size()));
    for (int w = 0; w < workers; ++w)
      pool.emplace_back([&] {
        try {
          for (std::size_t k; (k = next++) < pending.size();) {
            const int i = pending[k];
            first[i] = fresh(i);
            if (shoot(first[i], *nominal_unknowns, "nominal", &found[i]))
              record(Extremal(first[i]));
          }
        } catch (...) {
          const std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          next = pending.size();  // the others stop after their current extremal
        }
      });
  }
  if (failure) std::rethrow_exception(failure);
  for (int i : pending) {
    if (first[i].ok()) {
      last_unknowns = found[i];
      continue;
    }
    Extremal e = std::move(first[i]);
    shoot(e, *last_unknowns, "neighbour", &last_unknowns);
    record(std::move(e));
  }
  rewrite_in_order();
  return field;
}

}  // namespace fieldguide
