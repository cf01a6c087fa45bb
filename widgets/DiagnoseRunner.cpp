#include "widgets/DiagnoseRunner.h"

#include <exception>
#include <string>

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

namespace dm {

DiagnoseRunner::DiagnoseRunner(QObject* parent) : QObject(parent) {}

DiagnoseRunner::~DiagnoseRunner() {
  cancel();
  m_watcher.waitForFinished();
}

bool DiagnoseRunner::start(const BlowSignals& blow, const DiagnoseParams& params) {
  if (m_running) return false;
  m_running = true;
  Q_EMIT started();
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  QPointer<DiagnoseRunner> self(this);
  auto cancelFlag = m_cancel;
  m_watcher.setFuture(QtConcurrent::run([self, cancelFlag, blow, params]() {
    Progress progress;
    // Polled by the candidate refits on the engine's own threads too: the flag is atomic.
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
    std::shared_ptr<const Diagnosis> result;
    QString error;
    try {
      result = std::make_shared<const Diagnosis>(diagnose(blow, params, &progress));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    // The destructor waits for this worker, so the runner is still alive here.
    if (!self) return;
    QMetaObject::invokeMethod(
        self.data(),
        [self, result, error] {
          if (!self) return;
          self->m_running = false;
          if (result) {
            self->m_lastRun = result;
            // A cancelled run keeps the previous complete result.
            const bool cancelled = result->status == DiagnosisStatus::Cancelled;
            if (!cancelled || !self->m_last || self->m_last->status == DiagnosisStatus::Cancelled)
              self->m_last = result;
            Q_EMIT self->finished();
          } else {
            Q_EMIT self->failed(error);
          }
        },
        Qt::QueuedConnection);
  }));
  return true;
}

void DiagnoseRunner::cancel() {
  if (m_cancel) m_cancel->store(true);
}

void DiagnoseRunner::waitForWorker() { m_watcher.waitForFinished(); }

}  // namespace dm
