// The bundled precompression ramps (data/ramps/) are what `deltamatch-cli simulate` makes from their models
// (the ramps themselves: PrecompressionRampTest.cpp).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "BundledData.h"
#include "CliTestFixture.h"
#include "TestHelpers.h"

namespace {

namespace fs = std::filesystem;
using dm::test::rampRecords;

class PrecompressionRampsCli : public dm::test::CliTestFixture {};

TEST_F(PrecompressionRampsCli, BundledRampsAreWhatTheGeneratorMakes) {
  const auto files = rampRecords();
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    const std::string name = f.stem().string();
    const std::string model = dm::test::sourcePath("data/ramps/models/" + name + ".json");
    const fs::path out = m_dir / (name + ".csv");
    const fs::path truth = m_dir / (name + ".truth.json");
    const auto r = cli("simulate \"" + model + "\" --out \"" + out.string() + "\" --truth \"" + truth.string() + "\"");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // EXPECT_TRUE: a failing EXPECT_EQ would print both files.
    EXPECT_TRUE(dm::test::slurp(out) == dm::test::slurp(f)) << name << ": run data/ramps/generate.sh";
    EXPECT_TRUE(dm::test::slurp(truth) == dm::test::slurp(fs::path(f).replace_extension(".truth.json")))
        << name << ": run data/ramps/generate.sh";
  }
}

}  // namespace
