#include "widgets/MatchRunner.h"

#include <any>
#include <exception>
#include <utility>

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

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
    Progress progress;
    progress.isCancelled = [cancelFlag] { return cancelFlag->load(); };
    progress.report = [self](double fraction, const std::string& message) {
      const QString text = QString::fromStdString(message);
      if (self)
        QMetaObject::invokeMethod(
            self.data(),
            [self, fraction, text] {
              if (self) Q_EMIT self->progressChanged(fraction, text);
            },
            Qt::QueuedConnection);
    };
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
      if (self)
        QMetaObject::invokeMethod(
            self.data(),
            [self, shared] {
              if (!self) return;
              ++self->m_snapshots;
              Q_EMIT self->snapshotPosted(shared);
            },
            Qt::QueuedConnection);
    };
    std::shared_ptr<const MatchReport> report;
    QString error;
    try {
      report = std::make_shared<const MatchReport>(matchBlow(blow, request, &progress));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    // The destructor waits for this worker, so the runner is still alive here.
    if (!self) return;
    QMetaObject::invokeMethod(
        self.data(),
        [self, report, error] {
          if (!self) return;
          self->m_running = false;
          if (report) {
            self->m_lastRun = report;
            // A cancelled run keeps the previous complete result (issue 4: cancel leaves it untouched).
            if (!report->cancelled || !self->m_last || self->m_last->cancelled) self->m_last = report;
            Q_EMIT self->finished();
          } else {
            Q_EMIT self->failed(error);
          }
        },
        Qt::QueuedConnection);
  }));
  return true;
}

void MatchRunner::cancel() {
  if (m_cancel) m_cancel->store(true);
}

void MatchRunner::waitForWorker() { m_watcher.waitForFinished(); }

}  // namespace dm
