#pragma once
//! \file MatchRunner.h
//! Runs dm::matchBlow on a worker thread and adapts the engine's Progress callbacks to Qt signals.

#include <atomic>
#include <memory>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "match/BlowMatcher.h"
#include "record/BlowSignals.h"
#include "widgets/MatchSnapshot.h"

namespace dm {

//! One match at a time, off the GUI thread. The worker never touches widgets: it posts progress and
//! the result to this object's thread (queued), where progressChanged(), finished() and failed() are
//! emitted. cancel() sets the flag the engine polls (Progress::isCancelled); the engine then stops at
//! its next safe point and the last complete state is reported with MatchReport::cancelled set.
//! Every Progress::snapshot of the engine (ThesisSnapshot, OptimizerSnapshot) is copied once on the worker
//! and re-emitted here as snapshotPosted(), in order and before finished().
class MatchRunner : public QObject {
  Q_OBJECT

 public:
  //! An idle runner.
  explicit MatchRunner(QObject* parent = nullptr);
  //! Cancels a running match and waits for it.
  ~MatchRunner() override;

  //! Starts matching \p blow (copied) with \p request. Returns false (and does nothing) when a match
  //! is already running.
  bool start(const BlowSignals& blow, const MatchRequest& request);
  //! Asks the running match to stop; no-op when idle.
  void cancel();
  //! True from start() until finished() or failed() has been emitted.
  [[nodiscard]] bool isRunning() const { return m_running; }
  //! The result to keep: the last match that ran to the end. A cancelled run does not replace it; only while
  //! no run has completed yet does the last cancelled run's state stand in (MatchReport::cancelled set).
  [[nodiscard]] const std::shared_ptr<const MatchReport>& lastReport() const { return m_last; }
  //! The report of the most recent run, complete or cancelled (empty before the first one).
  [[nodiscard]] const std::shared_ptr<const MatchReport>& lastRunReport() const { return m_lastRun; }
  //! Snapshots emitted for the current (or last) run.
  [[nodiscard]] int snapshotCount() const { return m_snapshots; }
  //! Blocks until the worker is done (for tests and shutdown); the result signals still arrive
  //! through the event loop.
  void waitForWorker();

 Q_SIGNALS:
  //! start() accepted a new match (emitted before the worker begins).
  void started();
  //! Fraction in [0, 1] and the engine's message.
  void progressChanged(double fraction, const QString& message);
  //! The match ended (completely or cancelled); lastRunReport() holds it.
  void finished();
  //! A live snapshot of the running match (on this object's thread, never on the worker).
  void snapshotPosted(const dm::MatchSnapshotPtr& snapshot);
  //! The engine refused the input (std::invalid_argument) or failed.
  void failed(const QString& message);

 private:
  QFutureWatcher<void> m_watcher;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  std::shared_ptr<const MatchReport> m_last;
  std::shared_ptr<const MatchReport> m_lastRun;
  int m_snapshots = 0;
  bool m_running = false;
};

}  // namespace dm
