// Field generation killed with SIGKILL at random moments and restarted each
// time: the finished field equals an uninterrupted run's, with no extremal
// lost, duplicated or torn.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "fieldguide/guidance/extremal_field.hpp"
#include "temp_dir.hpp"

extern char** environ;
namespace fs = std::filesystem;

namespace {

// Starts the CLI; returns its pid.
pid_t start(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

// Waits up to `ms`; kills with SIGKILL if still running. True if it finished by itself.
bool run_for(pid_t pid, int ms, int* exit_code) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return false;
}

}  // namespace

TEST(Resume, FieldKilledAtRandomPointsEqualsAnUninterruptedRun) {
  const fieldguide::testing::TempDir dir("resume_kill");
  const std::string cli = FIELDGUIDE_CLI;
  auto command = [&](const fs::path& out) {
    return std::vector<std::string>{cli,     "field",      "orbit-transfer",
                                    "--out", out.string(), "--quiet"};
  };
  int code = -1;
  ASSERT_TRUE(run_for(start(command(dir / "full.jsonl")), 120000, &code));
  ASSERT_EQ(code, 0);

  // Kill at random points (fixed seed): once during the setup, then each
  // time the file has grown to a random number of extremals, plus a random
  // few milliseconds so that some kills land in the middle of a write.
  // Progress, not wall time, sets the points, so a slower machine kills at
  // the same places.
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> jitter(0, 40);
  auto lines_in = [](const fs::path& p) {
    std::ifstream in(p);
    std::string l;
    int n = 0;
    while (std::getline(in, l)) ++n;
    return n;
  };
  const fs::path cut_path = dir / "cut.jsonl";
  int kills = 0;
  bool finished = false;
  {
    const pid_t pid = start(command(cut_path));
    finished = run_for(pid, 50, &code);  // the header, before any extremal
    kills += !finished;
  }
  int target = 1;
  while (!finished && target < 21) {
    target = std::min(21, target + 1 + static_cast<int>(rng() % 5));
    const pid_t pid = start(command(cut_path));
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    int status = 0;
    while (lines_in(cut_path) < 1 + target && std::chrono::steady_clock::now() < give_up) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        finished = true;
        code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (finished) break;
    finished = run_for(pid, jitter(rng), &code);
    kills += !finished;
  }
  if (!finished) ASSERT_TRUE(run_for(start(command(dir / "cut.jsonl")), 120000, &code));
  EXPECT_EQ(code, 0);
  EXPECT_GE(kills, 4) << "the runs were too short to be interrupted";

  const fieldguide::ExtremalField full = fieldguide::read_field((dir / "full.jsonl").string());
  const fieldguide::ExtremalField cut = fieldguide::read_field((dir / "cut.jsonl").string());
  ASSERT_EQ(cut.extremals.size(), full.extremals.size());
  std::set<int> seen;
  for (std::size_t i = 0; i < full.extremals.size(); ++i) {
    const auto& a = full.extremals[i];
    const auto& b = cut.extremals[i];
    EXPECT_TRUE(seen.insert(b.index).second) << "extremal " << b.index << " twice";
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.sample, b.sample);
    EXPECT_TRUE(b.ok());
    // Shooting may start from another neighbour after a restart: the same
    // root to the solver's tolerance, not bit for bit.
    EXPECT_NEAR(a.objective, b.objective, 1e-8) << "extremal " << a.index;
    EXPECT_EQ(a.trajectory.size(), b.trajectory.size());
  }
  // Every line of the file is whole JSON: one header, one line per extremal.
  std::ifstream in(dir / "cut.jsonl");
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) lines += !line.empty();
  EXPECT_EQ(lines, 1 + static_cast<int>(full.extremals.size()));
  std::printf("killed %d times; %zu extremals, none lost or duplicated\n", kills,
              cut.extremals.size());
}
