// deltamatch-cli match and batch: the documented JSON keys (README), exit code 2 on bad input with
// nothing written, and batch progress and summary over 20 records.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "TestHelpers.h"

namespace {

namespace fs = std::filesystem;

class CliMatch : public dm::test::CliTestFixture {};
using dm::test::CliResult;
using dm::test::slurp;

void expectMatchKeys(const nlohmann::json& j) {
  for (const char* k : {"precompression_N",
                        "impact_time_s",
                        "t_max_velocity_s",
                        "two_L_over_c_s",
                        "impedance_Nspm",
                        "shear_total_N",
                        "toe_N",
                        "shaft_N",
                        "capacity_N",
                        "capacity_range_N",
                        "max_damping_N",
                        "match_quality",
                        "E1_N",
                        "E2_N",
                        "E3_N",
                        "elements_detail",
                        "phase",
                        "static_curve",
                        "iterations",
                        "runtime_s"})
    EXPECT_TRUE(j.contains(k)) << "missing key " << k;
  // R_o = S_o + S_p, a negative S_p pick (noise about zero) loading nothing (as in the static curve).
  EXPECT_NEAR(j["capacity_N"].get<double>(),
              j["shear_total_N"].get<double>() + std::max(0.0, j["precompression_N"].get<double>()),
              1e-6 * j["capacity_N"].get<double>());
  EXPECT_NEAR(j["toe_N"].get<double>() + j["shaft_N"].get<double>(), j["shear_total_N"].get<double>(), 1e-3);
  ASSERT_EQ(j["capacity_range_N"].size(), 2u);
  EXPECT_LE(j["capacity_range_N"][0].get<double>(), j["capacity_N"].get<double>() + 1e-6);
  EXPECT_GE(j["capacity_range_N"][1].get<double>(), j["capacity_N"].get<double>() - 1e-6);
  ASSERT_EQ(j["elements_detail"].size(), 10u);
  // Each element's soil acts over [depth_top_m, depth_m]; the skin elements tile the pile down to the toe
  // (the lowest one reaches L), and the toe element acts at L.
  double sum = 0.0, lastDepth = 0.0;
  const auto& el = j["elements_detail"];
  for (const auto& e : el) {
    for (const char* k : {"index", "depth_m", "depth_top_m", "S0_N", "quake_m", "damping_Nspm"})
      EXPECT_TRUE(e.contains(k)) << k;
    EXPECT_NEAR(e["depth_top_m"].get<double>(), lastDepth, 1e-9);
    if (&e != &el.back()) {
      EXPECT_GT(e["depth_m"].get<double>(), e["depth_top_m"].get<double>());
    }
    lastDepth = e["depth_m"].get<double>();
    EXPECT_GE(e["S0_N"].get<double>(), 0.0);
    sum += e["S0_N"].get<double>();
  }
  EXPECT_NEAR(sum, j["shear_total_N"].get<double>(), 1e-6 * sum);
  EXPECT_NEAR(el[el.size() - 2]["depth_m"].get<double>(), el.back()["depth_m"].get<double>(), 1e-9);
  for (const char* k : {"I_N", "II_N", "IIA_N", "III_shear_N", "III_max_damping_N", "case_rsp_N"})
    EXPECT_TRUE(j["phase"].contains(k)) << k;
  // The simulated load test starts at the origin and ends at the capacity (S_p included).
  const auto& c = j["static_curve"];
  ASSERT_GE(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0][0].get<double>(), 0.0);
  EXPECT_NEAR(c[c.size() - 1][0].get<double>(), j["capacity_N"].get<double>(), 1e-6 * j["capacity_N"].get<double>());
}

TEST_F(CliMatch, MatchWritesTheDocumentedJsonForBothMethods) {
  for (const std::string method : {"auto", "thesis"}) {
    const fs::path json = m_dir / (method + ".json");
    const CliResult r = cli("match \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --method " + method +
                            " --json \"" + json.string() + "\"");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("capacity R_o"), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j["method"], method);
    expectMatchKeys(j);
  }
}

// R_d from a field load test at max d_A (Ch. III.1) and the (3.4) bounds, checked by hand from the JSON.
TEST_F(CliMatch, LoadTestGivesRdAtMaxDynamicDisplacementAndTheBoundsOfThreeFour) {
  const fs::path test = m_dir / "loadtest.csv";
  // Bilinear: 100 kN/mm to 10 mm, then 10 kN/mm (the f60_mixed blow moves the top about 13 mm).
  std::ofstream(test) << "# deltamatch-loadtest 1\nload_kN,displacement_mm\n0,0\n1000,10\n1200,30\n";
  const fs::path json = m_dir / "corr.json";
  const CliResult r = cli("match \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --load-test \"" +
                          test.string() + "\" --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("R_d"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  ASSERT_TRUE(j.contains("correlation"));
  const auto& c = j["correlation"];
  const double d = c["max_dynamic_displacement_m"].get<double>();
  ASSERT_GT(d, 0.010);
  ASSERT_LT(d, 0.030);
  EXPECT_NEAR(c["R_d_N"].get<double>(), 1000e3 + (d - 0.010) * 10e6, 1.0);  // on the second branch
  // (3.4): L R_o / (2 EA) + q_1 and L R_o / EA + q_1, with EA = Z c of the F-60 pile and q_1 the quake
  // of the shallowest element carrying shear.
  const double L = 60.5 * 0.3048, EA = 9.82 * 0.0254 * 0.0254 * 30e6 * 6894.757293168361;
  double q1 = 0.0;
  for (const auto& e : j["elements_detail"])
    if (e["S0_N"].get<double>() > 0.0) {
      q1 = e["quake_m"].get<double>();
      break;
    }
  const double Ro = j["capacity_N"].get<double>();
  EXPECT_NEAR(c["lower_displacement_m"].get<double>(), 0.5 * L * Ro / EA + q1, 1e-6);
  EXPECT_NEAR(c["upper_displacement_m"].get<double>(), L * Ro / EA + q1, 1e-6);
  EXPECT_EQ(c["within_bounds"].get<bool>(),
            c["lower_displacement_m"].get<double>() <= d && d <= c["upper_displacement_m"].get<double>());
  // A bad load test stops the command before matching, naming file and line.
  std::ofstream(test) << "# deltamatch-loadtest 1\nload_kN,displacement_mm\n0,0\n1000,x\n";
  const CliResult bad = cli("match \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --load-test \"" +
                            test.string() + "\" --json \"" + (m_dir / "no.json").string() + "\"");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("loadtest.csv:4"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(m_dir / "no.json"));
}

TEST_F(CliMatch, BadInputExitsTwoAndWritesNothing) {
  const fs::path json = m_dir / "out.json";
  for (const std::string bad : {"tests/data/bad/record/ragged_row.csv", "tests/data/bad/record/empty.csv",
                                "tests/data/bad/record/missing_magic.csv", "data/does_not_exist.csv"}) {
    const CliResult r = cli("match \"" + dm::test::sourcePath(bad) + "\" --json \"" + json.string() + "\"");
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(json)) << bad;
  }
  const CliResult r = cli("match \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --elements 1");
  EXPECT_EQ(r.exitCode, 2);
  const CliResult b =
      cli("batch \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" \"" +
          dm::test::sourcePath("tests/data/bad/record/ragged_row.csv") + "\" --json \"" + json.string() + "\"");
  EXPECT_EQ(b.exitCode, 2) << b.err;
  EXPECT_NE(b.err.find("ragged_row.csv:"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(json));
}

TEST_F(CliMatch, BatchOfTwentyRecordsShowsProgressAndSummary) {
  std::string args;
  const char* files[] = {"steel10_toe", "f60_mixed", "toledo_slow_rise", "hpile30_friction", "concrete20_cohesive"};
  for (int i = 0; i < 20; ++i)
    args += " \"" + dm::test::sourcePath(std::string("data/") + files[i % 5] + ".csv") + "\"";
  const fs::path json = m_dir / "batch.json";
  const CliResult r = cli("batch" + args + " --jobs 2 --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("20/20"), std::string::npos) << "progress bar on stderr: " << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j["blows"].size(), 20u);
  ASSERT_EQ(j["capacity_by_blow"].size(), 20u);
  for (const auto& b : j["blows"]) expectMatchKeys(b);
  for (const auto& s : j["capacity_by_blow"])
    for (const char* k : {"blow", "record", "capacity_N", "capacity_range_N", "max_damping_N", "match_quality"})
      EXPECT_TRUE(s.contains(k)) << k;
  // A repeated record warm-started from its own previous solution gives (nearly) the same capacity.
  const double c0 = j["capacity_by_blow"][0]["capacity_N"], c5 = j["capacity_by_blow"][5]["capacity_N"];
  EXPECT_NEAR(c0, c5, 0.03 * c0);
}

}  // namespace

// --embedment-m / --embedment-ft (issue #16): the soil starts L - E below the gauges; elements_detail says
// where each element's soil acts. Skin friction from the gauges down (rs19 of data/recovery/lumped): with
// E >= L the top element carries soil. The same length in ft gives the same depths. With method thesis: exit 2.
TEST_F(CliMatch, EmbedmentPutsSoilOnTheTopElementAndSetsTheDepths) {
  const std::string rec = "\"" + dm::test::sourcePath("data/recovery/lumped/rs19.csv") + "\"";
  const fs::path none = m_dir / "none.json", metres = m_dir / "m.json", feet = m_dir / "ft.json";
  ASSERT_EQ(cli("match " + rec + " --json \"" + none.string() + "\"").exitCode, 0);
  const CliResult r = cli("match " + rec + " --embedment-m 12 --json \"" + metres.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(cli("match " + rec + " --embedment-ft " + std::to_string(12 / 0.3048) + " --json \"" + feet.string() + "\"")
                .exitCode,
            0);
  const nlohmann::json a = nlohmann::json::parse(slurp(none));
  const nlohmann::json m = nlohmann::json::parse(slurp(metres));
  const nlohmann::json f = nlohmann::json::parse(slurp(feet));
  EXPECT_EQ(a["elements_detail"][0]["S0_N"].get<double>(), 0.0);
  EXPECT_EQ(a["elements_detail"][0]["depth_top_m"].get<double>(), 0.0);
  const double L = a["elements_detail"].back()["depth_m"].get<double>();
  const double soilTop = L - 12.0;
  for (std::size_t e = 0; e + 1 < m["elements_detail"].size(); ++e) {
    const auto& d = m["elements_detail"][e];
    // above the soil: an empty range at the element's lower end
    EXPECT_GE(d["depth_top_m"].get<double>(), std::min(soilTop, d["depth_m"].get<double>()) - 1e-9) << e;
    if (d["depth_m"].get<double>() <= soilTop) {
      EXPECT_EQ(d["S0_N"].get<double>(), 0.0) << e;
    }
    EXPECT_NEAR(d["depth_top_m"].get<double>(), f["elements_detail"][e]["depth_top_m"].get<double>(), 1e-6) << e;
  }
  const fs::path whole = m_dir / "whole.json";
  ASSERT_EQ(cli("match " + rec + " --embedment-m 30 --json \"" + whole.string() + "\"").exitCode, 0);
  EXPECT_GT(nlohmann::json::parse(slurp(whole))["elements_detail"][0]["S0_N"].get<double>(), 0.0);
  EXPECT_EQ(cli("match " + rec + " --method thesis --embedment-m 12").exitCode, 2);
  EXPECT_EQ(cli("match " + rec + " --embedment-m 12 --embedment-ft 40").exitCode, 2);
}
