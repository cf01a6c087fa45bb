// deltamatch-cli report: every standard figure in every format plus report.pdf on a bundled record,
// exit 0 and the files listed on stdout; a broken record exits 2 and writes nothing.

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"

namespace {

namespace fs = std::filesystem;
class CliReport : public dm::test::CliTestFixture {};

TEST_F(CliReport, BundledRecordGivesEveryFigureAndTheReport) {
  const fs::path out = m_dir / "report";
  const auto r = cli("report \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --out \"" + out.string() +
                     "\" --method thesis --load-test \"" + dm::test::sourcePath("data/loadtests/f60_field.csv") +
                     "\" --size 800x500 --dpi 96 --date 2026-01-01");
#ifdef DM_CLI_HAS_FIGURES
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The single-blow figures of StandardFigures.h, each as png, svg and pdf; regression needs three blows.
  const std::set<std::string> keys{"record", "waves",       "force_match",   "delta_curves", "error_delta",
                                   "static", "pile_forces", "displacements", "resistance",   "capacity_by_blow",
                                   "extrema"};
  std::set<std::string> listed;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(out.string(), 0) == 0) listed.insert(line);
  for (const auto& k : keys)
    for (const char* ext : {".png", ".svg", ".pdf"}) {
      const fs::path f = out / (k + ext);
      EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 500) << f;
      EXPECT_EQ(listed.count(f.string()), 1U) << f << " not listed";
    }
  EXPECT_TRUE(fs::exists(out / "report.pdf"));
  EXPECT_EQ(listed.count((out / "report.pdf").string()), 1U);
  EXPECT_NE(r.err.find("skipped regression"), std::string::npos) << r.err;
  EXPECT_EQ(listed.size(), 3 * keys.size() + 1);
#else
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("without figures"), std::string::npos) << r.err;
#endif
}

// A project (.dmproj) brings its blows, markers, units and load test; with three blows that have R_d
// the regression figure (Figs. 3.50-3.52) is drawn too.
TEST_F(CliReport, ProjectGivesPerBlowFiguresAndTheProjectFigures) {
  dm::Project p;
  p.name = "three blows";
  p.units = dm::units::System::US;
  p.loadTestPath = dm::test::sourcePath("data/loadtests/f60_field.csv");
  for (const char* rec : {"data/f60_mixed.csv", "data/f60_mixed_us.csv", "data/f60_mixed.csv"}) {
    dm::ProjectBlow b;
    b.recordPath = dm::test::sourcePath(rec);
    b.record = dm::RecordReader().readFile(b.recordPath);
    p.blows.push_back(b);
  }
  p.blows[2].precompression_N = 150e3;  // a marker override: another S_p, so another R_o
  const fs::path proj = m_dir / "three.dmproj";
  dm::ProjectFile::write(p, proj.string(), false);
  const fs::path out = m_dir / "project";
  const auto r = cli("report \"" + proj.string() + "\" --out \"" + out.string() +
                     "\" --method thesis --format png --size 640x400 --date 2026-01-01");
#ifdef DM_CLI_HAS_FIGURES
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "regression.png")) << r.out << r.err;
  EXPECT_TRUE(fs::exists(out / "capacity_by_blow.png"));
  EXPECT_TRUE(fs::exists(out / "01_f60_mixed_force_match.png"));
  EXPECT_TRUE(fs::exists(out / "02_f60_mixed_us_static.png"));
  EXPECT_TRUE(fs::exists(out / "03_f60_mixed_force_match.png"));
  EXPECT_TRUE(fs::exists(out / "report.pdf"));
#else
  EXPECT_EQ(r.exitCode, 2);
#endif
}

TEST_F(CliReport, BrokenRecordExitsTwoAndWritesNothing) {
  const fs::path out = m_dir / "broken";
  const auto r =
      cli("report \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" \"" +
          dm::test::sourcePath("tests/data/bad/record/ragged_row.csv") + "\" --out \"" + out.string() + "\"");
  EXPECT_EQ(r.exitCode, 2) << r.err;
#ifdef DM_CLI_HAS_FIGURES
  EXPECT_NE(r.err.find("ragged_row.csv:"), std::string::npos) << r.err;
#endif
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written";
  const auto bad = cli("report \"" + dm::test::sourcePath("data/f60_mixed.csv") + "\" --out \"" + out.string() +
                       "\" --format png,gif");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

// --project-report: one PDF of a project's blows with their chosen solutions (not matched again), with the
// site data in its one title block; a project without solutions is refused (exit 2).
TEST_F(CliReport, ProjectReportCoversEveryBlowWithItsChosenSolution) {
  dm::Project p;
  p.name = "two blows";
  p.units = dm::units::System::US;
  p.site.site = "Maumee river bridge";
  p.site.pile = "P-17";
  p.site.testDate = "2026-03-14";
  p.site.operatorName = "R. Tester";
  for (const char* rec : {"data/steel10_toe.csv", "data/f60_mixed.csv"}) {
    dm::ProjectBlow b;
    b.recordPath = dm::test::sourcePath(rec);
    b.record = dm::RecordReader().readFile(b.recordPath);
    p.blows.push_back(b);
  }
  const fs::path bare = m_dir / "bare.dmproj";
  dm::ProjectFile::write(p, bare.string(), false);
  for (auto& b : p.blows) {
    dm::ProjectSolution s;
    s.name = "by inspection 1";
    s.method = "inspection";
    s.soil = dm::SoilParameters::zeros(10);
    for (int e = 1; e < 10; ++e) s.soil.ultimate_N(e) = 40e3;
    s.soil.quake_m.setConstant(2.5e-3);
    s.soil.damping_Nspm.setConstant(20e3);
    s.preferred = true;
    s.hasResults = false;
    b.solutions.push_back(s);
  }
  const fs::path proj = m_dir / "two.dmproj";
  dm::ProjectFile::write(p, proj.string(), false);
  const fs::path out = m_dir / "project-report";
  const auto r =
      cli("report \"" + proj.string() + "\" --out \"" + out.string() + "\" --project-report --date 2026-01-01");
#ifdef DM_CLI_HAS_FIGURES
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const fs::path pdf = out / "project-report.pdf";
  EXPECT_TRUE(fs::exists(pdf));
  EXPECT_NE(r.out.find("project report: 2 blows, 0 without a solution"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "report.pdf")) << "the project report only";
  if (std::system("pdftotext -v > /dev/null 2>&1") == 0) {
    const fs::path txt = m_dir / "project-report.txt";
    ASSERT_EQ(std::system(("pdftotext -layout \"" + pdf.string() + "\" \"" + txt.string() + "\"").c_str()), 0);
    const std::string text = dm::test::slurp(txt);
    for (const char* s : {"DeltaMatch project report", "Maumee river bridge", "P-17", "2026-03-14", "R. Tester",
                          "capacity R_o (kip)", "Blow S-1", "Blow S-26"})
      EXPECT_NE(text.find(s), std::string::npos) << s;
  }
  const auto none = cli("report \"" + bare.string() + "\" --out \"" + out.string() + "\" --project-report");
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.err.find("no blow of the project has a solution"), std::string::npos) << none.err;
#else
  EXPECT_EQ(r.exitCode, 2);
#endif
}

}  // namespace
