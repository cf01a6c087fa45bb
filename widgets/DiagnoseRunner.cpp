#include "widgets/DiagnoseRunner.h"

namespace dm {

DiagnoseRunner::DiagnoseRunner(QObject* parent)
    : EngineJob<Diagnosis>([](const Diagnosis& d) { return d.status == DiagnosisStatus::Cancelled; }, parent) {}

bool DiagnoseRunner::start(const BlowSignals& blow, const DiagnoseParams& params) {
  if (isRunning()) return false;
  return EngineJob<Diagnosis>::start(
      [blow, params](const Progress& progress) { return diagnose(blow, params, &progress); });
}

}  // namespace dm
