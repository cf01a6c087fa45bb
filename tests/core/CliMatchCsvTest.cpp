// deltamatch-cli match --match-csv / --resistance-csv (issue #20): the documented header rows in SI and US
// customary units (--csv-units), one row per sample and per soil element, the resistance table equal to the
// match's JSON, and a bad output path a clear error with exit code 2 and nothing written.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "stats/CsvTable.h"
#include "units/Units.h"

namespace {

namespace fs = std::filesystem;

class CliMatchCsv : public dm::test::CliTestFixture {};
using dm::test::CliResult;
using dm::test::slurp;

std::string firstLine(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line;
  std::getline(in, line);
  return line;
}

//! The CSV's 10 significant digits (and the JSON's full ones).
::testing::AssertionResult same(double csv, double value) { return dm::test::relClose(csv, value, 1e-9, 1e-9); }

std::string q(const fs::path& p) { return "\"" + p.string() + "\""; }

TEST_F(CliMatchCsv, WritesTheMatchDataAndTheResistanceTableWithTheirHeaders) {
  const fs::path match = m_dir / "match.csv", table = m_dir / "table.csv", json = m_dir / "m.json";
  const CliResult r = cli("match " + dm::test::sourcePath("data/f60_mixed.csv") + " --method thesis --match-csv " +
                          q(match) + " --resistance-csv " + q(table) + " --json " + q(json));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + match.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + table.string()), std::string::npos) << r.out;
  EXPECT_EQ(
      firstLine(match),
      "t (ms),F measured (kN),F computed (kN),Zv measured (kN),Zv computed (kN),WU measured (kN),WU computed (kN)");
  EXPECT_EQ(firstLine(table),
            "element,depth (m),S0 (kN),quake (mm),damping d (kN s/m),Smith J (s/m),max S (kN),max D (kN)");
  const dm::CsvTable m = dm::CsvTable::readFile(match.string());
  ASSERT_GT(m.rowCount(), 100);
  for (int k = 1; k < m.rowCount(); ++k) ASSERT_GT(m.number(k, 0).value(), m.number(k - 1, 0).value()) << k;
  // WU = (F - Z v)/2 in every row, measured and computed.
  for (int k = 0; k < m.rowCount(); k += 37) {
    const double scale = 1e-8 * std::max(1.0, std::fabs(m.number(k, 1).value()) + std::fabs(m.number(k, 3).value()));
    EXPECT_NEAR(m.number(k, 5).value(), 0.5 * (m.number(k, 1).value() - m.number(k, 3).value()), scale) << k;
    EXPECT_NEAR(m.number(k, 6).value(), 0.5 * (m.number(k, 2).value() - m.number(k, 3).value()), scale) << k;
  }
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  const auto& el = j["elements_detail"];
  const dm::CsvTable t = dm::CsvTable::readFile(table.string());
  ASSERT_EQ(t.rowCount(), static_cast<int>(el.size()));
  for (int e = 0; e < t.rowCount(); ++e) {
    EXPECT_EQ(t.cell(e, 0), std::to_string(e + 1));
    EXPECT_TRUE(same(t.number(e, 1).value(), el[e]["depth_m"].get<double>()));
    EXPECT_TRUE(same(t.number(e, 2).value(), el[e]["S0_N"].get<double>() / 1e3));
    EXPECT_TRUE(same(t.number(e, 3).value(), el[e]["quake_m"].get<double>() * 1e3));
    EXPECT_TRUE(same(t.number(e, 4).value(), el[e]["damping_Nspm"].get<double>() / 1e3));
  }
}

TEST_F(CliMatchCsv, UsCustomaryUnitsOnRequest) {
  const fs::path table = m_dir / "table_us.csv", json = m_dir / "m.json", match = m_dir / "match_us.csv";
  const CliResult r =
      cli("match " + dm::test::sourcePath("data/f60_mixed.csv") + " --method thesis --csv-units us --resistance-csv " +
          q(table) + " --match-csv " + q(match) + " --json " + q(json));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(firstLine(match),
            "t (ms),F measured (kip),F computed (kip),Zv measured (kip),Zv computed (kip),"
            "WU measured (kip),WU computed (kip)");
  EXPECT_EQ(firstLine(table),
            "element,depth (ft),S0 (kip),quake (in),damping d (kip s/ft),Smith J (s/ft),max S (kip),max D (kip)");
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  const dm::CsvTable t = dm::CsvTable::readFile(table.string());
  ASSERT_EQ(t.rowCount(), static_cast<int>(j["elements_detail"].size()));
  const auto& toe = j["elements_detail"].back();
  const int last = t.rowCount() - 1;
  EXPECT_TRUE(same(t.number(last, 1).value(), toe["depth_m"].get<double>() / dm::units::ft));
  EXPECT_TRUE(same(t.number(last, 2).value(), toe["S0_N"].get<double>() / dm::units::kip));
  EXPECT_TRUE(same(t.number(last, 3).value(), toe["quake_m"].get<double>() / dm::units::inch));
  EXPECT_TRUE(same(t.number(last, 4).value(), toe["damping_Nspm"].get<double>() / dm::units::kipPerFtPerS));
}

TEST_F(CliMatchCsv, ABadOutputPathIsAClearErrorAndWritesNothing) {
  const fs::path bad = m_dir / "no such folder" / "match.csv";
  const CliResult r =
      cli("match " + dm::test::sourcePath("data/f60_mixed.csv") + " --method thesis --match-csv " + q(bad));
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("cannot write " + bad.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(bad.parent_path()));
  const fs::path table = m_dir / "no such folder" / "table.csv";
  const CliResult t =
      cli("match " + dm::test::sourcePath("data/f60_mixed.csv") + " --method thesis --resistance-csv " + q(table));
  EXPECT_EQ(t.exitCode, 2) << t.out << t.err;
  EXPECT_NE(t.err.find("cannot write " + table.string()), std::string::npos) << t.err;
  // --csv-units is another name of --units (one option for every CSV output), and the error names --units.
  const CliResult u = cli("match " + dm::test::sourcePath("data/f60_mixed.csv") + " --csv-units imperial");
  EXPECT_NE(u.exitCode, 0);
  EXPECT_NE(u.err.find("--units"), std::string::npos) << u.err;
}

}  // namespace
