#pragma once
//! \file DiagnoseRunner.h
//! Runs dm::diagnose (the "doctor") on a worker thread and adapts the engine's Progress callbacks to Qt signals.

#include <atomic>
#include <memory>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "diagnose/Diagnoser.h"
#include "diagnose/Diagnosis.h"
#include "record/BlowSignals.h"

namespace dm {

//! One diagnosis at a time, off the GUI thread (as MatchRunner). The worker never touches widgets: it posts
//! progress and the result to this object's thread (queued), where progressChanged(), finished() and failed()
//! are emitted. cancel() sets the flag the engine polls (Progress::isCancelled); diagnose() then stops at its
//! next candidate and returns with DiagnosisStatus::Cancelled.
class DiagnoseRunner : public QObject {
  Q_OBJECT

 public:
  //! An idle runner.
  explicit DiagnoseRunner(QObject* parent = nullptr);
  //! Cancels a running diagnosis and waits for it.
  ~DiagnoseRunner() override;

  //! Starts diagnosing \p blow (copied) with \p params. Returns false (and does nothing) when a diagnosis is
  //! already running.
  bool start(const BlowSignals& blow, const DiagnoseParams& params = {});
  //! Asks the running diagnosis to stop; no-op when idle.
  void cancel();
  //! True from start() until finished() or failed() has been emitted.
  [[nodiscard]] bool isRunning() const { return m_running; }
  //! The result to keep: the last diagnosis that ran to the end. A cancelled run does not replace it; only while
  //! no run has completed yet does the last cancelled run stand in (its status says Cancelled).
  [[nodiscard]] const std::shared_ptr<const Diagnosis>& lastDiagnosis() const { return m_last; }
  //! The diagnosis of the most recent run, complete or cancelled (empty before the first one).
  [[nodiscard]] const std::shared_ptr<const Diagnosis>& lastRunDiagnosis() const { return m_lastRun; }
  //! True when the most recent run was cancelled (by cancel() or by the engine's status).
  [[nodiscard]] bool lastRunCancelled() const { return m_lastRun && m_lastRun->status == DiagnosisStatus::Cancelled; }
  //! Blocks until the worker is done (for tests and shutdown); the result signals still arrive through the
  //! event loop.
  void waitForWorker();

 Q_SIGNALS:
  //! start() accepted a new diagnosis (emitted before the worker begins).
  void started();
  //! Fraction in [0, 1] and the engine's message.
  void progressChanged(double fraction, const QString& message);
  //! The diagnosis ended (completely or cancelled); lastRunDiagnosis() holds it.
  void finished();
  //! The engine refused the input (std::invalid_argument) or failed.
  void failed(const QString& message);

 private:
  QFutureWatcher<void> m_watcher;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  std::shared_ptr<const Diagnosis> m_last;
  std::shared_ptr<const Diagnosis> m_lastRun;
  bool m_running = false;
};

}  // namespace dm
