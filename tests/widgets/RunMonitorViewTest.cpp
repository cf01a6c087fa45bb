// RunMonitorView: snapshots arriving faster than they can be drawn are coalesced (the latest one wins), the
// thesis routine's snapshots are shown as computed force = measured - Error Delta, a real thesis run through
// MatchRunner delivers its snapshots before finished(), and cancel keeps the previous complete report.

#include <memory>

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPushButton>
#include <QTimer>

#include "AnalysisViewData.h"
#include "units/Units.h"
#include "widgets/MatchRunner.h"
#include "widgets/RunMonitorView.h"

namespace {

using dm::RunMonitorView;

//! A thesis snapshot on the forward model's samples with a known Error Delta (a ramp).
dm::MatchSnapshotPtr fakeSnapshot(const dm::ForwardModel& model, int sequence, int distribution, int cycle) {
  dm::ThesisSnapshot t;
  t.distribution = distribution;
  t.cycle = cycle;
  t.soil = dm::SoilParameters::zeros(model.elements());
  t.t = model.time();
  t.errorDelta = Eigen::VectorXd::LinSpaced(t.t.size(), 0.0, 1e3 * sequence);
  t.quality.e1 = 1e3 * sequence;
  t.quality.e2 = -2e3;
  t.quality.e3 = 3e3;
  t.quality.cr1 = 5e3;
  t.quality.cr2 = 10e3;
  t.quality.cr3 = 20e3;
  auto s = std::make_shared<dm::MatchSnapshot>();
  s->sequence = sequence;
  s->data = t;
  return s;
}

void processEventsFor(int ms) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

TEST(RunMonitorView, CoalescesABurstAndShowsTheLatestSnapshot) {
  const auto& blow = dm::test::toledoBlow();
  const dm::ForwardModel model(blow, dm::test::tenElements());
  RunMonitorView view;
  view.setBlow(blow, dm::test::tenElements());
  for (int i = 1; i <= 50; ++i) view.addSnapshot(fakeSnapshot(model, i, 2, i));
  EXPECT_EQ(view.snapshotsReceived(), 50);
  EXPECT_EQ(view.snapshotsShown(), 1);  // the first one at once, the rest waits for the timer
  processEventsFor(4 * RunMonitorView::kReplotInterval_ms);
  EXPECT_EQ(view.snapshotsShown(), 2);  // one replot for the other 49
  ASSERT_TRUE(view.shownSnapshot());
  EXPECT_EQ(view.shownSnapshot()->sequence, 50);
  EXPECT_TRUE(view.errorPlot()->title().text().contains("distribution 2, cycle 50"));
  // Computed = measured - Error Delta; the Error Delta curve is the snapshot's.
  const auto k = static_cast<size_t>(model.time().size() / 2);
  const double err = 1e3 * 50 * static_cast<double>(k) / static_cast<double>(model.time().size() - 1);
  EXPECT_NEAR(view.errorPlot()->curve("error")->data()->sample(k).y(), err / 1e3, 1e-9);
  EXPECT_NEAR(view.forcePlot()->curve("computed")->data()->sample(k).y(),
              (model.measuredForce()(static_cast<Eigen::Index>(k)) - err) / 1e3, 1e-9);
  // Every thesis snapshot enters the |E| history, drawn or not.
  ASSERT_NE(view.criteriaPlot()->curve("E1"), nullptr);
  EXPECT_EQ(view.criteriaPlot()->curve("E1")->dataSize(), 50u);
  EXPECT_NEAR(view.criteriaPlot()->curve("E2")->data()->sample(10).y(), 2.0, 1e-12);
  EXPECT_TRUE(view.statusText().contains("CR3 = 20.0 kN")) << view.statusText().toStdString();

  view.setUnitSystem(dm::units::System::US);
  EXPECT_TRUE(view.errorPlot()->axisTitle(QwtPlot::yLeft).text().contains("kip"));
  EXPECT_NEAR(view.errorPlot()->curve("error")->data()->sample(k).y(), err / dm::units::kip, 1e-9);
  EXPECT_TRUE(view.statusText().contains("kip"));

  bool cancelled = false;
  QObject::connect(&view, &RunMonitorView::cancelRequested, [&] { cancelled = true; });
  view.setRunning(true);
  EXPECT_EQ(view.snapshotsShown(), 0);  // a new run starts empty
  view.cancelButton()->click();
  EXPECT_TRUE(cancelled);
}

//! Runs the event loop until finished() or failed() (60 s at most); returns true on finished().
bool waitFor(dm::MatchRunner& runner) {
  QEventLoop loop;
  bool ok = false;
  QObject::connect(&runner, &dm::MatchRunner::finished, &loop, [&] {
    ok = true;
    loop.quit();
  });
  QObject::connect(&runner, &dm::MatchRunner::failed, &loop, [&] { loop.quit(); });
  QTimer::singleShot(60000, &loop, &QEventLoop::quit);
  loop.exec();
  return ok;
}

TEST(RunMonitorView, ThesisRunThroughMatchRunnerShowsLiveSnapshotsBeforeFinished) {
  const auto& blow = dm::test::toledoBlow();
  dm::MatchRunner runner;
  RunMonitorView view;
  int posted = 0, postedAtFinish = -1, shownAtFinish = -1, lastSequence = 0;
  bool ordered = true;
  // Connected before attach(), so these run before the view's own end-of-run flush.
  QObject::connect(&runner, &dm::MatchRunner::snapshotPosted, [&](const dm::MatchSnapshotPtr& s) {
    ++posted;
    ordered = ordered && s && s->thesis() && s->sequence == lastSequence + 1;
    lastSequence = s ? s->sequence : lastSequence;
  });
  QObject::connect(&runner, &dm::MatchRunner::finished, [&] {
    postedAtFinish = posted;
    shownAtFinish = view.snapshotsShown();
  });
  view.setBlow(blow, dm::test::tenElements());
  view.attach(&runner);
  dm::MatchRequest req;
  req.method = dm::MatchMethod::Thesis;
  req.elements = 10;
  ASSERT_TRUE(runner.start(blow, req));
  EXPECT_TRUE(view.cancelButton()->isEnabled());
  ASSERT_TRUE(waitFor(runner));
  EXPECT_GE(postedAtFinish, 3);
  EXPECT_EQ(runner.snapshotCount(), postedAtFinish);
  EXPECT_TRUE(ordered);
  EXPECT_EQ(view.snapshotsReceived(), postedAtFinish);
  // The whole routine takes a few tens of ms here, about one replot interval: the first snapshot is drawn at
  // once, the rest is coalesced (see AutoRunShowsSnapshotsWhileRunning for a run long enough to show more).
  EXPECT_GE(shownAtFinish, 1);
  EXPECT_LT(shownAtFinish, postedAtFinish);
  RecordProperty("snapshots_posted", postedAtFinish);
  RecordProperty("snapshots_shown_before_finished", shownAtFinish);
  std::printf("[ info ] thesis run: %d snapshots posted, %d shown before finished()\n", postedAtFinish, shownAtFinish);
  processEventsFor(2 * RunMonitorView::kReplotInterval_ms);
  EXPECT_GE(view.snapshotsShown(), 2);  // and the last one at the end of the run
  // The end of the run draws the last snapshot: the routine's final analysis.
  ASSERT_TRUE(view.shownSnapshot());
  EXPECT_EQ(view.shownSnapshot()->sequence, postedAtFinish);
  EXPECT_FALSE(view.cancelButton()->isEnabled());
}

TEST(RunMonitorView, AutoRunShowsSnapshotsWhileRunning) {
  // Method auto: the thesis routine, then optimizer steps (their snapshots carry only the soil; the monitor
  // analyses the ones it draws). The run must last several replot intervals for this test to mean anything:
  // with the vectorized characteristics solver the default 3 restarts take only about 0.1 s here, so the test
  // asks for 24 (several tenths of a second).
  const auto& blow = dm::test::toledoBlow();
  dm::MatchRunner runner;
  RunMonitorView view;
  int shownAtFinish = -1, thesis = 0, optimizer = 0;
  QObject::connect(&runner, &dm::MatchRunner::snapshotPosted, [&](const dm::MatchSnapshotPtr& s) {
    thesis += s->thesis() ? 1 : 0;
    optimizer += s->optimizer() ? 1 : 0;
  });
  QObject::connect(&runner, &dm::MatchRunner::finished, [&] { shownAtFinish = view.snapshotsShown(); });
  view.setBlow(blow, dm::test::tenElements());
  view.attach(&runner);
  dm::MatchRequest req;
  req.method = dm::MatchMethod::Auto;
  req.elements = 10;
  req.optimizer.restarts = 24;
  ASSERT_TRUE(runner.start(blow, req));
  ASSERT_TRUE(waitFor(runner));
  EXPECT_GE(thesis, 3);
  EXPECT_GE(optimizer, 3);
  EXPECT_GE(shownAtFinish, 3);
  EXPECT_LT(shownAtFinish, thesis + optimizer);
  std::printf("[ info ] auto run: %d thesis + %d optimizer snapshots posted, %d shown before finished()\n", thesis,
              optimizer, shownAtFinish);
  ASSERT_TRUE(view.shownSnapshot());
  ASSERT_NE(view.shownSnapshot()->optimizer(), nullptr);
  EXPECT_TRUE(view.errorPlot()->title().text().contains("optimizer"));
  // Issue #20: at the monitor's width in a 1366x768 window (about 790 px) every title fits its plot.
  view.resize(790, 620);
  view.show();
  QCoreApplication::processEvents();
  for (const dm::PlotView* p : {view.forcePlot(), view.errorPlot(), view.criteriaPlot()}) {
    const QwtText t = p->title();
    EXPECT_LE(t.textSize(t.font()).width(), p->width()) << t.text().toStdString();
  }
  // The optimizer's E1-E3 come from the monitor's own analysis of the drawn snapshots.
  EXPECT_GT(view.criteriaPlot()->curve("E1")->dataSize(), static_cast<size_t>(thesis));
}

TEST(RunMonitorView, CancelLeavesThePreviousReportUntouched) {
  const auto& blow = dm::test::toledoBlow();
  dm::MatchRunner runner;
  RunMonitorView view;
  view.setBlow(blow, dm::test::tenElements());
  view.attach(&runner);
  dm::MatchRequest req;
  req.method = dm::MatchMethod::Thesis;
  req.elements = 10;
  ASSERT_TRUE(runner.start(blow, req));
  ASSERT_TRUE(waitFor(runner));
  const std::shared_ptr<const dm::MatchReport> first = runner.lastReport();
  ASSERT_TRUE(first);
  ASSERT_FALSE(first->cancelled);
  const double capacity = first->solution.capacity();

  // A slower run (auto, 30 elements), cancelled from the monitor's button as soon as it is under way.
  req.method = dm::MatchMethod::Auto;
  req.elements = 30;
  ASSERT_TRUE(runner.start(blow, req));
  view.cancelButton()->click();
  ASSERT_TRUE(waitFor(runner));
  ASSERT_TRUE(runner.lastRunReport());
  EXPECT_TRUE(runner.lastRunReport()->cancelled);
  EXPECT_EQ(runner.lastReport(), first);
  EXPECT_EQ(runner.lastReport()->solution.capacity(), capacity);
  EXPECT_EQ(runner.lastReport()->solution.soil.size(), 10);
}

}  // namespace
