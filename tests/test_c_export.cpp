// The law exported as C99 (fieldguide export): compiled with the system's C
// compiler in strict C99 mode, linked only against libm, and evaluated at
// states on and off the field; it must agree with FeedbackLaw::evaluate to
// 1e-12 for every correlation model and trend degree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "fieldguide/app/cli.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/c_export.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/guidance/law_selection.hpp"
#include "fieldguide/numerics/portable_exp.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "temp_dir.hpp"

using namespace fieldguide;
namespace fs = std::filesystem;

namespace {

const Problem& orbit_insertion() {
  static const Problem p = seed::make_orbit_insertion();
  return p;
}

const ExtremalField& field() {
  static const ExtremalField f =
      generate_field(orbit_insertion(), field_options(seed::orbit_insertion_field()));
  return f;
}

// A Gaussian law at the fixed θ0 (no likelihood search): quick to fit.
const FeedbackLaw& quick_law() {
  static const FeedbackLaw law = [] {
    FeedbackLawOptions o = law_options(seed::orbit_insertion_law(), 1e-8);
    o.kriging.search = ThetaSearch::Fixed;
    return FeedbackLaw::fit(orbit_insertion(), field(), o);
  }();
  return law;
}

int run(const std::string& command) {
  return std::system((command + " 2>&1").c_str());
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Evaluation points: every 7th site of the field, and the same states moved
// by up to ±20 % (off the field, where the law extrapolates), times along the flight.
std::vector<std::vector<double>> points() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<std::vector<double>> pts;
  int count = 0;
  for (const Extremal& e : field().extremals)
    for (std::size_t i = 0; i < e.trajectory.size(); ++i, ++count) {
      if (count % 7) continue;
      std::vector<double> row{e.trajectory.time(i)};
      for (double v : e.trajectory.state(i)) row.push_back(v);
      pts.push_back(row);
      for (std::size_t k = 0; k < row.size(); ++k) row[k] *= 1.0 + jitter(rng);
      pts.push_back(row);
    }
  return pts;
}

// Compiles the exported law with a driver that evaluates it at `pts`; returns
// one row per point: return code, controls, t_go.
std::vector<std::vector<double>> evaluate_in_c(const CLawSource& c, const fs::path& dir,
                                               const std::vector<std::vector<double>>& pts,
                                               int states, int controls) {
  fs::create_directories(dir);
  std::ofstream(dir / (c.name + ".h")) << c.header;
  std::ofstream(dir / (c.name + ".c")) << c.source;
  std::ofstream(dir / "driver.c") << "#include <stdio.h>\n#include \"" << c.name << ".h\"\n"
                                  << "int main(void) {\n  double t, x[" << states << "], u["
                                  << controls << "], tgo;\n  int k;\n"
                                  << "  while (scanf(\"%lf\", &t) == 1) {\n"
                                  << "    for (k = 0; k < " << states
                                  << "; ++k) if (scanf(\"%lf\", &x[k]) != 1) return 2;\n"
                                  << "    for (k = 0; k < " << controls << "; ++k) u[k] = -7.0;\n"
                                  << "    printf(\"%d\", " << c.name
                                  << "_evaluate(t, x, u, &tgo));\n"
                                  << "    for (k = 0; k < " << controls
                                  << "; ++k) printf(\" %.17g\", u[k]);\n"
                                  << "    printf(\" %.17g\\n\", tgo);\n  }\n  return 0;\n}\n";
  {
    std::ofstream in(dir / "points.txt");
    in.precision(17);
    for (const auto& p : pts) {
      for (double v : p) in << v << " ";
      in << "\n";
    }
  }
  const std::string cc = FIELDGUIDE_C_COMPILER;
  const std::string d = dir.string();
  const std::string flags = " -std=c99 -pedantic-errors -Wall -Wextra -Werror -O2 ";
  fs::remove(dir / "out.txt");
  const int compiled = run(cc + flags + "-c " + d + "/" + c.name + ".c -o " + d + "/law.o");
  EXPECT_EQ(compiled, 0) << c.name << ".c does not compile as strict C99";
  if (compiled != 0) return {};
  EXPECT_EQ(run("nm -u " + d + "/law.o > " + d + "/undefined.txt"), 0);
  std::istringstream undefined(slurp(dir / "undefined.txt"));
  std::string kind, symbol;
  // Only libm's exp, fabs, sqrt (and pow for the general exponential); no allocation, no stdio.
  const std::set<std::string> allowed{"exp", "fabs", "sqrt", "pow"};
  while (undefined >> kind >> symbol) EXPECT_TRUE(allowed.count(symbol)) << symbol;
  EXPECT_EQ(run(cc + flags + d + "/driver.c " + d + "/law.o -lm -o " + d + "/driver"), 0);
  EXPECT_EQ(run(d + "/driver < " + d + "/points.txt > " + d + "/out.txt"), 0);
  std::vector<std::vector<double>> rows;
  std::istringstream out(slurp(dir / "out.txt"));
  std::string line;
  while (std::getline(out, line)) {
    std::istringstream ls(line);
    std::vector<double> row;
    std::string tok;
    while (ls >> tok) row.push_back(std::strtod(tok.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

// max |C − C++| / max(1, |C++|) over all points and outputs.
double compare(const FeedbackLaw& law, const std::string& tag) {
  const Problem& problem = orbit_insertion();
  const int S = problem.sizes().states, C = problem.sizes().controls;
  const CLawSource c = export_law_c(law, "law_" + tag);
  const auto pts = points();
  const fieldguide::testing::TempDir dir("c_export_" + tag);
  const auto rows = evaluate_in_c(c, dir.path(), pts, S, C);
  EXPECT_EQ(rows.size(), pts.size());
  if (rows.size() != pts.size()) return INFINITY;
  double worst = 0;
  std::vector<double> u(C);
  FeedbackLaw::Workspace ws = law.workspace();
  for (std::size_t i = 0; i < std::min(rows.size(), pts.size()); ++i) {
    EXPECT_EQ(rows[i].size(), static_cast<std::size_t>(C + 2));
    if (rows[i].size() != static_cast<std::size_t>(C + 2)) break;
    EXPECT_EQ(rows[i][0], 0.0);
    std::fill(u.begin(), u.end(), -7.0);
    double tgo;
    law.evaluate(pts[i][0], std::span<const double>(pts[i]).subspan(1), u, tgo, ws);
    for (int k = 0; k < C; ++k)
      worst = std::max(worst, std::abs(rows[i][1 + k] - u[k]) / std::max(1.0, std::abs(u[k])));
    if (law.has_time_to_go())
      worst = std::max(worst, std::abs(rows[i][1 + C] - tgo) / std::max(1.0, std::abs(tgo)));
    else
      EXPECT_TRUE(std::isnan(rows[i][1 + C]));
  }
  return worst;
}

}  // namespace

TEST(CExport, TheFittedLawAgreesWithTheLibrary) {
  const FeedbackLaw law = select_validated_law(orbit_insertion(), field(),
                                               selection_options(seed::orbit_insertion_law()))
                              .law;
  const double worst = compare(law, "validated");
  std::cout << "  validated law (" << to_string(law.model().correlation()) << "), "
            << points().size() << " points: max relative difference " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
}

TEST(CExport, EveryCorrelationAndTrendAgreesWithTheLibrary) {
  for (Correlation corr :
       {Correlation::Exponential, Correlation::GeneralExponential, Correlation::Gaussian,
        Correlation::Linear, Correlation::Spline, Correlation::Cubic})
    for (int degree : {0, 1, 2}) {
      FeedbackLawOptions o = law_options(seed::orbit_insertion_law(), 1e-8);
      o.kriging.correlation = corr;
      o.kriging.regression = degree;
      o.kriging.search = ThetaSearch::Fixed;
      // Compact-support models need θ·|d| < 1 to reach neighbouring sites.
      o.kriging.theta0 = {0.5};
      // DACE's cubic model is not positive definite on the whole field's
      // clustered sites; three extremals of it are enough here.
      if (corr == Correlation::Cubic) {
        o.only_extremal = [](int e) { return e % 7 == 0; };
        o.kriging.theta0 = {5.0};
        o.kriging.nugget = 1e-3;
      }
      if (corr == Correlation::GeneralExponential) o.kriging.theta0 = {0.3, 0.3, 0.3, 1.5};
      const FeedbackLaw law = FeedbackLaw::fit(orbit_insertion(), field(), o);
      const std::string tag = to_string(corr) + "_" + std::to_string(degree);
      std::string ident = tag;
      for (char& ch : ident)
        if (ch == '-') ch = '_';
      const double worst = compare(law, ident);
      std::cout << "  " << tag << ": max relative difference " << worst << "\n";
      EXPECT_LT(worst, 1e-12) << tag;
    }
}

TEST(CExport, ASwitchingFunctionLawAgreesWithTheLibrary) {
  // The two-link arm's law reads ∂H/∂u of both torques and sets each from
  // its sign. Outside the switching layer the control is a bound, and C and
  // C++ agree exactly; inside it the control is s/layer, so a difference of
  // rounding in s is magnified by 1/layer (~1e3 of |∂H/∂u|'s range).
  const Problem arm = seed::make_two_link_arm();
  const ExtremalField arm_field = generate_field(arm, field_options(seed::two_link_arm_field()));
  LawRecipe recipe;  // the arm's own recipe is a switch-time law, which has no C export
  recipe.responses = {"switching_u1", "switching_u2", "t_go"};
  FeedbackLawOptions o = law_options(recipe, 1e-8);
  o.kriging.search = ThetaSearch::Fixed;
  o.kriging.theta0 = {0.5};
  const FeedbackLaw law = FeedbackLaw::fit(arm, arm_field, o);
  ASSERT_TRUE(law.has_switching());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::vector<std::vector<double>> pts;
  for (const Extremal& e : arm_field.extremals)
    for (std::size_t i = 0; i < e.trajectory.size(); i += 3) {
      std::vector<double> row{e.trajectory.time(i)};
      for (double v : e.trajectory.state(i)) row.push_back(v + jitter(rng));
      pts.push_back(row);
    }
  const CLawSource c = export_law_c(law, "law_arm");
  const fieldguide::testing::TempDir dir("c_export_switching");
  const auto rows = evaluate_in_c(c, dir.path(), pts, 4, 2);
  ASSERT_EQ(rows.size(), pts.size());
  FeedbackLaw::Workspace ws = law.workspace();
  int bangs = 0, exact = 0;
  double worst = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 4u);
    double u[2], tgo;
    law.evaluate(pts[i][0], std::span<const double>(pts[i]).subspan(1), u, tgo, ws);
    for (int k = 0; k < 2; ++k) {
      worst = std::max(worst, std::abs(rows[i][1 + k] - u[k]));
      if (std::abs(u[k]) == 1.0) ++bangs, exact += rows[i][1 + k] == u[k];
    }
    EXPECT_NEAR(rows[i][3], tgo, 1e-12 * std::max(1.0, std::abs(tgo)));
  }
  std::cout << "  switching law, " << pts.size() << " points: " << exact << " of " << bangs
            << " bang-bang controls identical, max difference " << worst << "\n";
  EXPECT_GT(bangs, static_cast<int>(pts.size()));
  EXPECT_EQ(exact, bangs);
  EXPECT_LT(worst, 1e-9);
}

TEST(CExport, NonFiniteInputIsRefusedAndNothingIsWritten) {
  const FeedbackLaw& law = quick_law();
  const CLawSource c = export_law_c(law, "law_nan");
  const fieldguide::testing::TempDir dir("c_export_nan");
  const auto rows =
      evaluate_in_c(c, dir.path(), {{0.1, NAN, NAN, NAN, NAN}}, orbit_insertion().sizes().states,
                    orbit_insertion().sizes().controls);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows[0].size(), 3u);  // rc, the one control, t_go
  EXPECT_EQ(rows[0][0], -1.0);
  EXPECT_EQ(rows[0][1], -7.0);  // u untouched
}

TEST(CExport, ABadNameIsAClearError) {
  const FeedbackLaw& law = quick_law();
  EXPECT_THROW(export_law_c(law, "2fast"), Error);
  EXPECT_THROW(export_law_c(law, "my-law"), Error);
  EXPECT_EQ(default_c_name("orbit-insertion"), "law_orbit_insertion");
}

TEST(PortableExp, IsWithinTwoUlpOfLibmOnTheWholeRange) {
  // Over [−708, 0] in 2e6 steps, plus the edges: clamped outside, NaN stays NaN.
  double worst = 0;
  for (int i = 0; i <= 2000000; ++i) {
    const double x = -708.0 * i / 2000000.0;
    const double ref = std::exp(x), got = portable_exp(x);
    const double ulp = std::nextafter(ref, INFINITY) - ref;
    worst = std::max(worst, std::abs(got - ref) / ulp);
  }
  std::cout << "  worst error " << worst << " ulp\n";
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(portable_exp(0.0), 1.0);
  EXPECT_EQ(portable_exp(-709.0), portable_exp(-708.0));
  EXPECT_NEAR(portable_exp(-708.0), 3.307553003638408e-308, 1e-322);
  EXPECT_EQ(portable_exp(-INFINITY), portable_exp(-708.0));
  EXPECT_EQ(portable_exp(1.0), 1.0);  // clamped
  EXPECT_TRUE(std::isnan(portable_exp(NAN)));
  EXPECT_NEAR(portable_exp(-1.0), 0.36787944117144233, 1e-16);
}

TEST(CExport, CommandLineWritesBothFilesOrNeither) {
  const FeedbackLaw& law = quick_law();
  const fieldguide::testing::TempDir dir("c_export_cli");
  const fs::path d = dir.path();
  std::ofstream(d / "law.json") << law.to_json();
  auto cli = [](std::vector<std::string> args, std::string& err) {
    args.insert(args.begin(), "fieldguide");
    std::vector<const char*> argv;
    for (auto& a : args) argv.push_back(a.c_str());
    std::ostringstream out, e;
    const int code = app::run_cli(static_cast<int>(argv.size()), argv.data(), out, e);
    err = e.str();
    return code;
  };
  std::string err;
  ASSERT_EQ(cli({"export", (d / "law.json").string(), "--c", (d / "out").string()}, err), 0) << err;
  const CLawSource expected = export_law_c(law, "law_orbit_insertion");
  EXPECT_EQ(slurp(d / "out" / "law_orbit_insertion.c"), expected.source);
  EXPECT_EQ(slurp(d / "out" / "law_orbit_insertion.h"), expected.header);
  // A truncated law file and a bad name: exit 2, a message, no files.
  const std::string text = law.to_json();
  std::ofstream(d / "cut.json") << text.substr(0, text.size() / 2);
  EXPECT_EQ(cli({"export", (d / "cut.json").string(), "--c", (d / "cut").string()}, err), 2);
  EXPECT_NE(err.find("cut.json"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "cut"));
  EXPECT_EQ(
      cli({"export", (d / "law.json").string(), "--c", (d / "bad").string(), "--name", "9lives"},
          err),
      2);
  EXPECT_NE(err.find("not a C identifier"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "bad"));
}
