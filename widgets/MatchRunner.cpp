#include "widgets/MatchRunner.h"

#include <any>
#include <exception>
#include <utility>

#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include "widgets/WorkerPost.h"

namespace dm {

MatchRunner::MatchRunner(QObject* parent) : QObject(parent) {
  // For queued connections of snapshotPosted() made by users of the runner.
  static const int registered = qRegisterMetaType<MatchSnapshotPtr>("dm::MatchSnapshotPtr");
  (void)registered;
}

MatchRunner::~MatchRunner() {
  cancel();
  m_watcher.waitForFinished();
}

bool MatchRunner::start(const BlowSignals& blow, const MatchRequest& request) {
  if (m_running) return false;
  m_running = true;
  m_snapshots = 0;
  Q_EMIT started();
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  QPointer<MatchRunner> self(this);
  auto cancelFlag = m_cancel;
  m_watcher.setFuture(QtConcurrent::run([self, cancelFlag, blow, request]() {
    Progress progress = workerProgress(self, cancelFlag);
    // The engine's snapshot is copied once here (the worker) and shared read-only with the GUI thread.
    progress.snapshot = [self, sequence = 0](const std::any& partial) mutable {
      auto snap = std::make_shared<MatchSnapshot>();
      if (const auto* t = std::any_cast<ThesisSnapshot>(&partial))
        snap->data = *t;
      else if (const auto* o = std::any_cast<OptimizerSnapshot>(&partial))
        snap->data = *o;
      else
        return;  // a partial result the views do not know
      snap->sequence = ++sequence;
      MatchSnapshotPtr shared = std::move(snap);
      postTo(self, [shared](MatchRunner* r) {
        ++r->m_snapshots;
        Q_EMIT r->snapshotPosted(shared);
      });
    };
    std::shared_ptr<const MatchReport> report;
    QString error;
    try {
      report = std::make_shared<const MatchReport>(matchBlow(blow, request, &progress));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    // The destructor waits for this worker, so the runner is still alive here.
    postTo(self, [report, error](MatchRunner* r) {
      r->m_running = false;
      if (report) {
        r->m_lastRun = report;
        // A cancelled run keeps the previous complete result (issue 4: cancel leaves it untouched).
        if (!report->cancelled || !r->m_last || r->m_last->cancelled) r->m_last = report;
        Q_EMIT r->finished();
      } else {
        Q_EMIT r->failed(error);
      }
    });
  }));
  return true;
}

void MatchRunner::cancel() {
  if (m_cancel) m_cancel->store(true);
}

void MatchRunner::waitForWorker() { m_watcher.waitForFinished(); }

}  // namespace dm
