// Batch manifests with site: rows (issue #19, cluster-ready batch): the row syntax and each bad case naming the
// manifest's file and line, the blow looked up in a site (no such pile, event, blow), the read-only site a shard
// opens, and the one-transaction replaceSolutions that `merge --site` stores with.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "SiteTestData.h"
#include "TestHelpers.h"
#include "batch/BatchManifest.h"
#include "batch/SiteBlowRef.h"
#include "common/TextFingerprint.h"
#include "record/RecordError.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"

namespace {

namespace fs = std::filesystem;

class BatchSiteRows : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = dm::test::tempRoot() /
            ("batch_site_rows_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  fs::path writeManifest(const std::string& name, const std::vector<std::string>& lines) const {
    const fs::path p = m_dir / name;
    std::ofstream out(p);
    for (const std::string& l : lines) out << l << "\n";
    return p;
  }
  //! A site with pile P1: an eod event (blows 1, 2), two restrikes (2026-05-03, 2026-05-09; blow 1 each).
  std::string makeSite() const {
    const std::string path = (m_dir / "s.dmsite").string();
    dm::SiteDatabase db = dm::SiteDatabase::create(path, {});
    dm::SitePile pile;
    pile.name = "P1";
    pile.pile = dm::test::siteRecord(1).pile;
    const std::int64_t pileId = db.addPile(pile);
    auto event = [&](dm::SiteEventKind kind, const std::string& date) {
      dm::SiteEvent e;
      e.pileId = pileId;
      e.kind = kind;
      e.dateTime = date;
      return db.addEvent(e);
    };
    const std::int64_t eod = event(dm::SiteEventKind::EndOfDrive, "2026-05-02");
    db.addBlow(dm::test::siteBlow(eod, 1, 11));
    db.addBlow(dm::test::siteBlow(eod, 2, 12));
    db.addBlow(dm::test::siteBlow(event(dm::SiteEventKind::Restrike, "2026-05-03"), 1, 13));
    db.addBlow(dm::test::siteBlow(event(dm::SiteEventKind::Restrike, "2026-05-09"), 1, 14));
    return path;
  }
  fs::path m_dir;
};

TEST_F(BatchSiteRows, SiteRecordsParseIntoSiteFilePileEventAndBlow) {
  const dm::SiteBlowRef a = dm::SiteBlowRef::parse("site:sites/s.dmsite#P1/eod/3", "/data/run");
  EXPECT_EQ(a.file, "sites/s.dmsite");
  EXPECT_EQ(a.sitePath, "/data/run/sites/s.dmsite");
  EXPECT_EQ(a.pile, "P1");
  EXPECT_EQ(a.kind, dm::SiteEventKind::EndOfDrive);
  EXPECT_EQ(a.dateTime, "");
  EXPECT_EQ(a.blow, 3);
  // An absolute site file; a pile name with '/' and '#'; an event with its date and time.
  const dm::SiteBlowRef b = dm::SiteBlowRef::parse("site:/abs/x.dmsite#A/B#2/restrike@2026-05-02T10:30/12", "/data");
  EXPECT_EQ(b.sitePath, "/abs/x.dmsite");
  EXPECT_EQ(b.pile, "A/B#2");
  EXPECT_EQ(b.kind, dm::SiteEventKind::Restrike);
  EXPECT_EQ(b.dateTime, "2026-05-02T10:30");
  EXPECT_EQ(b.blow, 12);
  EXPECT_EQ(b.describe(), "pile A/B#2, restrike 2026-05-02T10:30 blow 12");
  EXPECT_EQ(dm::SiteBlowRef::parse("site:../s.dmsite#P/bor/1", "/data/run").sitePath, "/data/s.dmsite");

  const fs::path manifest =
      writeManifest("m.csv", {"record,method,elements", "site:s.dmsite#P1/eod/2,thesis,4", "blows/b1.csv,,"});
  const dm::BatchManifest m = dm::BatchManifest::read(manifest.string());
  ASSERT_EQ(m.rows().size(), 2u);
  ASSERT_TRUE(m.rows()[0].site.has_value());
  EXPECT_EQ(m.rows()[0].site->blow, 2);
  EXPECT_EQ(m.rows()[0].recordPath, (m_dir / "s.dmsite").lexically_normal().string());
  EXPECT_EQ(m.rows()[0].toJson()["record"], "site:s.dmsite#P1/eod/2");  // the cell as written
  EXPECT_FALSE(m.rows()[1].site.has_value());
}

TEST_F(BatchSiteRows, MalformedSiteRecordsNameTheManifestLineAndTheProblem) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"site:s.dmsite", "no '#' after the site file (expected site:FILE.dmsite#PILE/EVENT/BLOW)"},
      {"site:#P1/eod/1", "no site file before '#'"},
      {"site:s.dmsite#P1/1", "'P1/1' after '#' is not PILE/EVENT/BLOW"},
      {"site:s.dmsite#/eod/1", "empty pile name"},
      {"site:s.dmsite#P1/E1/3", "event: unknown event kind \"E1\" (expected eod, restrike or bor)"},
      {"site:s.dmsite#P1/EOD/3", "unknown event kind \"EOD\""},
      {"site:s.dmsite#P1/eod@2026-13-01/3", "event date \"2026-13-01\" is not YYYY-MM-DD"},
      {"site:s.dmsite#P1/eod/x", "blow 'x' is not a whole number >= 1"},
      {"site:s.dmsite#P1/eod/0", "blow '0' is not a whole number >= 1"},
      {"site:s.dmsite#P1/eod/", "blow '' is not a whole number >= 1"},
  };
  for (const auto& [cell, problem] : cases) {
    const fs::path manifest = writeManifest("bad.csv", {"record", "", "blows/b1.csv", "\"" + cell + "\""});
    try {
      (void)dm::BatchManifest::read(manifest.string());
      ADD_FAILURE() << cell << ": no error";
    } catch (const dm::RecordError& e) {
      EXPECT_EQ(e.file(), manifest.string()) << cell;
      EXPECT_EQ(e.line(), 4) << cell;
      const std::string what = e.what();
      EXPECT_NE(what.find(manifest.string() + ":4: row 1: '" + cell + "': "), std::string::npos) << what;
      EXPECT_NE(what.find(problem), std::string::npos) << what;
    }
  }
}

TEST_F(BatchSiteRows, FindBlowNamesWhatTheSiteLacks) {
  const std::string path = makeSite();
  const dm::SiteDatabase db = dm::SiteDatabase::openReadOnly(path);
  const auto ref = [](const std::string& spec) { return dm::SiteBlowRef::parse(spec, "/"); };
  const std::int64_t eod2 = ref("site:s.dmsite#P1/eod/2").findBlow(db);
  EXPECT_EQ(db.loadBlow(eod2).number, 2);
  EXPECT_EQ(db.loadBlow(eod2).blow.record.blow, "12");  // siteBlow(eod, 2, seed 12)
  EXPECT_EQ(db.loadBlow(ref("site:s.dmsite#P1/restrike@2026-05-09/1").findBlow(db)).blow.record.blow, "14");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"site:s.dmsite#P9/eod/1", "no pile \"P9\""},
      {"site:s.dmsite#P1/bor/1", "pile \"P1\" has no beginning of restrike event"},
      {"site:s.dmsite#P1/restrike/1", "has 2 restrike events (2026-05-03, 2026-05-09): give the date"},
      {"site:s.dmsite#P1/restrike@2026-05-04/1", "has no restrike event on 2026-05-04"},
      {"site:s.dmsite#P1/eod/9", "pile P1, eod blow 9: no such blow (the event has 2 blows, numbered 1 to 2)"},
  };
  for (const auto& [spec, problem] : bad) {
    try {
      (void)ref(spec).findBlow(db);
      ADD_FAILURE() << spec << ": found";
    } catch (const dm::SiteError& e) {
      EXPECT_EQ(e.file(), path) << spec;
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
}

TEST_F(BatchSiteRows, AReadOnlySiteReadsButDoesNotWrite) {
  const std::string path = makeSite();
  dm::SiteDatabase db = dm::SiteDatabase::openReadOnly(path);
  EXPECT_EQ(db.listPiles().size(), 1u);
  const std::int64_t blowId = *db.findBlow(db.findEvent("P1", dm::SiteEventKind::EndOfDrive), 1);
  EXPECT_EQ(dm::textFingerprint(db.recordText(blowId)).size(), 24u);
  EXPECT_THROW(db.addSolution(blowId, dm::test::siteSolution(3), std::nullopt), dm::SiteError);
  EXPECT_EQ(db.solutionIds(blowId).size(), 1u);  // siteBlow's own solution only
  EXPECT_THROW((void)dm::SiteDatabase::openReadOnly((m_dir / "none.dmsite").string()), dm::SiteError);
  std::ofstream(m_dir / "text.dmsite") << "not a database at all, just some text that SQLite will not take\n";
  EXPECT_THROW((void)dm::SiteDatabase::openReadOnly((m_dir / "text.dmsite").string()), dm::SiteError);
  EXPECT_NE(dm::textFingerprint("a"), dm::textFingerprint("b"));
  EXPECT_EQ(dm::textFingerprint(""), "fnv1a64:cbf29ce484222325");  // the FNV-1a offset basis
}

TEST_F(BatchSiteRows, ReplaceSolutionsReplacesTheSameNameAndStoresAllOrNothing) {
  const std::string path = makeSite();
  dm::SiteDatabase db = dm::SiteDatabase::open(path, "test");
  const std::int64_t eventId = db.findEvent("P1", dm::SiteEventKind::EndOfDrive);
  const std::int64_t b1 = *db.findBlow(eventId, 1), b2 = *db.findBlow(eventId, 2);
  EXPECT_FALSE(db.findBlow(eventId, 3).has_value());
  auto write = [&](std::int64_t blowId, std::uint32_t seed) {
    dm::SiteSolutionWrite w;
    w.blowId = blowId;
    w.solution = dm::test::siteSolution(seed);
    w.solution.name = "thesis (batch)";
    w.solution.method = "thesis";
    w.result = dm::SiteResult::of(w.solution, db.loadBlow(blowId).blow.record.pile);
    return w;
  };
  EXPECT_EQ(db.replaceSolutions({write(b1, 21), write(b2, 22)}), 0);
  EXPECT_EQ(db.solutionIds(b1).size(), 2u);  // siteBlow's own and the batch's
  EXPECT_EQ(db.replaceSolutions({write(b1, 23), write(b2, 24)}), 2);
  ASSERT_EQ(db.solutionIds(b1).size(), 2u);
  EXPECT_EQ(db.solutionIds(b2).size(), 2u);
  // The replacement is the blow's shown (preferred) result.
  const dm::SiteResult expected = *write(b1, 23).result;
  const std::vector<dm::SiteBlowResult> shown = db.blowResults(eventId);
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_DOUBLE_EQ(shown[0].result.capacity_N, expected.capacity_N);
  // A missing blow stores nothing, not even the writes before it.
  EXPECT_THROW(db.replaceSolutions({write(b1, 25), {999999, dm::test::siteSolution(1), std::nullopt}}), dm::SiteError);
  EXPECT_DOUBLE_EQ(db.blowResults(eventId)[0].result.capacity_N, expected.capacity_N);
  EXPECT_EQ(db.solutionIds(b1).size(), 2u);
}

}  // namespace
