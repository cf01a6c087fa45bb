// .dmproj <-> .dmsite: a project imported into a site event and exported again has the same blows,
// records, markers, conditioning, notes and solutions, and the exported project is a valid project file.

#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "SiteTestData.h"
#include "TestHelpers.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"
#include "record/RecordWriter.h"
#include "site/SiteDatabase.h"
#include "site/SiteError.h"

namespace {

namespace fs = std::filesystem;

std::string recordCsv(const dm::Record& r) {
  std::ostringstream out;
  dm::RecordWriter(r.sourceUnits).write(r, out);
  return out.str();
}

dm::Project sampleProject() {
  dm::Project p;
  p.name = "F-60 field test";
  p.notes = "three blows";
  p.site.hammer = "Vulcan 06";
  for (const char* file : {"data/f60_mixed.csv", "data/f60_mixed_us.csv", "data/steel10_toe.csv"}) {
    dm::ProjectBlow b;
    b.recordPath = dm::test::sourcePath(file);
    b.record = dm::RecordReader().readFile(b.recordPath);
    b.notes = std::string("from ") + file;
    p.blows.push_back(b);
  }
  p.blows[0].impactTime_s = 2.0e-3;
  p.blows[0].precompression_N = 1.2e5;
  p.blows[0].timeShift_s = -5e-5;
  p.blows[0].useForceChannel = {true, false};
  p.blows[0].solutions = {dm::test::siteSolution(1, 8, false), dm::test::siteSolution(2, 8, true)};
  p.blows[0].solutions[0].method = "thesis";
  p.blows[0].solutions[0].soilTop_m = 1.5;
  p.blows[1].zeroLine = dm::ZeroLine::VelocityZeroAtEnd;
  p.blows[1].forceCalibration = {0.98, 1.01};
  p.blows[1].embedment_m = 14.0;
  p.blows[1].solutions = {dm::test::siteSolution(3, 5, true)};
  p.blows[1].solutions[0].hasResults = false;  // an edit not evaluated yet: no results row
  p.blows[2].finalSet_m = 3e-3;
  p.blows[2].strainZeroAfterBlow = true;
  return p;
}

void expectSameSolutions(const std::vector<dm::ProjectSolution>& a, const std::vector<dm::ProjectSolution>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, b[k].name);
    EXPECT_EQ(a[k].method, b[k].method);
    EXPECT_EQ(a[k].preferred, b[k].preferred);
    EXPECT_EQ(a[k].hasResults, b[k].hasResults);
    EXPECT_EQ(a[k].pileModel, b[k].pileModel);
    EXPECT_EQ(a[k].soilTop_m, b[k].soilTop_m);
    EXPECT_EQ(a[k].soil.ultimate_N, b[k].soil.ultimate_N);
    EXPECT_EQ(a[k].soil.quake_m, b[k].soil.quake_m);
    EXPECT_EQ(a[k].soil.damping_Nspm, b[k].soil.damping_Nspm);
    if (!a[k].hasResults) continue;
    EXPECT_EQ(a[k].precompression_N, b[k].precompression_N);
    EXPECT_EQ(a[k].quality.quality, b[k].quality.quality);
    EXPECT_EQ(a[k].quality.e1, b[k].quality.e1);
    EXPECT_EQ(a[k].maxDamping_N, b[k].maxDamping_N);
    EXPECT_EQ(a[k].capacityRange_N, b[k].capacityRange_N);
    EXPECT_EQ(a[k].iterations, b[k].iterations);
    EXPECT_EQ(a[k].runtime_s, b[k].runtime_s);
  }
}

void expectSameBlows(const dm::Project& a, const dm::Project& b) {
  ASSERT_EQ(a.blows.size(), b.blows.size());
  for (std::size_t i = 0; i < a.blows.size(); ++i) {
    SCOPED_TRACE("blow " + std::to_string(i + 1));
    const dm::ProjectBlow& x = a.blows[i];
    const dm::ProjectBlow& y = b.blows[i];
    EXPECT_EQ(recordCsv(x.record), recordCsv(y.record));
    EXPECT_EQ(x.record.sourceUnits, y.record.sourceUnits);
    EXPECT_EQ(x.impactTime_s, y.impactTime_s);
    EXPECT_EQ(x.precompression_N, y.precompression_N);
    EXPECT_EQ(x.timeShift_s, y.timeShift_s);
    EXPECT_EQ(x.useForceChannel, y.useForceChannel);
    EXPECT_EQ(x.useMotionChannel, y.useMotionChannel);
    EXPECT_EQ(x.zeroLine, y.zeroLine);
    EXPECT_EQ(x.finalSet_m, y.finalSet_m);
    EXPECT_EQ(x.strainZeroAfterBlow, y.strainZeroAfterBlow);
    EXPECT_EQ(x.forceCalibration, y.forceCalibration);
    EXPECT_EQ(x.embedment_m, y.embedment_m);
    EXPECT_EQ(x.notes, y.notes);
    expectSameSolutions(x.solutions, y.solutions);
  }
}

class SiteProjectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = dm::test::tempRoot() /
            ("site_project_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
    m_path = (m_dir / "s.dmsite").string();
  }
  void TearDown() override { fs::remove_all(m_dir); }
  fs::path m_dir;
  std::string m_path;
};

TEST_F(SiteProjectTest, ProjectToSiteToProjectKeepsEveryBlow) {
  const dm::Project project = sampleProject();
  dm::SiteImportOptions opt;
  opt.pileName = "F-60";
  opt.kind = dm::SiteEventKind::BeginningOfRestrike;
  opt.dateTime = "2026-04-01T08:15";
  opt.requiredCapacity_N = 1.2e6;
  std::int64_t eventId = 0;
  {
    dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"Bayou bridge", dm::units::System::US, ""}, "1.2.3");
    eventId = db.importProject(project, opt);
  }
  dm::SiteDatabase db = dm::SiteDatabase::open(m_path);
  EXPECT_EQ(db.findEvent("F-60", dm::SiteEventKind::BeginningOfRestrike), eventId);
  const auto piles = db.listPiles();
  ASSERT_EQ(piles.size(), 1U);
  EXPECT_EQ(piles[0].hammer, "Vulcan 06");  // from the project's site data
  EXPECT_EQ(piles[0].requiredCapacity_N, 1.2e6);
  EXPECT_EQ(piles[0].blowCount, 3);
  EXPECT_TRUE(db.pile(piles[0].id).pile.samePileAs(project.blows[0].record.pile));

  const auto blows = db.blowSummaries(eventId);
  ASSERT_EQ(blows.size(), 3U);
  EXPECT_TRUE(blows[0].hasResult);
  EXPECT_FALSE(blows[1].hasResult);  // its one solution has no results
  EXPECT_FALSE(blows[2].hasResult);
  EXPECT_EQ(db.loadBlow(blows[0].id).blow.recordPath, fs::absolute(project.blows[0].recordPath).string());
  const auto results = db.solutionIds(blows[0].id);
  ASSERT_EQ(results.size(), 2U);
  const std::optional<dm::SiteResult> r = db.result(results[1]);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->capacity_N, project.blows[0].solutions[1].capacity());
  EXPECT_EQ(r->softwareVersion, "1.2.3");
  EXPECT_TRUE(r->dataQuality.has_value());  // screened on import

  const dm::Project back = db.exportProject(eventId);
  expectSameBlows(project, back);
  EXPECT_EQ(back.units, dm::units::System::US);
  EXPECT_EQ(back.site.site, "Bayou bridge");
  EXPECT_EQ(back.site.pile, "F-60");
  EXPECT_EQ(back.site.testDate, "2026-04-01T08:15");
  EXPECT_EQ(back.site.hammer, "Vulcan 06");
  EXPECT_EQ(back.notes, project.notes);

  // The export is a project like any other: written and read again, embedded records included.
  const std::string out = (m_dir / "back.dmproj").string();
  dm::ProjectFile::write(back, out);
  expectSameBlows(project, dm::ProjectFile::read(out));
}

TEST_F(SiteProjectTest, ExportedBlowsWithoutTheirSourceFileReadFromTheEmbeddedCopy) {
  const fs::path copy = m_dir / "moved.csv";
  fs::copy_file(dm::test::sourcePath("data/steel10_toe.csv"), copy);
  dm::Project project;
  dm::ProjectBlow b;
  b.recordPath = copy.string();
  b.record = dm::RecordReader().readFile(b.recordPath);
  project.blows.push_back(b);
  dm::SiteImportOptions opt;
  opt.pileName = "P";
  opt.dateTime = "2026-04-01";
  opt.screenQuality = false;
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  const std::int64_t eventId = db.importProject(project, opt);
  EXPECT_FALSE(db.loadBlow(db.blowSummaries(eventId).at(0).id).dataQuality.has_value());
  fs::remove(copy);
  const dm::Project back = db.exportProject(eventId);
  ASSERT_EQ(back.blows.size(), 1U);
  EXPECT_EQ(recordCsv(back.blows[0].record), recordCsv(b.record));
  const std::string out = (m_dir / "e.dmproj").string();
  dm::ProjectFile::write(back, out);
  const dm::Project read = dm::ProjectFile::read(out);
  ASSERT_EQ(read.blows.size(), 1U);
  EXPECT_TRUE(read.blows[0].fromEmbeddedCopy);
  EXPECT_EQ(recordCsv(read.blows[0].record), recordCsv(b.record));
}

TEST_F(SiteProjectTest, ImportIsAllOrNothing) {
  dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"s", dm::units::System::SI, ""});
  dm::Project project = sampleProject();
  dm::SiteImportOptions opt;
  opt.pileName = "F-60";
  opt.dateTime = "2026-04-01";
  opt.screenQuality = false;
  db.importProject(project, opt);
  // The same event again is refused, and nothing of the second import stays (not even a new pile).
  EXPECT_THROW(db.importProject(project, opt), dm::SiteError);
  opt.pileName = "F-61";
  project.blows[2].solutions = {dm::test::siteSolution(9, 1, true)};  // invalid: one element
  EXPECT_THROW(db.importProject(project, opt), std::invalid_argument);
  EXPECT_EQ(db.listPiles().size(), 1U);
  EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM blows"), 3);
  opt.dateTime = "yesterday";
  EXPECT_THROW(db.importProject(sampleProject(), opt), std::invalid_argument);
  EXPECT_THROW(db.importProject(dm::Project{}, dm::SiteImportOptions{"P", {}, "2026-01-01", {}, {}, true}),
               std::invalid_argument);
  EXPECT_THROW((void)db.findEvent("F-60", dm::SiteEventKind::Restrike), dm::SiteError);
  EXPECT_THROW((void)db.findEvent("nope", dm::SiteEventKind::EndOfDrive), dm::SiteError);
}

}  // namespace
