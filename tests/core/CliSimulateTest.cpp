// `deltamatch-cli simulate` end to end: it reproduces the bundled data/ records from their models and names a
// bad model (the generator itself: SynthTest.cpp).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "BundledData.h"
#include "TestHelpers.h"

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tempPath(const std::string& name) {
  return (dm::test::tempRoot() / ("dm_synth_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(SynthCli, SimulateReproducesTheBundledDataByteForByte) {
  for (const std::string& name : dm::test::bundledRecords()) {
    const std::string model = dm::test::sourcePath(std::string("data/models/") + name + ".json");
    const std::string out = tempPath(std::string(name) + ".csv");
    const std::string truth = tempPath(std::string(name) + ".truth.json");
    const std::string cmd = std::string("\"") + DM_CLI_PATH + "\" simulate \"" + model + "\" --out \"" + out +
                            "\" --truth \"" + truth + "\"";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    // EXPECT_TRUE: a failing EXPECT_EQ would print both files.
    EXPECT_TRUE(readAll(out) == readAll(dm::test::sourcePath(std::string("data/") + name + ".csv")))
        << name << ": run data/generate.sh";
    EXPECT_TRUE(readAll(truth) == readAll(dm::test::sourcePath(std::string("data/") + name + ".truth.json")))
        << name << ": run data/generate.sh";
    std::remove(out.c_str());
    std::remove(truth.c_str());
  }
}

TEST(SynthCli, BadModelExitsWithInputErrorNamingTheFile) {
  const std::string model = tempPath("bad_model.json");
  { std::ofstream(model) << R"({"pile": {"segments": []}})"; }
  const std::string err = tempPath("bad_model.err");
  const std::string cmd = std::string("\"") + DM_CLI_PATH + "\" simulate \"" + model + "\" --out \"" +
                          tempPath("never.csv") + "\" 2> \"" + err + "\"";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string text = readAll(err);
  EXPECT_NE(text.find(model), std::string::npos) << text;
  EXPECT_NE(text.find("pile.segments"), std::string::npos) << text;
  EXPECT_FALSE(std::filesystem::exists(tempPath("never.csv")));
  std::remove(model.c_str());
  std::remove(err.c_str());
}

}  // namespace
