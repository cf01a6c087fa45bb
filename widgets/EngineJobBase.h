#pragma once
//! \file EngineJobBase.h
//! The signals and the worker plumbing of EngineJob<Result> (a template cannot be a Q_OBJECT).

#include <atomic>
#include <functional>
#include <memory>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "common/Progress.h"

namespace dm {

//! One engine computation at a time on a worker thread (QtConcurrent's pool, never this object's thread).
//! The worker never touches widgets: it posts progress and the result to this object's thread (queued),
//! where the signals below are emitted, in the order the worker posted them. cancel() sets the flag the
//! engine polls (Progress::isCancelled). EngineJob<Result> adds the result; use it, not this class.
class EngineJobBase : public QObject {
  Q_OBJECT

 public:
  //! Cancels a running computation and waits for its worker.
  ~EngineJobBase() override;

  //! Asks the running computation to stop at its next safe point; no-op when idle.
  void cancel();
  //! True from start() until finished() or failed() has been emitted.
  [[nodiscard]] bool isRunning() const { return m_running; }
  //! Blocks until the worker is done (for tests and shutdown); the result signals still arrive through
  //! the event loop.
  void waitForWorker();

 Q_SIGNALS:
  //! start() accepted a new computation (emitted before the worker begins).
  void started();
  //! Fraction in [0, 1] and the engine's message (Progress::report).
  void progressChanged(double fraction, const QString& message);
  //! The computation returned a result, complete or cancelled.
  void finished();
  //! The computation threw (e.g. std::invalid_argument for unusable input); the message is what().
  void failed(const QString& message);

 protected:
  explicit EngineJobBase(QObject* parent = nullptr);
  //! For start(): false when a computation is running. Otherwise marks this job running, arms a new cancel
  //! flag, emits started() and fills \p progress with the worker's callbacks (report posted here as
  //! progressChanged(), isCancelled polling the flag; the snapshot callbacks empty).
  bool begin(Progress& progress);
  //! Runs \p work on the worker thread; the job waits for it in waitForWorker() and on destruction.
  void runOnWorker(std::function<void()> work);
  //! The flag of the current (or last) run; set by cancel().
  [[nodiscard]] std::shared_ptr<const std::atomic<bool>> cancelFlag() const { return m_cancel; }
  //! Called on this object's thread just before finished() or failed().
  void end() { m_running = false; }

 private:
  QFutureWatcher<void> m_watcher;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  bool m_running = false;
};

}  // namespace dm
