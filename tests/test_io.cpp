// CSV parsing, atomic writes, trajectory interpolation and name matching.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "temp_dir.hpp"

using namespace fieldguide;
namespace fs = std::filesystem;
using fieldguide::testing::TempDir;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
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
  const TempDir d("atomic");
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

TEST(Csv, FirstRowOfNumbersIsRefusedNotTakenAsTheHeader) {
  // Read as names, "0,0.1" would silently drop the first control sample.
  const std::string text = "# written without a header\n0,0.1\n0.5,0.2\n";
  try {
    parse_csv(text, "u.csv");
    FAIL() << "a first row of numbers was accepted as a header";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "u.csv:2: the first row is all numbers: a data row, not a header naming the columns");
    EXPECT_NE(e.hint().find("header row naming the columns"), std::string::npos) << e.hint();
    EXPECT_NE(e.hint().find("CsvHeader::None"), std::string::npos) << e.hint();
  }
  // Exponents, minus signs, spaces and quotes still make numbers; one name makes a header.
  EXPECT_NE(error_of([] { parse_csv("\"1e-3\", -2 ,.5\n", "q.csv"); }).find("all numbers"),
            std::string::npos);
  EXPECT_EQ(parse_csv("t,2\n0,1\n", "n.csv").columns, (std::vector<std::string>{"t", "2"}));
}

TEST(Csv, WithoutAHeaderEveryRowIsDataInColumnsX1X2) {
  const CsvTable t = parse_csv("# no header\n0,0.1,7\n\n0.5,0.2,8\n", "d.csv", CsvHeader::None);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"x1", "x2", "x3"}));
  ASSERT_EQ(t.rows.size(), 2u);  // no row consumed as names
  EXPECT_EQ(t.rows[0], (std::vector<double>{0.0, 0.1, 7.0}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{0.5, 0.2, 8.0}));
  EXPECT_EQ(error_of([] { parse_csv("1,2\n3\n", "d.csv", CsvHeader::None); }),
            "d.csv:2: 1 cells, the first row has 2");
  // A header where none is expected is a row that is not numbers.
  EXPECT_EQ(error_of([] { parse_csv("t,u\n0,1\n", "d.csv", CsvHeader::None); }),
            "d.csv:1: column 'x1': 't' is not a number");
  EXPECT_EQ(error_of([] { parse_csv("# only\n", "e.csv", CsvHeader::None); }),
            "e.csv: empty file (no data rows)");
}

namespace {
// Three samples t = 0, 1, 2 with state k of sample i = 10 k + i, control
// 100 + i and costate −(10 k + i): every cell says where it belongs.
Trajectory labelled(const std::vector<std::string>& xs, const std::vector<std::string>& us,
                    const std::vector<int>& state_ids, bool costates) {
  Trajectory tr(xs, us, costates);
  for (int i = 0; i < 3; ++i) {
    std::vector<double> x, u, l;
    for (int k : state_ids) x.push_back(10 * k + i), l.push_back(-(10 * k + i));
    for (std::size_t c = 0; c < us.size(); ++c) u.push_back(100 + i + 1000 * c);
    tr.append(0, i, x, u, costates ? l : std::vector<double>{});
  }
  return tr;
}
}  // namespace

TEST(Trajectory, MatchNamesReordersAPermutation) {
  // The guess's columns in the order (v, r, theta); the problem's (r, theta, v).
  const Trajectory guess = labelled({"v", "r", "theta"}, {"beta", "alpha"}, {2, 0, 1}, true);
  const Trajectory m = match_names(guess, {"r", "theta", "v"}, {"alpha", "beta"});
  EXPECT_EQ(m.state_names(), (std::vector<std::string>{"r", "theta", "v"}));
  EXPECT_EQ(m.control_names(), (std::vector<std::string>{"alpha", "beta"}));
  ASSERT_EQ(m.size(), 3u);
  ASSERT_TRUE(m.has_costates());
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.time(i), double(i));
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m.state(i)[k], 10.0 * k + i);  // state k is back at column k
      EXPECT_EQ(m.costate(i)[k], -(10.0 * k + i));
    }
    EXPECT_EQ(m.control(i)[0], 100.0 + i + 1000);  // alpha was the guess's second control
    EXPECT_EQ(m.control(i)[1], 100.0 + i);
  }
  // Names already in order: the same trajectory.
  const Trajectory same = match_names(m, m.state_names(), m.control_names());
  EXPECT_EQ(same.times(), m.times());
  EXPECT_EQ(same.state(2)[1], m.state(2)[1]);
}

TEST(Trajectory, MatchNamesRefusesOtherNamesEvenOfTheSameSize) {
  // Sizes agree (3 states, 1 control): the old positional matching took it.
  const Trajectory guess = labelled({"x", "y", "v"}, {"theta"}, {0, 1, 2}, false);
  try {
    match_names(guess, {"r", "theta", "v"}, {"theta"});
    FAIL() << "names that differ were accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "guess trajectory does not match the problem: its states (x, y, v), the "
              "problem's (r, theta, v)");
    EXPECT_FALSE(e.hint().empty());
  }
  // Both lists named when both differ; a repeated name is no permutation.
  EXPECT_NE(error_of([&] {
              match_names(guess, {"x", "y", "v"}, {"u"});
            }).find("its controls (theta), the problem's (u)"),
            std::string::npos);
  const Trajectory twice = labelled({"x", "x", "v"}, {"theta"}, {0, 1, 2}, false);
  EXPECT_NE(error_of([&] {
              match_names(twice, {"x", "v", "v"}, {"theta"});
            }).find("(x, x, v)"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              match_names(guess, {"x", "y"}, {"theta"});
            }).find("(x, y)"),
            std::string::npos);
}
