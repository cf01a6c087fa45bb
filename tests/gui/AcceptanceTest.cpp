// Issue #4 acceptance, one test per item, on the whole main window offscreen with the bundled slow-rise
// record data/toledo_slow_rise.csv: marker times; moving the impact marker; editing element 9's S0 by
// -35 kN and undo; live snapshots of the thesis routine; cancel; save -> close -> reopen; a crash during
// autosave; units everywhere at once; and File -> Import adding blows (errors leave the project as it was).
//
// "Element 9" follows the ResistanceEditor test: 0-based index 9, i.e. the toe (thesis element 10). In the
// automatic solution of this record thesis element 9 carries less than 35 kN (about 16 kN), so only the
// toe can lose 35 kN; the test asserts that premise.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include <qwt_text.h>
#include <QAction>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QTabWidget>

#include "BlowController.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectController.h"
#include "delta/DeltaCurves.h"
#include "project/ProjectAutosave.h"
#include "project/ProjectFile.h"
#include "record/Conditioning.h"
#include "record/CsvImportSpecJson.h"
#include "record/RecordReader.h"
#include "widgets/BlowListModel.h"
#include "widgets/BlowNavigator.h"
#include "widgets/DeltaView.h"
#include "widgets/DoctorView.h"
#include "widgets/ImportBatch.h"
#include "widgets/InspectionSession.h"
#include "widgets/MatchView.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/ResistanceTableModel.h"
#include "widgets/ResultsView.h"
#include "widgets/RunMonitorView.h"
#include "widgets/SolutionListModel.h"
#include "widgets/SolutionsPanel.h"
#include "widgets/StaticView.h"
#include "widgets/TraceView.h"

namespace {

using dm::test::curveY;
using dm::test::slurp;
using dm::test::waitFor;

constexpr int kElement9 = 9;  // 0-based: the toe (see the file comment)
constexpr double kKip_N = 4448.2216152605;

dm::BlowSignals toledoBlow(const dm::ConditioningParams& params = {}) {
  return dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/toledo_slow_rise.csv")), params);
}

class Acceptance : public dm::test::GuiFixture {
 protected:
  dm::SolutionsPanel* panel() const { return m_window->solutions()->panel(); }
  dm::MatchView* matchView() const { return m_window->inspection()->matchView(); }
  dm::ResistanceEditor* editor() const { return m_window->inspection()->editor(); }
  QString resultText(dm::ResultsView::Row row) const { return m_window->solutions()->results()->text(row); }
};

TEST_F(Acceptance, LoadingARecordShowsTheExpectedMarkerTimes) {
  ASSERT_TRUE(openToledo());
  const dm::BlowSignals b = toledoBlow();
  const dm::TraceView* trace = m_window->traceView();
  EXPECT_EQ(trace->markerTime(dm::TraceView::kImpact).value(), 0.0);
  EXPECT_NEAR(trace->markerTime(dm::TraceView::kTMax).value(), b.tMaxVelocity_s, 1e-12);
  EXPECT_NEAR(trace->markerTime(dm::TraceView::kTMaxPlus2L).value(), b.tMaxVelocity_s + b.twoLoverC(), 1e-12);
  EXPECT_NEAR(trace->markerTime(dm::TraceView::kTMaxPlus4L).value(), b.tMaxVelocity_s + 2.0 * b.twoLoverC(), 1e-12);
  EXPECT_NEAR(m_window->deltaView()->markerTime(dm::DeltaView::kTMax).value(), b.tMaxVelocity_s, 1e-12);
  EXPECT_NEAR(m_window->deltaView()->markerTime(dm::DeltaView::kTMaxPlus2L).value(), b.tMaxVelocity_s + b.twoLoverC(),
              1e-12);
  EXPECT_EQ(m_window->blow().precompression_N, b.precompression_N);
  EXPECT_EQ(m_window->blow().impactTime_s, b.impactTime_s);
  EXPECT_GT(b.tMaxVelocity_s, 0.0);
  EXPECT_TRUE(m_window->analysis()->doctor()->hasBlow()) << "Analysis -> Diagnose works on the shown blow";
}

TEST_F(Acceptance, MovingTheImpactMarkerChangesSpAndTheMeasuredDelta) {
  ASSERT_TRUE(openToledo());
  const dm::BlowSignals before = m_window->blow();
  const std::vector<double> delta0 = curveY(m_window->deltaView(), QStringLiteral("Delta"));
  ASSERT_FALSE(delta0.empty());
  int edits = 0;
  QObject::connect(m_window.get(), &dm::MainWindow::blowEdited, [&] { ++edits; });
  // The drag ends in PlotView::markerReleased (display units, ms): the same path as the mouse.
  constexpr double kShift_ms = 0.4;  // later, onto the rise of the force
  Q_EMIT m_window->traceView()->markerReleased(dm::TraceView::kImpact, kShift_ms);
  EXPECT_EQ(edits, 1);
  dm::ConditioningParams moved;
  moved.impactTime_s = before.impactTime_s + kShift_ms * 1e-3;
  const dm::BlowSignals expected = toledoBlow(moved);
  EXPECT_EQ(m_window->blow().impactTime_s, expected.impactTime_s);
  EXPECT_EQ(m_window->blow().precompression_N, expected.precompression_N);
  EXPECT_GT(std::abs(expected.precompression_N - before.precompression_N), 200.0) << "S_p must change";
  const std::vector<double> delta1 = curveY(m_window->deltaView(), QStringLiteral("Delta"));
  const dm::MeasuredDelta md = dm::measuredDelta(expected);
  ASSERT_EQ(delta1.size(), static_cast<std::size_t>(md.delta.size()));
  double change = 0.0;
  for (std::size_t k = 0; k < delta1.size(); ++k) {
    EXPECT_NEAR(delta1[k], md.delta(static_cast<Eigen::Index>(k)) / 1e3, 1e-9) << k;
    if (k < delta0.size()) change = std::max(change, std::abs(delta1[k] - delta0[k]));
  }
  EXPECT_GT(change, 1.0) << "the Measured Delta curve (kN) must change";
  EXPECT_TRUE(m_window->projects()->modified());
  EXPECT_EQ(*m_window->projects()->project().blows[0].impactTime_s, moved.impactTime_s);
}

TEST_F(Acceptance, EditingElement9S0ChangesTheForceAndMatchQualityAndUndoRestoresBoth) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("auto")), 0);
  ASSERT_EQ(panel()->currentRow(), 0);
  const dm::ProjectSolution automatic = panel()->solutions()[0];
  ASSERT_GT(automatic.soil.ultimate_N(kElement9), 35e3);
  ASSERT_LT(automatic.soil.ultimate_N(8), 35e3) << "thesis element 9 cannot lose 35 kN";
  const std::vector<double> force0 = curveY(matchView()->forcePlot(), QStringLiteral("computed"));
  const std::vector<double> error0 = curveY(m_window->deltaView(), QStringLiteral("Error"));
  const double mq0 = matchView()->solutionSignals()->quality.quality;
  const QString mqText0 = resultText(dm::ResultsView::Quality);
  const double editorMq0 = editor()->quality().quality;
  ASSERT_FALSE(force0.empty());
  ASSERT_FALSE(error0.empty());

  // Typed into the table in kN, as the engineer does.
  dm::ResistanceTableModel* table = editor()->tableModel();
  const QModelIndex cell = table->index(kElement9, dm::ResistanceTableModel::UltimateColumn);
  ASSERT_TRUE(table->setData(cell, table->data(cell, Qt::EditRole).toDouble() - 35.0, Qt::EditRole));
  // The automatic solution is kept; the edit went to a "by inspection" copy, now shown.
  ASSERT_EQ(panel()->solutions().size(), 2U);
  EXPECT_EQ(panel()->solutions()[0].soil.ultimate_N, automatic.soil.ultimate_N);
  EXPECT_EQ(panel()->solutions()[1].name, "by inspection 1");
  EXPECT_EQ(panel()->currentRow(), 1);
  EXPECT_EQ(resultText(dm::ResultsView::SolutionName), QStringLiteral("by inspection 1"));
  EXPECT_NEAR(panel()->solutions()[1].soil.ultimate_N(kElement9), automatic.soil.ultimate_N(kElement9) - 35e3, 1e-6);
  EXPECT_NEAR(m_window->projects()->project().blows[0].solutions[1].capacity(), automatic.capacity() - 35e3, 1e-6);
  const std::vector<double> force1 = curveY(matchView()->forcePlot(), QStringLiteral("computed"));
  ASSERT_EQ(force1.size(), force0.size());
  double change = 0.0;
  for (std::size_t k = 0; k < force0.size(); ++k) change = std::max(change, std::abs(force1[k] - force0[k]));
  EXPECT_GT(change, 5.0) << "computed force (kN) in the match view";
  EXPECT_NE(curveY(m_window->deltaView(), QStringLiteral("Error")), error0) << "Error Delta follows the edit";
  EXPECT_NE(matchView()->solutionSignals()->quality.quality, mq0);
  EXPECT_NE(resultText(dm::ResultsView::Quality), mqText0) << "the results dock follows the edit";
  EXPECT_EQ(panel()->solutions()[1].quality.quality, editor()->quality().quality);

  // Edit -> Undo is the project's undo (issue #17): it takes the project back to before the edit, so
  // the "by inspection" copy the edit made goes too and the automatic solution is shown again. (Before
  // #17 the editor had its own history: undo only reset the copy's soil and the copy stayed.)
  QAction* undo = nullptr;
  for (QAction* menu : m_window->menuBar()->actions())
    if (menu->text() == QStringLiteral("&Edit"))
      for (QAction* a : menu->menu()->actions())
        if (a->objectName() == QStringLiteral("actionUndo")) undo = a;
  ASSERT_NE(undo, nullptr) << "Undo is in the Edit menu";
  ASSERT_TRUE(undo->isEnabled());
  undo->trigger();
  EXPECT_EQ(curveY(matchView()->forcePlot(), QStringLiteral("computed")), force0) << "bit for bit";
  EXPECT_EQ(curveY(m_window->deltaView(), QStringLiteral("Error")), error0);
  EXPECT_EQ(matchView()->solutionSignals()->quality.quality, mq0);
  EXPECT_EQ(editor()->quality().quality, editorMq0);
  ASSERT_EQ(panel()->solutions().size(), 1U) << "the copy made by the edit is undone with it";
  EXPECT_EQ(panel()->currentRow(), 0);
  EXPECT_EQ(panel()->solutions()[0].soil.ultimate_N, automatic.soil.ultimate_N);
  EXPECT_EQ(resultText(dm::ResultsView::Quality), mqText0);
}

TEST_F(Acceptance, ThesisRoutineDeliversLiveSnapshotsBeforeTheFinalSolution) {
  ASSERT_TRUE(openToledo());
  int snapshots = 0;
  int snapshotsAtResult = -1;
  QObject::connect(m_window->analysis()->runner(), &dm::MatchRunner::snapshotPosted,
                   [&](const dm::MatchSnapshotPtr& s) {
                     EXPECT_NE(s, nullptr);
                     EXPECT_NE(s->thesis(), nullptr);
                     ++snapshots;
                   });
  QObject::connect(m_window->solutions(), &dm::SolutionsController::matchAdded,
                   [&](int, int) { snapshotsAtResult = snapshots; });
  const int row = match(QStringLiteral("thesis"));
  ASSERT_EQ(row, 0);
  EXPECT_GE(snapshotsAtResult, 3);
  EXPECT_GE(m_window->analysis()->runMonitor()->snapshotsReceived(), 3) << "the run monitor got them live";
  EXPECT_GE(m_window->analysis()->runMonitor()->snapshotsShown(), 1);
  EXPECT_EQ(panel()->solutions()[0].name, "thesis routine");
  EXPECT_EQ(panel()->solutions()[0].method, "thesis");
}

TEST_F(Acceptance, CancelLeavesThePreviousSolutionUntouched) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  const std::vector<dm::ProjectSolution> before = panel()->solutions();
  const std::vector<double> force0 = curveY(matchView()->forcePlot(), QStringLiteral("computed"));
  const QString capacity0 = resultText(dm::ResultsView::Capacity);
  const auto shown0 = m_window->analysis()->shownReport();
  bool finished = false;
  QObject::connect(m_window->analysis()->runner(), &dm::MatchRunner::finished, [&] { finished = true; });
  int added = 0;
  QObject::connect(m_window->solutions(), &dm::SolutionsController::matchAdded, [&](int, int) { ++added; });
  ASSERT_TRUE(m_window->analysis()->startMatch(QStringLiteral("auto")));
  m_window->analysis()->runner()->cancel();  // Analysis -> Cancel match
  ASSERT_TRUE(waitFor([&] { return finished; }, 60000));
  QCoreApplication::processEvents();
  ASSERT_TRUE(m_window->analysis()->runner()->lastRunReport()->cancelled) << "the run ended before the cancel";
  EXPECT_EQ(added, 0);
  ASSERT_EQ(panel()->solutions().size(), before.size());
  EXPECT_EQ(panel()->solutions()[0].soil.ultimate_N, before[0].soil.ultimate_N);
  EXPECT_EQ(panel()->solutions()[0].quality.quality, before[0].quality.quality);
  EXPECT_EQ(m_window->projects()->project().blows[0].solutions.size(), before.size());
  EXPECT_EQ(curveY(matchView()->forcePlot(), QStringLiteral("computed")), force0);
  EXPECT_EQ(resultText(dm::ResultsView::Capacity), capacity0);
  EXPECT_EQ(m_window->analysis()->shownReport(), shown0);
}

TEST_F(Acceptance, SavingClosingAndReopeningGivesTheIdenticalProject) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("auto")), 0);
  ASSERT_TRUE(editor()->moveShear(kElement9, 8, 10e3));  // a "by inspection 1" solution
  m_window->setUnitSystem(dm::units::System::US);
  const QString path = dir("toledo.dmproj");
  QString error;
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  const std::string bytes = slurp(path.toStdString());
  const QString capacity = resultText(dm::ResultsView::Capacity);
  m_window.reset();  // close

  newWindow();
  ASSERT_TRUE(m_window->openFile(path, &error)) << error.toStdString();
  EXPECT_EQ(m_window->unitSystem(), dm::units::System::US);
  ASSERT_EQ(panel()->solutions().size(), 2U);
  EXPECT_EQ(panel()->solutions()[1].name, "by inspection 1");
  EXPECT_EQ(resultText(dm::ResultsView::Capacity), capacity);
  const QString again = dir("again.dmproj");
  ASSERT_TRUE(m_window->projects()->saveProject(again, &error)) << error.toStdString();
  EXPECT_TRUE(bytes == slurp(again.toStdString())) << "the reopened project differs from the saved one";
  EXPECT_FALSE(m_window->projects()->modified());
}

TEST_F(Acceptance, CrashDuringAutosaveLeavesTheLastGoodFileIntact) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  const QString path = dir("good.dmproj");
  QString error;
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  const std::string good = slurp(path.toStdString());
  panel()->model()->duplicate(0);  // unsaved work
  ASSERT_TRUE(m_window->projects()->autosave(&error)) << error.toStdString();
  const std::string recovery = m_window->projects()->recoveryPath().toStdString();
  const std::string lastAutosave = slurp(recovery);
  ASSERT_FALSE(lastAutosave.empty());
  // A child process autosaves the same window's project over and over and is killed mid-write.
  for (int round = 0; round < 6; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      QString e;
      for (;;) m_window->projects()->autosave(&e);  // until killed
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(7 + 9 * round));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_TRUE(good == slurp(path.toStdString())) << "round " << round << ": the saved project changed";
    EXPECT_TRUE(lastAutosave == slurp(recovery)) << "round " << round << ": the recovery file is not the complete one";
  }
  // The next start offers the recovery, and the project itself is the saved one.
  EXPECT_TRUE(dm::ProjectAutosave(path.toStdString()).recoveryAvailable());
  EXPECT_EQ(dm::ProjectAutosave(path.toStdString()).recover()->blows[0].solutions.size(), 2U);
  m_window.reset();
  newWindow();
  ASSERT_TRUE(m_window->openFile(path, &error)) << error.toStdString();
  EXPECT_EQ(panel()->solutions().size(), 1U);
}

TEST_F(Acceptance, SwitchingUnitsChangesAxisLabelsAndTableValuesConsistently) {
  ASSERT_TRUE(openToledo());
  ASSERT_EQ(match(QStringLiteral("auto")), 0);
  const auto title = [](const QwtPlot* p) { return p->axisTitle(QwtPlot::yLeft).text(); };
  const dm::ResistanceTableModel* table = editor()->tableModel();
  const QModelIndex cell = table->index(kElement9, dm::ResistanceTableModel::UltimateColumn);
  const auto header = [&] {
    return table->headerData(dm::ResistanceTableModel::UltimateColumn, Qt::Horizontal, Qt::DisplayRole).toString();
  };
  const std::vector<double> traceKN = curveY(m_window->traceView(), QStringLiteral("F"));
  const std::vector<double> matchKN = curveY(matchView()->forcePlot(), QStringLiteral("computed"));
  const double cellKN = table->data(cell, Qt::EditRole).toDouble();
  const double capacity = panel()->solutions()[0].capacity();
  EXPECT_TRUE(title(m_window->traceView()).contains(QStringLiteral("(kN)")))
      << title(m_window->traceView()).toStdString();
  EXPECT_TRUE(title(matchView()->forcePlot()).contains(QStringLiteral("(kN)")));
  EXPECT_TRUE(header().contains(QStringLiteral("kN")));
  EXPECT_EQ(resultText(dm::ResultsView::Capacity), QStringLiteral("%1 kN").arg(capacity / 1e3, 0, 'f', 0));

  m_window->setUnitSystem(dm::units::System::US);
  for (const QwtPlot* p :
       {static_cast<const QwtPlot*>(m_window->traceView()), static_cast<const QwtPlot*>(m_window->deltaView()),
        static_cast<const QwtPlot*>(matchView()->forcePlot()),
        static_cast<const QwtPlot*>(m_window->analysis()->runMonitor()->forcePlot())})
    EXPECT_TRUE(title(p).contains(QStringLiteral("(kip)"))) << title(p).toStdString();
  EXPECT_TRUE(m_window->analysis()->staticView()->axisTitle(QwtPlot::xBottom).text().contains(QStringLiteral("kip")));
  EXPECT_TRUE(header().contains(QStringLiteral("kip"))) << header().toStdString();
  EXPECT_EQ(editor()->unitSystem(), dm::units::System::US);
  const std::vector<double> traceKip = curveY(m_window->traceView(), QStringLiteral("F"));
  const std::vector<double> matchKip = curveY(matchView()->forcePlot(), QStringLiteral("computed"));
  ASSERT_EQ(traceKip.size(), traceKN.size());
  ASSERT_EQ(matchKip.size(), matchKN.size());
  for (std::size_t k = 0; k < traceKN.size(); k += 37)
    EXPECT_NEAR(traceKip[k], traceKN[k] * 1e3 / kKip_N, 1e-12 * std::max(1.0, std::abs(traceKip[k]))) << k;
  for (std::size_t k = 0; k < matchKN.size(); k += 11)
    EXPECT_NEAR(matchKip[k], matchKN[k] * 1e3 / kKip_N, 1e-12 * std::max(1.0, std::abs(matchKip[k]))) << k;
  EXPECT_NEAR(table->data(cell, Qt::EditRole).toDouble(), cellKN * 1e3 / kKip_N, 1e-9);
  EXPECT_EQ(resultText(dm::ResultsView::Capacity), QStringLiteral("%1 kip").arg(capacity / kKip_N, 0, 'f', 1));
  const dm::BlowListModel* blows = m_window->blows()->navigator()->model();
  EXPECT_NEAR(blows->data(blows->index(0, dm::BlowListModel::Capacity), Qt::UserRole).toDouble(), capacity / kKip_N,
              1e-9);

  m_window->setUnitSystem(dm::units::System::SI);
  EXPECT_EQ(curveY(m_window->traceView(), QStringLiteral("F")), traceKN) << "back to kN exactly";
  EXPECT_NEAR(table->data(cell, Qt::EditRole).toDouble(), cellKN, 1e-9);
}

TEST_F(Acceptance, ImportAddsBlowsToTheProjectAndErrorsLeaveItUntouched) {
  ASSERT_TRUE(openToledo());
  const dm::CsvImportSpec spec = dm::readImportSpec(dm::test::sourcePath("tests/data/import/time_2f_2a.json"));
  QString error;
  const auto blows =
      dm::importAll({source("tests/data/import/blow_a.csv"), source("tests/data/import/blow_b.csv")}, spec, &error);
  ASSERT_EQ(blows.size(), 2U) << error.toStdString();
  ASSERT_TRUE(m_window->projects()->importBlows(blows, &error)) << error.toStdString();
  ASSERT_EQ(m_window->projects()->project().blows.size(), 3U);
  EXPECT_EQ(m_window->blows()->navigator()->model()->rowCount(), 3);
  EXPECT_EQ(m_window->projects()->currentBlow(), 1) << "the first imported blow is shown";
  EXPECT_TRUE(m_window->projects()->modified());

  // A record that cannot be conditioned: nothing is added.
  const dm::Project before = m_window->projects()->project();
  std::vector<dm::ImportedBlow> bad = blows;
  bad[1].record.force_N.clear();  // no force channel
  EXPECT_FALSE(m_window->projects()->importBlows(bad, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("blow_b"))) << error.toStdString();
  EXPECT_EQ(m_window->projects()->project().blows.size(), before.blows.size());
  EXPECT_EQ(m_window->projects()->currentBlow(), 1);
  EXPECT_FALSE(m_window->projects()->importBlows({}, &error));
  EXPECT_EQ(m_window->projects()->project().blows.size(), 3U);
}

}  // namespace
