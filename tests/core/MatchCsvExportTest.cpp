// The CSV exports of a match (issue #20): the match data (t, F measured and computed, Z v and WU measured and
// computed) and the resistance table (per soil element), with units in the header row, in SI and US
// customary units; the values are the final analysis's own (SolutionSignals), read back through CsvTable.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "match/SolutionSignals.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "report/CsvWriter.h"
#include "report/MatchDataCsv.h"
#include "report/ResistanceTableCsv.h"
#include "stats/CsvTable.h"
#include "units/Units.h"

namespace {

using dm::units::System;

struct Matched {
  dm::Solution solution;
  dm::SolutionSignals signals;
};

//! The thesis routine on the bundled F-60 blow and the final analysis of its solution (once per process).
const Matched& f60Thesis() {
  static const Matched m = [] {
    const dm::BlowSignals blow = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed.csv")));
    dm::MatchRequest req;
    req.method = dm::MatchMethod::Thesis;
    const dm::MatchReport rep = dm::matchBlow(blow, req);
    dm::ForwardModelParams fp = dm::forwardParamsOf(rep.solution);
    fp.elements = req.elements;
    return Matched{rep.solution, dm::simulateSolution(blow, rep.solution, fp)};
  }();
  return m;
}

dm::CsvTable readBack(const std::string& text) {
  std::istringstream in(text);
  return dm::CsvTable::read(in, "export");
}

double cell(const dm::CsvTable& t, int row, int column) {
  const std::optional<double> v = t.number(row, column);
  EXPECT_TRUE(v.has_value()) << "row " << row << " column " << column;
  return v.value_or(std::numeric_limits<double>::quiet_NaN());
}

//! The CSV's 10 significant digits.
::testing::AssertionResult same(double csv, double value) { return dm::test::relClose(csv, value, 1e-9, 1e-12); }

TEST(CsvWriter, QuotesFieldsWithCommasQuotesAndLineBreaksAndWritesExactNumbers) {
  EXPECT_EQ(dm::CsvWriter::quote("plain"), "plain");
  EXPECT_EQ(dm::CsvWriter::quote("a,b"), "\"a,b\"");
  EXPECT_EQ(dm::CsvWriter::quote("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(dm::CsvWriter::quote("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(dm::CsvWriter::number(0.1 + 0.2), "0.3") << "10 significant digits, not the exact round trip";
  EXPECT_EQ(dm::CsvWriter::number(1234.5), "1234.5");
  EXPECT_EQ(dm::CsvWriter::number(-3e-5), "-3e-05");
  EXPECT_TRUE(dm::test::relClose(std::stod(dm::CsvWriter::number(M_PI)), M_PI, 1e-9));
  EXPECT_EQ(dm::CsvWriter::number(std::nullopt), "");
  EXPECT_EQ(dm::CsvWriter::number(std::numeric_limits<double>::quiet_NaN()), "");
  std::ostringstream out;
  dm::CsvWriter(out).row({"a,b", "c"});
  const dm::CsvTable t = readBack("x,y\n" + out.str());
  ASSERT_EQ(t.rowCount(), 1);
  EXPECT_EQ(t.cell(0, 0), "a,b");
  EXPECT_EQ(t.cell(0, 1), "c");
}

TEST(MatchDataCsv, ColumnsUnitsAndValuesAreTheSolutionsSignalsInSIAndUS) {
  const dm::SolutionSignals& s = f60Thesis().signals;
  ASSERT_GT(s.t.size(), 100);
  ASSERT_EQ(s.computedZv_N.size(), s.t.size());
  // The model is driven by the measured motion: its top Z v follows the measured one, but is its own array.
  const double peak = s.measuredZv_N.cwiseAbs().maxCoeff();
  EXPECT_LT((s.computedZv_N - s.measuredZv_N).cwiseAbs().maxCoeff(), 0.05 * peak);
  const Eigen::VectorXd wuM = s.measuredWaveUp_N(), wuC = s.computedWaveUp_N();
  for (const System system : {System::SI, System::US}) {
    const bool us = system == System::US;
    const double force = us ? dm::units::kip : dm::units::kN;
    std::ostringstream out;
    dm::MatchDataCsv::write(out, s, system);
    const dm::CsvTable t = readBack(out.str());
    const std::vector<std::string> expected =
        us ? std::vector<std::string>{"t (ms)",
                                      "F measured (kip)",
                                      "F computed (kip)",
                                      "Zv measured (kip)",
                                      "Zv computed (kip)",
                                      "WU measured (kip)",
                                      "WU computed (kip)"}
           : std::vector<std::string>{"t (ms)",           "F measured (kN)",  "F computed (kN)", "Zv measured (kN)",
                                      "Zv computed (kN)", "WU measured (kN)", "WU computed (kN)"};
    EXPECT_EQ(t.columns(), expected);
    ASSERT_EQ(t.rowCount(), s.t.size());
    for (const int k : {0, static_cast<int>(s.t.size() / 2), static_cast<int>(s.t.size() - 1)}) {
      EXPECT_TRUE(same(cell(t, k, 0), s.t(k) / dm::units::ms));
      EXPECT_TRUE(same(cell(t, k, 1), s.measuredForce_N(k) / force));
      EXPECT_TRUE(same(cell(t, k, 2), s.computedForce_N(k) / force));
      EXPECT_TRUE(same(cell(t, k, 3), s.measuredZv_N(k) / force));
      EXPECT_TRUE(same(cell(t, k, 4), s.computedZv_N(k) / force));
      EXPECT_TRUE(same(cell(t, k, 5), wuM(k) / force));
      EXPECT_TRUE(same(cell(t, k, 6), wuC(k) / force));
    }
  }
}

TEST(ResistanceTableCsv, ColumnsUnitsAndValuesAreTheSolutionsSoilInSIAndUS) {
  const Matched& m = f60Thesis();
  const dm::SoilParameters& soil = m.solution.soil;
  ASSERT_EQ(soil.size(), 10);
  ASSERT_GT(soil.totalUltimate(), 0.0);
  for (const System system : {System::SI, System::US}) {
    const bool us = system == System::US;
    const double force = us ? dm::units::kip : dm::units::kN;
    const double depth = us ? dm::units::ft : 1.0;
    const double quake = us ? dm::units::inch : 1e-3;
    const double damping = us ? dm::units::kipPerFtPerS : dm::units::kN;
    const double smithJ = us ? 1.0 / dm::units::ft : 1.0;
    std::ostringstream out;
    dm::ResistanceTableCsv::write(out, m.solution, m.signals, system);
    const dm::CsvTable t = readBack(out.str());
    const std::vector<std::string> expected =
        us ? std::vector<std::string>{"element",     "depth (ft)",           "S0 (kip)",
                                      "quake (in)",  "damping d (kip s/ft)", "Smith J (s/ft)",
                                      "max S (kip)", "max D (kip)"}
           : std::vector<std::string>{"element",       "depth (m)",  "S0 (kN)",   "quake (mm)", "damping d (kN s/m)",
                                      "Smith J (s/m)", "max S (kN)", "max D (kN)"};
    EXPECT_EQ(t.columns(), expected);
    ASSERT_EQ(t.rowCount(), soil.size());
    int withJ = 0;
    for (int e = 0; e < soil.size(); ++e) {
      EXPECT_EQ(t.cell(e, 0), std::to_string(e + 1));
      EXPECT_TRUE(same(cell(t, e, 1), m.signals.elementDepth_m(e) / depth));
      EXPECT_TRUE(same(cell(t, e, 2), soil.ultimate_N(e) / force));
      EXPECT_TRUE(same(cell(t, e, 3), soil.quake_m(e) / quake));
      EXPECT_TRUE(same(cell(t, e, 4), soil.damping_Nspm(e) / damping));
      if (soil.ultimate_N(e) > 0.0) {
        EXPECT_TRUE(same(cell(t, e, 5), soil.damping_Nspm(e) / soil.ultimate_N(e) / smithJ));
        ++withJ;
      } else {
        EXPECT_EQ(t.cell(e, 5), "") << "J = d/S0 is undefined without S0";
      }
      EXPECT_TRUE(same(cell(t, e, 6), m.signals.maxStatic_N(e) / force));
      EXPECT_TRUE(same(cell(t, e, 7), m.signals.maxDamping_N(e) / force));
    }
    EXPECT_GT(withJ, 0);
    EXPECT_NEAR(cell(t, soil.size() - 1, 1) * depth, m.signals.elementDepth_m(soil.size() - 1), 1e-6)
        << "the toe element ends at the pile's length";
  }
}

TEST(MatchCsvExport, FilesAreWrittenAtomicallyAndABadPathLeavesNothing) {
  const Matched& m = f60Thesis();
  const std::filesystem::path dir = dm::test::tempRoot() / "match_csv_export";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "match.csv";
  {
    std::ofstream old(path);
    old << "old contents\n";
  }
  dm::MatchDataCsv::writeFile(path.string(), m.signals, System::SI);
  const dm::CsvTable t = dm::CsvTable::readFile(path.string());
  EXPECT_EQ(t.rowCount(), m.signals.t.size()) << "the old file is replaced by the whole table";
  const std::filesystem::path bad = dir / "no such folder" / "r.csv";
  EXPECT_THROW(dm::ResistanceTableCsv::writeFile(bad.string(), m.solution, m.signals, System::US), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(bad.parent_path()));
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "match.csv") << "no temporary file is left";
  std::filesystem::remove_all(dir);
}

TEST(MatchCsvExport, SignalsOfAnotherSolutionAreRejected) {
  const Matched& m = f60Thesis();
  dm::Solution other = m.solution;
  other.soil = dm::SoilParameters::zeros(7);
  std::ostringstream out;
  EXPECT_THROW(dm::ResistanceTableCsv::write(out, other, m.signals, System::SI), std::invalid_argument);
  dm::SolutionSignals shortZv = m.signals;
  shortZv.computedZv_N.resize(3);
  EXPECT_THROW(dm::MatchDataCsv::write(out, shortZv, System::SI), std::invalid_argument);
}

}  // namespace
