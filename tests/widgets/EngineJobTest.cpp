// EngineJob<Result>, the background run behind MatchRunner and DiagnoseRunner (issue #17), on callables that
// need no engine: the work runs on a worker thread, never the GUI thread; its progress reports arrive on the
// GUI thread in the order they were made and before the result; the result is delivered once; cancel() stops
// the work, which is reported as a cancelled result (finished) or, when the work throws, as failed().

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>

#include "widgets/EngineJob.h"

namespace {

using IntJob = dm::EngineJob<int>;

//! What a job emitted, and on which thread.
struct Recorder {
  std::vector<double> fractions;
  std::vector<QString> messages;
  int finished = 0;
  int failed = 0;
  int started = 0;
  QString error;
  bool allOnGuiThread = true;
  int progressAtFinish = -1;

  void attach(dm::EngineJobBase& job) {
    const auto onGui = [this] {
      if (QThread::currentThread() != QCoreApplication::instance()->thread()) allOnGuiThread = false;
    };
    QObject::connect(&job, &dm::EngineJobBase::started, [this, onGui] {
      onGui();
      ++started;
    });
    QObject::connect(&job, &dm::EngineJobBase::progressChanged, [this, onGui](double f, const QString& m) {
      onGui();
      fractions.push_back(f);
      messages.push_back(m);
    });
    QObject::connect(&job, &dm::EngineJobBase::finished, [this, onGui] {
      onGui();
      ++finished;
      progressAtFinish = static_cast<int>(fractions.size());
    });
    QObject::connect(&job, &dm::EngineJobBase::failed, [this, onGui](const QString& e) {
      onGui();
      ++failed;
      error = e;
    });
  }
};

//! Runs the event loop until \p job has finished or failed (or \p timeout_ms pass), then a little longer so
//! that a second (wrong) delivery would be seen. Returns true when it ended within the timeout.
bool waitFor(dm::EngineJobBase& job, int timeout_ms = 10000) {
  QEventLoop loop;
  bool ended = false;
  QObject::connect(&job, &dm::EngineJobBase::finished, &loop, [&] {
    ended = true;
    loop.quit();
  });
  QObject::connect(&job, &dm::EngineJobBase::failed, &loop, [&] {
    ended = true;
    loop.quit();
  });
  QTimer::singleShot(timeout_ms, &loop, &QEventLoop::quit);
  if (job.isRunning()) loop.exec();
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 50) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  return ended || !job.isRunning();
}

//! Work that reports until cancelled (or \p maxSteps), then returns -(steps done) as a "cancelled" result.
IntJob::Work untilCancelled(std::atomic<int>* steps, int maxSteps = 2000) {
  return [steps, maxSteps](const dm::Progress& p) {
    for (int k = 0; k < maxSteps; ++k) {
      if (p.cancelled()) return -(k + 1);
      p.notify(static_cast<double>(k) / maxSteps, "step");
      steps->store(k + 1);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return maxSteps;
  };
}

TEST(EngineJob, RunsOffTheGuiThreadPostsProgressInOrderAndDeliversTheResultOnce) {
  Recorder rec;  // outlives the job
  IntJob job;
  rec.attach(job);
  std::atomic<QThread*> workerThread{nullptr};
  constexpr int kReports = 25;
  ASSERT_TRUE(job.start([&workerThread](const dm::Progress& p) {
    workerThread = QThread::currentThread();
    for (int k = 1; k <= kReports; ++k) p.notify(k / static_cast<double>(kReports), "report " + std::to_string(k));
    return 42;
  }));
  EXPECT_EQ(rec.started, 1) << "started() is emitted by start(), before the worker begins";
  EXPECT_TRUE(job.isRunning());
  ASSERT_TRUE(waitFor(job));
  EXPECT_FALSE(job.isRunning());

  ASSERT_NE(workerThread.load(), nullptr);
  EXPECT_NE(workerThread.load(), QCoreApplication::instance()->thread()) << "the work ran on the GUI thread";
  EXPECT_TRUE(rec.allOnGuiThread) << "a signal was emitted on the worker";
  ASSERT_EQ(rec.fractions.size(), static_cast<std::size_t>(kReports));
  for (int k = 1; k <= kReports; ++k) {
    EXPECT_DOUBLE_EQ(rec.fractions[static_cast<std::size_t>(k - 1)], k / static_cast<double>(kReports));
    EXPECT_EQ(rec.messages[static_cast<std::size_t>(k - 1)], QStringLiteral("report %1").arg(k));
  }
  EXPECT_EQ(rec.finished, 1) << "the result is delivered once";
  EXPECT_EQ(rec.failed, 0);
  EXPECT_EQ(rec.progressAtFinish, kReports) << "every report arrives before finished()";
  ASSERT_TRUE(job.lastResult());
  EXPECT_EQ(*job.lastResult(), 42);
  EXPECT_EQ(job.lastRunResult(), job.lastResult());
  EXPECT_FALSE(job.lastRunCancelled());
}

TEST(EngineJob, RefusesASecondStartWhileRunningAndAnEmptyWork) {
  IntJob job;
  std::atomic<bool> release{false};
  ASSERT_TRUE(job.start([&release](const dm::Progress&) {
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return 1;
  }));
  EXPECT_FALSE(job.start([](const dm::Progress&) { return 2; })) << "one run at a time";
  release = true;
  ASSERT_TRUE(waitFor(job));
  ASSERT_TRUE(job.lastResult());
  EXPECT_EQ(*job.lastResult(), 1) << "the refused work did not run";
  EXPECT_THROW(job.start(IntJob::Work{}), std::invalid_argument);
  EXPECT_FALSE(job.isRunning());
}

TEST(EngineJob, CancelStopsTheWorkAndKeepsThePreviousCompleteResult) {
  Recorder rec;
  IntJob job([](const int& r) { return r < 0; });
  rec.attach(job);
  ASSERT_TRUE(job.start([](const dm::Progress&) { return 7; }));
  ASSERT_TRUE(waitFor(job));
  const IntJob::ResultPtr complete = job.lastResult();
  ASSERT_TRUE(complete);

  std::atomic<int> steps{0};
  ASSERT_TRUE(job.start(untilCancelled(&steps)));
  while (steps.load() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  QElapsedTimer timer;
  timer.start();
  job.cancel();
  job.waitForWorker();
  EXPECT_LT(timer.elapsed(), 1000) << "the work polls the flag every 5 ms";
  EXPECT_LT(steps.load(), 2000) << "the work ran to its end";
  EXPECT_TRUE(job.isRunning()) << "the result is still on its way through the event loop";
  ASSERT_TRUE(waitFor(job));
  EXPECT_EQ(rec.finished, 2) << "a cancelled run is reported by finished(), once";
  EXPECT_EQ(rec.failed, 0);
  ASSERT_TRUE(job.lastRunResult());
  EXPECT_LT(*job.lastRunResult(), 0);
  EXPECT_TRUE(job.lastRunCancelled());
  EXPECT_EQ(job.lastResult(), complete) << "a cancelled run leaves the complete result untouched";
  EXPECT_TRUE(rec.allOnGuiThread);
}

TEST(EngineJob, WithoutACancelledTestTheFlagSaysWhetherARunWasCancelled) {
  IntJob job;  // no predicate: a run is cancelled when cancel() came before the work returned
  std::atomic<int> steps{0};
  ASSERT_TRUE(job.start(untilCancelled(&steps)));
  while (steps.load() < 1) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  job.cancel();
  ASSERT_TRUE(waitFor(job));
  EXPECT_TRUE(job.lastRunCancelled());
  ASSERT_TRUE(job.lastResult()) << "with no complete run yet, the cancelled one stands in";
  EXPECT_EQ(job.lastResult(), job.lastRunResult());

  ASSERT_TRUE(job.start([](const dm::Progress&) { return 5; }));
  ASSERT_TRUE(waitFor(job));
  EXPECT_FALSE(job.lastRunCancelled()) << "each run arms a new flag";
  ASSERT_TRUE(job.lastResult());
  EXPECT_EQ(*job.lastResult(), 5) << "a complete run replaces a cancelled stand-in";
}

TEST(EngineJob, WorkThatThrowsIsReportedByFailedOnceAndNotByFinished) {
  Recorder rec;  // outlives the job
  IntJob job;
  rec.attach(job);
  ASSERT_TRUE(job.start([](const dm::Progress&) -> int { throw std::invalid_argument("elements must be >= 3"); }));
  ASSERT_TRUE(waitFor(job));
  EXPECT_EQ(rec.failed, 1);
  EXPECT_EQ(rec.finished, 0);
  EXPECT_EQ(rec.error, QStringLiteral("elements must be >= 3"));
  EXPECT_FALSE(job.isRunning());
  EXPECT_FALSE(job.lastResult());
  EXPECT_FALSE(job.lastRunResult());

  // Work that answers a cancel by throwing takes the failed path too.
  std::atomic<bool> running{false};
  ASSERT_TRUE(job.start([&running](const dm::Progress& p) -> int {
    running = true;
    while (!p.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    throw std::runtime_error("cancelled");
  }));
  while (!running.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  job.cancel();
  ASSERT_TRUE(waitFor(job));
  EXPECT_EQ(rec.failed, 2);
  EXPECT_EQ(rec.finished, 0);
  EXPECT_EQ(rec.error, QStringLiteral("cancelled"));
  EXPECT_TRUE(rec.allOnGuiThread);
}

TEST(EngineJob, DestroyingARunningJobCancelsAndWaitsForTheWorker) {
  auto job = std::make_unique<IntJob>();
  int emitted = 0;
  QObject::connect(job.get(), &dm::EngineJobBase::progressChanged, [&] { ++emitted; });
  QObject::connect(job.get(), &dm::EngineJobBase::finished, [&] { ++emitted; });
  std::atomic<int> steps{0};
  ASSERT_TRUE(job->start(untilCancelled(&steps)));
  while (steps.load() < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  QElapsedTimer timer;
  timer.start();
  job.reset();  // the worker's posts to the gone job must be dropped
  EXPECT_LT(timer.elapsed(), 1000);
  const int done = steps.load();
  EXPECT_LT(done, 2000) << "the destructor cancelled the work";
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(steps.load(), done) << "the worker is done when the destructor returns";
  const int before = emitted;
  QCoreApplication::processEvents();
  EXPECT_EQ(emitted, before) << "nothing is delivered for a destroyed job";
}

}  // namespace
