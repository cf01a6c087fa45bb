#include "widgets/MatchRunner.h"

#include <exception>
#include <utility>

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

namespace dm {

MatchRunner::MatchRunner(QObject* parent) : QObject(parent) {}

MatchRunner::~MatchRunner() {
  cancel();
  m_watcher.waitForFinished();
}

bool MatchRunner::start(const BlowSignals& blow, const MatchRequest& request) {
  if (m_running) return false;
  m_running = true;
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
            self->m_last = report;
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
