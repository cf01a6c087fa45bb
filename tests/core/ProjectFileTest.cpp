// The project file: round trip (identical project, byte-identical rewrite), the embedded record copy,
// and clear errors (file, line for JSON syntax, location for the rest) for every kind of bad project.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "project/ProjectFile.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"

namespace {

namespace fs = std::filesystem;
using dm::test::slurp;

class ProjectFileTest : public dm::test::CliTestFixture {
 protected:
  dm::Project sample() const {
    dm::Project p;
    p.name = "F-60 restrikes";
    p.units = dm::units::System::US;
    p.notes = "two blows";
    p.loadTestPath = dm::test::sourcePath("data/loadtests/f60_field.csv");
    for (const char* rec : {"data/f60_mixed.csv", "data/f60_mixed_us.csv"}) {
      dm::ProjectBlow b;
      b.recordPath = dm::test::sourcePath(rec);
      b.record = dm::RecordReader().readFile(b.recordPath);
      b.notes = std::string("blow from ") + rec;
      p.blows.push_back(b);
    }
    p.blows[0].impactTime_s = 5.1e-3;
    p.blows[0].precompression_N = 175e3;
    dm::ProjectSolution s;
    s.name = "by inspection";
    s.method = "inspection";
    s.soil = dm::SoilParameters::zeros(10);
    s.soil.ultimate_N(9) = 450e3;
    s.soil.quake_m.setConstant(2.5e-3);
    s.soil.damping_Nspm(9) = 80e3;
    p.blows[1].solutions.push_back(s);
    return p;
  }
  void writeText(const fs::path& f, const std::string& text) const { std::ofstream(f, std::ios::binary) << text; }
  //! The error of reading \p text as a project.
  dm::RecordError errorOf(const std::string& text) const {
    const fs::path f = m_dir / "bad.dmproj";
    writeText(f, text);
    try {
      (void)dm::ProjectFile::read(f.string());
    } catch (const dm::RecordError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for: " << text.substr(0, 200);
    return dm::RecordError("", 0, "");
  }
};

TEST_F(ProjectFileTest, RoundTripGivesTheIdenticalProject) {
  const fs::path f = m_dir / "p.dmproj";
  const dm::Project p = sample();
  dm::ProjectFile::write(p, f.string());
  const dm::Project q = dm::ProjectFile::read(f.string());
  EXPECT_EQ(q.name, p.name);
  EXPECT_EQ(q.units, p.units);
  EXPECT_EQ(q.notes, p.notes);
  ASSERT_TRUE(q.loadTestPath);
  EXPECT_TRUE(fs::equivalent(*q.loadTestPath, *p.loadTestPath));
  ASSERT_EQ(q.blows.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(fs::equivalent(q.blows[i].recordPath, p.blows[i].recordPath));
    EXPECT_FALSE(q.blows[i].fromEmbeddedCopy);
    EXPECT_EQ(q.blows[i].record.force_N[0], p.blows[i].record.force_N[0]);
    EXPECT_EQ(q.blows[i].notes, p.blows[i].notes);
  }
  EXPECT_DOUBLE_EQ(*q.blows[0].impactTime_s, 5.1e-3);
  EXPECT_DOUBLE_EQ(*q.blows[0].precompression_N, 175e3);
  EXPECT_FALSE(q.blows[1].impactTime_s);
  ASSERT_EQ(q.blows[1].solutions.size(), 1U);
  EXPECT_EQ(q.blows[1].solutions[0].name, "by inspection");
  EXPECT_EQ(q.blows[1].solutions[0].soil.ultimate_N, p.blows[1].solutions[0].soil.ultimate_N);
  EXPECT_EQ(q.blows[1].solutions[0].soil.damping_Nspm, p.blows[1].solutions[0].soil.damping_Nspm);
  // Saving what was read gives the same bytes; paths are stored relative to the project folder.
  const fs::path g = m_dir / "q.dmproj";
  dm::ProjectFile::write(q, g.string());
  EXPECT_TRUE(slurp(f) == slurp(g));
  EXPECT_EQ(slurp(f).find("\"/"), std::string::npos) << "no absolute paths";
}

TEST_F(ProjectFileTest, EmbeddedCopyReplacesAMissingRecord) {
  const fs::path rec = m_dir / "blow.csv";
  fs::copy_file(dm::test::sourcePath("data/steel10_toe.csv"), rec);
  dm::Project p;
  dm::ProjectBlow b;
  b.recordPath = rec.string();
  b.record = dm::RecordReader().readFile(rec.string());
  p.blows.push_back(b);
  const fs::path f = m_dir / "moved.dmproj";
  dm::ProjectFile::write(p, f.string());
  fs::remove(rec);
  const dm::Project q = dm::ProjectFile::read(f.string());
  ASSERT_EQ(q.blows.size(), 1U);
  EXPECT_TRUE(q.blows[0].fromEmbeddedCopy);
  EXPECT_EQ(q.blows[0].record.time_s, b.record.time_s);
  EXPECT_EQ(q.blows[0].record.motion[1], b.record.motion[1]);
  // Without the embedded copy the missing record is an error naming it.
  dm::ProjectFile::write(p, f.string(), false);
  try {
    (void)dm::ProjectFile::read(f.string());
    FAIL() << "no error";
  } catch (const dm::RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("blow.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no embedded copy"), std::string::npos) << e.what();
  }
}

TEST_F(ProjectFileTest, BadProjectsGiveClearErrors) {
  const std::string head = R"({"format": "deltamatch-project", "version": 1, )";
  auto has = [](const dm::RecordError& e, const std::string& s) {
    return std::string(e.what()).find(s) != std::string::npos;
  };
  const dm::RecordError syntax = errorOf("{\n  \"format\": \"deltamatch-project\",\n  \"version\": 1,\n  oops\n}");
  EXPECT_EQ(syntax.line(), 4) << syntax.what();
  EXPECT_TRUE(has(syntax, "bad.dmproj"));
  EXPECT_TRUE(has(errorOf(R"({"format": "something else", "version": 1})"), "not a DeltaMatch project"));
  EXPECT_TRUE(has(errorOf("[1, 2]"), "not a DeltaMatch project"));
  EXPECT_TRUE(has(errorOf(R"({"format": "deltamatch-project", "version": )" +
                          std::to_string(dm::Project::kVersion + 1) + R"(, "blows": []})"),
                  "newer DeltaMatch"));
  EXPECT_TRUE(has(errorOf(head + R"("blows": [], "colour": 1})"), "unknown key \"colour\""));
  EXPECT_TRUE(has(errorOf(head + R"("units": "metric", "blows": []})"), "\"units\""));
  EXPECT_TRUE(has(errorOf(head + R"("blows": [{"record": "nowhere.csv"}]})"), "blows[0].record"));
  const std::string rec = dm::test::sourcePath("data/f60_mixed.csv");
  EXPECT_TRUE(has(errorOf(head + R"("blows": [{"record": ")" + rec +
                          R"(", "solutions": [{"S0_N": [1, -2], "quake_m": [0, 0], "damping_Nspm": [0, 0]}]}]})"),
                  "blows[0].solutions[0].S0_N[1]"));
  EXPECT_TRUE(has(errorOf(head + R"("blows": [{"record": ")" + rec + R"(", "markers": {"impact_time_s": "soon"}}]})"),
                  "impact_time_s"));
  std::string deep = head + "\"notes\": ";
  for (int i = 0; i < 40; ++i) deep += "[";
  for (int i = 0; i < 40; ++i) deep += "]";
  EXPECT_TRUE(has(errorOf(deep + ", \"blows\": []}"), "nested deeper"));
  // A referenced record that exists but is broken is its own error (file and line), not a fallback.
  const dm::RecordError broken = errorOf(head + R"("blows": [{"record": ")" +
                                         dm::test::sourcePath("tests/data/bad/record/ragged_row.csv") + "\"}]}");
  EXPECT_TRUE(has(broken, "ragged_row.csv")) << broken.what();
  EXPECT_GT(broken.line(), 0);
  try {
    (void)dm::ProjectFile::read((m_dir / "missing.dmproj").string());
    FAIL();
  } catch (const dm::RecordError& e) {
    EXPECT_TRUE(has(e, "missing.dmproj"));
  }
}

TEST_F(ProjectFileTest, FailedSaveLeavesNothingBehind) {
  const fs::path f = m_dir / "no_such_folder" / "p.dmproj";
  EXPECT_THROW(dm::ProjectFile::write(sample(), f.string()), std::exception);
  EXPECT_FALSE(fs::exists(f.parent_path()));
}

}  // namespace

namespace {

// Schema migration from version 1 (tests/data/projects/v1_steel10.dmproj, written by the first schema):
// it reads into the current Project (time shift 0), and saving writes the current version, which reads
// back identically.
class ProjectMigration : public dm::test::CliTestFixture {};

TEST_F(ProjectMigration, VersionOneReadsAndSavesAsTheCurrentVersion) {
  const dm::Project p = dm::ProjectFile::read(dm::test::sourcePath("tests/data/projects/v1_steel10.dmproj"));
  ASSERT_EQ(p.blows.size(), 1U);
  EXPECT_EQ(p.name, "steel10 (schema version 1)");
  EXPECT_DOUBLE_EQ(*p.blows[0].impactTime_s, 0.00502);
  EXPECT_DOUBLE_EQ(*p.blows[0].precompression_N, 60000.0);
  EXPECT_EQ(p.blows[0].timeShift_s, 0.0);
  EXPECT_FALSE(p.blows[0].fromEmbeddedCopy);
  ASSERT_EQ(p.blows[0].solutions.size(), 1U);
  EXPECT_DOUBLE_EQ(p.blows[0].solutions[0].soil.ultimate_N(9), 1.4e6);
  const fs::path out = m_dir / "migrated.dmproj";
  dm::ProjectFile::write(p, out.string());
  const std::string text = slurp(out);
  EXPECT_NE(text.find("\"version\": " + std::to_string(dm::Project::kVersion)), std::string::npos);
  EXPECT_NE(text.find("\"time_shift_s\""), std::string::npos);
  dm::Project q = dm::ProjectFile::read(out.string());
  q.blows[0].timeShift_s = 0.25e-3;  // the marker the new version adds survives a round trip
  dm::ProjectFile::write(q, out.string());
  EXPECT_DOUBLE_EQ(dm::ProjectFile::read(out.string()).blows[0].timeShift_s, 0.25e-3);
  EXPECT_DOUBLE_EQ(dm::ProjectFile::read(out.string()).blows[0].conditioning().timeShift_s, 0.25e-3);
}

}  // namespace
