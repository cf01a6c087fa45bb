// MatchRunner: the match runs off the GUI thread, results arrive through the event loop, a second start
// is refused while running, and cancel() stops the optimizer promptly with the last complete state.

#include <chrono>

#include <gtest/gtest.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>

#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "widgets/MatchRunner.h"

namespace {

dm::BlowSignals f60() {
  return dm::condition(dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/data/f60_mixed.csv"));
}

//! Runs the event loop until \p runner has finished or failed (or 60 s pass). Returns true on finished().
bool waitFor(dm::MatchRunner& runner, QString* error = nullptr) {
  QEventLoop loop;
  bool ok = false;
  QObject::connect(&runner, &dm::MatchRunner::finished, &loop, [&] {
    ok = true;
    loop.quit();
  });
  QObject::connect(&runner, &dm::MatchRunner::failed, &loop, [&](const QString& e) {
    if (error) *error = e;
    loop.quit();
  });
  QTimer::singleShot(60000, &loop, &QEventLoop::quit);
  loop.exec();
  return ok;
}

TEST(MatchRunner, ThesisMatchFinishesOffTheGuiThread) {
  dm::MatchRunner runner;
  dm::MatchRequest req;
  req.method = dm::MatchMethod::Thesis;
  ASSERT_TRUE(runner.start(f60(), req));
  EXPECT_TRUE(runner.isRunning());
  EXPECT_FALSE(runner.start(f60(), req)) << "one match at a time";
  ASSERT_TRUE(waitFor(runner));
  EXPECT_FALSE(runner.isRunning());
  ASSERT_TRUE(runner.lastReport());
  EXPECT_GT(runner.lastReport()->solution.capacity(), 500e3);  // f60_mixed: 1076 kN
  EXPECT_FALSE(runner.lastReport()->cancelled);
}

TEST(MatchRunner, CancelStopsTheOptimizerQuickly) {
  dm::MatchRunner runner;
  dm::MatchRequest req;
  req.method = dm::MatchMethod::Auto;
  req.elements = 30;  // about a second of work uncancelled
  ASSERT_TRUE(runner.start(f60(), req));
  QThread::msleep(50);
  QElapsedTimer timer;
  timer.start();
  runner.cancel();
  runner.waitForWorker();
  EXPECT_LT(timer.elapsed(), 500);  // the engine's own budget is 100 ms (MatchCancelTest)
  ASSERT_TRUE(waitFor(runner));
  ASSERT_TRUE(runner.lastReport());
  EXPECT_TRUE(runner.lastReport()->cancelled);
}

TEST(MatchRunner, BadInputIsReportedNotThrown) {
  dm::MatchRunner runner;
  dm::MatchRequest req;
  req.elements = 1;  // refused by MatchRequest::validate
  ASSERT_TRUE(runner.start(f60(), req));
  QString error;
  EXPECT_FALSE(waitFor(runner, &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_FALSE(runner.isRunning());
}

}  // namespace
