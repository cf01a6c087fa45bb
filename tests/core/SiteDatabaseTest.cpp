// The site database (.dmsite): every table round trips through the file, foreign keys hold (a pile's
// deletion cascades, a dangling reference is refused), writes are all or nothing, the schema version is
// migrated from 0 and refused when newer, and a file that is no site is reported with its name.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "SiteTestData.h"
#include "TestHelpers.h"
#include "record/RecordWriter.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"

namespace {

namespace fs = std::filesystem;

std::string slurpText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class SiteDatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir =
        dm::test::tempRoot() / ("site_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
    m_path = (m_dir / "test.dmsite").string();
  }
  void TearDown() override { fs::remove_all(m_dir); }

  //! A site with one pile and one event; returns the event id.
  std::int64_t makeSite(dm::SiteDatabase& db) const {
    dm::SitePile p;
    p.name = "P-1";
    p.pile = dm::PileModel({{5.0, 0.02, 3e10, 2400.0}, {7.0, 0.015, 2.1e11, 7850.0}});
    p.pile.setPlug({120.0, 3e4});
    p.pile.setSplices({{5.0, 1e-3, 2e5}});
    p.hammer = "D30-32";
    p.requiredCapacity_N = 1.8e6;
    p.notes = "north corner";
    const std::int64_t pileId = db.addPile(p);
    dm::SiteEvent e;
    e.pileId = pileId;
    e.kind = dm::SiteEventKind::Restrike;
    e.dateTime = "2026-03-14T09:30";
    e.notes = "after 7 days";
    return db.addEvent(e);
  }

  static std::string csv(const dm::Record& r) {
    std::ostringstream out;
    dm::RecordWriter(r.sourceUnits).write(r, out);
    return out.str();
  }

  static std::int64_t count(dm::SiteDatabase& db, const std::string& table) {
    return db.connection().queryInt("SELECT count(*) FROM " + table);
  }

  fs::path m_dir;
  std::string m_path;
};

TEST_F(SiteDatabaseTest, EveryTableRoundTripsThroughTheFile) {
  const dm::SiteBlow written = dm::test::siteBlow(0, 3, 11);
  std::int64_t eventId = 0;
  std::int64_t blowId = 0;
  {
    dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"Harbour wall", dm::units::System::US, "phase 2"}, "9.9.9");
    eventId = makeSite(db);
    dm::SiteBlow b = written;
    b.eventId = eventId;
    blowId = db.addBlow(b);
  }
  dm::SiteDatabase db = dm::SiteDatabase::open(m_path);
  EXPECT_EQ(db.connection().queryInt("PRAGMA user_version"), dm::SiteDatabase::kVersion);
  EXPECT_EQ(db.connection().queryText("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(db.connection().queryInt("PRAGMA foreign_keys"), 1);

  const dm::SiteHeader h = db.site();
  EXPECT_EQ(h.name, "Harbour wall");
  EXPECT_EQ(h.units, dm::units::System::US);
  EXPECT_EQ(h.notes, "phase 2");

  const auto piles = db.listPiles();
  ASSERT_EQ(piles.size(), 1U);
  EXPECT_EQ(piles[0].name, "P-1");
  EXPECT_EQ(piles[0].hammer, "D30-32");
  EXPECT_EQ(piles[0].requiredCapacity_N, 1.8e6);
  EXPECT_EQ(piles[0].eventCount, 1);
  EXPECT_EQ(piles[0].blowCount, 1);
  const dm::SitePile p = db.pile(piles[0].id);
  ASSERT_EQ(p.pile.segments().size(), 2U);
  EXPECT_EQ(p.pile.segments()[1].modulus_Pa, 2.1e11);
  EXPECT_EQ(p.pile.segments()[0].length_m, 5.0);
  EXPECT_EQ(p.pile.plug().mass_kg, 120.0);
  ASSERT_EQ(p.pile.splices().size(), 1U);
  EXPECT_EQ(p.pile.splices()[0].tensionLimit_N, 2e5);
  EXPECT_EQ(p.notes, "north corner");

  const auto events = db.events(p.id);
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].id, eventId);
  EXPECT_EQ(events[0].kind, dm::SiteEventKind::Restrike);
  EXPECT_EQ(events[0].dateTime, "2026-03-14T09:30");
  EXPECT_EQ(events[0].notes, "after 7 days");
  EXPECT_EQ(events[0].blowCount, 1);

  const auto blows = db.blowSummaries(eventId);
  ASSERT_EQ(blows.size(), 1U);
  EXPECT_EQ(blows[0].id, blowId);
  EXPECT_EQ(blows[0].number, 3);
  EXPECT_EQ(blows[0].depth_m, written.depth_m);
  EXPECT_TRUE(blows[0].hasResult);
  // The listing's R_o and MQ are those of the blow's stored results row.
  const auto stored = db.result(db.solutionIds(blowId).at(0));
  ASSERT_TRUE(stored.has_value());
  ASSERT_TRUE(blows[0].capacity_N.has_value());
  EXPECT_DOUBLE_EQ(*blows[0].capacity_N, stored->capacity_N);
  EXPECT_DOUBLE_EQ(blows[0].matchQuality.value_or(-1.0), stored->matchQuality);
  EXPECT_EQ(blows[0].dataQuality, written.dataQuality);

  const dm::SiteBlow b = db.loadBlow(blowId);
  EXPECT_EQ(b.eventId, eventId);
  EXPECT_EQ(b.number, 3);
  EXPECT_EQ(b.blowsPer025m, written.blowsPer025m);
  EXPECT_EQ(b.stroke_m, written.stroke_m);
  EXPECT_FALSE(b.energy_J.has_value());
  EXPECT_EQ(b.dataQuality, dm::QualityStatus::Warn);
  EXPECT_EQ(db.recordText(blowId), csv(written.blow.record));
  EXPECT_EQ(csv(b.blow.record), csv(written.blow.record));
  EXPECT_EQ(b.blow.record.extraMetadata, written.blow.record.extraMetadata);
  EXPECT_EQ(b.blow.impactTime_s, written.blow.impactTime_s);
  EXPECT_EQ(b.blow.precompression_N, written.blow.precompression_N);
  EXPECT_EQ(b.blow.timeShift_s, written.blow.timeShift_s);
  EXPECT_EQ(b.blow.useForceChannel, written.blow.useForceChannel);
  EXPECT_EQ(b.blow.finalSet_m, written.blow.finalSet_m);
  EXPECT_EQ(b.blow.notes, written.blow.notes);

  ASSERT_EQ(b.blow.solutions.size(), 1U);
  const dm::ProjectSolution& s = b.blow.solutions[0];
  const dm::ProjectSolution& w = written.blow.solutions[0];
  EXPECT_EQ(s.name, w.name);
  EXPECT_EQ(s.method, w.method);
  EXPECT_TRUE(s.preferred);
  EXPECT_EQ(s.soil.ultimate_N, w.soil.ultimate_N);
  EXPECT_EQ(s.soil.quake_m, w.soil.quake_m);
  EXPECT_EQ(s.soil.damping_Nspm, w.soil.damping_Nspm);
  EXPECT_EQ(s.precompression_N, w.precompression_N);
  EXPECT_EQ(s.quality.quality, w.quality.quality);
  EXPECT_EQ(s.capacityRange_N, w.capacityRange_N);
  EXPECT_EQ(s.iterations, w.iterations);

  const auto ids = db.solutionIds(blowId);
  ASSERT_EQ(ids.size(), 1U);
  const std::optional<dm::SiteResult> r = db.result(ids[0]);
  ASSERT_TRUE(r.has_value());
  const dm::SiteResult expected = dm::SiteResult::of(w, written.blow.record.pile);
  EXPECT_EQ(r->capacity_N, w.capacity());
  EXPECT_EQ(r->shaft_N, w.shaftCapacity());
  EXPECT_EQ(r->toe_N, w.toeCapacity());
  EXPECT_EQ(r->smithShaft_spm, expected.smithShaft_spm);
  EXPECT_EQ(r->smithToe_spm, expected.smithToe_spm);
  EXPECT_EQ(r->quakeShaft_m, expected.quakeShaft_m);
  EXPECT_EQ(r->quakeToe_m, w.soil.quake_m(w.soil.size() - 1));
  EXPECT_EQ(r->matchQuality, w.quality.quality);
  EXPECT_EQ(r->dataQuality, dm::QualityStatus::Warn);
  EXPECT_EQ(r->softwareVersion, "9.9.9");
}

TEST_F(SiteDatabaseTest, ResultsAreComputedFromTheSoil) {
  dm::ProjectSolution s = dm::test::siteSolution(5, 4);
  s.soil.ultimate_N << 1e5, 2e5, 3e5, 4e5;
  s.soil.quake_m << 1e-3, 2e-3, 3e-3, 4e-3;
  s.soil.damping_Nspm << 1e4, 1e4, 1e4, 8e4;
  const dm::SiteResult r = dm::SiteResult::of(s, dm::PileModel::uniform(10.0, 0.01, 2.1e11, 7850.0));
  EXPECT_NEAR(r.smithShaft_spm, 3e4 / 6e5, 1e-12);              // sum_skin d / R_s
  EXPECT_NEAR(r.smithToe_spm, 8e4 / 4e5, 1e-12);                // d_toe / R_b
  EXPECT_NEAR(r.quakeShaft_m, (1e2 + 4e2 + 9e2) / 6e5, 1e-12);  // R_u-weighted
  EXPECT_EQ(r.quakeToe_m, 4e-3);
  EXPECT_EQ(r.capacity_N, 1e6 + s.precompression_N);
}

TEST_F(SiteDatabaseTest, EditsOfAShownBlowAreWrittenWithoutItsRecordOrSolutions) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  const std::int64_t eventId = makeSite(db);
  const std::int64_t blowId = db.addBlow(dm::test::siteBlow(eventId, 1, 3));
  const std::string record = db.recordText(blowId);
  dm::ProjectBlow edited = db.loadBlow(blowId).blow;
  edited.impactTime_s = 2.5e-3;
  edited.precompression_N = 7.5e3;
  edited.useForceChannel = {false, true};
  edited.finalSet_m = 4e-3;
  edited.notes = "moved impact";
  edited.embedment_m = 11.0;
  edited.solutions.clear();  // not written: the site keeps its solutions
  db.updateBlowEdits(blowId, edited);
  const dm::ProjectBlow b = dm::SiteDatabase::open(m_path).loadBlow(blowId).blow;
  EXPECT_EQ(b.impactTime_s, 2.5e-3);
  EXPECT_EQ(b.precompression_N, 7.5e3);
  EXPECT_EQ(b.useForceChannel, (std::vector<bool>{false, true}));
  EXPECT_EQ(b.finalSet_m, 4e-3);
  EXPECT_EQ(b.notes, "moved impact");
  EXPECT_EQ(b.embedment_m, 11.0);
  EXPECT_EQ(b.solutions.size(), 1U);
  EXPECT_EQ(db.recordText(blowId), record);
  EXPECT_THROW(db.updateBlowEdits(blowId + 100, edited), dm::SiteError);
}

TEST_F(SiteDatabaseTest, DeletingAPileCascadesToEverythingBelowIt) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  const std::int64_t eventId = makeSite(db);
  for (int n = 1; n <= 3; ++n) db.addBlow(dm::test::siteBlow(eventId, n, n));
  EXPECT_EQ(count(db, "blows"), 3);
  EXPECT_EQ(count(db, "solutions"), 3);
  EXPECT_EQ(count(db, "results"), 3);
  db.deletePile(db.listPiles().at(0).id);
  for (const char* table : {"piles", "events", "blows", "solutions", "results"})
    EXPECT_EQ(count(db, table), 0) << table;
  EXPECT_THROW(db.deletePile(12345), dm::SiteError);
}

TEST_F(SiteDatabaseTest, ForeignKeysAreEnforced) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  // Below the API's own checks: SQLite itself refuses a dangling reference.
  EXPECT_THROW(db.connection().exec("INSERT INTO events (pile_id, kind, date_time) VALUES (42, 'eod', '2026-01-01')"),
               dm::SiteError);
  dm::SiteEvent e;
  e.pileId = 42;
  e.dateTime = "2026-01-01";
  EXPECT_THROW(db.addEvent(e), dm::SiteError);
  EXPECT_THROW(db.addBlow(dm::test::siteBlow(77, 1, 1)), dm::SiteError);
  EXPECT_EQ(count(db, "events"), 0);
  EXPECT_EQ(count(db, "blows"), 0);
}

TEST_F(SiteDatabaseTest, AFailedWriteLeavesNothingBehind) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  const std::int64_t eventId = makeSite(db);
  db.addBlow(dm::test::siteBlow(eventId, 1, 1));
  // The second solution is invalid (one element): found after the blow and the first solution were written.
  dm::SiteBlow bad = dm::test::siteBlow(eventId, 2, 2);
  bad.blow.solutions.push_back(dm::test::siteSolution(3, 1, false));
  EXPECT_THROW(db.addBlow(bad), std::invalid_argument);
  EXPECT_EQ(count(db, "blows"), 1);
  EXPECT_EQ(count(db, "solutions"), 1);
  EXPECT_EQ(count(db, "results"), 1);
  EXPECT_THROW(db.addBlow(dm::test::siteBlow(eventId, 1, 5)), dm::SiteError);  // number 1 is taken
  EXPECT_EQ(count(db, "blows"), 1);
  db.addBlow(dm::test::siteBlow(eventId, 2, 2));  // the connection is usable after the rollback
  EXPECT_EQ(count(db, "blows"), 2);
}

TEST_F(SiteDatabaseTest, ListingsNeedNoRecord) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  const std::int64_t eventId = makeSite(db);
  for (int n = 1; n <= 4; ++n) db.addBlow(dm::test::siteBlow(eventId, n, n));
  db.connection().exec("UPDATE solutions SET solution_json = 'not json' WHERE blow_id = 2");
  db.connection().exec("UPDATE blows SET record_csv = 'garbage' WHERE blow_number = 2");
  db.connection().exec("DELETE FROM results WHERE solution_id = (SELECT id FROM solutions WHERE blow_id = 3)");
  // Listing works with a broken record and solution: it reads neither.
  const auto blows = db.blowSummaries(eventId);
  ASSERT_EQ(blows.size(), 4U);
  EXPECT_TRUE(blows[0].hasResult);
  EXPECT_FALSE(blows[2].hasResult);
  EXPECT_FALSE(blows[2].capacity_N.has_value());
  EXPECT_FALSE(blows[2].matchQuality.has_value());
  EXPECT_EQ(db.listPiles().at(0).blowCount, 4);
  // Loading the broken blow names the site file and the blow.
  try {
    (void)db.loadBlow(blows[1].id);
    ADD_FAILURE() << "no error";
  } catch (const dm::RecordError& e) {
    EXPECT_NE(std::string(e.what()).find(m_path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("blow 2"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)db.loadBlow(blows[0].id));
}

TEST_F(SiteDatabaseTest, AnEmptyFileIsMigratedToTheCurrentVersion) {
  std::ofstream(m_path).close();  // version 0: an empty SQLite database
  {
    dm::SiteDatabase db = dm::SiteDatabase::open(m_path);
    EXPECT_EQ(db.connection().queryInt("PRAGMA user_version"), dm::SiteDatabase::kVersion);
    EXPECT_EQ(db.connection().queryInt("PRAGMA application_id"), dm::SiteDatabase::kApplicationId);
    EXPECT_EQ(db.site().name, "");
    makeSite(db);
  }
  dm::SiteDatabase again = dm::SiteDatabase::open(m_path);  // migrating twice changes nothing
  EXPECT_EQ(again.listPiles().size(), 1U);
}

TEST_F(SiteDatabaseTest, AFileFromANewerVersionIsRefused) {
  {
    dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
    db.connection().exec("PRAGMA user_version = " + std::to_string(dm::SiteDatabase::kVersion + 1));
  }
  try {
    (void)dm::SiteDatabase::open(m_path);
    ADD_FAILURE() << "no error";
  } catch (const dm::SiteError& e) {
    EXPECT_EQ(e.file(), m_path);
    EXPECT_NE(
        std::string(e.what()).find("newer DeltaMatch (site version " + std::to_string(dm::SiteDatabase::kVersion + 1)),
        std::string::npos)
        << e.what();
  }
}

TEST_F(SiteDatabaseTest, FilesThatAreNoSiteAreReportedByName) {
  const std::string text = (m_dir / "notes.dmsite").string();
  const std::string textContent = "this is a text file, not a database\n" + std::string(200, 'x') + "\n";
  std::ofstream(text) << textContent;
  const std::string other = (m_dir / "other.sqlite").string();
  { dm::SqliteConnection(other, dm::SqliteConnection::Mode::CreateIfMissing).exec("CREATE TABLE t (x)"); }
  const std::string missing = (m_dir / "missing.dmsite").string();
  for (const auto& [file, words] : std::vector<std::pair<std::string, std::string>>{
           {text, "not a DeltaMatch site file"}, {other, "another program"}, {missing, "no such site file"}}) {
    try {
      (void)dm::SiteDatabase::open(file);
      ADD_FAILURE() << file << ": no error";
    } catch (const dm::SiteError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(slurpText(text), textContent) << "the text file was changed";
  EXPECT_THROW((void)dm::SiteDatabase::create(text, {}), dm::SiteError);  // never overwritten
}

TEST_F(SiteDatabaseTest, BadArgumentsAreRefused) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  const std::int64_t eventId = makeSite(db);
  dm::SiteEvent e;
  e.pileId = db.listPiles().at(0).id;
  for (const char* date : {"2026-02-30", "14.03.2026", "2026-03-14T25:00", "2026-03-14 09:30", ""}) {
    e.dateTime = date;
    EXPECT_THROW(db.addEvent(e), std::invalid_argument) << date;
  }
  e.dateTime = "2026-03-14T09:30";
  e.kind = dm::SiteEventKind::Restrike;
  EXPECT_THROW(db.addEvent(e), dm::SiteError);  // the same restrike twice
  dm::SiteBlow b = dm::test::siteBlow(eventId, 0, 1);
  EXPECT_THROW(db.addBlow(b), std::invalid_argument);
  b.number = 1;
  b.depth_m = -1.0;
  EXPECT_THROW(db.addBlow(b), std::invalid_argument);
  dm::SitePile p;
  p.name = "P-1";
  EXPECT_THROW(db.addPile(p), dm::SiteError);  // taken
  p.name = "";
  EXPECT_THROW(db.addPile(p), std::invalid_argument);
  EXPECT_THROW((void)dm::siteEventKindFromString("eos"), std::invalid_argument);
}

}  // namespace
