// Data quality in the workstation (issue #15, 5): the Data quality dock on a faulty record (traffic lights,
// value and limit; selecting the failed check shades its part of the record in the traces), the status bar
// and the Results dock, the navigator's mark on faulty blows, and Match all skipping failing blows.

#include <QDockWidget>
#include <QLabel>
#include <QTableWidget>

#include "BlowController.h"
#include "GuiFixture.h"
#include "ProjectController.h"
#include "QualityController.h"
#include "project/ProjectFile.h"
#include "record/RecordReader.h"
#include "widgets/BlowListModel.h"
#include "widgets/BlowNavigator.h"
#include "widgets/DataQualityPanel.h"
#include "widgets/ResultsView.h"
#include "widgets/TraceView.h"

namespace {

using dm::test::waitFor;

class DataQualityGui : public dm::test::GuiFixture {
 protected:
  dm::QualityController* quality() const { return m_window->quality(); }
  bool open(const char* rel) {
    QString error;
    const bool ok = m_window->openFile(source(rel), &error);
    EXPECT_TRUE(ok) << error.toStdString();
    return ok;
  }
  //! A project with a clipped blow first and a clean blow second (both from data/faults).
  QString twoBlowProject() {
    dm::Project p;
    p.name = "quality";
    for (const char* rel : {"data/faults/clipping_steel18.csv", "data/faults/clean_steel18.csv"}) {
      dm::ProjectBlow b;
      b.recordPath = dm::test::sourcePath(rel);
      b.record = dm::RecordReader().readFile(b.recordPath);
      p.blows.push_back(b);
    }
    const QString path = dir("quality.dmproj");
    dm::ProjectFile::write(p, path.toStdString());
    return path;
  }
};

TEST_F(DataQualityGui, TheDockShowsTheChecksOfAFaultyRecordAndShadesThePartAtFault) {
  ASSERT_TRUE(open("data/faults/clipping_steel18.csv"));
  const dm::QualityReport& r = quality()->report();
  ASSERT_EQ(r.overall(), dm::QualityStatus::Fail);
  const dm::DataQualityPanel* panel = quality()->panel();
  ASSERT_EQ(panel->table()->rowCount(), static_cast<int>(r.checks().size()));
  int clippingRow = -1;
  for (int row = 0; row < panel->table()->rowCount(); ++row)
    if (panel->table()->item(row, dm::DataQualityPanel::Check)->text().startsWith(QStringLiteral("clipping")))
      clippingRow = row;
  ASSERT_GE(clippingRow, 0);
  EXPECT_EQ(panel->table()->item(clippingRow, dm::DataQualityPanel::Status)->text(), QStringLiteral("fail"));
  EXPECT_NE(panel->table()->item(clippingRow, dm::DataQualityPanel::Value)->text(), QStringLiteral("\u2014"));
  EXPECT_TRUE(quality()->statusLabel()->text().contains(QStringLiteral("Data quality: fail (")) &&
              quality()->statusLabel()->text().contains(QStringLiteral("clipping A1, A2")))
      << quality()->statusLabel()->text().toStdString();
  EXPECT_TRUE(m_window->solutions()->results()->text(dm::ResultsView::DataQuality).startsWith(QStringLiteral("fail")));

  // Selecting the clipping check shades the clipped run in the trace view and explains it.
  ASSERT_TRUE(m_window->raiseView(QStringLiteral("quality")));
  const dm::QualityCheck* clip = r.find("clipping");
  ASSERT_NE(clip, nullptr);
  ASSERT_TRUE(clip->faultStart_s && clip->faultEnd_s);
  // --show quality selects the first failed check; it is shaded when it names a time range.
  const dm::QualityCheck* worst = nullptr;
  for (const dm::QualityCheck& c : r.checks())
    if (!worst && c.status == dm::QualityStatus::Fail) worst = &c;
  ASSERT_NE(worst, nullptr);
  EXPECT_TRUE(
      quality()->panel()->messageText().contains(QString::fromStdString(worst->name) + QStringLiteral(": fail")));
  EXPECT_EQ(m_window->traceView()->faultSpan().has_value(), worst->faultStart_s.has_value());
  ASSERT_TRUE(quality()->panel()->selectCheck(QStringLiteral("clipping")));
  const auto clipSpan = m_window->traceView()->faultSpan();
  ASSERT_TRUE(clipSpan);
  EXPECT_DOUBLE_EQ(clipSpan->first, *clip->faultStart_s);
  EXPECT_DOUBLE_EQ(clipSpan->second, *clip->faultEnd_s);
  EXPECT_EQ(m_window->traceView()->faultCheck(), QStringLiteral("clipping"));
  EXPECT_TRUE(quality()->panel()->messageText().contains(QStringLiteral("clipping: fail")));
  // A check without a time range at fault removes the shading.
  ASSERT_TRUE(quality()->panel()->selectCheck(QStringLiteral("sampling")));
  EXPECT_FALSE(m_window->traceView()->faultSpan());
}

TEST_F(DataQualityGui, ACleanRecordPassesEverywhere) {
  ASSERT_TRUE(open("data/faults/clean_conc16.csv"));
  EXPECT_EQ(quality()->report().overall(), dm::QualityStatus::Pass);
  EXPECT_TRUE(quality()->statusLabel()->text().endsWith(QStringLiteral("Data quality: pass")))
      << quality()->statusLabel()->text().toStdString();
  EXPECT_FALSE(quality()->showWorst()) << "nothing to select";
  EXPECT_FALSE(m_window->traceView()->faultSpan());
}

TEST_F(DataQualityGui, TheNavigatorMarksFaultyBlowsAndMatchAllCanSkipThem) {
  QString error;
  ASSERT_TRUE(m_window->openFile(twoBlowProject(), &error)) << error.toStdString();
  const dm::BlowListModel* model = m_window->blows()->navigator()->model();
  ASSERT_EQ(model->rowCount(), 2);
  EXPECT_TRUE(model->data(model->index(0, dm::BlowListModel::Id), Qt::DecorationRole).isValid()) << "clipped blow";
  EXPECT_TRUE(model->data(model->index(0, dm::BlowListModel::Id), Qt::ToolTipRole)
                  .toString()
                  .contains(QStringLiteral("clipping A1, A2")));
  EXPECT_FALSE(model->data(model->index(1, dm::BlowListModel::Id), Qt::DecorationRole).isValid()) << "clean blow";

  dm::MatchRequest quick;
  quick.optimizer.maxIterations = 6;
  quick.optimizer.restarts = 0;
  quick.optimizer.computeRanges = false;
  m_window->blows()->setRequestTemplate(quick);
  EXPECT_FALSE(m_window->blows()->skipFailingBlows()) << "default: failing blows are matched and keep their mark";
  m_window->blows()->setSkipFailingBlows(true);
  bool finished = false;
  int matched = -1;
  QObject::connect(m_window->blows(), &dm::BlowController::batchFinished, [&](int n, bool) {
    finished = true;
    matched = n;
  });
  ASSERT_TRUE(m_window->blows()->matchAll());
  ASSERT_TRUE(waitFor([&] { return finished; }, 300000));
  EXPECT_EQ(matched, 1);
  EXPECT_EQ(m_window->blows()->skippedBlows(), std::vector<int>{0});
  const dm::Project& p = m_window->projects()->project();
  EXPECT_TRUE(p.blows[0].solutions.empty());
  EXPECT_EQ(p.blows[1].solutions.size(), 1U);
}

}  // namespace
