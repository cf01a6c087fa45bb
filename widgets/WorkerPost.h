#pragma once
//! \file WorkerPost.h
//! How the runners' workers hand things to the GUI thread: queued calls on a guarded receiver, never a
//! widget touched from the worker.

#include <atomic>
#include <memory>
#include <string>
#include <utility>

#include <QMetaObject>
#include <QPointer>
#include <QString>

#include "common/Progress.h"

namespace dm {

//! Calls \p f(receiver) on \p receiver's thread (queued), unless the receiver is gone by then.
template <class T, class F>
void postTo(const QPointer<T>& receiver, F f) {
  if (!receiver) return;
  QMetaObject::invokeMethod(
      receiver.data(),
      [receiver, f = std::move(f)]() mutable {
        if (receiver) f(receiver.data());
      },
      Qt::QueuedConnection);
}

//! A worker's Progress: cancelled by \p flag (atomic: the engine polls it from its own threads too), and
//! each report posted to \p receiver as progressChanged(fraction, text).
template <class T>
Progress workerProgress(const QPointer<T>& receiver, const std::shared_ptr<std::atomic<bool>>& flag) {
  Progress progress;
  progress.isCancelled = [flag] { return flag->load(); };
  progress.report = [receiver](double fraction, const std::string& message) {
    postTo(receiver,
           [fraction, text = QString::fromStdString(message)](T* r) { Q_EMIT r->progressChanged(fraction, text); });
  };
  return progress;
}

}  // namespace dm
