// deltamatch-cli site create|import|export|list end to end: a project goes into a site and comes back with
// the same blows; the listing counts piles, events and blows; bad input exits 2 naming the file.

#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestFixture.h"
#include "SiteTestData.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"
#include "record/RecordWriter.h"

namespace {

namespace fs = std::filesystem;

std::string recordCsv(const dm::Record& r) {
  std::ostringstream out;
  dm::RecordWriter(r.sourceUnits).write(r, out);
  return out.str();
}

class CliSite : public dm::test::CliTestFixture {
 protected:
  //! A project of \p blows blows (the bundled f60 record), the first with a solution.
  std::string writeProject(const std::string& name, int blows) const {
    dm::Project p;
    p.name = name;
    for (int i = 0; i < blows; ++i) {
      dm::ProjectBlow b;
      b.recordPath = dm::test::sourcePath("data/f60_mixed.csv");
      b.record = dm::RecordReader().readFile(b.recordPath);
      b.notes = "blow " + std::to_string(i + 1);
      p.blows.push_back(b);
    }
    p.blows[0].impactTime_s = 2.5e-3;
    p.blows[0].solutions.push_back(dm::test::siteSolution(4, 10, true));
    const std::string path = (m_dir / (name + ".dmproj")).string();
    dm::ProjectFile::write(p, path);
    return path;
  }
  [[nodiscard]] std::string site() const { return "\"" + (m_dir / "s.dmsite").string() + "\""; }
};

TEST_F(CliSite, ProjectsGoInAndComeBackOut) {
  const std::string eod = writeProject("eod", 3);
  const std::string restrike = writeProject("restrike", 2);
  const auto created = cli("site create " + site() + " --name \"Bridge 7\" --units us");
  ASSERT_EQ(created.exitCode, 0) << created.err;
  auto r =
      cli("site import " + site() + " \"" + eod + "\" --pile B7-12 --event eod --date 2026-05-02 --required-kip 400");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("imported 3 blows"), std::string::npos) << r.out;
  r = cli("site import " + site() + " \"" + restrike + "\" --pile B7-12 --event restrike --date 2026-05-09T14:30");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli("site import " + site() + " \"" + restrike + "\" --pile B7-13 --event eod --date 2026-05-03 --no-screen");
  ASSERT_EQ(r.exitCode, 0) << r.err;

  const fs::path listJson = m_dir / "list.json";
  r = cli("site list " + site() + " --json \"" + listJson.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("site \"Bridge 7\" (us units)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pile B7-12  hammer -  required 400 kip  2 events  5 blows"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("restrike 2026-05-09T14:30 2 blows  1 matched"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(dm::test::slurp(listJson));
  ASSERT_EQ(j["piles"].size(), 2U);
  EXPECT_EQ(j["piles"][0]["name"], "B7-12");
  EXPECT_EQ(j["piles"][0]["blows"], 5);
  EXPECT_NEAR(j["piles"][0]["required_capacity_N"].get<double>(), 400 * 4448.2216152605, 1e-6);
  EXPECT_EQ(j["piles"][0]["events"][0]["kind"], "eod");
  EXPECT_EQ(j["piles"][0]["events"][0]["blows"], 3);
  EXPECT_EQ(j["piles"][0]["events"][0]["matched"], 1);
  EXPECT_EQ(j["piles"][1]["events"][0]["blows"], 2);

  const std::string out = (m_dir / "back.dmproj").string();
  r = cli("site export " + site() + " --pile B7-12 --event eod --out \"" + out + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const dm::Project original = dm::ProjectFile::read(eod);
  const dm::Project back = dm::ProjectFile::read(out);
  ASSERT_EQ(back.blows.size(), 3U);
  EXPECT_EQ(back.site.site, "Bridge 7");
  EXPECT_EQ(back.site.pile, "B7-12");
  EXPECT_EQ(back.units, dm::units::System::US);
  for (std::size_t i = 0; i < back.blows.size(); ++i) {
    EXPECT_EQ(recordCsv(back.blows[i].record), recordCsv(original.blows[i].record));
    EXPECT_EQ(back.blows[i].notes, original.blows[i].notes);
    EXPECT_EQ(back.blows[i].impactTime_s, original.blows[i].impactTime_s);
    ASSERT_EQ(back.blows[i].solutions.size(), original.blows[i].solutions.size());
  }
  EXPECT_EQ(back.blows[0].solutions[0].soil.ultimate_N, original.blows[0].solutions[0].soil.ultimate_N);
}

TEST_F(CliSite, BadInputExitsTwoNamingTheProblem) {
  const std::string project = writeProject("p", 1);
  const fs::path text = m_dir / "notes.dmsite";
  std::ofstream(text) << "not a database, just some text that is long enough to have a header\n";
  auto r = cli("site list \"" + text.string() + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find(text.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a DeltaMatch site file"), std::string::npos) << r.err;

  ASSERT_EQ(cli("site create " + site() + " --name S").exitCode, 0);
  r = cli("site create " + site() + " --name S");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("already exists"), std::string::npos) << r.err;

  r = cli("site import " + site() + " \"" + project + "\" --pile P --event eod --date 2026-13-01");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("2026-13-01"), std::string::npos) << r.err;
  r = cli("site import " + site() + " \"" + project + "\" --pile P --event later --date 2026-01-01");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("later"), std::string::npos) << r.err;
  r = cli("site import " + site() + " \"" + (m_dir / "missing.dmproj").string() + "\" --pile P --date 2026-01-01");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.dmproj"), std::string::npos) << r.err;

  ASSERT_EQ(cli("site import " + site() + " \"" + project + "\" --pile P --date 2026-01-01").exitCode, 0);
  r = cli("site import " + site() + " \"" + project + "\" --pile P --date 2026-01-01");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("already has an end of drive event on 2026-01-01"), std::string::npos) << r.err;
  r = cli("site export " + site() + " --pile Q --out \"" + (m_dir / "x.dmproj").string() + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no pile \"Q\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m_dir / "x.dmproj"));
  r = cli("site list \"" + (m_dir / "none.dmsite").string() + "\"");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no such site file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m_dir / "none.dmsite"));
}

}  // namespace
