// Every input the fuzzers crashed on (fuzz/regressions/TARGET/) and every
// seed input (fuzz/corpus/TARGET/), replayed through the same code the fuzz
// targets run: each must end in a clear fieldguide::Error or succeed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/fuzz_bodies.hpp"

namespace fs = std::filesystem;

namespace {
void replay(const std::string& target, void (*body)(const std::string&), int* count) {
  for (const char* kind : {"regressions", "corpus"}) {
    const fs::path dir = fs::path(FIELDGUIDE_SOURCE_DIR) / "fuzz" / kind / target;
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(body(s.str()));
      ++*count;
    }
  }
}
}  // namespace

TEST(FuzzRegressions, ConfigLoader) {
  int n = 0;
  replay("config", fieldguide::fuzz::config, &n);
  EXPECT_GE(n, 4);
}
TEST(FuzzRegressions, ModelAndLawLoaders) {
  int n = 0;
  replay("model", fieldguide::fuzz::model, &n);
  EXPECT_GE(n, 4);
}
TEST(FuzzRegressions, FieldLoader) {
  int n = 0;
  replay("field", fieldguide::fuzz::field, &n);
  EXPECT_GE(n, 2);
}
TEST(FuzzRegressions, TrajectoryCsvReader) {
  int n = 0;
  replay("csv", fieldguide::fuzz::csv, &n);
  EXPECT_GE(n, 4);
}
