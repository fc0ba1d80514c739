// Kriging fit and prediction on the DACE oracle data (1400 × 5) and on a
// synthetic p = 1450, n = 5, ν = 3 field: fit time and ψ evaluations, RMSE on
// the novel points, single-point latency (median of 20 000 calls, no
// allocation) and batch throughput. DACE's own figures (Octave, same kind of
// 2-core machine) are read from the oracle's JSON for the ratio; the Python
// peers run in bench/kriging_peers.py.
//
// Usage: bench_kriging [--data tests/data/dace] [--threads T] [--json out.json]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fieldguide/surrogate/kriging.hpp"

using namespace fieldguide;
using Clock = std::chrono::steady_clock;

namespace {

Eigen::MatrixXd load(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> r;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  Eigen::MatrixXd M(rows.size(), rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) M(i, j) = rows[i][j];
  return M;
}

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Latency {
  double median_us, p90_us, batch_points_per_s;
};

Latency latency(const KrigingModel& m, const Eigen::MatrixXd& X) {
  KrigingModel::Workspace ws = m.workspace();
  std::vector<double> x(m.dims()), y(m.responses());
  std::vector<double> t;
  const int reps = 20000;
  t.reserve(reps);
  double sink = 0;
  for (int r = 0; r < reps; ++r) {
    for (int k = 0; k < m.dims(); ++k) x[k] = X(r % X.rows(), k);
    const auto t0 = Clock::now();
    m.predict(x, y, ws);
    t.push_back(seconds(t0) * 1e6);
    sink += y[0];
  }
  std::sort(t.begin(), t.end());
  const auto t0 = Clock::now();
  const int batch = 100000;
  for (int r = 0; r < batch; ++r) {
    for (int k = 0; k < m.dims(); ++k) x[k] = X(r % X.rows(), k);
    m.predict(x, y, ws);
    sink += y[0];
  }
  const double bs = seconds(t0);
  if (sink == 12345.678) std::printf(" ");
  return {t[t.size() / 2], t[t.size() * 9 / 10], batch / bs};
}

double rmse(const KrigingModel& m, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  double s = 0;
  for (int i = 0; i < X.rows(); ++i) {
    std::vector<double> x(X.cols());
    for (int k = 0; k < X.cols(); ++k) x[k] = X(i, k);
    const double d = m.predict(x)[0] - Y(i, 0);
    s += d * d;
  }
  return std::sqrt(s / X.rows());
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = "tests/data/dace", json_path;
  int threads = 2;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc)
      dir = argv[++i];
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_kriging [--data DIR] [--threads T] [--json out.json]\n");
      return 2;
    }
  }
  const Eigen::MatrixXd S = load(dir + "/S.csv"), Y = load(dir + "/Y.csv");
  const Eigen::MatrixXd Xn = load(dir + "/Xnovel.csv"), Yn = load(dir + "/Ynovel.csv");
  std::ifstream js(dir + "/dace_octave.json");
  const nlohmann::json dace = nlohmann::json::parse(js);
  nlohmann::json out = nlohmann::json::array();
  std::printf(
      "| data | config | fit s (ours) | psi evals | s per psi | DACE fit s | DACE s per psi | "
      "speed-up per psi | RMSE novel (ours) | RMSE novel (DACE) | t_pred median us | "
      "DACE t_pred us | batch points/s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& cfg : dace["configs"]) {
    KrigingOptions o;
    o.regression = cfg["regr_order"].get<int>();
    o.correlation = correlation_from_string(cfg["corr"].get<std::string>());
    o.theta0 = {0.5};
    o.lower = {1e-3};
    o.upper = {10.0};
    o.threads = threads;
    KrigingFitSummary sum;
    const auto t0 = Clock::now();
    const KrigingModel m = KrigingModel::fit(S, Y, o, &sum);
    const double fit_s = seconds(t0);
    const Latency lat = latency(m, Xn);
    const double ours_rmse = rmse(m, Xn, Yn);
    const double per = fit_s / sum.evaluations, dace_per = cfg["s_per_objective"].get<double>();
    std::printf(
        "| oracle 1400x5 | %s | %.3f | %d | %.4f | %.2f | %.3f | %.1fx | %.6g | %.6g | %.2f | "
        "%.0f | %.0f |\n",
        cfg["name"].get<std::string>().c_str(), fit_s, sum.evaluations, per,
        cfg["fit_s"].get<double>(), dace_per, dace_per / per, ours_rmse,
        cfg["err_novel_extremals"]["rmse"].get<double>(), lat.median_us,
        cfg["single_predict"]["median_us"].get<double>(), lat.batch_points_per_s);
    out.push_back({{"data", "oracle"},
                   {"config", cfg["name"]},
                   {"fit_seconds", fit_s},
                   {"evaluations", sum.evaluations},
                   {"rmse_novel", ours_rmse},
                   {"predict_median_us", lat.median_us},
                   {"predict_p90_us", lat.p90_us},
                   {"batch_points_per_second", lat.batch_points_per_s},
                   {"memory_bytes", m.prediction_memory_bytes()}});
  }
  // Synthetic p = 1450, n = 5, ν = 3 (the AOTV law's shape): smooth responses.
  {
    const int p = 1450, n = 5;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-1, 1);
    Eigen::MatrixXd X(p, n), R(p, 3);
    for (int i = 0; i < p; ++i) {
      for (int k = 0; k < n; ++k) X(i, k) = U(rng);
      R(i, 0) = std::sin(X(i, 0) + 0.5 * X(i, 1)) + 0.2 * X(i, 2) * X(i, 3);
      R(i, 1) = std::cos(X(i, 1) - X(i, 4)) + 0.1 * X(i, 0);
      R(i, 2) = X(i, 0) * X(i, 0) + std::exp(0.3 * X(i, 2));
    }
    KrigingOptions o;
    o.regression = 1;
    o.correlation = Correlation::Exponential;
    o.threads = threads;
    KrigingFitSummary sum;
    const auto t0 = Clock::now();
    const KrigingModel m = KrigingModel::fit(X, R, o, &sum);
    const double fit_s = seconds(t0);
    const Latency lat = latency(m, X);
    std::printf(
        "| synthetic 1450x5, nu=3 | poly1_exp | %.3f | %d | %.4f | | | | | | %.2f | | %.0f |\n",
        fit_s, sum.evaluations, fit_s / sum.evaluations, lat.median_us, lat.batch_points_per_s);
    std::printf("\nsynthetic model memory M = %.1f kB, t_pred p90 = %.2f us\n",
                m.prediction_memory_bytes() / 1024.0, lat.p90_us);
    out.push_back({{"data", "synthetic"},
                   {"fit_seconds", fit_s},
                   {"evaluations", sum.evaluations},
                   {"predict_median_us", lat.median_us},
                   {"predict_p90_us", lat.p90_us},
                   {"batch_points_per_second", lat.batch_points_per_s},
                   {"memory_bytes", m.prediction_memory_bytes()}});
  }
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << "\n";
  return 0;
}
