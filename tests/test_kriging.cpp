// Kriging against the real DACE toolbox's outputs on a 1400 × 5 field-like
// data set (tests/data/dace, see its README): ψ at given θ, the box-search
// trace row by row, the fitted θ, β, σ², and predictions and MSE at novel points.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/surrogate/kriging.hpp"

using namespace fieldguide;

namespace {

const std::string kDir = FIELDGUIDE_TEST_DATA "/dace/";

Eigen::MatrixXd load(const std::string& name) {
  std::ifstream in(kDir + name);
  EXPECT_TRUE(in.good()) << kDir + name;
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  Eigen::MatrixXd M(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) M(i, j) = rows[i][j];
  return M;
}

nlohmann::json settings() {
  std::ifstream in(kDir + "dace_octave.json");
  return nlohmann::json::parse(in);
}

struct Config {
  const char* name;
  int regression;
  Correlation correlation;
};
const Config kConfigs[] = {{"poly1_exp", 1, Correlation::Exponential},
                           {"poly1_gauss", 1, Correlation::Gaussian},
                           {"poly0_gauss", 0, Correlation::Gaussian}};

KrigingOptions dace_options(const Config& c) {
  KrigingOptions o;
  o.regression = c.regression;
  o.correlation = c.correlation;
  o.theta0 = {0.5};
  o.lower = {1e-3};
  o.upper = {10.0};
  return o;
}

class Dace : public ::testing::TestWithParam<Config> {
 protected:
  static void SetUpTestSuite() {
    S = new Eigen::MatrixXd(load("S.csv"));
    Y = new Eigen::MatrixXd(load("Y.csv"));
  }
  static void TearDownTestSuite() {
    delete S;
    delete Y;
  }
  static Eigen::MatrixXd* S;
  static Eigen::MatrixXd* Y;
};
Eigen::MatrixXd* Dace::S = nullptr;
Eigen::MatrixXd* Dace::Y = nullptr;

}  // namespace

TEST_P(Dace, PsiAtEveryTracedThetaAndTheTraceItself) {
  const Config c = GetParam();
  const Eigen::MatrixXd trace = load(std::string(c.name) + "_boxmin_trace.csv");
  KrigingFitSummary sum;
  const KrigingModel model = KrigingModel::fit(*S, *Y, dace_options(c), &sum);
  ASSERT_EQ(static_cast<int>(sum.trace.size()), trace.rows());
  // Every θ, every accept/reject decision, and ψ: to 1e-10 where R is well
  // conditioned. Small Gaussian θ make R nearly singular and ψ then depends on
  // the rounding order of the factorization (DACE's sparse Cholesky vs our
  // blocked one), so the tolerance grows with the conditioning.
  int loose = 0;
  for (int r = 0; r < trace.rows(); ++r) {
    for (int k = 0; k < 5; ++k)
      EXPECT_NEAR(sum.trace[r].theta[k], trace(r, k), 1e-12 * trace(r, k)) << "row " << r;
    const double rel = std::abs(sum.trace[r].psi - trace(r, 5)) / trace(r, 5);
    const double kappa = sum.trace[r].condition;
    const bool ill = kappa > 1e6;
    EXPECT_LT(rel, std::max(1e-10, 1e-15 * kappa)) << "row " << r << " kappa >= " << kappa;
    if (ill) ++loose;
    EXPECT_EQ(sum.trace[r].kind, static_cast<int>(trace(r, 6))) << "row " << r;
  }
  EXPECT_LE(loose, trace.rows() / 10);
  // Fitted θ, β (normalized units), σ² (unscaled) and ψ.
  nlohmann::json ref;
  const nlohmann::json all = settings();
  for (const auto& cfg : all["configs"])
    if (cfg["name"] == c.name) ref = cfg;
  const auto theta = ref["theta"].get<std::vector<double>>();
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(model.theta()[k], theta[k], 1e-6 * theta[k]);
  EXPECT_NEAR(sum.psi, ref["psi"].get<double>(), 1e-10 * ref["psi"].get<double>());
  EXPECT_NEAR(model.sigma2()[0], ref["sigma2"].get<double>(), 1e-8 * ref["sigma2"].get<double>());
  std::vector<double> beta = ref["beta"].is_array()
                                 ? ref["beta"].get<std::vector<double>>()
                                 : std::vector<double>{ref["beta"].get<double>()};
  ASSERT_EQ(model.beta().rows(), static_cast<int>(beta.size()));
  for (std::size_t i = 0; i < beta.size(); ++i) EXPECT_NEAR(model.beta()(i, 0), beta[i], 1e-8);
  EXPECT_EQ(sum.evaluations, ref["nv"].get<int>());

  // Predictions and MSE at the novel points.
  const Eigen::MatrixXd X = load("Xnovel.csv");
  const Eigen::MatrixXd P = load(std::string(c.name) + "_pred_novel.csv");
  const Eigen::MatrixXd E = load(std::string(c.name) + "_mse_novel.csv");
  KrigingModel::Workspace ws = model.workspace();
  double y[1];
  for (int i = 0; i < X.rows(); ++i) {
    std::vector<double> xi(5);
    for (int k = 0; k < 5; ++k) xi[k] = X(i, k);
    model.predict(xi, y, ws);
    EXPECT_NEAR(y[0], P(i, 0), 1e-8) << "point " << i;
    if (i % 20 == 0) EXPECT_NEAR(model.mse(xi)[0], E(i, 0), 1e-8 * std::abs(E(i, 0)) + 1e-14);
  }
}

INSTANTIATE_TEST_SUITE_P(Configurations, Dace, ::testing::ValuesIn(kConfigs),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Kriging, AStopRequestEndsTheFitWithAnError) {
  // A host's Ctrl-C: polled before each ψ evaluation of the θ search; asked
  // to stop at the fourth, the fit ends there with an Error, no model.
  Eigen::MatrixXd X(12, 1), Y(12, 1);
  for (int i = 0; i < 12; ++i) {
    X(i, 0) = i / 11.0;
    Y(i, 0) = std::sin(6.0 * X(i, 0));
  }
  KrigingOptions o;
  int polls = 0;
  o.stop_requested = [&polls] { return ++polls >= 4; };
  EXPECT_THROW(KrigingModel::fit(X, Y, o), Error);
  EXPECT_EQ(polls, 4);
  o.stop_requested = nullptr;
  EXPECT_NO_THROW(KrigingModel::fit(X, Y, o));  // the same fit without the hook
}
