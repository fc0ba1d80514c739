#include "output.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "fieldguide/core/error.hpp"

namespace fieldguide::app {

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

std::string exponent_text(double v) {
  if (!(std::isfinite(v) && v > 0)) return std::to_string(v);
  const int e = static_cast<int>(std::floor(std::log10(v)));
  std::ostringstream s;
  s << std::setprecision(3) << v / std::pow(10.0, e);
  if (s.str() == "10") return "1e" + std::to_string(e + 1);  // log10 rounded down
  return s.str() + "e" + std::to_string(e);
}

nlohmann::json simulation_json(const Problem& problem, const SimulationResult& r) {
  nlohmann::json j;
  j["problem"] = problem.id();
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["final_time"] = r.final_time;
  j["final_state"] = r.final_state;
  j["state_names"] = problem.info().state_names;
  j["objective"] = r.objective;
  j["reported_objective"] = problem.info().reported_objective_scale * r.objective;
  j["terminal_residual"] = r.terminal;
  j["terminal_names"] = problem.info().terminal_names;
  j["terminal_inequality"] = r.terminal_inequality;
  j["path_max"] = r.path_max;
  j["path_names"] = problem.info().path_names;
  j["integrator"] = {{"steps", r.stats.steps},
                     {"rejected", r.stats.rejected},
                     {"evaluations", r.stats.evaluations}};
  return j;
}

double predict_seconds(const KrigingModel& model, std::span<const double> x, int reps) {
  KrigingModel::Workspace ws = model.workspace();
  std::vector<double> y(model.responses());
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) model.predict(x, y, ws);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "'", "check the path");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json saddle_point_check_json(const SaddlePointCheck& c) {
  return {{"passed", c.passed},
          {"minimizer_best", c.minimizer_best},
          {"maximizer_best", c.maximizer_best},
          {"gap", c.gap},
          {"tolerance", c.tolerance},
          {"detail", c.detail}};
}

void write_json(const std::string& path, const nlohmann::json& j) {
  write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace fieldguide::app
