// deltamatch-cli diagnose: the JSON contract of issue #6 and the exit codes.

#include <gtest/gtest.h>

#include <cmath>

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
  // The shaft/toe split of each capacity: the toe moves towards the truth once the lag is modelled.
  const nlohmann::json truth =
      nlohmann::json::parse(dm::test::slurp(dm::test::sourcePath("data/doctor/lag_steel18.truth.json")));
  double toeTruth = 0.0;
  for (const auto& s : truth["soil"]["segments"])
    if (s["kind"] == "toe") toeTruth += s["ultimate_N"].get<double>();
  ASSERT_GT(toeTruth, 0.0);
  const double toe0 = j["toe_before_N"], toe1 = j["toe_after_N"];
  EXPECT_LT(std::fabs(toe1 - toeTruth), std::fabs(toe0 - toeTruth)) << toe0 << " -> " << toe1 << " of " << toeTruth;
  EXPECT_NEAR(j["shaft_after_N"].get<double>() + toe1, j["capacity_after_N"].get<double>(), 1.0);
  EXPECT_NE(r.out.find("shaft "), std::string::npos) << r.out;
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

namespace {

class CliEffect : public dm::test::CliTestFixture {};

// Effects by hand: `match --effect` holds the given values (or fits them with --fit-effects).
TEST_F(CliEffect, MatchWithAnEffectByHandLowersTheGapOnTheLagRecord) {
  const std::string rec = "\"" + dm::test::sourcePath("data/doctor/lag_steel18.csv") + "\"";
  const auto plain = m_dir / "plain.json", held = m_dir / "held.json", fitted = m_dir / "fitted.json";
  ASSERT_EQ(cli("match " + rec + " --json \"" + plain.string() + "\"").exitCode, 0);
  const auto r = cli("match " + rec + " --effect signal_lag:tau=0.0002 --json \"" + held.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(
      cli("match " + rec + " --effect signal_lag:tau=0.0001 --fit-effects --json \"" + fitted.string() + "\"").exitCode,
      0);
  const auto jp = nlohmann::json::parse(dm::test::slurp(plain));
  const auto jh = nlohmann::json::parse(dm::test::slurp(held));
  const auto jf = nlohmann::json::parse(dm::test::slurp(fitted));
  EXPECT_LT(jh["match_quality"].get<double>(), 0.5 * jp["match_quality"].get<double>());
  ASSERT_EQ(jh["effects"].size(), 1u);
  EXPECT_EQ(jh["effects"][0]["name"], "signal_lag");
  EXPECT_DOUBLE_EQ(jh["effects"][0]["parameters"]["tau"].get<double>(), 0.0002);  // held
  const double tau = jf["effects"][0]["parameters"]["tau"].get<double>();
  EXPECT_NEAR(tau, 0.0002, 0.3 * 0.0002);  // fitted from 0.1 ms towards the hidden 0.2 ms
  EXPECT_NE(tau, 0.0001);
}

// Issue #17: `match --effect` ran a plain match, threw it away and fitted again with the effects; it printed
// the plain match's iterations, wrote no static curve and named the characteristics pile model whatever
// --pile-model said. One fit now, reported with its own iterations, pile model and static curve (left out
// only where the effect changes the static response, which the static analysis does not model).
TEST_F(CliEffect, MatchWithAnEffectReportsItsOwnFit) {
  const auto held = m_dir / "held.json", gap = m_dir / "gap.json";
  const auto r = cli("match \"" + dm::test::sourcePath("data/doctor/lag_steel18.csv") +
                     "\" --effect signal_lag:tau=0.0002 --json \"" + held.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto jh = nlohmann::json::parse(dm::test::slurp(held));
  ASSERT_GE(jh["static_curve"].size(), 2u);
  const double last = jh["static_curve"].back()[0].get<double>();  // [load_N, displacement_m]
  EXPECT_NEAR(last, jh["capacity_N"].get<double>(), 1e-6 * jh["capacity_N"].get<double>());
  EXPECT_NE(r.out.find(std::to_string(jh["iterations"].get<int>()) + " iterations"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("auto with signal_lag(tau = 0.2 ms)"), std::string::npos) << r.out;

  const auto g = cli("match \"" + dm::test::sourcePath("data/doctor/gap_conc16.csv") +
                     "\" --effect toe_gap:g=0.001 --pile-model lumped --json \"" + gap.string() + "\"");
  ASSERT_EQ(g.exitCode, 0) << g.err;
  const auto jg = nlohmann::json::parse(dm::test::slurp(gap));
  EXPECT_EQ(jg["pile_model"], "lumped");
  EXPECT_NE(g.out.find("lumped pile model"), std::string::npos) << g.out;
  EXPECT_TRUE(jg["static_curve"].empty());  // a toe gap changes the static response
}

TEST_F(CliEffect, BadEffectOptionsExitTwoNamingTheProblem) {
  const std::string rec = "\"" + dm::test::sourcePath("data/doctor/lag_steel18.csv") + "\"";
  auto r = cli("match " + rec + " --effect signal_lag");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing tau=VALUE (s)"), std::string::npos) << r.err;
  r = cli("match " + rec + " --effect signal_lag:tau=0.01");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
  r = cli("match " + rec + " --effect toe_gap:gap=0.001");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("unknown parameter"), std::string::npos) << r.err;
  r = cli("match " + rec + " --method thesis --effect toe_gap:g=0.001");
  EXPECT_EQ(r.exitCode, 2);
}

}  // namespace
