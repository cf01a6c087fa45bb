// Issue #20 acceptance: one engineer's session on one main window, in order, as the user works: open a
// record, edit it by inspection (the title gets its "*"), try to quit and cancel, save, switch to US units
// (every view, the status line and the PDF report in kip), load the field load test and open another pile
// (the test does not follow it), diagnose and adopt the doctor's result, and report a solution made by
// inspection.
//
// The resistance editor edits a solution, so the record is matched first (the thesis routine, the fastest
// run the other tests use); the match already leaves unsaved work, so step 2 checks that the title has no
// "*" as opened and has one after the edit, which is the edit's own undo step.

#include <cmath>

#include <qwt_text.h>
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include "AnalysisController.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "diagnose/Diagnosis.h"
#include "project/ProjectFile.h"
#include "widgets/DeltaView.h"
#include "widgets/DoctorView.h"
#include "widgets/MatchView.h"
#include "widgets/ResistanceBarChart.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/ResistanceTableModel.h"
#include "widgets/ResultsView.h"
#include "widgets/RunMonitorView.h"
#include "widgets/SolutionsPanel.h"
#include "widgets/StaticView.h"
#include "widgets/TraceView.h"

namespace {

constexpr double kKip_N = 4448.2216152605;

QString pdfText(const QString& path) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), path, QStringLiteral("-")});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
  return QString::fromUtf8(p.readAllStandardOutput());
}

QString axes(const QwtPlot* p) {
  return p->axisTitle(QwtPlot::xBottom).text() + QStringLiteral(" | ") + p->axisTitle(QwtPlot::yLeft).text();
}

//! No SI unit left in \p text: kN, kN·s/m, a length in (m) or (mm).
bool hasSiUnit(const QString& text) {
  return text.contains(QStringLiteral("kN")) || text.contains(QStringLiteral("(m)")) ||
         text.contains(QStringLiteral("(mm)")) || text.contains(QStringLiteral(" mm"));
}

class WalkThrough : public dm::test::GuiFixture {
 protected:
  QAction* menuAction(const QString& menu, const QString& objectName, const QString& text = {}) const {
    for (QAction* m : m_window->menuBar()->actions())
      if (m->text() == menu && m->menu())
        for (QAction* a : m->menu()->findChildren<QAction*>())
          if ((!objectName.isEmpty() && a->objectName() == objectName) || (!text.isEmpty() && a->text() == text))
            return a;
    return nullptr;
  }
  dm::SolutionsPanel* panel() const { return m_window->solutions()->panel(); }
  dm::ResistanceEditor* editor() const { return m_window->inspection()->editor(); }
  QString status() const { return m_window->statusBar()->currentMessage(); }
  QString resultText(dm::ResultsView::Row row) const { return m_window->solutions()->results()->text(row); }
  //! Types \p delta (display units) onto element \p e's S0 in the editor's table, as the engineer does.
  bool typeS0(int e, double delta) {
    dm::ResistanceTableModel* table = editor()->tableModel();
    const QModelIndex cell = table->index(e, dm::ResistanceTableModel::UltimateColumn);
    const bool ok = table->setData(cell, table->data(cell, Qt::EditRole).toDouble() + delta, Qt::EditRole);
    QCoreApplication::processEvents();
    return ok;
  }
};

TEST_F(WalkThrough, AnEngineersSessionFromOpenToReport) {
  // 1. Open a record.
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/f60_mixed.csv"), &error)) << error.toStdString();
  m_window->show();
  QApplication::setActiveWindow(m_window.get());
  const QString opened = m_window->windowTitle();
  EXPECT_TRUE(opened.contains(QString::fromStdString(m_window->record().name))) << opened.toStdString();
  EXPECT_FALSE(opened.endsWith(QLatin1Char('*'))) << "nothing edited yet: " << opened.toStdString();
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  ASSERT_EQ(panel()->currentRow(), 0);
  const dm::ProjectSolution thesis = panel()->solutions()[0];

  // 2. Edit by inspection: +50 kN on element 3's S0, typed into the editor's table.
  ASSERT_TRUE(editor()->isEnabled());
  const int steps = m_window->document()->undoStack()->index();
  ASSERT_TRUE(typeS0(3, 50.0));
  EXPECT_EQ(m_window->document()->undoStack()->index(), steps + 1) << "the edit is one undo step";
  ASSERT_EQ(panel()->solutions().size(), 2U);
  EXPECT_EQ(panel()->currentRow(), 1);
  const dm::ProjectSolution inspected = panel()->solutions()[1];
  EXPECT_EQ(inspected.name, "by inspection 1");
  EXPECT_EQ(inspected.method, "inspection");
  EXPECT_NEAR(inspected.soil.ultimate_N(3), thesis.soil.ultimate_N(3) + 50e3, 1e-6);
  EXPECT_NEAR(inspected.capacity(), thesis.capacity() + 50e3, 1e-6);
  const QString edited = m_window->windowTitle();
  EXPECT_TRUE(edited.endsWith(QLatin1Char('*'))) << edited.toStdString();
  EXPECT_TRUE(m_window->projects()->modified());

  // 3. Try to quit (File -> Quit closes the window): the prompt offers Save/Discard/Cancel; Cancel keeps it.
  QAction* quit = menuAction(QStringLiteral("&File"), QStringLiteral("actionQuit"), QStringLiteral("&Quit"));
  ASSERT_NE(quit, nullptr) << "Quit is in the File menu";
  QString asked;
  QMessageBox::StandardButtons offered;
  {
    auto* timer = new QTimer(m_window.get());
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, &asked, &offered] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      asked = box->text();
      offered = box->standardButtons();
      timer->stop();
      timer->deleteLater();
      box->button(QMessageBox::Cancel)->click();
    });
    timer->start();
  }
  quit->trigger();
  QCoreApplication::processEvents();
  EXPECT_TRUE(asked.contains(QStringLiteral("Save the changes"))) << asked.toStdString();
  EXPECT_TRUE(offered.testFlag(QMessageBox::Save));
  EXPECT_TRUE(offered.testFlag(QMessageBox::Discard));
  EXPECT_TRUE(offered.testFlag(QMessageBox::Cancel));
  EXPECT_TRUE(m_window->isVisible()) << "Cancel keeps the window open";
  EXPECT_TRUE(m_window->windowTitle().endsWith(QLatin1Char('*')));
  ASSERT_EQ(m_window->projects()->project().blows[0].solutions.size(), 2U) << "with the edit";
  EXPECT_EQ(m_window->projects()->project().blows[0].solutions[1].soil.ultimate_N, inspected.soil.ultimate_N);

  // 4. Save the project: the "*" goes.
  const QString project = dir("f60.dmproj");
  ASSERT_TRUE(m_window->projects()->saveProject(project, &error)) << error.toStdString();
  QCoreApplication::processEvents();
  EXPECT_FALSE(m_window->windowTitle().endsWith(QLatin1Char('*'))) << m_window->windowTitle().toStdString();
  EXPECT_TRUE(m_window->windowTitle().contains(QStringLiteral("f60"))) << m_window->windowTitle().toStdString();
  EXPECT_FALSE(m_window->projects()->modified());
  EXPECT_EQ(dm::ProjectFile::read(project.toStdString()).blows[0].solutions.size(), 2U) << "the edit is saved";

  // 5. View -> Units -> US with the solution's result line in the status bar (shown again by choosing it).
  panel()->setCurrentRow(0);
  panel()->setCurrentRow(1);
  QCoreApplication::processEvents();
  ASSERT_TRUE(status().startsWith(QStringLiteral("by inspection 1 (inspection): R_o ="))) << status().toStdString();
  EXPECT_TRUE(status().contains(QStringLiteral(" kN"))) << status().toStdString();
  QAction* us = menuAction(QStringLiteral("&View"), QString(), QStringLiteral("&US customary (kip, ft, in)"));
  ASSERT_NE(us, nullptr) << "View -> Units -> US customary";
  us->trigger();
  QCoreApplication::processEvents();
  ASSERT_EQ(m_window->unitSystem(), dm::units::System::US);
  EXPECT_TRUE(m_window->windowTitle().endsWith(QLatin1Char('*'))) << "the units are the project's";
  dm::MatchView* matchView = m_window->inspection()->matchView();
  const struct {
    const char* name;
    const QwtPlot* plot;
    const char* unit;
  } views[] = {
      {"trace", m_window->traceView(), "(kip)"},
      {"Delta", m_window->deltaView(), "(kip)"},
      {"match force", matchView->forcePlot(), "(kip)"},
      {"match profile", matchView->profilePlot(), "(ft)"},
      {"match displacement", matchView->displacementPlot(), "(in)"},
      {"static", m_window->analysis()->staticView(), "(kip)"},
      {"run monitor", m_window->analysis()->runMonitor()->forcePlot(), "(kip)"},
      {"editor bar chart", editor()->barChart(), "(kip)"},
  };
  for (const auto& v : views) {
    const QString a = axes(v.plot);
    EXPECT_TRUE(a.contains(QString::fromLatin1(v.unit))) << v.name << ": " << a.toStdString();
    EXPECT_FALSE(hasSiUnit(a)) << v.name << ": " << a.toStdString();
  }
  EXPECT_TRUE(axes(m_window->analysis()->staticView()).contains(QStringLiteral("(in)")))
      << axes(m_window->analysis()->staticView()).toStdString();
  EXPECT_TRUE(axes(editor()->barChart()).contains(QStringLiteral("(ft)"))) << axes(editor()->barChart()).toStdString();
  const dm::ResistanceTableModel* table = editor()->tableModel();
  QString headers;
  for (int c = 0; c < dm::ResistanceTableModel::ColumnCount; ++c)
    headers += table->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString() + QStringLiteral(" | ");
  EXPECT_TRUE(headers.contains(QStringLiteral("kip"))) << headers.toStdString();
  EXPECT_TRUE(headers.contains(QStringLiteral("ft"))) << headers.toStdString();
  EXPECT_TRUE(headers.contains(QStringLiteral("in"))) << headers.toStdString();
  EXPECT_FALSE(hasSiUnit(headers)) << headers.toStdString();
  EXPECT_EQ(resultText(dm::ResultsView::Capacity),
            QStringLiteral("%1 kip").arg(inspected.capacity() / kKip_N, 0, 'f', 1));
  EXPECT_TRUE(resultText(dm::ResultsView::Toe).endsWith(QStringLiteral(" kip")))
      << resultText(dm::ResultsView::Toe).toStdString();
  // The result line on screen when the units change follows them.
  EXPECT_TRUE(status().startsWith(QStringLiteral("by inspection 1 (inspection): R_o ="))) << status().toStdString();
  EXPECT_TRUE(status().contains(QStringLiteral(" kip"))) << status().toStdString();
  EXPECT_FALSE(status().contains(QStringLiteral("kN"))) << status().toStdString();
  const QString summary = [&] {
    for (QLabel* l : m_window->statusBar()->findChildren<QLabel*>())
      if (l->text().startsWith(QStringLiteral("Blow "))) return l->text();
    return QString();
  }();
  EXPECT_TRUE(summary.contains(QStringLiteral(" ft")) && summary.contains(QStringLiteral(" kip")))
      << summary.toStdString();
  const QString usReport = dir("f60_us.pdf");
  ASSERT_TRUE(m_window->analysis()->exportReport(usReport, &error)) << error.toStdString();
  const QString usText = pdfText(usReport);
  ASSERT_FALSE(usText.isEmpty()) << "pdftotext could not read " << usReport.toStdString();
  EXPECT_TRUE(usText.contains(QStringLiteral("kip"))) << "the report in the window's units";
  EXPECT_FALSE(usText.contains(QStringLiteral("kN"))) << "no kN left in the US report";
  EXPECT_TRUE(usText.contains(QString::number(inspected.capacity() / kKip_N, 'f', 1)))
      << "R_o of the solution shown, in kip";

  // 6. The field load test of the F-60 pile, then another pile: the test does not stay attached.
  ASSERT_TRUE(m_window->analysis()->loadLoadTest(source("data/loadtests/f60_field.csv"), &error))
      << error.toStdString();
  QCoreApplication::processEvents();
  ASSERT_TRUE(m_window->document()->loadTest().has_value());
  EXPECT_TRUE(status().contains(QStringLiteral("R_d ="))) << "correlated: " << status().toStdString();
  EXPECT_TRUE(status().contains(QStringLiteral("kip"))) << status().toStdString();
  answer(QMessageBox::Discard, &asked);  // the units and the load test are not to be kept
  m_window->openRecord(source("data/hpile30_friction.csv"));
  QCoreApplication::processEvents();
  EXPECT_FALSE(asked.isEmpty()) << "opening another record asked about the unsaved edits";
  ASSERT_TRUE(m_window->recordPath().endsWith(QStringLiteral("hpile30_friction.csv")))
      << m_window->recordPath().toStdString();
  EXPECT_TRUE(m_window->windowTitle().contains(QString::fromStdString(m_window->record().name)))
      << m_window->windowTitle().toStdString();
  EXPECT_FALSE(m_window->windowTitle().endsWith(QLatin1Char('*'))) << "as opened";
  EXPECT_FALSE(m_window->document()->loadTest().has_value());
  EXPECT_TRUE(m_window->analysis()->loadTestPath().isEmpty());
  EXPECT_FALSE(m_window->document()->project().loadTestPath.has_value());
  EXPECT_EQ(m_window->unitSystem(), dm::units::System::US) << "the units carry over to the next record";
  EXPECT_TRUE(m_window->projects()->project().blows[0].solutions.empty());
  EXPECT_FALSE(status().contains(QStringLiteral("R_d"))) << status().toStdString();

  // 7. Diagnose (Analysis -> Diagnose) and adopt the doctor's result as a solution.
  dm::DoctorView* doctor = m_window->analysis()->doctor();
  ASSERT_TRUE(doctor->hasBlow());
  bool shown = false;
  QObject::connect(doctor, &dm::DoctorView::diagnosisShown, [&] { shown = true; });
  ASSERT_TRUE(doctor->startDiagnosis());
  ASSERT_TRUE(dm::test::waitFor([&] { return shown; }, 300000)) << "the diagnosis did not finish";
  const auto d = doctor->diagnosis();
  ASSERT_NE(d, nullptr);
  ASSERT_TRUE(doctor->adoptButton()->isEnabled());
  doctor->adoptButton()->click();
  QCoreApplication::processEvents();
  {
    const auto& solutions = m_window->projects()->project().blows[0].solutions;
    ASSERT_EQ(solutions.size(), 1U);
    EXPECT_EQ(solutions[0].method, "doctor");
    // As AdoptDiagnosisTest: the adopted solution carries the doctor's final MQ exactly (the Solutions dock
    // and the status line show it).
    EXPECT_EQ(solutions[0].quality.quality, d->finalQuality());
    EXPECT_EQ(solutions[0].soil.ultimate_N, d->final.soil.ultimate_N);
    EXPECT_TRUE(status().contains(QString::number(d->finalQuality(), 'f', 4))) << status().toStdString();
  }
  EXPECT_EQ(panel()->currentRow(), 0) << "the adopted solution is shown";
  // The editor re-analyses the adopted soil and effects on matching's mesh (forwardParamsOf: 96
  // characteristics cells over L/c), the doctor on its own 48 cells (DiagnoseParams::characteristicsCells), so
  // its MQ is close to the doctor's, not equal (here about 4 % apart); the exact check is the stored one above.
  EXPECT_NEAR(editor()->quality().quality, d->finalQuality(), 0.1 * d->finalQuality())
      << "the editor shows the adopted solution with the doctor's effects";
  EXPECT_EQ(m_window->document()->effects(0, m_window->projects()->project().blows[0].solutions[0].name).describe(),
            d->chosen.describe());

  // 8. A solution by inspection made from it is the chosen one; the report names it and its method.
  ASSERT_TRUE(editor()->isEnabled());
  ASSERT_TRUE(typeS0(2, 10.0));  // +10 kip
  ASSERT_EQ(panel()->solutions().size(), 2U);
  ASSERT_EQ(panel()->currentRow(), 1);
  const dm::ProjectSolution chosen = panel()->solutions()[1];
  EXPECT_EQ(chosen.name, "by inspection 1");
  EXPECT_EQ(chosen.method, "inspection");
  EXPECT_NEAR(chosen.soil.ultimate_N(2), d->final.soil.ultimate_N(2) + 10.0 * kKip_N, 1e-6);
  ASSERT_NE(m_window->analysis()->shownReport(), nullptr);
  EXPECT_EQ(m_window->analysis()->shownReport()->solution.name, "by inspection 1");
  EXPECT_TRUE(status().startsWith(QStringLiteral("by inspection 1 (inspection)"))) << status().toStdString();
  EXPECT_FALSE(status().contains(QStringLiteral("R_d"))) << "no load test on this pile: " << status().toStdString();
  const QString report = dir("hpile30.pdf");
  ASSERT_TRUE(m_window->analysis()->exportReport(report, &error)) << error.toStdString();
  const QString text = pdfText(report);
  ASSERT_FALSE(text.isEmpty()) << "pdftotext could not read " << report.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("by inspection 1"))) << "the PDF names the solution";
  EXPECT_TRUE(text.contains(QStringLiteral("inspection"))) << "and its method";
  EXPECT_TRUE(text.contains(QStringLiteral("hpile30"))) << "of this pile";
  EXPECT_FALSE(text.contains(QStringLiteral("R_d"))) << "no load test attached";
  EXPECT_TRUE(text.contains(QString::number(chosen.capacity() / kKip_N, 'f', 1)))
      << "R_o of the chosen solution, " << chosen.capacity() / kKip_N << " kip";
}

}  // namespace
