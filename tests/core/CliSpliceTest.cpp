// `deltamatch-cli simulate` with a splice with slack ("pile": {"splices": [...]}): it writes a record and its
// truth, the truth echoes the splice, the splice changes the record, and a negative slack exits with the
// input-error code naming the key path.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "record/RecordReader.h"

namespace {

namespace fs = std::filesystem;
using dm::test::CliResult;
using dm::test::slurp;

class SpliceCli : public dm::test::CliTestFixture {
 protected:
  // data/models/concrete20_cohesive.json with a splice of \p slack_mm at 8 m (none when \p spliced is false).
  [[nodiscard]] fs::path writeSpliceModel(const std::string& name, double slack_mm, bool spliced = true) const {
    nlohmann::json j = nlohmann::json::parse(slurp(dm::test::sourcePath("data/models/concrete20_cohesive.json")));
    if (spliced)
      j["pile"]["splices"] =
          nlohmann::json::array({{{"depth_m", 8.0}, {"slack_mm", slack_mm}, {"tension_limit_kN", 200.0}}});
    const fs::path p = m_dir / name;
    std::ofstream(p) << j.dump(2);
    return p;
  }
};

TEST_F(SpliceCli, SimulateWithASpliceWritesTheRecordAndItsTruth) {
  const fs::path spliceModel = writeSpliceModel("spliced.json", 2.0);
  const fs::path out = m_dir / "r.csv", truth = m_dir / "t.json";
  const CliResult r = cli("simulate \"" + spliceModel.string() + "\" --out \"" + out.string() + "\" --truth \"" +
                          truth.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const dm::Record rec = dm::RecordReader().readFile(out.string());
  EXPECT_GT(rec.sampleCount(), 100);
  EXPECT_NEAR(rec.pile.length(), 20.0, 1e-9);
  const nlohmann::json t = nlohmann::json::parse(slurp(truth));
  ASSERT_TRUE(t["pile"].contains("splices")) << t["pile"].dump();
  EXPECT_EQ(t["pile"]["splices"][0]["depth_m"], 8.0);
  EXPECT_NEAR(t["pile"]["splices"][0]["slack_m"].get<double>(), 2e-3, 1e-15);
  EXPECT_NEAR(t["pile"]["splices"][0]["tension_limit_N"].get<double>(), 200e3, 1e-9);
  // The splice changes the record: the same model without it gives another one.
  const fs::path plainModel = writeSpliceModel("plain.json", 0.0, false), plainOut = m_dir / "plain.csv";
  const CliResult p = cli("simulate \"" + plainModel.string() + "\" --out \"" + plainOut.string() + "\"");
  ASSERT_EQ(p.exitCode, 0) << p.err;
  EXPECT_NE(slurp(out), slurp(plainOut));
}

TEST_F(SpliceCli, ANegativeSlackExitsWithAnInputErrorNamingTheKey) {
  const fs::path spliceModel = writeSpliceModel("bad.json", -1.0);
  const fs::path never = m_dir / "never.csv";
  const CliResult r = cli("simulate \"" + spliceModel.string() + "\" --out \"" + never.string() + "\"");
  std::printf("slack_mm -1: %s", r.err.c_str());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("pile.splices[0].slack_mm"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(spliceModel.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(never));
}

}  // namespace
