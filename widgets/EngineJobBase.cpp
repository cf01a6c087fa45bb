#include "widgets/EngineJobBase.h"

#include <utility>

#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include "widgets/WorkerPost.h"

namespace dm {

EngineJobBase::EngineJobBase(QObject* parent) : QObject(parent) {}

EngineJobBase::~EngineJobBase() {
  cancel();
  m_watcher.waitForFinished();
}

bool EngineJobBase::begin(Progress& progress) {
  if (m_running) return false;
  m_running = true;
  Q_EMIT started();
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  progress = workerProgress(QPointer<EngineJobBase>(this), m_cancel);
  return true;
}

void EngineJobBase::runOnWorker(std::function<void()> work) { m_watcher.setFuture(QtConcurrent::run(std::move(work))); }

void EngineJobBase::cancel() {
  if (m_cancel) m_cancel->store(true);
}

void EngineJobBase::waitForWorker() { m_watcher.waitForFinished(); }

}  // namespace dm
