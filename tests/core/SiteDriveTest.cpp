// Driving logs, matched-blow listings, set-up and summaries of the site database (issue #19 section 2): the
// v1 -> v2 migration, the representative-blow rule, the setup factor, the worst-first order and the results
// CSV, against hand numbers.

#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "SiteTestData.h"
#include "TestHelpers.h"
#include "site/SetupAnalysis.h"
#include "site/SiteCapacityProfile.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"
#include "site/SiteResultsCsv.h"
#include "site/SiteSummary.h"

namespace {

namespace fs = std::filesystem;

class SiteDriveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = dm::test::tempRoot() /
            ("sitedrive_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
    m_path = (m_dir / "test.dmsite").string();
  }
  void TearDown() override { fs::remove_all(m_dir); }

  static std::int64_t addEvent(dm::SiteDatabase& db, std::int64_t pileId, dm::SiteEventKind kind,
                               const std::string& date) {
    dm::SiteEvent e;
    e.pileId = pileId;
    e.kind = kind;
    e.dateTime = date;
    return db.addEvent(e);
  }

  fs::path m_dir;
  std::string m_path;
};

dm::DrivingLog smallLog() { return dm::DrivingLog({{0.0, 0.25, 2, 1.0}, {0.25, 0.5, 6, 1.1}, {0.5, 0.75, 10, {}}}); }

TEST_F(SiteDriveTest, AVersion1FileIsMigratedAndKeepsItsData) {
  {
    dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"old", dm::units::System::SI, ""});
    dm::SitePile p;
    p.name = "A1";
    db.addPile(p);
    // What a version-1 build wrote: the same tables without driving_log.
    db.connection().exec("DROP TABLE driving_log; PRAGMA user_version = 1;");
  }
  dm::SiteDatabase db = dm::SiteDatabase::open(m_path);
  EXPECT_EQ(db.connection().queryInt("PRAGMA user_version"), 2);
  EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM sqlite_master WHERE name = 'driving_log'"), 1);
  ASSERT_EQ(db.listPiles().size(), 1U);
  const std::int64_t pileId = *db.findPile("A1");
  EXPECT_TRUE(db.drivingLog(pileId).empty());
  db.setDrivingLog(pileId, smallLog());
  EXPECT_EQ(db.drivingLog(pileId).rows().size(), 3U);
}

TEST_F(SiteDriveTest, TheDrivingLogRoundTripsAndGoesWithItsPile) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  dm::SitePile p;
  p.name = "A1";
  const std::int64_t pileId = db.addPile(p);
  db.setDrivingLog(pileId, smallLog());
  const dm::DrivingLog back = dm::SiteDatabase::open(m_path).drivingLog(pileId);
  ASSERT_EQ(back.rows().size(), 3U);
  EXPECT_DOUBLE_EQ(back.rows()[1].fromDepth_m, 0.25);
  EXPECT_DOUBLE_EQ(back.rows()[1].blowsPer025m, 6.0);
  EXPECT_DOUBLE_EQ(*back.rows()[1].stroke_m, 1.1);
  EXPECT_FALSE(back.rows()[2].stroke_m);
  db.setDrivingLog(pileId, dm::DrivingLog({{1.0, 1.5, 3, {}}}));  // replaces, not appends
  EXPECT_EQ(db.drivingLog(pileId).rows().size(), 1U);
  EXPECT_THROW(db.setDrivingLog(pileId + 99, smallLog()), dm::SiteError);
  db.deletePile(pileId);
  EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM driving_log"), 0);
}

TEST_F(SiteDriveTest, EachEventIsRepresentedByTheBlowOfTheRule) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  dm::SitePile p;
  p.name = "A1";
  p.requiredCapacity_N = 5e5;
  const std::int64_t pileId = db.addPile(p);
  const std::int64_t eod = addEvent(db, pileId, dm::SiteEventKind::EndOfDrive, "2026-05-01");
  const std::int64_t restrike = addEvent(db, pileId, dm::SiteEventKind::Restrike, "2026-05-08");
  for (const int n : {3, 9, 5}) db.addBlow(dm::test::siteBlow(eod, n, static_cast<std::uint32_t>(n)));
  for (const int n : {4, 2}) db.addBlow(dm::test::siteBlow(restrike, n, static_cast<std::uint32_t>(10 + n)));
  dm::SiteBlow unmatched = dm::test::siteBlow(restrike, 1, 30);  // the lowest number, but no result
  unmatched.blow.solutions.clear();
  db.addBlow(unmatched);

  const std::vector<dm::SiteBlowResult> blows = db.blowResults(eod);
  ASSERT_EQ(blows.size(), 3U);
  EXPECT_EQ(blows[0].number, 3);
  EXPECT_EQ(blows[2].number, 9);
  const std::vector<dm::SiteEventResult> events = db.eventResults(pileId);
  ASSERT_EQ(events.size(), 2U);
  EXPECT_EQ(events[0].blow->number, 9);  // end of drive: the last matched blow
  EXPECT_EQ(events[1].blow->number, 2);  // restrike: the first matched blow
  EXPECT_DOUBLE_EQ(events[1].blow->result.capacity_N, db.result(db.solutionIds(events[1].blow->blowId)[0])->capacity_N);

  // A second, preferred solution of blow 9 is the one reported.
  dm::ProjectSolution better = dm::test::siteSolution(77, 6, true);
  better.soil.ultimate_N *= 2.0;
  const std::int64_t sid = db.addSolution(blows[2].blowId, better,
                                          dm::SiteResult::of(better, db.loadBlow(blows[2].blowId).blow.record.pile));
  EXPECT_EQ(db.eventResults(pileId)[0].blow->solutionId, sid);

  const dm::SiteCapacityProfile profile = dm::SiteCapacityProfile::of(db, pileId);
  ASSERT_EQ(profile.blows.size(), 3U);  // siteBlow gives depth 10 + 0.01 n
  EXPECT_LT(*profile.blows[0].depth_m, *profile.blows[1].depth_m);
  EXPECT_EQ(profile.eventDate, "2026-05-01");
  EXPECT_DOUBLE_EQ(*profile.requiredCapacity_N, 5e5);
}

dm::SiteEventResult eventResult(dm::SiteEventKind kind, const std::string& date, std::optional<double> capacity_kN,
                                double shaft_kN, int blow) {
  dm::SiteEventResult e;
  e.pileName = "A1";
  e.event.kind = kind;
  e.event.dateTime = date;
  if (capacity_kN) {
    dm::SiteBlowResult b;
    b.number = blow;
    b.result.capacity_N = *capacity_kN * 1e3;
    b.result.shaft_N = shaft_kN * 1e3;
    b.result.toe_N = (*capacity_kN - shaft_kN) * 1e3;
    e.blow = b;
  }
  return e;
}

TEST(SetupAnalysis, DaysAndTheSetupFactorAgainstHandNumbers) {
  using K = dm::SiteEventKind;
  const dm::SetupAnalysis a({eventResult(K::EndOfDrive, "2026-05-01T12:00", 1000.0, 600.0, 40),
                             eventResult(K::Restrike, "2026-05-03", std::nullopt, 0.0, 0),  // not matched
                             eventResult(K::BeginningOfRestrike, "2026-05-04T18:00", 1300.0, 900.0, 1),
                             eventResult(K::Restrike, "2026-05-08T00:00", 1500.0, 1100.0, 1)});
  ASSERT_EQ(a.points().size(), 3U);
  EXPECT_EQ(*a.reference(), 0U);
  EXPECT_EQ(*a.latestRestrike(), 2U);
  EXPECT_DOUBLE_EQ(a.points()[0].days, 0.0);
  EXPECT_DOUBLE_EQ(a.points()[1].days, 3.25);  // 1 May 12:00 to 4 May 18:00
  EXPECT_DOUBLE_EQ(a.points()[2].days, 6.5);
  EXPECT_DOUBLE_EQ(*a.setupFactor(), 1.5);  // 1500 / 1000
  EXPECT_DOUBLE_EQ(*a.shaftSetupFactor(), 1100.0 / 600.0);

  const dm::SetupAnalysis noEod({eventResult(K::Restrike, "2026-05-08", 1500.0, 1100.0, 1)});
  EXPECT_FALSE(noEod.setupFactor());
  EXPECT_FALSE(noEod.reference());
  EXPECT_DOUBLE_EQ(noEod.points()[0].days, 0.0);
  EXPECT_DOUBLE_EQ(dm::SiteEvent::days("1970-01-02T06:00:36"), 1.25 + 36.0 / 86400.0);
  EXPECT_THROW((void)dm::SiteEvent::days("2026-02-30"), std::invalid_argument);
}

TEST(SiteSummary, PilesAreListedWorstFirst) {
  using K = dm::SiteEventKind;
  auto verdict = [](const std::string& name, std::optional<double> required_kN, std::optional<double> capacity_kN) {
    dm::SitePileVerdict v;
    v.pileName = name;
    if (required_kN) v.requiredCapacity_N = *required_kN * 1e3;
    if (capacity_kN) v.governing = eventResult(K::Restrike, "2026-05-08", capacity_kN, 0.0, 1);
    return v;
  };
  const dm::SiteSummary s({verdict("A", 1000.0, 1200.0), verdict("B", std::nullopt, 900.0), verdict("C", 1000.0, 950.0),
                           verdict("D", 500.0, std::nullopt), verdict("E", 2000.0, 1800.0)});
  ASSERT_EQ(s.verdicts().size(), 5U);
  EXPECT_EQ(s.verdicts()[0].pileName, "E");  // 0.90
  EXPECT_EQ(s.verdicts()[1].pileName, "C");  // 0.95
  EXPECT_EQ(s.verdicts()[2].pileName, "A");  // 1.20
  EXPECT_EQ(s.verdicts()[3].pileName, "B");  // no ratio: by name
  EXPECT_EQ(s.verdicts()[4].pileName, "D");
  EXPECT_DOUBLE_EQ(*s.verdicts()[0].ratio(), 0.9);
  EXPECT_FALSE(*s.verdicts()[0].passes());
  EXPECT_TRUE(*s.verdicts()[2].passes());
  EXPECT_FALSE(s.verdicts()[3].passes());
  EXPECT_EQ(s.passing(), 1);
  EXPECT_EQ(s.failing(), 2);
}

TEST(SiteResultsCsv, ColumnsCarryTheirUnitsAndValuesConvert) {
  dm::SiteEventResult e = eventResult(dm::SiteEventKind::EndOfDrive, "2026-05-01", 1000.0, 600.0, 40);
  e.pileName = "A,1";
  e.blow->depth_m = 12.192;  // 40 ft
  e.blow->result.smithShaft_spm = 0.5;
  e.blow->result.smithToe_spm = std::numeric_limits<double>::quiet_NaN();  // does not apply
  e.blow->result.quakeShaft_m = 2.54e-3;
  e.blow->result.quakeToe_m = 5.08e-3;
  e.blow->result.matchQuality = 0.0375;
  e.blow->result.dataQuality = dm::QualityStatus::Warn;
  const dm::SiteEventResult none = eventResult(dm::SiteEventKind::Restrike, "2026-05-08", std::nullopt, 0.0, 0);
  std::ostringstream si, us;
  dm::SiteResultsCsv::write(si, {e, none}, dm::units::System::SI);
  dm::SiteResultsCsv::write(us, {e, none}, dm::units::System::US);
  EXPECT_EQ(si.str(),
            "pile,event,date,blow,depth_m,capacity_kN,shaft_kN,toe_kN,J_s_s/m,J_t_s/m,Q_s_mm,Q_t_mm,MQ,data_quality\n"
            "\"A,1\",eod,2026-05-01,40,12.192,1000,600,400,0.5,,2.54,5.08,0.0375,warn\n"
            "A1,restrike,2026-05-08,,,,,,,,,,,\n");
  EXPECT_EQ(us.str(),
            "pile,event,date,blow,depth_ft,capacity_kip,shaft_kip,toe_kip,J_s_s/ft,J_t_s/ft,Q_s_in,Q_t_in,MQ,"
            "data_quality\n"
            "\"A,1\",eod,2026-05-01,40,40,224.8089431,134.88536586,89.9235772399,0.1524,,0.1,0.2,0.0375,warn\n"
            "A1,restrike,2026-05-08,,,,,,,,,,,\n");
}

}  // namespace
