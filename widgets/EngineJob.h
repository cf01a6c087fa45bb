#pragma once
//! \file EngineJob.h
//! A background run of one engine computation for the GUI: worker thread, typed progress, cancel, and the
//! result posted to the GUI thread. MatchRunner and DiagnoseRunner are EngineJob<MatchReport> and
//! EngineJob<Diagnosis>.

#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

#include <QPointer>
#include <QString>

#include "common/Progress.h"
#include "widgets/EngineJobBase.h"
#include "widgets/WorkerPost.h"

namespace dm {

//! Runs a callable Result(const Progress&) on a worker thread, one run at a time. The Progress it gets reports
//! to progressChanged() and polls cancel(); the callable may add snapshot callbacks to a copy (they run on the
//! worker: post what they produce with postTo()). When it returns, the result is posted to this object's thread
//! and finished() is emitted once; when it throws, failed(what()) is emitted once instead. Signals arrive in
//! the order the worker posted them, so every progress report and snapshot comes before finished().
//! A cancelled run (as \p isCancelledResult of the constructor says) is reported by finished() too, with
//! lastRunCancelled() true; it does not replace lastResult(), the last complete one.
template <class Result>
class EngineJob : public EngineJobBase {
 public:
  using ResultPtr = std::shared_ptr<const Result>;
  using Work = std::function<Result(const Progress&)>;
  //! Says whether a result is the state of a cancelled run. Empty: a run is cancelled when cancel() was called
  //! before the callable returned.
  using CancelledTest = std::function<bool(const Result&)>;

  //! An idle job.
  explicit EngineJob(CancelledTest isCancelledResult = {}, QObject* parent = nullptr)
      : EngineJobBase(parent), m_isCancelled(std::move(isCancelledResult)) {}
  //! Cancels a running computation and waits for it (before the members the posted results refer to go).
  ~EngineJob() override {
    cancel();
    waitForWorker();
  }
  EngineJob(const EngineJob&) = delete;
  EngineJob& operator=(const EngineJob&) = delete;

  //! Starts \p work on the worker (it must own copies of its inputs). Returns false (and does nothing) when a
  //! run is going on; throws std::invalid_argument for an empty \p work.
  bool start(Work work) {
    if (!work) throw std::invalid_argument("EngineJob::start: no work");
    Progress progress;
    if (!begin(progress)) return false;
    QPointer<EngineJob> self(this);
    runOnWorker([self, progress, flag = cancelFlag(), work = std::move(work)]() {
      ResultPtr result;
      QString error;
      try {
        result = std::make_shared<const Result>(work(progress));
      } catch (const std::exception& e) {
        error = QString::fromStdString(e.what());
      } catch (...) {
        error = QStringLiteral("unknown error");
      }
      const bool flagged = flag->load();
      // The destructor waits for this worker, so the job is still alive here; the post is dropped if the job
      // is gone by the time the event loop would deliver it.
      postTo(self, [result, error, flagged](EngineJob* job) { job->deliver(result, error, flagged); });
    });
    return true;
  }

  //! The result to keep: the last run that ended complete. A cancelled run does not replace it; only while no
  //! run has completed does the last cancelled one stand in.
  [[nodiscard]] const ResultPtr& lastResult() const { return m_last; }
  //! The result of the most recent run, complete or cancelled (empty before the first one, or after a failure
  //! of the first one).
  [[nodiscard]] const ResultPtr& lastRunResult() const { return m_lastRun; }
  //! True when the most recent run that returned a result was cancelled.
  [[nodiscard]] bool lastRunCancelled() const { return m_lastRun && m_lastRunCancelled; }

 private:
  // On this object's thread: exactly one call per run, then finished() or failed().
  void deliver(const ResultPtr& result, const QString& error, bool flagged) {
    end();
    if (!result) {
      Q_EMIT failed(error);
      return;
    }
    const bool cancelled = m_isCancelled ? m_isCancelled(*result) : flagged;
    m_lastRun = result;
    if (!cancelled || !m_last || m_lastCancelled) {
      m_last = result;
      m_lastCancelled = cancelled;
    }
    m_lastRunCancelled = cancelled;
    Q_EMIT finished();
  }

  CancelledTest m_isCancelled;
  ResultPtr m_last;
  ResultPtr m_lastRun;
  bool m_lastCancelled = false;
  bool m_lastRunCancelled = false;
};

}  // namespace dm
