// deltamatch-cli delta: the Measured Delta curve as CSV (t, F, Z v, F_free, Delta), consistent with
// (A3.18) on the record's own samples, and exit code 2 with nothing written on bad input.

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestHelpers.h"

namespace {

namespace fs = std::filesystem;

int runCli(const std::string& args, const fs::path& err) {
  const std::string cmd = std::string("\"") + DM_CLI_PATH + "\" " + args + " >/dev/null 2>\"" + err.string() + "\"";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(CliDelta, WritesTheMeasuredDeltaCurve) {
  const fs::path dir = dm::test::tempRoot() / "dm_cli_delta";
  fs::create_directories(dir);
  const fs::path out = dir / "delta.csv";
  ASSERT_EQ(runCli("delta \"" + dm::test::sourcePath("data/steel10_toe.csv") + "\" --out \"" + out.string() + "\"",
                   dir / "err.txt"),
            0);
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# deltamatch measured delta", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,force_N,zv_N,free_force_N,delta_N");
  int rows = 0;
  double lastT = -1.0, maxF = 0.0, maxEarlyDelta = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 5u) << line;
    EXPECT_GT(v[0], lastT);
    EXPECT_GE(v[0], 0.0);  // the curve starts at impact
    lastT = v[0];
    // Delta = F - F_free, up to the file's 10 significant digits (half a unit of the 10th digit in each of
    // the three columns; a tolerance relative to F alone failed where F is small and F_free is not).
    EXPECT_NEAR(v[4], v[1] - v[3], 1e-9 * (std::fabs(v[1]) + std::fabs(v[3]) + std::fabs(v[4])) + 1e-9);
    maxF = std::max(maxF, v[1]);
    // Before 2L/c (3.9 ms on this 10 m pile) the free pile force is Z v (A3.18, r = 0), and the toe-bearing
    // pile has little skin friction, so Delta stays small.
    if (v[0] < 1.5e-3) {
      EXPECT_NEAR(v[3], v[2], 1e-6 * std::max(1.0, std::fabs(v[2])));
      maxEarlyDelta = std::max(maxEarlyDelta, std::fabs(v[4]));
    }
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_LT(maxEarlyDelta, 0.1 * maxF);
  fs::remove_all(dir);
}

TEST(CliDelta, BadRecordExitsTwoAndWritesNothing) {
  const fs::path dir = dm::test::tempRoot() / "dm_cli_delta_bad";
  fs::create_directories(dir);
  const fs::path out = dir / "delta.csv";
  const fs::path err = dir / "err.txt";
  EXPECT_EQ(runCli("delta \"" + dm::test::sourcePath("tests/data/bad/record/non_monotonic_time.csv") + "\" --out \"" +
                       out.string() + "\"",
                   err),
            2);
  std::ifstream e(err);
  std::stringstream msg;
  msg << e.rdbuf();
  EXPECT_NE(msg.str().find("non_monotonic_time.csv:"), std::string::npos) << msg.str();
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
