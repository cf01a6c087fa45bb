// Issue #20, item 14: nothing shown belongs to another record, project or conditioning.

#include <cmath>

#include <QCheckBox>
#include <QLabel>
#include <QUndoStack>

#include "AnalysisController.h"
#include "BlowController.h"
#include "GuiFixture.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "TraceController.h"
#include "match/SolutionSignals.h"
#include "widgets/BlowNavigator.h"
#include "widgets/MarkerPanel.h"
#include "widgets/RunMonitorView.h"

namespace {

class StaleState : public dm::test::GuiFixture {};

TEST_F(StaleState, SolutionsGetTheQualityOfTheNewSignalsWhenAChannelLeavesTheAverage) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/f60_mixed.csv"), &error)) << error.toStdString();
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  const dm::ProjectSolution before = m_window->projects()->project().blows[0].solutions[0];
  m_window->traces()->panel()->averageBox("F2")->setChecked(false);
  QCoreApplication::processEvents();
  const dm::ProjectSolution after = m_window->projects()->project().blows[0].solutions[0];
  EXPECT_EQ(after.soil.ultimate_N, before.soil.ultimate_N) << "the soil is the solution's";
  // The MQ it gives on the new signals, computed independently here.
  const dm::SolutionSignals expected = dm::simulateSolution(m_window->blow(), after, dm::forwardParamsOf(after));
  EXPECT_EQ(after.quality.quality, expected.quality.quality);
  EXPECT_NE(after.quality.quality, before.quality.quality) << "F1 alone is matched differently";
  m_window->document()->undoStack()->undo();
  EXPECT_EQ(m_window->projects()->project().blows[0].solutions[0].quality.quality, before.quality.quality)
      << "undo gives back the quality of the average";
}

TEST_F(StaleState, OpeningARecordClearsTheBatchLineAndTheRunMonitor) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/f60_mixed.csv"), &error)) << error.toStdString();
  ASSERT_EQ(match(QStringLiteral("thesis")), 0);
  EXPECT_GT(m_window->analysis()->runMonitor()->snapshotsReceived(), 0);
  auto* batch = m_window->blows()->navigator()->findChild<QLabel*>(QStringLiteral("batchStatus"));
  ASSERT_NE(batch, nullptr);
  // As a finished Match all leaves it.
  m_window->blows()->navigator()->setBatchProgress(false, 1, 1, 1.0);
  ASSERT_FALSE(batch->text().isEmpty());

  ASSERT_TRUE(m_window->openFile(source("data/toledo_slow_rise.csv"), &error)) << error.toStdString();
  EXPECT_TRUE(batch->text().isEmpty()) << batch->text().toStdString();
  EXPECT_EQ(m_window->analysis()->runMonitor()->snapshotsReceived(), 0) << "the previous record's run is gone";
}

}  // namespace
