#include "widgets/DiagnoseRunner.h"

#include <exception>
#include <string>

#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include "widgets/WorkerPost.h"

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
    Progress progress = workerProgress(self, cancelFlag);
    std::shared_ptr<const Diagnosis> result;
    QString error;
    try {
      result = std::make_shared<const Diagnosis>(diagnose(blow, params, &progress));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    // The destructor waits for this worker, so the runner is still alive here.
    postTo(self, [result, error](DiagnoseRunner* r) {
      r->m_running = false;
      if (result) {
        r->m_lastRun = result;
        // A cancelled run keeps the previous complete result.
        const bool cancelled = result->status == DiagnosisStatus::Cancelled;
        if (!cancelled || !r->m_last || r->m_last->status == DiagnosisStatus::Cancelled) r->m_last = result;
        Q_EMIT r->finished();
      } else {
        Q_EMIT r->failed(error);
      }
    });
  }));
  return true;
}

void DiagnoseRunner::cancel() {
  if (m_cancel) m_cancel->store(true);
}

void DiagnoseRunner::waitForWorker() { m_watcher.waitForFinished(); }

}  // namespace dm
