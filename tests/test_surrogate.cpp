// Latin hypercubes, and kriging behaviour beyond the DACE match: every
// correlation model interpolates, several responses, gradients against finite
// differences, robust handling of bad fields, and the model file.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fieldguide/core/error.hpp"
#include "fieldguide/surrogate/kriging.hpp"
#include "fieldguide/surrogate/latin_hypercube.hpp"

using namespace fieldguide;

TEST(LatinHypercube, OnePointPerStratumInEveryDimension) {
  for (auto pos : {StratumPosition::Random, StratumPosition::Centre}) {
    LhsOptions o;
    o.points = 26;
    o.dims = 5;
    o.seed = 7;
    o.position = pos;
    const Design d = latin_hypercube(o);
    for (int k = 0; k < o.dims; ++k) {
      std::set<int> strata;
      for (int i = 0; i < o.points; ++i) {
        ASSERT_GE(d.at(i, k), 0.0);
        ASSERT_LT(d.at(i, k), 1.0);
        strata.insert(static_cast<int>(d.at(i, k) * o.points));
      }
      EXPECT_EQ(static_cast<int>(strata.size()), o.points) << "dimension " << k;
    }
  }
}

TEST(LatinHypercube, MaximinImprovesAndExchangeSearchDoesBetter) {
  LhsOptions o;
  o.points = 21;
  o.dims = 2;
  o.seed = 3;
  o.candidates = 1;
  const double one = min_distance(maximin_latin_hypercube(o));
  o.candidates = 200;
  const Design best_of = maximin_latin_hypercube(o);
  const double many = min_distance(best_of);
  o.exchange_sweeps = 20;
  const Design exchanged = maximin_latin_hypercube(o);
  EXPECT_GE(many, one);
  EXPECT_GE(min_distance(exchanged), many);
  // Exchanges keep the Latin property.
  for (int k = 0; k < 2; ++k) {
    std::set<int> strata;
    for (int i = 0; i < o.points; ++i) strata.insert(static_cast<int>(exchanged.at(i, k) * 21));
    EXPECT_EQ(strata.size(), 21u);
  }
  // Same seed, same design.
  EXPECT_EQ(maximin_latin_hypercube(o).x, exchanged.x);
}

namespace {

// A smooth two-response field on [0, 1]² sampled on a jittered grid.
void field(int per_side, Eigen::MatrixXd& S, Eigen::MatrixXd& Y) {
  const int m = per_side * per_side;
  S.resize(m, 2);
  Y.resize(m, 2);
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j) {
      const int r = i * per_side + j;
      S(r, 0) = (i + 0.3 + 0.4 * std::sin(7.0 * r)) / per_side;
      S(r, 1) = (j + 0.3 + 0.4 * std::cos(5.0 * r)) / per_side;
      Y(r, 0) = std::sin(3 * S(r, 0)) * std::cos(2 * S(r, 1));
      Y(r, 1) = S(r, 0) * S(r, 0) + 0.5 * S(r, 1);
    }
}

}  // namespace

TEST(Kriging, EveryCorrelationInterpolatesTheSites) {
  Eigen::MatrixXd S, Y;
  field(7, S, Y);
  for (auto c : {Correlation::Exponential, Correlation::GeneralExponential, Correlation::Gaussian,
                 Correlation::Linear, Correlation::Spline, Correlation::Cubic})
    for (int reg : {0, 1, 2}) {
      KrigingOptions o;
      o.correlation = c;
      o.regression = reg;
      // The cubic model is not positive definite at long correlation lengths
      // (DACE fails there too): start it shorter.
      o.theta0 = {c == Correlation::Cubic ? 5.0 : 1.0};
      if (c == Correlation::GeneralExponential) o.theta0 = {1.0, 1.0, 1.5};
      o.lower = {0.1};
      o.upper = {20.0};
      if (c == Correlation::GeneralExponential) o.lower = {0.1, 0.1, 1.0}, o.upper = {20, 20, 2};
      const KrigingModel m = KrigingModel::fit(S, Y, o);
      for (int i = 0; i < S.rows(); i += 5) {
        const std::vector<double> x = {S(i, 0), S(i, 1)};
        const auto y = m.predict(x);
        EXPECT_NEAR(y[0], Y(i, 0), 1e-7) << to_string(c) << " reg " << reg;
        EXPECT_NEAR(y[1], Y(i, 1), 1e-7) << to_string(c) << " reg " << reg;
        EXPECT_LT(std::abs(m.mse(x)[0]), 1e-8);
      }
    }
}

TEST(Kriging, GradientMatchesFiniteDifferences) {
  Eigen::MatrixXd S, Y;
  field(6, S, Y);
  for (auto c : {Correlation::Gaussian, Correlation::Spline, Correlation::Cubic})
    for (int reg : {1, 2}) {
      KrigingOptions o;
      o.correlation = c;
      o.regression = reg;
      o.search = ThetaSearch::Fixed;
      o.theta0 = {2.0};
      const KrigingModel m = KrigingModel::fit(S, Y, o);
      const std::vector<double> x = {0.37, 0.61};
      const auto g = m.gradient(x);
      for (int k = 0; k < 2; ++k) {
        std::vector<double> xp = x, xm = x;
        xp[k] += 1e-6;
        xm[k] -= 1e-6;
        for (int j = 0; j < 2; ++j) {
          const double fd = (m.predict(xp)[j] - m.predict(xm)[j]) / 2e-6;
          EXPECT_NEAR(g[j * 2 + k], fd, 1e-5 * (1 + std::abs(fd))) << to_string(c);
        }
      }
    }
}

TEST(Kriging, DuplicateSitesAreRejectedOrMerged) {
  Eigen::MatrixXd S, Y;
  field(5, S, Y);
  S.row(7) = S.row(3);
  KrigingOptions o;
  try {
    KrigingModel::fit(S, Y, o);
    FAIL() << "duplicates accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sites 4 and 8 coincide"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("merge"), std::string::npos);
  }
  o.duplicates = DuplicatePolicy::Merge;
  KrigingFitSummary sum;
  const KrigingModel m = KrigingModel::fit(S, Y, o, &sum);
  EXPECT_EQ(sum.merged_sites, 1);
  EXPECT_EQ(m.sites(), 24);
  const auto y = m.predict(std::vector<double>{S(3, 0), S(3, 1)});
  EXPECT_NEAR(y[0], 0.5 * (Y(3, 0) + Y(7, 0)), 1e-7);  // merged responses are averaged
}

TEST(Kriging, NearDuplicatesAreFlaggedAndMergeOrNuggetFixesThem) {
  Eigen::MatrixXd S, Y;
  field(5, S, Y);
  S.row(7) = S.row(3);
  S(7, 0) += 1e-13;
  Y(7, 0) += 0.5;  // contradictory responses at nearly the same site
  KrigingOptions o;
  o.search = ThetaSearch::Fixed;
  o.theta0 = {0.5};
  KrigingFitSummary sum;
  const KrigingModel plain = KrigingModel::fit(S, Y, o, &sum);
  EXPECT_GT(sum.condition, 1e12);
  ASSERT_EQ(sum.warnings.size(), 1u);
  EXPECT_NE(sum.warnings[0].find("nugget"), std::string::npos);
  for (double v : plain.predict(std::vector<double>{0.5, 0.5})) EXPECT_TRUE(std::isfinite(v));
  o.duplicates = DuplicatePolicy::Merge;
  o.merge_tolerance = 1e-9;
  KrigingFitSummary merged;
  KrigingModel::fit(S, Y, o, &merged);
  EXPECT_EQ(merged.merged_sites, 1);
  EXPECT_TRUE(merged.warnings.empty());
  o.duplicates = DuplicatePolicy::Reject;
  o.nugget = 1e-6;
  KrigingFitSummary nug;
  KrigingModel::fit(S, Y, o, &nug);
  EXPECT_LT(nug.condition, 1e9);
}

TEST(Kriging, SingularCorrelationIsAnErrorWithAConditionEstimate) {
  Eigen::MatrixXd S, Y;
  field(5, S, Y);
  S.row(7) = S.row(3);
  S(7, 0) += 1e-12;
  KrigingOptions o;
  o.search = ThetaSearch::Fixed;
  o.correlation = Correlation::Gaussian;
  o.theta0 = {1e-3};  // long correlation length and no nugget: R is singular
  o.nugget = 0.0;
  try {
    KrigingModel::fit(S, Y, o);
    FAIL() << "a singular R was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("condition estimate"), std::string::npos);
    EXPECT_NE(e.hint().find("nugget"), std::string::npos);
  }
}

TEST(Kriging, MoreTrendTermsThanSitesIsRejected) {
  Eigen::MatrixXd S(5, 3), Y(5, 1);
  S.setRandom();
  Y.setRandom();
  KrigingOptions o;
  o.regression = 2;  // 10 terms in 3 dimensions
  EXPECT_THROW(KrigingModel::fit(S, Y, o), Error);
  Eigen::MatrixXd bad = S;
  bad(1, 1) = std::nan("");
  o.regression = 0;
  EXPECT_THROW(KrigingModel::fit(bad, Y, o), Error);
}

TEST(Kriging, ModelFileRoundTripsAndRejectsDamage) {
  Eigen::MatrixXd S, Y;
  field(6, S, Y);
  KrigingOptions o;
  o.correlation = Correlation::Spline;
  const KrigingModel m = KrigingModel::fit(S, Y, o);
  const std::string text = m.to_json();
  const KrigingModel back = KrigingModel::from_json(text, "model.json");
  const std::vector<double> x = {0.42, 0.77};
  EXPECT_EQ(m.predict(x), back.predict(x));
  EXPECT_NEAR(m.mse(x)[0], back.mse(x)[0], 1e-12);  // factors rebuilt on first use
  EXPECT_THROW(KrigingModel::from_json(text.substr(0, text.size() / 2), "t.json"), Error);
  std::string flipped = text;
  flipped[flipped.find("\"theta\":[") + 9] = '-';  // a negative θ
  EXPECT_THROW(KrigingModel::from_json(flipped, "f.json"), Error);
  std::string other = text;
  other.replace(other.find("fieldguide-kriging"), 18, "something-else-xx");
  try {
    KrigingModel::from_json(other, "o.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("o.json"), std::string::npos);
  }
}

TEST(Kriging, FitIsIdenticalForAnyThreadCount) {
  Eigen::MatrixXd S, Y;
  field(18, S, Y);  // 324 sites: several Cholesky blocks
  KrigingOptions o;
  o.threads = 1;
  const KrigingModel a = KrigingModel::fit(S, Y, o);
  o.threads = 2;
  const KrigingModel b = KrigingModel::fit(S, Y, o);
  EXPECT_EQ(a.to_json(), b.to_json());
}
