// deltamatch-cli diagnose: the JSON contract of issue #6 and the exit codes.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CliTestFixture.h"

namespace {

using dm::test::CliTestFixture;

class CliDiagnose : public CliTestFixture {};

TEST_F(CliDiagnose, WritesTheContractKeysAndNamesTheHiddenLag) {
  const auto out = m_dir / "lag.json";
  const auto r = cli("diagnose \"" + dm::test::sourcePath("data/doctor/lag_steel18.csv") + "\" --json \"" +
                     out.string() + "\" --units us");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("kip"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  for (const char* key : {"baseline_match_quality", "windows", "candidates", "chosen", "final_match_quality",
                          "gap_reduction", "explanation", "capacity_before_N", "capacity_after_N"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_TRUE(j["windows"].is_array());
  ASSERT_FALSE(j["windows"].empty());
  for (const auto& w : j["windows"]) {
    EXPECT_LT(w["from_s"].get<double>(), w["to_s"].get<double>());
    EXPECT_TRUE(w["meaning"].is_string());
    EXPECT_TRUE(w["mean_error_N"].is_number());
  }
  ASSERT_FALSE(j["candidates"].empty());
  double last = INFINITY;
  for (const auto& c : j["candidates"]) {
    for (const char* key : {"name", "improvement", "score", "parameters", "significant"}) EXPECT_TRUE(c.contains(key));
    EXPECT_LE(c["score"].get<double>(), last);  // ranked
    last = c["score"].get<double>();
  }
  ASSERT_FALSE(j["chosen"].empty());
  EXPECT_EQ(j["chosen"][0], "signal_lag");
  EXPECT_EQ(j["candidates"][0]["name"], "signal_lag");
  EXPECT_TRUE(j["candidates"][0]["parameters"].contains("tau"));
  const double q0 = j["baseline_match_quality"], q1 = j["final_match_quality"];
  EXPECT_NEAR(j["gap_reduction"].get<double>(), 1.0 - q1 / q0, 1e-12);
  EXPECT_GT(j["gap_reduction"].get<double>(), 0.4);
}

TEST_F(CliDiagnose, ScreensOnlyTheNamedCandidates) {
  const auto out = m_dir / "two.json";
  const auto r = cli("diagnose \"" + dm::test::sourcePath("data/doctor/lag_steel18.csv") + "\" --json \"" +
                     out.string() + "\" --candidates hardening,signal_lag");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  EXPECT_EQ(j["candidates"].size(), 2u);
  const auto bad = cli("diagnose \"" + dm::test::sourcePath("data/doctor/lag_steel18.csv") + "\" --candidates toe-gap");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("known: signal_lag"), std::string::npos) << bad.err;
}

TEST_F(CliDiagnose, BadRecordExitsTwoAndWritesNothing) {
  const auto out = m_dir / "bad.json";
  const auto r = cli("diagnose \"" + dm::test::sourcePath("tests/data/bad/record/utf16le_bom.csv") + "\" --json \"" +
                     out.string() + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("utf16le_bom.csv:1:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
