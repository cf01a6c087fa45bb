// Autodetection of a generic CSV/ASCII file's layout and mapping (core/record/CsvAutodetection.h): header
// spellings to roles, channels and units, names that must stay ignored, the delimiter and decimal separator,
// metadata lines above the header, channel numbering, and binary files refused by name. The detected spec
// imports the committed semicolon file to the same SI channels as the hand-made mapping of blow_a.csv.

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "TestHelpers.h"
#include "record/CsvAutodetection.h"
#include "record/CsvImport.h"
#include "record/CsvImportSpecJson.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "record/TextFileCheck.h"
#include "units/Units.h"

namespace {

using dm::ColumnRole;

struct Spelling {
  const char* header;
  ColumnRole role;
  int channel;
  const char* unit;
};

class HeaderSpelling : public ::testing::TestWithParam<Spelling> {};

TEST_P(HeaderSpelling, GivesRoleChannelAndUnit) {
  const Spelling& s = GetParam();
  const dm::ColumnGuess g = dm::guessColumn(s.header);
  EXPECT_EQ(g.role, s.role) << s.header << ": " << g.why;
  EXPECT_EQ(g.channel, s.channel) << s.header;
  EXPECT_EQ(g.unit, s.unit) << s.header;
  EXPECT_TRUE(g.why.empty()) << s.header << ": " << g.why;
}

INSTANTIATE_TEST_SUITE_P(
    Recognized, HeaderSpelling,
    ::testing::Values(
        Spelling{"t [ms]", ColumnRole::Time, 0, "ms"}, Spelling{"time (s)", ColumnRole::Time, 0, "s"},
        Spelling{"Time", ColumnRole::Time, 0, ""}, Spelling{"t_ms", ColumnRole::Time, 0, "ms"},
        Spelling{"# time_s", ColumnRole::Time, 0, "s"}, Spelling{"T(msec)", ColumnRole::Time, 0, "ms"},
        Spelling{"F1 [kN]", ColumnRole::Force, 1, "kN"}, Spelling{"Force2 (kip)", ColumnRole::Force, 2, "kip"},
        Spelling{"force1_kN", ColumnRole::Force, 1, "kN"}, Spelling{"F3 [N]", ColumnRole::Force, 3, "N"},
        Spelling{"Force 4 [lbs]", ColumnRole::Force, 4, "lbf"}, Spelling{"FRC2 {KN}", ColumnRole::Force, 2, "kN"},
        Spelling{"F", ColumnRole::Force, 0, ""}, Spelling{"A1 [g]", ColumnRole::Acceleration, 1, "g"},
        Spelling{"acc1 m/s2", ColumnRole::Acceleration, 1, "mps2"},
        Spelling{"Accel_2 [m/s^2]", ColumnRole::Acceleration, 2, "mps2"},
        Spelling{"acceleration3 (ft/s\xC2\xB2)", ColumnRole::Acceleration, 3, "ftps2"},
        Spelling{"accel1_mps2", ColumnRole::Acceleration, 1, "mps2"},
        Spelling{"A.2 [G]", ColumnRole::Acceleration, 2, "g"}, Spelling{"V1 [ft/s]", ColumnRole::Velocity, 1, "ftps"},
        Spelling{"v2 [m/s]", ColumnRole::Velocity, 2, "mps"},
        Spelling{"Velocity-1 (fps)", ColumnRole::Velocity, 1, "ftps"},
        Spelling{"vel4 m/s", ColumnRole::Velocity, 4, "mps"}));

struct Ignored {
  const char* header;
  const char* why;
};

class IgnoredHeader : public ::testing::TestWithParam<Ignored> {};

TEST_P(IgnoredHeader, StaysIgnoreWithAReason) {
  const dm::ColumnGuess g = dm::guessColumn(GetParam().header);
  EXPECT_EQ(g.role, ColumnRole::Ignore) << GetParam().header;
  EXPECT_NE(g.why.find(GetParam().why), std::string::npos) << GetParam().header << ": " << g.why;
}

INSTANTIATE_TEST_SUITE_P(
    UnknownOrAmbiguous, IgnoredHeader,
    ::testing::Values(Ignored{"strain1 [ue]", "unknown column name"}, Ignored{"index", "unknown column name"},
                      Ignored{"", "unknown column name"}, Ignored{"FA1", "unknown column name"},
                      Ignored{"F/A ratio", "unknown column name"}, Ignored{"Fz [kN]", "unknown column name"},
                      Ignored{"V [V]", "unit 'V' not recognized"},  // volts, not a velocity
                      Ignored{"A1 [mA]", "unit 'mA' not recognized"}, Ignored{"F1 [g]", "not a force unit"},
                      Ignored{"v1 [kN]", "not a velocity unit"}, Ignored{"Force [MN]", "unit 'MN' not recognized"},
                      Ignored{"F5 [kN]", "channel 5 is not 1 to 4"}, Ignored{"A0 [g]", "channel 0 is not 1 to 4"},
                      Ignored{"t2 [ms]", "numbered time"}, Ignored{"time [us]", "unit 'us' not recognized"}));

dm::CsvAutodetection detect(const std::string& text) {
  std::istringstream in(text);
  return dm::autodetectCsv(in, "gen.txt");
}

//! The detected columns as "role:column:unit" for compact comparisons.
std::vector<std::string> columns(const dm::CsvImportSpec& spec) {
  static const char* names[] = {"ignore", "time", "force", "acceleration", "velocity"};
  std::vector<std::string> out;
  for (const dm::ColumnMapping& c : spec.columns)
    out.push_back(std::string(names[static_cast<int>(c.role)]) + ":" + std::to_string(c.column) + ":" + c.unit);
  return out;
}

bool hasNote(const dm::CsvAutodetection& a, const std::string& text) {
  for (const std::string& n : a.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

TEST(CsvAutodetection, SemicolonFileWithMetadataAndDecimalCommaImportsWithoutManualSteps) {
  const dm::CsvAutodetection a = dm::autodetectCsv(dm::test::sourcePath("tests/data/import/semicolon_kN_g.csv"));
  EXPECT_EQ(a.spec.delimiter, ';');
  EXPECT_EQ(a.spec.decimalSeparator, ',');
  EXPECT_TRUE(a.spec.hasHeaderRow);
  EXPECT_EQ(a.spec.skipLines, 2);  // "# logger: …" and "Date; …"
  EXPECT_EQ(a.header.at(1), "F1 [kN]");
  EXPECT_EQ(columns(a.spec), (std::vector<std::string>{"time:0:ms", "force:1:kN", "force:2:kN", "acceleration:3:g",
                                                       "acceleration:4:g"}));
  EXPECT_TRUE(hasNote(a, "header on line 3")) << a.notes.front();

  // With a pile the detected spec imports the same channels as the committed mapping of blow_a.csv (the same
  // values written with a decimal point and commas).
  dm::CsvImportSpec spec = a.spec;
  const dm::CsvImportSpec committed = dm::readImportSpec(dm::test::sourcePath("tests/data/import/time_2f_2a.json"));
  spec.pile = committed.pile;
  const dm::Record r = dm::importCsv(dm::test::sourcePath("tests/data/import/semicolon_kN_g.csv"), spec);
  const dm::Record ref = dm::importCsv(dm::test::sourcePath("tests/data/import/blow_a.csv"), committed);
  ASSERT_EQ(r.sampleCount(), 40);
  EXPECT_EQ(r.time_s, ref.time_s);
  ASSERT_EQ(r.force_N.size(), 2U);
  ASSERT_EQ(r.motion.size(), 2U);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(r.force_N[k], ref.force_N[k]);
    EXPECT_EQ(r.motion[k], ref.motion[k]);
  }
  EXPECT_DOUBLE_EQ(r.force_N[0](5), 125.1476 * 1000.0);  // line 9: 125,1476 kN
  EXPECT_DOUBLE_EQ(r.motion[0](5), 1.2515 * 9.80665);    // 1,2515 g
  EXPECT_DOUBLE_EQ(r.time_s(5), 0.25e-3);                // 0,2500 ms
}

TEST(CsvAutodetection, DetectsEachDelimiter) {
  const auto a = detect("time_ms,F1_kN,A1_g\n0,1,2\n0.05,1.5,2.5\n0.1,2,3\n");
  EXPECT_EQ(a.spec.delimiter, ',');
  EXPECT_EQ(a.spec.decimalSeparator, '.');
  EXPECT_EQ(a.spec.skipLines, 0);
  EXPECT_EQ(columns(a.spec), (std::vector<std::string>{"time:0:ms", "force:1:kN", "acceleration:2:g"}));

  const auto tab = detect("t [ms]\tF1 [kN]\tV1 [ft/s]\n0\t1\t2\n0.05\t1.5\t2.5\n0.1\t2\t3\n");
  EXPECT_EQ(tab.spec.delimiter, '\t');  // blanks would split the names too
  EXPECT_EQ(columns(tab.spec), (std::vector<std::string>{"time:0:ms", "force:1:kN", "velocity:2:ftps"}));

  const auto blanks = detect("t(s)   F1(kN)  F2(kN)   A1(g)\n 0.00000  1.0  1.1  0.1\n 0.00005  2.0  2.1  0.2\n");
  EXPECT_EQ(blanks.spec.delimiter, ' ');
  EXPECT_EQ(columns(blanks.spec),
            (std::vector<std::string>{"time:0:s", "force:1:kN", "force:2:kN", "acceleration:3:g"}));

  const auto blanksComma = detect("t[ms] F1[kN] A1[g]\n0,00 1,5 0,2\n0,05 2,5 0,3\n0,10 3,5 0,4\n");
  EXPECT_EQ(blanksComma.spec.delimiter, ' ');
  EXPECT_EQ(blanksComma.spec.decimalSeparator, ',');

  const auto semicolonPoint = detect("t [ms];F1 [kN];A1 [g];\n0.0;1;2;\n0.05;1.5;2.5;\n");  // trailing ';'
  EXPECT_EQ(semicolonPoint.spec.delimiter, ';');
  EXPECT_EQ(semicolonPoint.spec.decimalSeparator, '.');
  EXPECT_EQ(semicolonPoint.header.size(), 3U);
}

TEST(CsvAutodetection, SkipsMetadataAndFindsNoHeaderWhenThereIsNone) {
  const auto a = detect(
      "Project: test pile\nSampling rate: 20000 Hz\n\nt [ms], F1 [kN], A1 [g]\n\n0, 1, 2\n0.05, 1.5, 2.5\n"
      "0.1, 2, 3\n");
  EXPECT_TRUE(a.spec.hasHeaderRow);
  EXPECT_EQ(a.spec.skipLines, 3);  // two metadata lines and a blank one; a blank line follows the header
  EXPECT_EQ(a.spec.delimiter, ',');
  EXPECT_EQ(a.spec.columns.size(), 3U);

  const auto none = detect("Logger X\n0;1;2\n0,5;1,5;2,5\n1;2;3\n");
  EXPECT_FALSE(none.spec.hasHeaderRow);
  EXPECT_EQ(none.spec.skipLines, 1);
  EXPECT_EQ(none.spec.decimalSeparator, ',');
  EXPECT_TRUE(none.spec.columns.empty());
  EXPECT_TRUE(hasNote(none, "give the roles by hand"));
}

TEST(CsvAutodetection, NumbersChannelsAndLeavesOutWhatCannotBeMapped) {
  // Unnumbered channels take the free numbers; a repeated number keeps its first column.
  const auto a = detect("F [kN],F2 [kN],F [kN],F2 [kN],A [g],x\n1,2,3,4,5,6\n1,2,3,4,5,6\n");
  EXPECT_EQ(columns(a.spec), (std::vector<std::string>{"force:0:kN", "force:1:kN", "force:2:kN", "acceleration:4:g"}));
  EXPECT_TRUE(hasNote(a, "column 4 'F2 [kN]' ignored: channel 2 is already column 2"));
  EXPECT_TRUE(hasNote(a, "column 6 'x' ignored: unknown column name"));
  EXPECT_TRUE(hasNote(a, "no time column"));

  // Acceleration and velocity: the accelerations are used.
  const auto both = detect("t [ms],F1 [kN],A1 [g],V1 [m/s]\n0,1,2,3\n0.05,1,2,3\n");
  EXPECT_EQ(columns(both.spec), (std::vector<std::string>{"time:0:ms", "force:1:kN", "acceleration:2:g"}));
  EXPECT_TRUE(hasNote(both, "'V1 [m/s]' ignored: accelerations are used"));

  // Five unnumbered forces: the fifth is left out.
  const auto five = detect("F,F,F,F,F,A\n1,2,3,4,5,6\n1,2,3,4,5,6\n");
  EXPECT_EQ(five.spec.columns.size(), 5U);
  EXPECT_TRUE(hasNote(five, "column 5 'F' ignored: already 4 force channels"));
}

TEST(CsvAutodetection, UnitsMissingFromTheHeaderAreAssumedAndSaid) {
  const auto seconds = detect("time,force,acc\n0,1,2\n0.00005,1,2\n0.0001,1,2\n");
  EXPECT_EQ(columns(seconds.spec), (std::vector<std::string>{"time:0:s", "force:1:kN", "acceleration:2:g"}));
  EXPECT_TRUE(hasNote(seconds, "column 1 'time': no unit in the header, s assumed from its step"));
  EXPECT_TRUE(hasNote(seconds, "column 2 'force': no unit in the header, kN assumed"));
  const auto millis = detect("time,force,vel\n0,1,2\n0.05,1,2\n0.1,1,2\n");
  EXPECT_EQ(columns(millis.spec), (std::vector<std::string>{"time:0:ms", "force:1:kN", "velocity:2:mps"}));
}

TEST(CsvAutodetection, FilesWithoutNumbersOrNotTextAreRefusedByName) {
  try {
    (void)detect("just some words\nand more words\n");
    FAIL() << "no error";
  } catch (const dm::RecordError& e) {
    EXPECT_EQ(e.file(), "gen.txt");
    EXPECT_NE(e.reason().find("delimiter could not be detected"), std::string::npos) << e.what();
  }
  const std::string png = dm::test::sourcePath("tests/data/golden/record.png");
  for (const auto& read : std::initializer_list<std::function<void()>>{[&] { dm::checkTextFile(png); },
                                                                       [&] { (void)dm::autodetectCsv(png); },
                                                                       [&] { (void)dm::previewCsv(png, ',', 20); }}) {
    try {
      read();
      ADD_FAILURE() << "no error for a PNG";
    } catch (const dm::RecordError& e) {
      EXPECT_EQ(e.file(), png);
      EXPECT_EQ(std::string(e.what()).rfind(png + ": not a text file (byte 0x1A at offset 6)", 0), 0U) << e.what();
    }
  }
  EXPECT_NO_THROW(dm::checkTextFile(dm::test::sourcePath("tests/data/import/semicolon_kN_g.csv")));
}

TEST(CsvAutodetection, MappedColumnsForThePreviewAreSi) {
  const std::string path = dm::test::sourcePath("tests/data/import/semicolon_kN_g.csv");
  dm::CsvImportSpec spec = dm::autodetectCsv(path).spec;  // no pile: the preview does not need one
  spec.columns[1].scale = 2.0;
  spec.columns.push_back({0, ColumnRole::Ignore, "", 1.0});
  const std::vector<Eigen::VectorXd> c = dm::readMappedColumns(path, spec, 10);
  ASSERT_EQ(c.size(), spec.columns.size());
  ASSERT_EQ(c[0].size(), 10);
  EXPECT_DOUBLE_EQ(c[0](5), 0.25e-3);
  EXPECT_DOUBLE_EQ(c[1](5), 2.0 * 125.1476e3);  // scale, then kN -> N
  EXPECT_DOUBLE_EQ(c[3](6), 2.4721 * dm::units::g);
  EXPECT_EQ(c.back().size(), 0);
}

TEST(RecordReaderHint, AnOrdinaryCsvOpenedAsARecordPointsToTheImport) {
  std::istringstream in("time_ms,F1_kN,A1_g\n0,1,2\n");
  try {
    (void)dm::RecordReader().read(in, "plain.csv");
    FAIL() << "no error";
  } catch (const dm::RecordError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.reason().find("missing header line '# deltamatch-record 1'"), std::string::npos);
    EXPECT_NE(e.reason().find("File \u2192 Import CSV/ASCII"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("plain.csv:1: ", 0), 0U) << e.what();
  }
}

}  // namespace
