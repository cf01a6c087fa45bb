// `deltamatch-cli simulate` with a pile cracked in tension ("pile": {"cracked": [...]}): it writes a record and
// its truth, and a bad tension ratio exits with the input-error code naming the key path.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "record/RecordReader.h"

namespace {

std::string tempPath(const std::string& name) {
  return (dm::test::tempRoot() / ("dm_crack_" + std::to_string(::getpid()) + "_" + name)).string();
}

// data/models/concrete20_cohesive.json with a zone cracked in tension from 6 to 12 m.
std::string writeModel(const std::string& name, double ratio) {
  nlohmann::json j =
      nlohmann::json::parse(dm::test::slurp(dm::test::sourcePath("data/models/concrete20_cohesive.json")));
  j["pile"]["cracked"] = nlohmann::json::array({{{"top_m", 6.0}, {"bottom_m", 12.0}, {"tension_ratio", ratio}}});
  const std::string path = tempPath(name);
  std::ofstream(path) << j.dump(2);
  return path;
}

TEST(CrackZoneCli, SimulateWithACrackedZoneWritesTheRecordAndItsTruth) {
  const std::string model = writeModel("cracked.json", 0.3);
  const std::string out = tempPath("cracked.csv"), truth = tempPath("cracked.truth.json");
  const std::string cmd =
      std::string("\"") + DM_CLI_PATH + "\" simulate \"" + model + "\" --out \"" + out + "\" --truth \"" + truth + "\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const dm::Record rec = dm::RecordReader().readFile(out);
  EXPECT_GT(rec.sampleCount(), 100);
  EXPECT_NEAR(rec.pile.length(), 20.0, 1e-9);
  const nlohmann::json t = nlohmann::json::parse(dm::test::slurp(truth));
  ASSERT_TRUE(t["pile"].contains("cracked")) << t["pile"].dump();
  EXPECT_EQ(t["pile"]["cracked"][0]["tension_ratio"], 0.3);
  // The crack changes the record: the same model without it gives another one.
  const std::string soundModel = tempPath("sound.json"), soundOut = tempPath("sound.csv");
  {
    nlohmann::json j = nlohmann::json::parse(dm::test::slurp(model));
    j["pile"].erase("cracked");
    std::ofstream(soundModel) << j.dump(2);
  }
  const std::string cmd2 =
      std::string("\"") + DM_CLI_PATH + "\" simulate \"" + soundModel + "\" --out \"" + soundOut + "\"";
  ASSERT_EQ(std::system(cmd2.c_str()), 0) << cmd2;
  EXPECT_NE(dm::test::slurp(out), dm::test::slurp(soundOut));
  for (const std::string& f : {model, out, truth, soundModel, soundOut}) std::remove(f.c_str());
}

TEST(CrackZoneCli, ABadTensionRatioExitsWithAnInputErrorNamingTheKey) {
  for (const double ratio : {0.0, 1.5}) {
    const std::string model = writeModel("bad.json", ratio);
    const std::string err = tempPath("bad.err"), never = tempPath("never.csv");
    const std::string cmd =
        std::string("\"") + DM_CLI_PATH + "\" simulate \"" + model + "\" --out \"" + never + "\" 2> \"" + err + "\"";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 2) << ratio;
    const std::string text = dm::test::slurp(err);
    std::printf("tension_ratio %.1f: %s", ratio, text.c_str());
    EXPECT_NE(text.find("pile.cracked[0].tension_ratio"), std::string::npos) << text;
    EXPECT_NE(text.find(model), std::string::npos) << text;
    EXPECT_FALSE(std::filesystem::exists(never));
    std::remove(model.c_str());
    std::remove(err.c_str());
  }
}

}  // namespace
