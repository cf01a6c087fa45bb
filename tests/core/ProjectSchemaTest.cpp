// Project schema version 3: full solutions (S_p, quality, max D, ranges, preferred flag) round trip
// exactly; version 2 (tests/data/projects/v2_restrike3.dmproj) and version 1 files migrate (their
// solutions have no results and the first one is preferred); the reader stays strict about the new keys.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "match/ForwardModel.h"
#include "project/ProjectFile.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"

namespace {

namespace fs = std::filesystem;
using dm::test::slurp;

class ProjectSchema : public dm::test::CliTestFixture {
 protected:
  static dm::ProjectSolution solution(const std::string& name, double toe_N, bool preferred) {
    dm::ProjectSolution s;
    s.name = name;
    s.method = "auto";
    s.soil = dm::SoilParameters::zeros(10);
    s.soil.ultimate_N.setConstant(12345.678901234567);
    s.soil.ultimate_N(0) = 0.0;
    s.soil.ultimate_N(9) = toe_N;
    s.soil.quake_m.setConstant(2.54e-3);
    s.soil.damping_Nspm.setLinSpaced(0.0, 1.0e5 / 3.0);
    s.precompression_N = 61234.5;
    s.quality.quality = 0.0123456789;
    s.quality.e1 = -1234.5;  // mean Error Delta may be negative
    s.quality.e2 = 2345.6;
    s.quality.e3 = 1.0 / 3.0;
    s.quality.cr1 = 20e3;
    s.quality.cr2 = 50e3;
    s.quality.cr3 = 100e3;
    s.quality.maxForce = 1.0e6;
    s.maxDamping_N = 98765.4321;
    s.capacityRange_N = {1.1e6, 1.3e6};
    s.toeRange_N = {0.9e6, 1.0e6};
    s.shaftRange_N = {0.1e6, 0.2e6};
    s.precompressionShare_N = Eigen::VectorXd::LinSpaced(10, 0.0, 6123.45);
    s.iterations = 42;
    s.runtime_s = 1.25;
    s.preferred = preferred;
    return s;
  }
  dm::Project sample() const {
    dm::Project p;
    p.name = "schema 3";
    dm::ProjectBlow b;
    b.recordPath = dm::test::sourcePath("data/steel10_toe.csv");
    b.record = dm::RecordReader().readFile(b.recordPath);
    b.solutions = {solution("automatic", 1.2e6, false), solution("by inspection 1", 1.1e6, true)};
    p.blows.push_back(b);
    return p;
  }
  void expectSame(const dm::ProjectSolution& a, const dm::ProjectSolution& b) const {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.preferred, b.preferred);
    EXPECT_EQ(a.hasResults, b.hasResults);
    EXPECT_EQ(a.soil.ultimate_N, b.soil.ultimate_N);
    EXPECT_EQ(a.soil.quake_m, b.soil.quake_m);
    EXPECT_EQ(a.soil.damping_Nspm, b.soil.damping_Nspm);
    EXPECT_EQ(a.precompression_N, b.precompression_N);  // exact: JSON numbers round trip
    EXPECT_EQ(a.quality.quality, b.quality.quality);
    EXPECT_EQ(a.quality.e1, b.quality.e1);
    EXPECT_EQ(a.quality.e2, b.quality.e2);
    EXPECT_EQ(a.quality.e3, b.quality.e3);
    EXPECT_EQ(a.quality.cr1, b.quality.cr1);
    EXPECT_EQ(a.quality.cr3, b.quality.cr3);
    EXPECT_EQ(a.quality.maxForce, b.quality.maxForce);
    EXPECT_EQ(a.maxDamping_N, b.maxDamping_N);
    EXPECT_EQ(a.capacityRange_N, b.capacityRange_N);
    EXPECT_EQ(a.toeRange_N, b.toeRange_N);
    EXPECT_EQ(a.shaftRange_N, b.shaftRange_N);
    EXPECT_EQ(a.precompressionShare_N, b.precompressionShare_N);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.runtime_s, b.runtime_s);
    EXPECT_EQ(a.capacity(), b.capacity());
    EXPECT_EQ(a.soilTop_m, b.soilTop_m);
  }
  std::string errorOf(const std::string& text) const {
    const fs::path f = m_dir / "bad.dmproj";
    std::ofstream(f, std::ios::binary) << text;
    try {
      (void)dm::ProjectFile::read(f.string());
    } catch (const dm::RecordError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for: " << text.substr(0, 300);
    return {};
  }
};

TEST_F(ProjectSchema, FullSolutionsRoundTripExactly) {
  const fs::path f = m_dir / "p.dmproj";
  const dm::Project p = sample();
  dm::ProjectFile::write(p, f.string());
  EXPECT_NE(slurp(f).find("\"version\": " + std::to_string(dm::Project::kVersion)), std::string::npos);
  const dm::Project q = dm::ProjectFile::read(f.string());
  ASSERT_EQ(q.blows.size(), 1U);
  ASSERT_EQ(q.blows[0].solutions.size(), 2U);
  for (std::size_t k = 0; k < 2; ++k) expectSame(q.blows[0].solutions[k], p.blows[0].solutions[k]);
  ASSERT_NE(q.blows[0].preferredSolution(), nullptr);
  EXPECT_EQ(q.blows[0].preferredSolution()->name, "by inspection 1");
  const fs::path g = m_dir / "q.dmproj";
  dm::ProjectFile::write(q, g.string());
  EXPECT_TRUE(slurp(f) == slurp(g));
}

TEST_F(ProjectSchema, VersionTwoMigrates) {
  const dm::Project p = dm::ProjectFile::read(dm::test::sourcePath("tests/data/projects/v2_restrike3.dmproj"));
  EXPECT_EQ(p.units, dm::units::System::US);
  ASSERT_EQ(p.blows.size(), 3U);
  ASSERT_EQ(p.blows[0].solutions.size(), 2U);
  EXPECT_TRUE(p.blows[0].solutions[0].preferred);
  EXPECT_FALSE(p.blows[0].solutions[1].preferred);
  for (const auto& s : p.blows[0].solutions) EXPECT_FALSE(s.hasResults) << s.name;
  EXPECT_DOUBLE_EQ(p.blows[0].solutions[0].soil.ultimate_N(9), 600000.0);
  EXPECT_DOUBLE_EQ(p.blows[0].solutions[1].soil.totalUltimate(), 8 * 30000.0 + 500000.0);
  EXPECT_EQ(p.blows[0].record.blow, "set 9");
  EXPECT_EQ(p.blows[2].notes, "another pile (no warm start from blow 2)");
  // Saved as version 3 ("results": null until evaluated), it reads back to the same bytes.
  const fs::path out = m_dir / "migrated.dmproj";
  dm::ProjectFile::write(p, out.string(), false);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("\"version\": " + std::to_string(dm::Project::kVersion)), std::string::npos);
  EXPECT_NE(text.find("\"results\": null"), std::string::npos);
  const fs::path again = m_dir / "again.dmproj";
  dm::ProjectFile::write(dm::ProjectFile::read(out.string()), again.string(), false);
  EXPECT_TRUE(slurp(out) == slurp(again));
}

TEST_F(ProjectSchema, VersionOneStillMigrates) {
  const dm::Project p = dm::ProjectFile::read(dm::test::sourcePath("tests/data/projects/v1_steel10.dmproj"));
  ASSERT_EQ(p.blows.size(), 1U);
  ASSERT_EQ(p.blows[0].solutions.size(), 1U);
  EXPECT_TRUE(p.blows[0].solutions[0].preferred);
  EXPECT_FALSE(p.blows[0].solutions[0].hasResults);
  EXPECT_EQ(p.blows[0].timeShift_s, 0.0);
}

TEST_F(ProjectSchema, ReaderIsStrictAboutSolutions) {
  const std::string rec = dm::test::sourcePath("data/steel10_toe.csv");
  const std::string soil = R"("S0_N": [0, 5], "quake_m": [0.002, 0.002], "damping_Nspm": [0, 0])";
  auto project = [&](const std::string& solutions) {
    return R"({"format": "deltamatch-project", "version": 3, "blows": [{"record": ")" + rec + R"(", "solutions": [)" +
           solutions + "]}]}";
  };
  auto has = [](const std::string& what, const std::string& part) { return what.find(part) != std::string::npos; };
  EXPECT_TRUE(has(errorOf(project("{" + soil + R"(, "results": null})")), "solutions[0].preferred"));
  EXPECT_TRUE(has(errorOf(project("{" + soil + R"(, "preferred": 1, "results": null})")), "preferred"));
  EXPECT_TRUE(has(errorOf(project("{" + soil + R"(, "preferred": false})")), "solutions[0].results"));
  EXPECT_TRUE(has(errorOf(project("{" + soil + R"(, "preferred": true, "results": null}, {)" + soil +
                                  R"(, "preferred": true, "results": null})")),
                  "more than one solution is marked preferred"));
  EXPECT_TRUE(has(errorOf(project("{" + soil + R"(, "preferred": false, "results": {"precompression_N": 1}})")),
                  "results.quality"));
  EXPECT_TRUE(
      has(errorOf(project("{" + soil + R"(, "preferred": false, "results": null, "colour": "red"})")), "\"colour\""));
  // A complete results object written by this build, with one key misspelt.
  dm::Project p = sample();
  const fs::path f = m_dir / "good.dmproj";
  dm::ProjectFile::write(p, f.string(), false);
  std::string text = slurp(f);
  const auto at = text.find("\"max_damping_N\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 15, "\"max_dampingN\"");
  EXPECT_TRUE(has(errorOf(text), "unknown key \"max_dampingN\""));
}

}  // namespace

// Schema 5: the blow's embedment (issue #16), written only when given; a file without it (v4 and older)
// reads as "not given".
TEST_F(ProjectSchema, VersionFiveEmbedmentRoundTripsAndIsAbsentWhenNotGiven) {
  const fs::path dir = m_dir;
  dm::Project p;
  p.name = "schema 5";
  dm::ProjectBlow b;
  b.recordPath = dm::test::sourcePath("data/steel10_toe.csv");
  b.record = dm::RecordReader().readFile(b.recordPath);
  p.blows.push_back(b);
  const fs::path none = dir / "none.dmproj";
  dm::ProjectFile::write(p, none.string());
  EXPECT_EQ(slurp(none).find("embedment_m"), std::string::npos) << "not given: not written";
  EXPECT_FALSE(dm::ProjectFile::read(none.string()).blows[0].embedment_m.has_value());
  p.blows[0].embedment_m = 9.75;
  const fs::path given = dir / "given.dmproj";
  dm::ProjectFile::write(p, given.string());
  const dm::Project q = dm::ProjectFile::read(given.string());
  ASSERT_TRUE(q.blows[0].embedment_m.has_value());
  EXPECT_EQ(*q.blows[0].embedment_m, 9.75);
  const dm::Project old = dm::ProjectFile::read(dm::test::sourcePath("tests/data/projects/v2_restrike3.dmproj"));
  for (const auto& blow : old.blows) EXPECT_FALSE(blow.embedment_m.has_value());
  std::string text = slurp(given);
  const std::string key = "\"embedment_m\": 9.75";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "\"embedment_m\": -1.0");
  const fs::path bad = dir / "bad.dmproj";
  std::ofstream(bad, std::ios::binary) << text;
  EXPECT_THROW((void)dm::ProjectFile::read(bad.string()), dm::RecordError);
}

// Schema 6: each solution's soil top (from an embedment), written only when given; re-analyses take it
// (forwardParamsOf). A v5 solution has none.
TEST_F(ProjectSchema, VersionSixSolutionSoilTopRoundTripsAndReachesReanalyses) {
  dm::Project p = sample();
  p.blows[0].solutions[1].soilTop_m = 1.25;
  const fs::path f = m_dir / "soil-top.dmproj";
  dm::ProjectFile::write(p, f.string());
  const std::string text = slurp(f);
  EXPECT_EQ(text.find("soil_top_m"), text.rfind("soil_top_m")) << "written for the one solution that has it";
  const dm::Project q = dm::ProjectFile::read(f.string());
  EXPECT_LT(q.blows[0].solutions[0].soilTop_m, 0.0);
  EXPECT_EQ(q.blows[0].solutions[1].soilTop_m, 1.25);
  const dm::ForwardModelParams fp = dm::forwardParamsOf(q.blows[0].solutions[1]);
  EXPECT_EQ(fp.soilTop_m, 1.25);
  EXPECT_EQ(fp.elements, 10);
  EXPECT_EQ(fp.pileModel, q.blows[0].solutions[1].pileModel);
  std::string bad = text;
  const std::string key = "\"soil_top_m\": 1.25";
  const auto at = bad.find(key);
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, key.size(), "\"soil_top_m\": -2.0");
  EXPECT_NE(errorOf(bad).find("soil_top_m"), std::string::npos);
}

// Schema 7: the project's site object (the report's title block) and the project and blow notes round trip;
// a project without site data writes no "site" key, and a v6 file (without one) opens with empty site data.
TEST_F(ProjectSchema, VersionSevenSiteAndNotesRoundTripAndOldFilesOpen) {
  dm::Project p = sample();
  const fs::path none = m_dir / "no-site.dmproj";
  dm::ProjectFile::write(p, none.string());
  EXPECT_EQ(slurp(none).find("\"site\""), std::string::npos) << "no site data: no key";
  p.notes = "Restrike after 7 days.\nCloudy, 12 \u00b0C.";
  p.blows[0].notes = "blow 3: hammer misfired once";
  p.site.site = "Toledo bridge, pier 4";
  p.site.pile = "P-17";
  p.site.testDate = "2026-03-14";
  p.site.operatorName = "A. Engineer";
  p.site.hammer = "Delmag D30";
  p.site.instrument = "2 strain + 2 accel";
  const fs::path f = m_dir / "site.dmproj";
  dm::ProjectFile::write(p, f.string());
  const dm::Project q = dm::ProjectFile::read(f.string());
  EXPECT_EQ(q.site, p.site);
  EXPECT_EQ(q.notes, p.notes);
  EXPECT_EQ(q.blows[0].notes, p.blows[0].notes);
  const dm::Project old = dm::ProjectFile::read(dm::test::sourcePath("tests/data/projects/v2_restrike3.dmproj"));
  EXPECT_TRUE(old.site.empty());
  std::string text = slurp(f);
  const std::string key = "\"pile\": \"P-17\"";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  std::string mistyped = text;
  mistyped.replace(at, key.size(), "\"pile\": 17");
  EXPECT_NE(errorOf(mistyped).find("site.pile"), std::string::npos);
  std::string unknown = text;
  unknown.replace(at, key.size(), "\"pier\": \"4\"");
  EXPECT_NE(errorOf(unknown).find("pier"), std::string::npos);
}
