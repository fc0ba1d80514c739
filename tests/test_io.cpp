// CSV parsing, atomic writes and trajectory interpolation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"

using namespace fieldguide;
namespace fs = std::filesystem;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("fieldguide_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Csv, ParsesNumbersAndSkipsCommentsAndBlankLines) {
  const CsvTable t = parse_csv("# controls\nt, u1\n0, 1.5\n\n1e-1,-2\n", "c.csv");
  ASSERT_EQ(t.columns, (std::vector<std::string>{"t", "u1"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[1][0], 0.1);
  EXPECT_DOUBLE_EQ(t.rows[1][1], -2.0);
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of([] { parse_csv("t,u1\n0,1\n1,abc\n", "c.csv"); }),
            "c.csv:3: column 'u1': 'abc' is not a number");
  EXPECT_EQ(error_of([] { parse_csv("t,u1\n0,1,2\n", "c.csv"); }),
            "c.csv:2: 3 cells, the header has 2");
  EXPECT_EQ(error_of([] { parse_csv("", "e.csv"); }), "e.csv: empty file (no header row)");
  EXPECT_NE(error_of([] { read_csv("/nonexistent/x.csv"); }).find("cannot read"),
            std::string::npos);
}

TEST(Csv, ControlsNeedTimeAndEveryControlColumn) {
  const CsvTable t = parse_csv("t,alpha\n0,1\n", "c.csv");
  EXPECT_NE(error_of([&] {
              controls_from_csv(t, {"alpha", "sigma"});
            }).find("sigma"),
            std::string::npos);
  const CsvTable back = parse_csv("t,u\n1,0\n0,1\n", "b.csv");
  EXPECT_NE(error_of([&] { controls_from_csv(back, {"u"}); }).find("before the previous"),
            std::string::npos);
}

TEST(AtomicWrite, WritesWholeFileAndReportsAMissingDirectory) {
  const fs::path d = temp_dir("atomic");
  write_file_atomic(d / "a.txt", "hello\n");
  std::ifstream in(d / "a.txt");
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "hello");
  EXPECT_NE(
      error_of([&] { write_file_atomic(d / "missing" / "a.txt", "x"); }).find("does not exist"),
      std::string::npos);
  // No temporary file is left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++files;
  EXPECT_EQ(files, 1);
}

TEST(AtomicWrite, UnwritableDirectoryGivesAnError) {
  // Nothing can be created in /proc, not even by root (CI runs as root, so a
  // permission-bit test would not exercise the error path there).
  const std::string msg = error_of([] { write_file_atomic("/proc/fieldguide_out.json", "x"); });
  EXPECT_NE(msg.find("cannot write '/proc/fieldguide_out.json'"), std::string::npos) << msg;
}

TEST(Trajectory, InterpolatesWithinPhasesAndJumpsAtBoundaries) {
  Trajectory tr({"x"}, {"u"});
  const double x0[] = {0}, x1[] = {1}, x2[] = {3};
  const double u0[] = {1}, u1[] = {-1};
  tr.append(0, 0.0, x0, u0);
  tr.append(0, 1.0, x1, u0);
  tr.append(1, 1.0, x1, u1);
  tr.append(1, 2.0, x2, u1);
  EXPECT_DOUBLE_EQ(tr.state_at(0.5)[0], 0.5);
  EXPECT_DOUBLE_EQ(tr.state_at(1.5)[0], 2.0);
  EXPECT_DOUBLE_EQ(tr.control_at(0.999)[0], 1.0);
  EXPECT_DOUBLE_EQ(tr.control_at(1.0)[0], -1.0);  // boundary takes the later phase
  EXPECT_DOUBLE_EQ(tr.state_at(5.0)[0], 3.0);     // clamped
  EXPECT_EQ(tr.phase_boundaries(), (std::vector<double>{1.0}));
  EXPECT_THROW(tr.append(1, 0.5, x0, u0), Error);
  const std::string csv = trajectory_to_csv(tr);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "phase,t,x,u");
  const CsvTable back = parse_csv(csv, "round-trip");
  EXPECT_EQ(back.rows.size(), 4u);
  EXPECT_DOUBLE_EQ(back.rows[3][2], 3.0);
  const auto j = trajectory_to_json(tr);
  EXPECT_EQ(j["t"].size(), 4u);
  EXPECT_EQ(j["phase"][2], 1);
}
