#include "law_trial_codec.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"

namespace fieldguide::detail {
namespace {

using nlohmann::json;

// JSON has no NaN or infinity; a cost gap without an optimum is NaN and a
// peak path without path constraints −∞, so they travel as words.
json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double number_from(const json& j) {
  if (j.is_number()) return j.get<double>();
  if (j == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (j == "inf") return std::numeric_limits<double>::infinity();
  if (j == "-inf") return -std::numeric_limits<double>::infinity();
  throw Error("law trial: " + j.dump().substr(0, 40) + " is not a number");
}

json numbers(std::span<const double> v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

std::vector<double> numbers_from(const json& j) {
  std::vector<double> v;
  for (const json& x : j) v.push_back(number_from(x));
  return v;
}

// An enum sent as its integer value, checked against its last enumerator.
template <typename Enum>
Enum enum_from(const json& j, const char* key, Enum last) {
  return static_cast<Enum>(json_integer(j, key, 0, static_cast<int>(last)));
}

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The bytes of v in base64, appended to `out`.
void append_base64(const std::vector<double>& v, std::string& out) {
  const auto* b = reinterpret_cast<const unsigned char*>(v.data());
  const std::size_t n = v.size() * sizeof(double);
  std::size_t k = out.size();
  out.resize(k + (n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3, k += 4) {
    const unsigned w = b[i] << 16 | (i + 1 < n ? b[i + 1] << 8 : 0) | (i + 2 < n ? b[i + 2] : 0);
    out[k] = kBase64[w >> 18 & 63];
    out[k + 1] = kBase64[w >> 12 & 63];
    out[k + 2] = i + 1 < n ? kBase64[w >> 6 & 63] : '=';
    out[k + 3] = i + 2 < n ? kBase64[w & 63] : '=';
  }
}

std::vector<double> from_base64(std::string_view text) {
  static const std::array<int, 256> value = [] {
    std::array<int, 256> v;
    v.fill(-1);
    for (int i = 0; i < 64; ++i) v[static_cast<unsigned char>(kBase64[i])] = i;
    return v;
  }();
  const std::size_t pad = text.ends_with("==") ? 2 : text.ends_with('=') ? 1 : 0;
  const std::size_t n = text.size() / 4 * 3 - pad;
  if (text.size() % 4 != 0 || n % sizeof(double) != 0)
    throw Error("law trial: a packed column has a bad length");
  std::vector<double> v(n / sizeof(double));
  auto* b = reinterpret_cast<unsigned char*>(v.data());
  for (std::size_t i = 0, k = 0; i < text.size(); i += 4, k += 3) {
    unsigned w = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      const bool padding = i + c >= text.size() - pad;
      const int d = padding ? 0 : value[static_cast<unsigned char>(text[i + c])];
      if (d < 0) throw Error("law trial: a packed column holds a character outside base64");
      w = w << 6 | static_cast<unsigned>(d);
    }
    for (std::size_t c = 0; c < 3 && k + c < n; ++c) b[k + c] = w >> (16 - 8 * c) & 255;
  }
  return v;
}

// The packed columns of a line, in the order they were written.
struct Columns {
  std::vector<std::vector<double>> data;
  int add(std::vector<double> c) {
    data.push_back(std::move(c));
    return static_cast<int>(data.size()) - 1;
  }
  std::vector<double> take(const json& index) {
    if (!index.is_number_unsigned() || index.get<std::size_t>() >= data.size())
      throw Error("law trial: a trajectory names a column the line does not hold");
    return std::move(data[index.get<std::size_t>()]);
  }
};

// phase, t, then x, u and λ row by row, each as a column; without columns
// (a journal's record), the column names alone.
json trajectory_json(const Trajectory& tr, Columns* columns) {
  json j = {{"state_names", tr.state_names()},
            {"control_names", tr.control_names()},
            {"costates", tr.has_costates()}};
  if (!columns) return j;
  std::vector<double> phase, x, u, lambda;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    phase.push_back(tr.phase(i));
    for (double v : tr.state(i)) x.push_back(v);
    for (double v : tr.control(i)) u.push_back(v);
    for (double v : tr.costate(i)) lambda.push_back(v);
  }
  j["columns"] = {columns->add(phase), columns->add(tr.times()), columns->add(x), columns->add(u),
                  columns->add(lambda)};
  return j;
}

Trajectory trajectory_from(const json& j, Columns* columns) {
  const auto xs = j.at("state_names").get<std::vector<std::string>>();
  const auto us = j.at("control_names").get<std::vector<std::string>>();
  const bool costates = j.at("costates").get<bool>();
  if (!columns) return Trajectory(xs, us, costates);
  const json& c = j.at("columns");
  const std::vector<double> phase = columns->take(c.at(0)), t = columns->take(c.at(1)),
                            x = columns->take(c.at(2)), u = columns->take(c.at(3)),
                            lambda = columns->take(c.at(4));
  const std::size_t n = t.size(), nx = xs.size(), nu = us.size();
  if (phase.size() != n || x.size() != n * nx || u.size() != n * nu ||
      lambda.size() != (costates ? n * nx : 0))
    throw Error("law trial: a trajectory's columns have different lengths");
  Trajectory tr(xs, us, costates);
  const std::span<const double> X(x), U(u), L(lambda);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(phase[i] >= 0 && phase[i] <= 1000) || phase[i] != std::floor(phase[i]))
      throw Error("law trial: a trajectory sample's phase is not a whole number in [0, 1000]");
    tr.append(static_cast<int>(phase[i]), t[i], X.subspan(i * nx, nx), U.subspan(i * nu, nu),
              costates ? L.subspan(i * nx, nx) : L.subspan(0, 0));
  }
  return tr;
}

json simulation_json(const SimulationResult& s, Columns* columns) {
  return {{"status", static_cast<int>(s.status)},
          {"message", s.message},
          {"final_time", number(s.final_time)},
          {"final_state", numbers(s.final_state)},
          {"objective", number(s.objective)},
          {"lagrange", number(s.lagrange)},
          {"terminal", numbers(s.terminal)},
          {"terminal_inequality", numbers(s.terminal_inequality)},
          {"junction", numbers(s.junction)},
          {"path_max", numbers(s.path_max)},
          {"state_bound_excess", numbers(s.state_bound_excess)},
          {"stopped", s.stopped},
          {"stats", {s.stats.steps, s.stats.rejected, s.stats.evaluations}},
          {"trajectory", trajectory_json(s.trajectory, columns)}};
}

SimulationResult simulation_from(const json& j, Columns* columns) {
  SimulationResult s;
  s.status = enum_from(j, "status", OdeStatus::NonFinite);
  s.message = j.at("message").get<std::string>();
  s.final_time = number_from(j.at("final_time"));
  s.final_state = numbers_from(j.at("final_state"));
  s.objective = number_from(j.at("objective"));
  s.lagrange = number_from(j.at("lagrange"));
  s.terminal = numbers_from(j.at("terminal"));
  s.terminal_inequality = numbers_from(j.at("terminal_inequality"));
  s.junction = numbers_from(j.at("junction"));
  s.path_max = numbers_from(j.at("path_max"));
  s.state_bound_excess = numbers_from(j.at("state_bound_excess"));
  s.stopped = j.at("stopped").get<bool>();
  const json& stats = j.at("stats");
  s.stats = {stats.at(0).get<long>(), stats.at(1).get<long>(), stats.at(2).get<long>()};
  s.trajectory = trajectory_from(j.at("trajectory"), columns);
  return s;
}

json flight_json(const ClosedLoopResult& f, Columns* columns) {
  return {{"flight", simulation_json(f.flight, columns)},
          {"predicted_final_time", number(f.predicted_final_time)},
          {"end", static_cast<int>(f.end)},
          {"disturbance_times", numbers(f.disturbance_times)},
          {"status", static_cast<int>(f.status)},
          {"miss", number(f.miss)},
          {"inequality_violation", number(f.inequality_violation)},
          {"tolerance", number(f.tolerance)}};
}

ClosedLoopResult flight_from(const json& j, Columns* columns) {
  ClosedLoopResult f;
  f.flight = simulation_from(j.at("flight"), columns);
  f.predicted_final_time = number_from(j.at("predicted_final_time"));
  f.end = enum_from(j, "end", FlightEnd::Manifold);
  f.disturbance_times = numbers_from(j.at("disturbance_times"));
  f.status = enum_from(j, "status", FlightStatus::IntegrationFailed);
  f.miss = number_from(j.at("miss"));
  f.inequality_violation = number_from(j.at("inequality_violation"));
  f.tolerance = number_from(j.at("tolerance"));
  return f;
}

json optimum_json(const OpenLoopOptimum& o, Columns* columns) {
  return {{"status", static_cast<int>(o.status)},
          {"detail", o.detail},
          {"objective", number(o.objective)},
          {"final_time", number(o.final_time)},
          {"trajectory", trajectory_json(o.trajectory, columns)}};
}

OpenLoopOptimum optimum_from(const json& j, Columns* columns) {
  OpenLoopOptimum o;
  o.status = enum_from(j, "status", OpenLoopStatus::Failed);
  o.detail = j.at("detail").get<std::string>();
  o.objective = number_from(j.at("objective"));
  o.final_time = number_from(j.at("final_time"));
  o.trajectory = trajectory_from(j.at("trajectory"), columns);
  return o;
}

// The trial with its trajectories' columns in `columns`, or left out.
json trial_json(const LawTrial& t, Columns* columns) {
  json j = {{"initial_state", numbers(t.initial_state)},
            {"flight", flight_json(t.flight, columns)},
            {"open_loop", optimum_json(t.open_loop, columns)},
            {"cost_gap", number(t.cost_gap)},
            {"peak_path", number(t.peak_path)},
            {"open_loop_continued", numbers(t.open_loop_continued)}};
  if (t.error) j["error"] = *t.error;
  return j;
}

LawTrial trial_from(const json& j, Columns* columns) {
  try {
    LawTrial t;
    t.initial_state = numbers_from(j.at("initial_state"));
    if (j.contains("error")) t.error = j.at("error").get<std::string>();
    t.flight = flight_from(j.at("flight"), columns);
    t.open_loop = optimum_from(j.at("open_loop"), columns);
    t.cost_gap = number_from(j.at("cost_gap"));
    t.peak_path = number_from(j.at("peak_path"));
    t.open_loop_continued = numbers_from(j.at("open_loop_continued"));
    t.resumed = !columns;
    return t;
  } catch (const json::exception& e) {
    throw Error(std::string("law trial: ") + e.what());
  }
}

}  // namespace

std::string law_trial_line(const LawTrial& t) {
  Columns columns;
  // JSON text escapes every tab inside its strings, so the first raw tab
  // ends the object.
  std::string line = trial_json(t, &columns).dump(-1, ' ', false, json::error_handler_t::replace);
  for (const std::vector<double>& c : columns.data) {
    line += '\t';
    append_base64(c, line);
  }
  return line;
}

LawTrial law_trial_from_line(std::string_view line) {
  std::size_t end = line.find('\t');
  json j;
  try {
    j = json::parse(line.substr(0, end));
  } catch (const json::exception& e) {
    throw Error(std::string("law trial from a worker: ") + e.what());
  }
  Columns columns;
  while (end != std::string_view::npos) {
    const std::size_t from = end + 1;
    end = line.find('\t', from);
    columns.data.push_back(from_base64(line.substr(from, end - from)));
  }
  return trial_from(j, &columns);
}

json law_trial_record(const LawTrial& trial) {
  return trial_json(trial, nullptr);
}

LawTrial law_trial_from_record(const json& record) {
  return trial_from(record, nullptr);
}

}  // namespace fieldguide::detail
