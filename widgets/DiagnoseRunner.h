#pragma once
//! \file DiagnoseRunner.h
//! Runs dm::diagnose (the "doctor") on a worker thread: an EngineJob<Diagnosis>.

#include <memory>

#include <QObject>

#include "diagnose/Diagnoser.h"
#include "diagnose/Diagnosis.h"
#include "record/BlowSignals.h"
#include "widgets/EngineJob.h"

namespace dm {

//! One diagnosis at a time, off the GUI thread (EngineJob: progressChanged(), finished() and failed() on this
//! object's thread, cancel()). On cancel diagnose() stops at its next candidate and returns with
//! DiagnosisStatus::Cancelled.
class DiagnoseRunner : public EngineJob<Diagnosis> {
  Q_OBJECT

 public:
  //! An idle runner.
  explicit DiagnoseRunner(QObject* parent = nullptr);

  //! Starts diagnosing \p blow (copied) with \p params. Returns false (and does nothing) when a diagnosis is
  //! already running.
  bool start(const BlowSignals& blow, const DiagnoseParams& params = {});
  //! The result to keep: the last diagnosis that ran to the end. A cancelled run does not replace it; only while
  //! no run has completed yet does the last cancelled run stand in (its status says Cancelled).
  [[nodiscard]] const std::shared_ptr<const Diagnosis>& lastDiagnosis() const { return lastResult(); }
  //! The diagnosis of the most recent run, complete or cancelled (empty before the first one).
  [[nodiscard]] const std::shared_ptr<const Diagnosis>& lastRunDiagnosis() const { return lastRunResult(); }
};

}  // namespace dm
