// deltamatch-cli check (issue #15): the JSON contract, exit codes and units; match and batch carry the
// data-quality verdict.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "CliTestFixture.h"

namespace {

using dm::test::CliTestFixture;

class CliCheck : public CliTestFixture {
 protected:
  [[nodiscard]] std::string record(const char* name) const {
    return "\"" + dm::test::sourcePath(std::string("data/faults/") + name) + "\"";
  }
};

TEST_F(CliCheck, WritesStatusChecksAndQuantitiesAndExitsZeroWhateverTheStatus) {
  const auto out = m_dir / "clip.json";
  const auto r = cli("check " + record("clipping_steel18.csv") + " --json \"" + out.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  EXPECT_EQ(j["status"], "fail");
  std::set<std::string> names;
  for (const auto& c : j["checks"]) {
    for (const char* key : {"name", "status", "value", "limit", "unit", "message"}) EXPECT_TRUE(c.contains(key)) << key;
    names.insert(c["name"].get<std::string>());
    if (c["name"] == "clipping") {
      EXPECT_EQ(c["status"], "fail");
    }
  }
  EXPECT_EQ(names,
            (std::set<std::string>{"proportionality", "force_agreement", "motion_agreement", "velocity_drift",
                                   "clipping", "loose_gauge", "pretrigger", "sampling", "wave_speed", "calibration"}));
  for (const char* key : {"FMX_N", "VMX_mps", "DMX_m", "DFN_m", "EMX_J", "CSX_Pa", "TSX_Pa", "BTA", "BTA_depth_m",
                          "RMX_N", "RSP_N", "CSB_Pa"})
    EXPECT_TRUE(j["quantities"].contains(key)) << key;
  EXPECT_GT(j["quantities"]["FMX_N"].get<double>(), 0.0);
  EXPECT_NE(r.out.find("clipping         fail"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kN"), std::string::npos);
}

// Issue #15, C: in the JSON and the printed summary a check's value and limit are the same kind of number
// (F/Zv = 1.23 against the band 0.8 - 1.2, not against the deviation 0.2), and "rule" says how the status
// follows from them.
TEST_F(CliCheck, ValueAndLimitAreComparableByTheRuleOfEachCheck) {
  const auto out = m_dir / "both.json";
  const auto r = cli("check " + record("strain_calibration_both_conc16.csv") + " " +
                     record("accel_calibration_conc24.csv") + " --json \"" + out.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("proportionality  fail        1.232  (limit 0.80 \u2013 1.20)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("motion_agreement fail        1.236  (limit 0.85 \u2013 1.15)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(limit \u2264 3 samples)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(limit \u2265 10 kHz)"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  int judged = 0;
  for (const auto& rec : j["records"])
    for (const auto& c : rec["checks"]) {
      ASSERT_TRUE(c.contains("rule")) << c.dump();
      if (c["value"].is_null()) continue;
      ++judged;
      const double v = c["value"].get<double>();
      const double l = c["limit"].get<double>();
      bool beyond = false;
      if (c["rule"] == "at_most") {
        beyond = v > l;
      } else if (c["rule"] == "at_least") {
        beyond = v < l;
      } else {
        ASSERT_EQ(c["rule"], "within") << c.dump();
        ASSERT_TRUE(c["band"].is_array() && c["band"].size() == 2) << c.dump();
        const double lo = c["band"][0].get<double>();
        const double hi = c["band"][1].get<double>();
        EXPECT_TRUE(l == lo || l == hi) << c.dump();
        beyond = v < lo || v > hi;
      }
      EXPECT_EQ(beyond, c["status"] != "pass") << c.dump();
    }
  EXPECT_GE(judged, 16);
}

TEST_F(CliCheck, StrictExitsThreeOnAFailAndZeroOnACleanRecord) {
  EXPECT_EQ(cli("check " + record("clipping_steel18.csv") + " --strict").exitCode, 3);
  const auto clean = cli("check " + record("clean_conc16.csv") + " --strict --units us");
  EXPECT_EQ(clean.exitCode, 0) << clean.err;
  EXPECT_NE(clean.out.find("kip"), std::string::npos) << clean.out;
  EXPECT_NE(clean.out.find("data quality pass"), std::string::npos) << clean.out;
}

TEST_F(CliCheck, SeveralRecordsGiveTheWorstStatusAndOneEntryEach) {
  const auto out = m_dir / "two.json";
  const auto r = cli("check " + record("clean_conc16.csv") + " " + record("bending_hp12.csv") + " --json \"" +
                     out.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  EXPECT_EQ(j["status"], "fail");
  ASSERT_EQ(j["records"].size(), 2u);
  EXPECT_EQ(j["records"][0]["status"], "pass");
  EXPECT_EQ(j["records"][1]["status"], "fail");
}

TEST_F(CliCheck, BadInputExitsTwoNamingTheFile) {
  const auto missing = cli("check \"" + (m_dir / "nope.csv").string() + "\"");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("nope.csv"), std::string::npos) << missing.err;
  const auto limits = m_dir / "limits.json";
  std::ofstream(limits) << R"({"ru_over_fmx": {"warn": 2.0, "fail": 1.0}})";
  const auto bad = cli("check " + record("clean_conc16.csv") + " --limits \"" + limits.string() + "\"");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("limits.json"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("ru_over_fmx"), std::string::npos) << bad.err;
  EXPECT_EQ(cli("check " + record("clean_conc16.csv") + " --units furlongs").exitCode, 2);
}

TEST_F(CliCheck, StricterLimitsFromAFileTurnAPassIntoAWarn) {
  const auto limits = m_dir / "tight.json";
  std::ofstream(limits) << R"({"force_agreement_ratio": {"warn": 0.01, "fail": 0.5}})";
  const auto out = m_dir / "tight_out.json";
  ASSERT_EQ(cli("check " + record("clean_conc16.csv") + " --limits \"" + limits.string() + "\" --json \"" +
                out.string() + "\"")
                .exitCode,
            0);
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  EXPECT_EQ(j["status"], "warn");
  EXPECT_DOUBLE_EQ(j["limits"]["force_agreement_ratio"]["warn"].get<double>(), 0.01);
}

TEST_F(CliCheck, MatchOnAFailingRecordStillRunsAndSaysSoFirst) {
  const auto out = m_dir / "match.json";
  const auto r = cli("match " + record("clipping_steel18.csv") + " --json \"" + out.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_LT(r.out.find("DATA QUALITY FAIL"), r.out.find("capacity R_o")) << r.out;
  EXPECT_NE(r.out.find("data quality: fail ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("clipping A1, A2"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  EXPECT_EQ(j["data_quality"]["status"], "fail");
  bool clip = false;
  for (const auto& c : j["data_quality"]["checks"]) {
    EXPECT_NE(c["status"], "pass");
    clip = clip || c["name"] == "clipping";
  }
  EXPECT_TRUE(clip);
  ASSERT_TRUE(j["warnings"].is_array());
  EXPECT_FALSE(j["warnings"].empty());
  EXPECT_TRUE(j.contains("capacity_N"));
}

TEST_F(CliCheck, BatchCarriesDataQualityAndWarningsPerBlow) {
  const auto out = m_dir / "batch.json";
  const auto r = cli("batch " + record("clean_conc16.csv") + " " + record("clipping_steel18.csv") + " --json \"" +
                     out.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  ASSERT_EQ(j["blows"].size(), 2u);
  for (const auto& b : j["blows"]) {
    EXPECT_TRUE(b.contains("data_quality"));
    EXPECT_TRUE(b["warnings"].is_array());
  }
  EXPECT_EQ(j["blows"][1]["data_quality"]["status"], "fail");
}

}  // namespace

namespace {

// The drift and calibration options (issue #15, 4) on match and check: the corrected record passes its
// drift check, match --json echoes the correction, and inconsistent options are bad input (exit 2).
TEST_F(CliCheck, DriftAndCalibrationOptionsCorrectTheRecordAndAreEchoed) {
  const auto before = cli("check " + record("accel_zero_shift_conc16.csv"));
  ASSERT_EQ(before.exitCode, 0) << before.err;
  EXPECT_EQ(before.out.find("velocity_drift   pass"), std::string::npos) << before.out;
  const auto after = cli("check " + record("accel_zero_shift_conc16.csv") + " --zero-line velocity_zero_at_end");
  ASSERT_EQ(after.exitCode, 0) << after.err;
  EXPECT_NE(after.out.find("velocity_drift   pass"), std::string::npos) << after.out;

  const auto out = m_dir / "drift.json";
  const auto m = cli("match " + record("accel_zero_shift_conc16.csv") +
                     " --zero-line velocity_zero_at_end --force-calibration 1.0,0.95 --json \"" + out.string() + "\"");
  ASSERT_EQ(m.exitCode, 0) << m.err;
  EXPECT_NE(m.out.find("conditioning: zero line velocity_zero_at_end"), std::string::npos) << m.out;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(out));
  EXPECT_EQ(j["conditioning"]["zero_line"], "velocity_zero_at_end");
  EXPECT_GT(std::abs(j["conditioning"]["zero_line_shift_mps2"].get<double>()), 0.0);
  EXPECT_EQ(j["conditioning"]["force_calibration"], nlohmann::json::array({1.0, 0.95}));
  bool calibrationWarned = false;
  for (const auto& c : j["data_quality"]["checks"])
    if (c["name"] == "calibration") calibrationWarned = c["status"] == "warn";
  EXPECT_TRUE(calibrationWarned) << j["data_quality"].dump();

  const auto noSet = cli("match " + record("clean_conc16.csv") + " --zero-line final_set");
  EXPECT_EQ(noSet.exitCode, 2);
  EXPECT_NE(noSet.err.find("final set"), std::string::npos) << noSet.err;
  const auto wrongCount = cli("check " + record("clean_conc16.csv") + " --motion-calibration 1.0");
  EXPECT_EQ(wrongCount.exitCode, 2);
  EXPECT_NE(wrongCount.err.find("clean_conc16.csv"), std::string::npos) << wrongCount.err;
  EXPECT_NE(wrongCount.err.find("1 given for 2 channels"), std::string::npos) << wrongCount.err;
}

}  // namespace
