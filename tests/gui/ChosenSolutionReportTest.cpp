// Issue #20, items 3-5: the PDF report, the static view and the status line describe the solution chosen in
// the Solutions dock (an edit by inspection included), in the window's units; export is there whenever a
// solution with results is shown, not only right after an automatic run.

#include <QAction>
#include <QProcess>

#include "AnalysisController.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/ResistanceTableModel.h"
#include "widgets/SolutionsPanel.h"

namespace {

QString pdfText(const QString& path) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), path, QStringLiteral("-")});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
  return QString::fromUtf8(p.readAllStandardOutput());
}

class ChosenSolutionReport : public dm::test::GuiFixture {};

TEST_F(ChosenSolutionReport, TheReportIsForTheSolutionEditedByInspectionAndNamesIt) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  const double thesis_N = m_window->analysis()->shownReport()->solution.capacity();
  // An edit by inspection: +40 kN on element 5 makes "by inspection 1", now shown.
  dm::ResistanceTableModel* table = m_window->inspection()->editor()->tableModel();
  const QModelIndex cell = table->index(5, dm::ResistanceTableModel::UltimateColumn);
  ASSERT_TRUE(table->setData(cell, table->data(cell, Qt::EditRole).toDouble() + 40.0, Qt::EditRole));
  QCoreApplication::processEvents();
  const auto& report = m_window->analysis()->shownReport();
  ASSERT_NE(report, nullptr) << "an edited solution can be reported";
  EXPECT_EQ(report->solution.name, "by inspection 1");
  EXPECT_NEAR(report->solution.capacity(), thesis_N + 40e3, 1.0);
  EXPECT_FALSE(report->staticCurve.points.empty()) << "its own static curve";

  m_window->setUnitSystem(dm::units::System::US);
  const QString path = dir("inspection.pdf");
  QString error;
  ASSERT_TRUE(m_window->analysis()->exportReport(path, &error)) << error.toStdString();
  const QString text = pdfText(path);
  ASSERT_FALSE(text.isEmpty()) << "pdftotext could not read " << path.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("by inspection 1"))) << "the PDF names the solution";
  EXPECT_TRUE(text.contains(QStringLiteral("inspection"))) << "and its method";
  EXPECT_TRUE(text.contains(QStringLiteral("kip"))) << "in the window's units";
  const QString capacity = QString::number((thesis_N + 40e3) / dm::units::kip, 'f', 1);
  EXPECT_TRUE(text.contains(capacity)) << "R_o of the edited solution, " << capacity.toStdString() << " kip";

  // Choosing the thesis solution again reports that one.
  m_window->solutions()->panel()->setCurrentRow(0);
  QCoreApplication::processEvents();
  ASSERT_NE(m_window->analysis()->shownReport(), nullptr);
  EXPECT_EQ(m_window->analysis()->shownReport()->solution.name, "thesis routine");
  EXPECT_NEAR(m_window->analysis()->shownReport()->solution.capacity(), thesis_N, 1e-6);
}

TEST_F(ChosenSolutionReport, AReopenedProjectCanBeReportedWithoutMatchingAgain) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  const QString project = dir("toledo.dmproj");
  QString error;
  ASSERT_TRUE(m_window->projects()->saveProject(project, &error)) << error.toStdString();
  newWindow();
  ASSERT_TRUE(m_window->openFile(project, &error)) << error.toStdString();
  QCoreApplication::processEvents();
  ASSERT_NE(m_window->analysis()->shownReport(), nullptr) << "the stored solution is shown and reportable";
  const QString path = dir("reopened.pdf");
  ASSERT_TRUE(m_window->analysis()->exportReport(path, &error)) << error.toStdString();
  EXPECT_TRUE(pdfText(path).contains(QStringLiteral("thesis routine")));
}

}  // namespace
