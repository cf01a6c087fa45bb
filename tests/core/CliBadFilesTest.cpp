// deltamatch-cli exits with 2 and names the error on every bad record, project and load test of tests/data/bad/,
// writing nothing (the readers themselves: BadFilesTest.cpp).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "CliTestFixture.h"
#include "TestHelpers.h"

namespace {

namespace fs = std::filesystem;

class BadFilesCli : public dm::test::CliTestFixture {};

TEST_F(BadFilesCli, CliExitsTwoOnEveryBadRecordProjectAndLoadTest) {
  for (const std::string kind : {"record", "project", "loadtest"}) {
    for (const auto& entry : fs::directory_iterator(dm::test::sourcePath("tests/data/bad/" + kind))) {
      const std::string name = entry.path().filename().string();
      if (name == "README.md" || name.find("_ok.") != std::string::npos) continue;
      const std::string file = "\"" + entry.path().string() + "\"";
      const fs::path out = m_dir / "out";
      std::string args;
      if (kind == "record")
        args = "info " + file;
      else if (kind == "loadtest")
        args = "match \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --load-test " + file;
      else
        args = "report " + file + " --out \"" + out.string() + "\"";
      const auto r = cli(args);
      EXPECT_EQ(r.exitCode, 2) << kind << "/" << name << ": " << r.err;
      EXPECT_NE(r.err.find("error"), std::string::npos) << kind << "/" << name;
      EXPECT_FALSE(fs::exists(out)) << kind << "/" << name << ": nothing may be written";
    }
  }
}

}  // namespace
