// Numerical faults and damaged files (issue: reliability): each gives a
// status and a message, never a crash, a non-finite answer reported as good,
// or a partial output file.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <type_traits>

#include "fieldguide/app/cli.hpp"
#include "fieldguide/core/error.hpp"
#include "fieldguide/guidance/closed_loop.hpp"
#include "fieldguide/numerics/ode.hpp"
#include "fieldguide/problems/seed_problems.hpp"
#include "fieldguide/transcribe/simulate.hpp"
#include "simple_problems.hpp"
#include "temp_dir.hpp"

using namespace fieldguide;
namespace fs = std::filesystem;
using fieldguide::testing::TempDir;

namespace {

// x' = u·(1 + √(0.5 − x)): the user's dynamics return NaN once x passes 0.5,
// and x(1) = 1 can only be reached through there.
struct NanPastHalf : fieldguide::testing::MinimumEnergy {
  ProblemInfo info() const {
    ProblemInfo i = MinimumEnergy::info();
    i.id = "nan-past-half";
    return i;
  }
  template <typename T>
  void dynamics(int, const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> dx) const {
    using std::sqrt;
    dx[0] = u[0] * (1.0 + sqrt(0.5 - x[0]));
  }
};

// x(1) = 1 with |u| ≤ 0.1: no control reaches the target.
struct Unreachable : fieldguide::testing::MinimumEnergy {
  ProblemInfo info() const {
    ProblemInfo i = MinimumEnergy::info();
    i.id = "unreachable";
    i.phases[0].control_bounds = {{-0.1, 0.1}};
    return i;
  }
};

// The ballistic hop whose user code aborts the process for launch speeds
// above 1.15: the nominal (1.1) is fine, some extremals of the box v0 ∈
// [1, 1.2] kill their worker.
struct AbortingHop : fieldguide::testing::BallisticHop {
  ProblemInfo info() const {
    ProblemInfo i = BallisticHop::info();
    i.id = "aborting-hop";
    return i;
  }
  template <typename T>
  void dynamics(int k, const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p,
                std::span<T> dx) const {
    if constexpr (std::is_same_v<T, double>)
      if (x[1] > 1.15) std::abort();
    BallisticHop::dynamics<T>(k, t, x, u, p, dx);
  }
};

struct CliRun {
  int code;
  std::string err;
};
CliRun cli(std::vector<std::string> args) {
  args.insert(args.begin(), "fieldguide");
  std::vector<const char*> argv;
  for (auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = app::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, err.str()};
}

// Loads `text` with `load`; true if it loaded, false for an Error; any other
// exception fails the test (a crash would end it).
template <typename Load>
bool loads(const std::string& text, Load load, const std::string& what) {
  try {
    load(text);
    return true;
  } catch (const Error&) {
    return false;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": not an Error: " << e.what();
    return false;
  }
}

}  // namespace

TEST(Faults, NanFromUserDynamicsIsAStatusInSimulationAndCollocation) {
  const Problem p{NanPastHalf{}};
  const std::vector<double> end{1.0}, x0{0.0};
  const SimulationResult s = simulate(
      p, [](int, double, std::span<const double>, std::span<double> u) { u[0] = 1.0; }, end, x0);
  EXPECT_EQ(s.status, OdeStatus::NonFinite);
  EXPECT_FALSE(s.message.empty());
  // IPOPT meets NaN wherever x > 0.5 and cannot reach x(1) = 1.
  const CollocationSolution c = solve_gauss_collocation(p, {}, {});
  EXPECT_FALSE(c.ok());
  EXPECT_FALSE(c.nlp.message.empty());
  EXPECT_GT(std::abs(c.terminal_residual.at(0)), 1e-3) << "reported as reaching the target";
  std::cout << "  simulation: " << s.message << "\n  collocation: " << to_string(c.nlp.status)
            << ": " << c.nlp.message << "\n";
}

TEST(Faults, InfeasibleTerminalConstraintIsReportedAsInfeasible) {
  const Problem p{Unreachable{}};
  CollocationOptions o;
  o.nodes = {20};  // one segment: the spread of IPOPT's infeasible point below is its own
  const CollocationSolution c = solve_gauss_collocation(p, {}, o);
  EXPECT_EQ(c.nlp.status, NlpStatus::Infeasible) << c.nlp.message;
  // Near the closest reachable x(1) = 0.1 (IPOPT's infeasible point spreads
  // the violation over the defects too), and not reported as reached.
  EXPECT_LT(c.terminal_residual.at(0), -0.8);
  EXPECT_FALSE(c.ok());
}

TEST(Faults, StepSizeUnderflowAtASingularity) {
  // x' = 1/(1 − t)²: the right-hand side grows without bound at t = 1.
  auto rhs = [](double t, std::span<const double>, std::span<double> dx) {
    dx[0] = 1.0 / ((1.0 - t) * (1.0 - t));
  };
  const std::vector<double> x0{0.0};
  const auto r = integrate_dopri5<double>(rhs, 0.0, 2.0, std::span<const double>(x0));
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.status == OdeStatus::StepUnderflow || r.status == OdeStatus::NonFinite)
      << to_string(r.status);
  EXPECT_FALSE(r.message.empty());
  EXPECT_LT(r.t, 1.0);
  std::cout << "  " << to_string(r.status) << " at t = " << r.t << ": " << r.message << "\n";
}

TEST(Faults, KrigingWithMoreTrendTermsThanSitesIsAClearError) {
  // Five sites in 3-D cannot carry the 10 terms of a quadratic trend.
  Eigen::MatrixXd S(5, 3), Y(5, 1);
  S << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  Y << 0, 1, 2, 3, 4;
  KrigingOptions o;
  o.regression = 2;
  try {
    KrigingModel::fit(S, Y, o);
    FAIL() << "fitted 10 terms to 5 sites";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("10"), std::string::npos) << e.what();
  }
}

TEST(Faults, TruncatedAndBitFlippedLawAndFieldFilesNeverCrash) {
  const Problem p = seed::make_orbit_insertion();
  FieldOptions fo = field_options(seed::orbit_insertion_field());
  fo.extremals = 4;
  const TempDir d("files");
  fo.path = (d / "field.jsonl").string();
  const ExtremalField field = generate_field(p, fo);
  ASSERT_EQ(field.failed(), 0);
  FeedbackLawOptions lo = law_options(seed::orbit_insertion_law(), 1e-8);
  lo.kriging.search = ThetaSearch::Fixed;
  const std::string law = FeedbackLaw::fit(p, field, lo).to_json();
  std::ifstream in(fo.path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string field_text = ss.str();

  auto load_law = [&p](const std::string& t) { FeedbackLaw::from_json(p, t, "law.json"); };
  auto load_field = [](const std::string& t) { return parse_field(t, "field.jsonl"); };
  // Truncation: the law is one JSON document, so every cut is an error; a
  // field file keeps its whole lines (a cut last line is what a kill leaves).
  int law_loaded = 0;
  for (std::size_t n = 0; n < law.size(); n += 97)
    law_loaded += loads(law.substr(0, n), load_law, "law cut at " + std::to_string(n));
  EXPECT_EQ(law_loaded, 0);
  for (std::size_t n = 0; n < field_text.size(); n += 211) {
    const std::string cut = field_text.substr(0, n);
    try {
      const ExtremalField f = load_field(cut);
      EXPECT_LE(f.extremals.size(), field.extremals.size());
      for (std::size_t e = 0; e < f.extremals.size(); ++e)
        EXPECT_EQ(f.extremals[e].objective, field.extremals[e].objective);
    } catch (const Error&) {
    }
  }
  // Bit flips: 400 random single-bit changes of each file.
  std::mt19937_64 rng(11);
  int law_rejected = 0, field_rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string a = law, b = field_text;
    a[rng() % a.size()] ^= static_cast<char>(1u << (rng() % 8));
    b[rng() % b.size()] ^= static_cast<char>(1u << (rng() % 8));
    law_rejected += !loads(a, load_law, "flipped law");
    field_rejected += !loads(b, load_field, "flipped field");
  }
  // Most flips hit structure or a digit's validity and are rejected; the
  // rest change a number and load as a (different) valid file.
  std::cout << "  bit flips rejected: law " << law_rejected << "/400, field " << field_rejected
            << "/400\n";
  EXPECT_GT(law_rejected, 100);
  EXPECT_GT(field_rejected, 100);

  // From the command line: exit 2, the file named, nothing written.
  std::ofstream(d / "cut.json") << law.substr(0, law.size() / 3);
  const CliRun r = cli({"guide", "orbit-insertion", "--model", (d / "cut.json").string(), "--json",
                        (d / "out.json").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cut.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out.json"));
}

TEST(Faults, FullDiskGivesAnErrorAndLeavesNoFile) {
  // A child process may write at most 512 bytes per file (RLIMIT_FSIZE): a
  // write past that fails as on a full disk.
  const TempDir d("full");
  int pipe_fd[2];
  ASSERT_EQ(pipe(pipe_fd), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{512, 512};
    setrlimit(RLIMIT_FSIZE, &lim);
    const CliRun r = cli({"solve", "two-link-arm", "--method", "gpm", "--nodes", "20", "--quiet",
                          "--json", (d / "out.json").string()});
    const std::string msg = std::to_string(r.code) + "\n" + r.err;
    (void)!write(pipe_fd[1], msg.data(), msg.size());
    _exit(0);
  }
  close(pipe_fd[1]);
  std::string msg;
  char buf[512];
  for (ssize_t n; (n = read(pipe_fd[0], buf, sizeof buf)) > 0;) msg.append(buf, n);
  close(pipe_fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(msg.substr(0, 2), "2\n") << msg;
  EXPECT_NE(msg.find("cannot write"), std::string::npos) << msg;
  EXPECT_NE(msg.find("disk space"), std::string::npos) << msg;
  std::cout << msg.substr(2);
  EXPECT_TRUE(fs::is_empty(d)) << "a partial or temporary file was left";
}

TEST(Faults, ACollocationWorkerProcessThatDiesIsReportedAndTheFileKeepsTheRest) {
  // `field --threads 2` solves collocation extremals in forked processes; one
  // killed by the user's code (SIGABRT) must not take the run down silently
  // or leave a damaged file: the caller gets an Error and a resumable file.
  const Problem p{AbortingHop{}};
  const TempDir d("worker_abort");
  FieldOptions o = field_options(AbortingHop::field());
  o.collocation.start = MeshStart{1, 10};
  o.extremals = 6;
  o.threads = 2;
  o.path = (d / "f.jsonl").string();
  try {
    generate_field(p, o);
    FAIL() << "a worker died and nobody said so";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("worker process was killed by signal 6"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.hint()).find("FieldOptions::threads = 1"), std::string::npos)
        << e.hint();
  }
  // Whatever was finished is on disk, whole lines only, each a valid extremal.
  // (The worker that drew no launch above 1.15 finished all of its share.)
  const ExtremalField f = read_field(o.path);
  EXPECT_GE(f.extremals.size(), 1u);
  EXPECT_LT(f.extremals.size(), 6u);
  for (const Extremal& e : f.extremals) {
    EXPECT_TRUE(e.ok());
    EXPECT_LE(e.initial_state[1], 1.15);
    EXPECT_NEAR(e.final_time, 2.0 * e.initial_state[1], 1e-6);  // t_f = 2 v0
  }
}
