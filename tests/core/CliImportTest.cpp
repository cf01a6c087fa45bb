// Saved import mappings and deltamatch-cli import: the mapping JSON round-trips and refuses bad keys;
// `import` converts a generic CSV into a record that reads back with the mapped channels, exits 2 on
// every malformed generic CSV of tests/data/bad/csvimport (nothing written) and 0 on the *_ok files; a
// mapping with only the pile lets `import` detect layout, roles and units from the file's header.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "CliTestFixture.h"
#include "TestHelpers.h"
#include "record/CsvImportSpecJson.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "units/Units.h"

namespace {

namespace fs = std::filesystem;
class CliImport : public dm::test::CliTestFixture {};

const std::string kSpec = "tests/data/import/time_2f_2a.json";

TEST(ImportSpecJson, ReadsUsPileQuantitiesAndRoundTrips) {
  const dm::CsvImportSpec s = dm::readImportSpec(dm::test::sourcePath(kSpec));
  ASSERT_EQ(s.columns.size(), 5U);
  EXPECT_EQ(s.columns[0].role, dm::ColumnRole::Time);
  EXPECT_EQ(s.columns[3].unit, "g");
  EXPECT_NEAR(s.pile.length(), 59.06 * dm::units::ft, 1e-9);
  EXPECT_NEAR(s.pile.waveSpeedAtTop(), 17000.0 * dm::units::ft, 1e-6);
  const dm::CsvImportSpec t = dm::importSpecFromJson(dm::importSpecToJson(s), "round trip");
  EXPECT_EQ(dm::importSpecToJson(t), dm::importSpecToJson(s));
  EXPECT_EQ(t.name, "generic import");
}

TEST(ImportSpecJson, BadMappingsNameTheKey) {
  auto error = [](const std::string& text) {
    try {
      (void)dm::importSpecFromJson(nlohmann::json::parse(text), "m.json");
    } catch (const dm::RecordError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string pile = R"("pile": {"length_m": 10, "area_m2": 0.01, "modulus_Pa": 2e11, "density_kgpm3": 7850})";
  EXPECT_NE(error(R"({"columns": [], "colour": 1, )" + pile + "}").find("unknown key \"colour\""), std::string::npos);
  EXPECT_NE(error(R"({"columns": [{"column": 0, "role": "strain"}], )" + pile + "}").find("columns[0]: role"),
            std::string::npos);
  EXPECT_NE(error(R"({"columns": [{"column": 0, "role": "time", "unit": "ms"}], "pile": {"length_m": 10}})")
                .find("missing area_m2"),
            std::string::npos);
  EXPECT_NE(error(R"({"columns": [{"column": 0, "role": "time", "unit": "ms"}], )" + pile + "}").find("m.json"),
            std::string::npos);  // no force and no motion: the spec's own validation, with the file name
}

TEST_F(CliImport, ConvertsAGenericFileIntoARecord) {
  const fs::path out = m_dir / "imported.csv";
  const auto r = cli("import \"" + dm::test::sourcePath("tests/data/bad/csvimport/crlf_ok.csv") + "\" --spec \"" +
                     dm::test::sourcePath(kSpec) + "\" --out \"" + out.string() + "\" --units us");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const dm::Record rec = dm::RecordReader().readFile(out.string());
  EXPECT_EQ(rec.force_N.size(), 2U);
  EXPECT_EQ(rec.motion.size(), 2U);
  EXPECT_EQ(rec.sampleCount(), 40);
  EXPECT_EQ(rec.sourceUnits, dm::units::System::US);
  EXPECT_NEAR(rec.force_N[1](1), 10.5e3, 1e-6);             // 10.5 kN in the second force column
  EXPECT_NEAR(rec.motion[0](1), 0.3 * dm::units::g, 1e-9);  // 0.3 g
  EXPECT_NEAR(rec.time_s(2), 0.1e-3, 1e-12);
}

TEST_F(CliImport, AMappingWithOnlyThePileDetectsTheColumns) {
  const fs::path mapping = m_dir / "pile_only.json";
  std::ofstream(mapping) << R"({"pile": {"length_ft": 59.06, "area_in2": 9.765, "modulus_ksi": 30000,
                                "wave_speed_ftps": 17000}, "name": "detected", "blow": "1"})";
  const std::string file = dm::test::sourcePath("tests/data/import/semicolon_kN_g.csv");
  const fs::path out = m_dir / "detected.csv";
  const auto r = cli("import \"" + file + "\" --spec \"" + mapping.string() + "\" --out \"" + out.string() + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("detected semicolon delimiter, decimal comma, 5 columns; header on line 3"), std::string::npos)
      << r.out;
  const dm::Record rec = dm::RecordReader().readFile(out.string());
  ASSERT_EQ(rec.force_N.size(), 2U);
  ASSERT_EQ(rec.motion.size(), 2U);
  EXPECT_EQ(rec.sampleCount(), 40);
  EXPECT_NEAR(rec.force_N[0](5), 125.1476e3, 1e-6);            // "125,1476" kN on line 9
  EXPECT_NEAR(rec.motion[1](5), 1.2765 * dm::units::g, 1e-9);  // A2 "1,2765" g
  EXPECT_NEAR(rec.time_s(5), 0.25e-3, 1e-12);
  EXPECT_EQ(rec.name, "detected");

  // A file whose header names no column gives a clear error, and --help says what is detected.
  const fs::path noHeader = m_dir / "no_header.csv";
  std::ofstream(noHeader) << "0;1;2\n1;2;3\n2;3;4\n";
  const auto bad = cli("import \"" + noHeader.string() + "\" --spec \"" + mapping.string() + "\" --out \"" +
                       (m_dir / "x.csv").string() + "\"");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("no_header.csv: no column roles detected"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(m_dir / "x.csv"));
  const auto help = cli("import --help");
  EXPECT_NE(help.out.find("Without \"columns\""), std::string::npos) << help.out;
}

TEST_F(CliImport, MalformedGenericFilesExitTwoAndWriteNothing) {
  int bad = 0;
  for (const auto& e : fs::directory_iterator(dm::test::sourcePath("tests/data/bad/csvimport"))) {
    const std::string name = e.path().filename().string();
    if (name == "README.md") continue;
    const fs::path out = m_dir / ("out_" + name);
    const auto r = cli("import \"" + e.path().string() + "\" --spec \"" + dm::test::sourcePath(kSpec) + "\" --out \"" +
                       out.string() + "\"");
    if (name.find("_ok.") != std::string::npos) {
      EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
      continue;
    }
    ++bad;
    EXPECT_EQ(r.exitCode, 2) << name;
    EXPECT_NE(r.err.find(name), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << name;
  }
  EXPECT_GE(bad, 9);
}

}  // namespace
