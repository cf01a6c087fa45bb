// Issue #20: File > Export match data (CSV) and resistance table (CSV). The export functions (no dialog)
// write the shown solution's final analysis, the same arrays the Match tab draws, in the window's units;
// before a match and to a bad path they fail with a reason and write nothing.

#include <cmath>

#include <QAction>
#include <QFileInfo>

#include "AnalysisController.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "stats/CsvTable.h"
#include "units/Units.h"
#include "widgets/MatchView.h"

namespace {

class MatchCsvExportGui : public dm::test::GuiFixture {};

double number(const dm::CsvTable& t, int row, int column) { return t.number(row, column).value_or(std::nan("")); }

TEST_F(MatchCsvExportGui, ExportsWriteTheShownMatchInTheWindowsUnits) {
  auto* matchCsv = m_window->findChild<QAction*>(QStringLiteral("actionExportMatchCsv"));
  auto* tableCsv = m_window->findChild<QAction*>(QStringLiteral("actionExportResistanceCsv"));
  ASSERT_NE(matchCsv, nullptr);
  ASSERT_NE(tableCsv, nullptr);
  ASSERT_TRUE(openToledo());
  EXPECT_FALSE(matchCsv->isEnabled()) << "nothing to export before a match";
  QString error;
  const QString early = dir("early.csv");
  EXPECT_FALSE(m_window->analysis()->exportMatchDataCsv(early, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("match"))) << error.toStdString();
  EXPECT_FALSE(QFileInfo::exists(early));

  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  EXPECT_TRUE(matchCsv->isEnabled());
  EXPECT_TRUE(tableCsv->isEnabled());
  const dm::SolutionSignals* shown = m_window->inspection()->matchView()->solutionSignals();
  ASSERT_NE(shown, nullptr);

  const QString path = dir("match.csv");
  ASSERT_TRUE(m_window->analysis()->exportMatchDataCsv(path, &error)) << error.toStdString();
  const dm::CsvTable m = dm::CsvTable::readFile(path.toStdString());
  EXPECT_EQ(m.columns().at(1), "F measured (kN)");
  EXPECT_EQ(m.columns().at(4), "Zv computed (kN)");
  ASSERT_EQ(m.rowCount(), shown->t.size()) << "the samples the Match tab draws";
  for (const int k : {0, m.rowCount() / 3, m.rowCount() - 1}) {
    EXPECT_TRUE(dm::test::relClose(number(m, k, 0), shown->t(k) * 1e3, 1e-9, 1e-9)) << k;
    EXPECT_TRUE(dm::test::relClose(number(m, k, 2), shown->computedForce_N(k) / 1e3, 1e-9, 1e-6)) << k;
    EXPECT_TRUE(dm::test::relClose(number(m, k, 4), shown->computedZv_N(k) / 1e3, 1e-9, 1e-6)) << k;
    EXPECT_TRUE(dm::test::relClose(number(m, k, 6), shown->computedWaveUp_N()(k) / 1e3, 1e-9, 1e-6)) << k;
  }

  m_window->setUnitSystem(dm::units::System::US);
  const QString table = dir("resistance.csv");
  ASSERT_TRUE(m_window->analysis()->exportResistanceTableCsv(table, &error)) << error.toStdString();
  const dm::CsvTable t = dm::CsvTable::readFile(table.toStdString());
  EXPECT_EQ(t.columns().at(2), "S0 (kip)");
  EXPECT_EQ(t.columns().at(1), "depth (ft)");
  const dm::SoilParameters& soil = m_window->analysis()->shownReport()->solution.soil;
  ASSERT_EQ(t.rowCount(), soil.size());
  for (int e = 0; e < soil.size(); ++e)
    EXPECT_TRUE(dm::test::relClose(number(t, e, 2), soil.ultimate_N(e) / dm::units::kip, 1e-9, 1e-9)) << e;

  const QString bad = dir("missing folder/resistance.csv");
  error.clear();
  EXPECT_FALSE(m_window->analysis()->exportResistanceTableCsv(bad, &error));
  EXPECT_TRUE(error.contains(bad)) << error.toStdString();
  EXPECT_FALSE(QFileInfo::exists(bad));
}

}  // namespace
