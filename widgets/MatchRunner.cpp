#include "widgets/MatchRunner.h"

#include <utility>

#include "widgets/WorkerPost.h"

namespace dm {

MatchRunner::MatchRunner(QObject* parent)
    : EngineJob<MatchReport>([](const MatchReport& r) { return r.cancelled; }, parent) {
  // For queued connections of snapshotPosted() made by users of the runner.
  static const int registered = qRegisterMetaType<MatchSnapshotPtr>("dm::MatchSnapshotPtr");
  (void)registered;
}

template <class Snapshot>
std::function<void(const Snapshot&)> MatchRunner::snapshotPoster(const QPointer<MatchRunner>& self) {
  // The engine's snapshot is copied once here (the worker) and shared read-only with the GUI thread.
  return [self, sequence = 0](const Snapshot& partial) mutable {
    auto snap = std::make_shared<MatchSnapshot>();
    snap->data = partial;
    snap->sequence = ++sequence;
    MatchSnapshotPtr shared = std::move(snap);
    postTo(self, [shared](MatchRunner* r) {
      ++r->m_snapshots;
      Q_EMIT r->snapshotPosted(shared);
    });
  };
}

bool MatchRunner::start(const BlowSignals& blow, const MatchRequest& request) {
  if (isRunning()) return false;
  m_snapshots = 0;
  const QPointer<MatchRunner> self(this);
  return EngineJob<MatchReport>::start([blow, request, thesis = snapshotPoster<ThesisSnapshot>(self),
                                        optimizer = snapshotPoster<OptimizerSnapshot>(self)](const Progress& job) {
    Progress progress = job;
    progress.thesisSnapshot = thesis;
    progress.optimizerSnapshot = optimizer;
    return matchBlow(blow, request, &progress);
  });
}

}  // namespace dm
