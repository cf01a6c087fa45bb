// deltamatch-cli site log|add-blows|match|summary|export-csv end to end (issue #19 section 2): blows get their
// depth from the driving log, `site match` stores the R_o `match` prints for the same record, the results
// CSV has the documented columns in both unit systems with values that convert by the exact factors, and a
// bad driving log exits 2 naming its file and line.

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "drive/DrivingLogReader.h"
#include "site/SiteDatabase.h"
#include "site/SiteResultsCsv.h"
#include "stats/CsvTable.h"
#include "units/Units.h"

namespace {

namespace fs = std::filesystem;

class CliSiteDrive : public dm::test::CliTestFixture {
 protected:
  [[nodiscard]] std::string site() const { return "\"" + (m_dir / "s.dmsite").string() + "\""; }
  [[nodiscard]] std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = m_dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return "\"" + p.string() + "\"";
  }
};

TEST_F(CliSiteDrive, SiteMatchStoresWhatMatchFinds) {
  ASSERT_EQ(cli("site create " + site() + " --name demo").exitCode, 0);
  // 4 + 8 blows: the record (blow "S-26", not a number) becomes blow 1 of the drive, 0.25 ft into the log.
  const std::string log = write("log.csv", "depth_ft,blows_per_ft\n16.4042,4\n17.4042,8\n");
  auto r = cli("site log " + site() + " --pile F60 " + log);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("2 rows"), std::string::npos) << r.out;
  const std::string record = "\"" + dm::test::sourcePath("data/f60_mixed.csv") + "\"";
  r = cli("site add-blows " + site() + " --pile F60 --event eod --date 2026-05-02 " + record + " " + record);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("eod blow 1 at"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("eod blow 2 at"), std::string::npos) << r.out;

  r = cli("site match " + site() + " --pile F60 --event eod --every 2");  // blow 1 only
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("matched 1 blows"), std::string::npos) << r.out;
  const fs::path json = m_dir / "match.json";
  r = cli("match " + record + " --json \"" + json.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const double ro = nlohmann::json::parse(dm::test::slurp(json)).at("capacity_N").get<double>();

  const dm::SiteDatabase db = dm::SiteDatabase::open((m_dir / "s.dmsite").string());
  const std::int64_t eventId = db.findEvent("F60", dm::SiteEventKind::EndOfDrive);
  const std::vector<dm::SiteBlowResult> blows = db.blowResults(eventId);
  ASSERT_EQ(blows.size(), 1U);
  EXPECT_EQ(blows[0].number, 1);
  std::printf("site match R_o = %.3f kN, match R_o = %.3f kN\n", blows[0].result.capacity_N / 1e3, ro / 1e3);
  EXPECT_NEAR(blows[0].result.capacity_N, ro, 1e-9 * ro);
  // Depth by the driving-log rule: the first blow of 4 over [15.4042, 16.4042] ft.
  const double from_m = 15.4042 * dm::units::ft;
  EXPECT_NEAR(*blows[0].depth_m, from_m + 0.25 * dm::units::ft, 1e-12);
  EXPECT_NEAR(*db.blowSummaries(eventId)[1].depth_m, from_m + 0.5 * dm::units::ft, 1e-12);

  // The results CSV in both systems: the documented columns, values by the exact factors.
  const fs::path si = m_dir / "si.csv", us = m_dir / "us.csv";
  ASSERT_EQ(cli("site export-csv " + site() + " --out \"" + si.string() + "\"").exitCode, 0);
  ASSERT_EQ(cli("site export-csv " + site() + " --out \"" + us.string() + "\" --units us").exitCode, 0);
  const dm::CsvTable a = dm::CsvTable::readFile(si.string());
  const dm::CsvTable b = dm::CsvTable::readFile(us.string());
  EXPECT_EQ(a.columns(), dm::SiteResultsCsv::columns(dm::units::System::SI));
  EXPECT_EQ(b.columns(), dm::SiteResultsCsv::columns(dm::units::System::US));
  for (const char* c : {"pile", "event", "date", "blow", "depth_m", "capacity_kN", "shaft_kN", "toe_kN", "J_s_s/m",
                        "J_t_s/m", "Q_s_mm", "Q_t_mm", "MQ", "data_quality"})
    EXPECT_TRUE(a.columnIndex(c)) << c;
  ASSERT_EQ(a.rowCount(), 1);
  ASSERT_EQ(b.rowCount(), 1);
  EXPECT_EQ(a.cell(0, 0), "F60");
  EXPECT_EQ(a.cell(0, 1), "eod");
  EXPECT_NEAR(*a.number(0, 5) * 1e3, ro, 1e-9 * ro);
  const std::array<double, 10> factors{1.0,
                                       1.0 / dm::units::ft,
                                       dm::units::kN / dm::units::kip,
                                       dm::units::kN / dm::units::kip,
                                       dm::units::kN / dm::units::kip,
                                       dm::units::ft,
                                       dm::units::ft,
                                       1e-3 / dm::units::inch,
                                       1e-3 / dm::units::inch,
                                       1.0};
  for (int c = 3; c <= 12; ++c) {
    const std::optional<double> x = a.number(0, c), y = b.number(0, c);
    ASSERT_EQ(x.has_value(), y.has_value()) << a.columns()[static_cast<std::size_t>(c)];
    if (x) {
      EXPECT_NEAR(*y, *x * factors[static_cast<std::size_t>(c - 3)], 1e-10 * std::abs(*y) + 1e-12)
          << b.columns()[static_cast<std::size_t>(c)];
    }
  }
  EXPECT_EQ(a.cell(0, 13), b.cell(0, 13));

  r = cli("site summary " + site());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("F60"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no requirement"), std::string::npos) << r.out;
}

TEST_F(CliSiteDrive, BadInputExitsTwoNamingTheFileAndLine) {
  ASSERT_EQ(cli("site create " + site() + " --name demo").exitCode, 0);
  const std::string log = write("bad.csv", "depth_m,blows_per_0.25m\n1.0,4\n1.25,x\n");
  auto r = cli("site log " + site() + " --pile P " + log);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.csv:3: 'x' in column 'blows_per_0.25m' is not a number"), std::string::npos) << r.err;
  r = cli("site match " + site() + " --pile nobody --event eod");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no pile \"nobody\""), std::string::npos) << r.err;
  r = cli("site add-blows " + site() + " --pile P --event eod --date 2026-13-01 \"" +
          dm::test::sourcePath("data/f60_mixed.csv") + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--date"), std::string::npos) << r.err;
  r = cli("site chart " + site() + " --pile P --kind depth --out \"" + (m_dir / "x.png").string() + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no pile \"P\""), std::string::npos) << r.err;
}

}  // namespace
