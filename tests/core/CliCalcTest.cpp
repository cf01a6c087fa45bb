// `deltamatch-cli calc` end to end (the calculators themselves: FieldCalculatorsTest.cpp).

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "units/Units.h"

namespace {

using dm::test::relClose;
namespace u = dm::units;

namespace fs = std::filesystem;

class CliCalc : public dm::test::CliTestFixture {};
using dm::test::CliResult;
using dm::test::slurp;

TEST_F(CliCalc, FrequenciesUsUnitsF60) {
  const fs::path json = m_dir / "f.json";
  const CliResult r =
      cli("calc frequencies --units us --length 60.5 --wave-speed 17000 --capacity 242 --area 9.82 "
          "--hammer-cushion 9300 --transducer-cushion 7250 --upper-weight 4.71 --lower-weight 1.10 --json \"" +
          json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("cps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kip/in"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j.at("calculator"), "frequencies");
  EXPECT_NEAR(j.at("f1_Hz").get<double>(), 70.25, 0.01);
  EXPECT_NEAR(j.at("f2_Hz").get<double>(), 99.0, 0.5);
  EXPECT_NEAR(j.at("f3_Hz").get<double>(), 88.6, 0.1);
  EXPECT_NEAR(j.at("f4_Hz").get<double>(), 398.3, 0.1);
}

TEST_F(CliCalc, FreefallSetSiAndUs) {
  const CliResult si = cli("calc freefall-set --delta-t 54");
  ASSERT_EQ(si.exitCode, 0) << si.err;
  EXPECT_NE(si.out.find("14.29"), std::string::npos) << si.out;  // 0.5 x 9.80665 x 0.054^2 = 14.298 mm
  EXPECT_NE(si.out.find(" mm"), std::string::npos) << si.out;
  const CliResult us = cli("calc freefall-set --delta-t 54 --units us");
  ASSERT_EQ(us.exitCode, 0) << us.err;
  EXPECT_NE(us.out.find("0.5629"), std::string::npos) << us.out;
  EXPECT_NE(us.out.find(" in"), std::string::npos) << us.out;
}

TEST_F(CliCalc, BadOrMissingArgumentsExitTwo) {
  EXPECT_EQ(cli("calc frequencies --wave-speed 17000").exitCode, 2);                  // missing --length
  const CliResult negative = cli("calc frequencies --length -3 --wave-speed 17000");  // invalid value
  EXPECT_EQ(negative.exitCode, 2);
  EXPECT_TRUE(negative.out.empty()) << negative.out;
  EXPECT_NE(negative.err.find("pile length"), std::string::npos) << negative.err;
  EXPECT_EQ(cli("calc frequencies --length 20 --wave-speed 5000 --capacity 900").exitCode, 2);  // f2 without area
  EXPECT_EQ(cli("calc freefall-set --delta-t abc").exitCode, 2);
  EXPECT_EQ(cli("calc selection --modulus 210 --wave-speed 5000 --capacity 1000").exitCode, 2);
  EXPECT_EQ(cli("calc impact-velocity --drop-height 1 --units metric").exitCode, 2);
  EXPECT_EQ(cli("calc no-such-calculator").exitCode, 2);
  EXPECT_EQ(cli("calc").exitCode, 2);
}

TEST_F(CliCalc, SelectionAndImpactVelocity) {
  const fs::path json = m_dir / "s.json";
  const CliResult r =
      cli("calc selection --modulus 210 --wave-speed 5000 --capacity 1000 --top-velocity 3 --area 0.01 "
          "--toe-velocity 1 --toe-damping 200 --json \"" +
          json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_NEAR(j.at("min_area_m2").get<double>(), 3.968254e-3, 1e-9);
  EXPECT_NEAR(j.at("max_toe_velocity_mps").get<double>(), 3.6190476, 1e-6);
  EXPECT_EQ(j.at("exceeds_quake"), true);
  EXPECT_NEAR(j.at("required_area_m2").get<double>(), 5.7142857e-3, 1e-9);

  const fs::path rec = m_dir / "force.csv";
  std::ofstream(rec) << "time_ms,force_kN\n0,0\n1,10\n2,20\n3,30\n4,40\n";
  const fs::path j2 = m_dir / "v.json";
  const CliResult v = cli("calc impact-velocity --drop-height 1.5 --ram-weight 19.6133 --force-record \"" +
                          rec.string() + "\" --t-a 3 --json \"" + j2.string() + "\"");
  ASSERT_EQ(v.exitCode, 0) << v.err;
  const nlohmann::json k = nlohmann::json::parse(slurp(j2));
  EXPECT_NEAR(k.at("impulse_Ns").get<double>(), 45.0, 1e-9);
  EXPECT_NEAR(k.at("v_diesel_mps").get<double>(), std::sqrt(2.0 * u::g * 1.5) - 45.0 / 2000.0, 1e-6);
}

TEST_F(CliCalc, StressesFromRecord) {
  // (4.11) through the CLI: the bound is Delta(t_m + 2L/c) / (2A), A = 0.0063354712 m^2 from the record header.
  const fs::path json = m_dir / "st.json";
  const std::string rec = dm::test::sourcePath("data/f60_mixed.csv");
  const CliResult r = cli("calc stresses \"" + rec + "\" --depth 9 --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_TRUE(relClose(j.at("toe_stress_bound_Pa").get<double>() * 2.0 * 0.0063354712,
                       j.at("delta_tm_2L_N").get<double>(), 1e-6));
  EXPECT_GT(j.at("max_stress_4_12_Pa").get<double>(), 0.0);
  EXPECT_TRUE(j.contains("min_stress_4_13_Pa"));
  EXPECT_EQ(cli("calc stresses \"" + rec + "\" --depth 100").exitCode, 2);  // below the toe (L = 18.44 m)
  EXPECT_EQ(cli("calc stresses no_such_file.csv --depth 1").exitCode, 2);
}

}  // namespace
