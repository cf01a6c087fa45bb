#pragma once
//! \file MatchRunner.h
//! Runs dm::matchBlow on a worker thread (an EngineJob<MatchReport>) and re-emits its snapshots as a signal.

#include <functional>
#include <memory>

#include <QObject>
#include <QPointer>

#include "match/BlowMatcher.h"
#include "record/BlowSignals.h"
#include "widgets/EngineJob.h"
#include "widgets/MatchSnapshot.h"

namespace dm {

//! One match at a time, off the GUI thread (EngineJob: progressChanged(), finished() and failed() on this
//! object's thread, cancel()). On cancel the engine stops at its next safe point and the last complete state is
//! reported with MatchReport::cancelled set. Every snapshot of the engine (Progress::thesisSnapshot,
//! Progress::optimizerSnapshot) is copied once on the worker and re-emitted here as snapshotPosted(), in order
//! and before finished().
class MatchRunner : public EngineJob<MatchReport> {
  Q_OBJECT

 public:
  //! An idle runner.
  explicit MatchRunner(QObject* parent = nullptr);

  //! Starts matching \p blow (copied) with \p request. Returns false (and does nothing) when a match
  //! is already running.
  bool start(const BlowSignals& blow, const MatchRequest& request);
  //! The result to keep: the last match that ran to the end. A cancelled run does not replace it; only while
  //! no run has completed yet does the last cancelled run's state stand in (MatchReport::cancelled set).
  [[nodiscard]] const std::shared_ptr<const MatchReport>& lastReport() const { return lastResult(); }
  //! The report of the most recent run, complete or cancelled (empty before the first one).
  [[nodiscard]] const std::shared_ptr<const MatchReport>& lastRunReport() const { return lastRunResult(); }
  //! Snapshots emitted for the current (or last) run.
  [[nodiscard]] int snapshotCount() const { return m_snapshots; }

 Q_SIGNALS:
  //! A live snapshot of the running match (on this object's thread, never on the worker).
  void snapshotPosted(const dm::MatchSnapshotPtr& snapshot);

 private:
  //! The worker's callback for one kind of snapshot: copies it, numbers it (1-based within its kind, as the
  //! analyses of its stage) and posts it to \p self.
  template <class Snapshot>
  static std::function<void(const Snapshot&)> snapshotPoster(const QPointer<MatchRunner>& self);

  int m_snapshots = 0;
};

}  // namespace dm
