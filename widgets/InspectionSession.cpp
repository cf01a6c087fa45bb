#include "widgets/InspectionSession.h"

#include <cmath>
#include <stdexcept>

#include <QUndoStack>

#include "widgets/EditEffectsCommand.h"
#include "widgets/EditResistanceCommand.h"

namespace dm {

namespace {

Eigen::VectorXd& fieldOf(SoilParameters& soil, ResistanceField field) {
  switch (field) {
    case ResistanceField::Quake:
      return soil.quake_m;
    case ResistanceField::Damping:
      return soil.damping_Nspm;
    case ResistanceField::Ultimate:
      break;
  }
  return soil.ultimate_N;
}

QString fieldName(ResistanceField field) {
  switch (field) {
    case ResistanceField::Quake:
      return QStringLiteral("quake");
    case ResistanceField::Damping:
      return QStringLiteral("damping");
    case ResistanceField::Ultimate:
      break;
  }
  return QStringLiteral("S0");
}

//! An element that receives static resistance needs a quake (SoilParameters::validate); automatic
//! solutions leave it 0 where S0 = 0, so it takes the nearest positive one (or 2.54 mm, the thesis's 0.1 in).
void ensureQuake(SoilParameters& soil, int e) {
  if (soil.ultimate_N(e) <= 0.0 || soil.quake_m(e) > 0.0) return;
  for (int d = 1; d < soil.size(); ++d) {
    for (const int k : {e - d, e + d}) {
      if (k >= 0 && k < soil.size() && soil.quake_m(k) > 0.0) {
        soil.quake_m(e) = soil.quake_m(k);
        return;
      }
    }
  }
  soil.quake_m(e) = 2.54e-3;
}

}  // namespace

InspectionSession::InspectionSession(QObject* parent) : QObject(parent), m_stack(new QUndoStack(this)) {}

InspectionSession::~InspectionSession() {
  // The commands call restore() on this session; drop them before the model goes.
  m_stack->clear();
}

void InspectionSession::setBlow(const BlowSignals& blow, const SoilParameters& soil, double precompression_N,
                                const InspectionModelParams& params) {
  auto model = std::make_unique<InspectionModel>(blow, soil, precompression_N, params);
  m_stack->clear();
  m_model = std::move(model);
  m_locks = QVector<bool>(m_model->elements(), false);
  Q_EMIT blowChanged();
}

const InspectionModel& InspectionSession::model() const {
  if (!m_model) throw std::logic_error("InspectionSession: no blow");
  return *m_model;
}

const ModelEffects& InspectionSession::effects() const {
  static const ModelEffects none;
  return m_model ? m_model->effects() : none;
}

bool InspectionSession::isLocked(int e) const { return e >= 0 && e < m_locks.size() && m_locks[e]; }

void InspectionSession::setLocked(int e, bool locked) {
  if (e < 0 || e >= m_locks.size()) throw std::out_of_range("InspectionSession::setLocked: element out of range");
  if (m_locks[e] == locked) return;
  m_locks[e] = locked;
  Q_EMIT lockChanged(e);
}

bool InspectionSession::setValue(int e, ResistanceField field, double value_SI) {
  if (!validElement(e) || !std::isfinite(value_SI) || value_SI < 0.0) return false;
  SoilParameters next = soil();
  fieldOf(next, field)(e) = value_SI;
  ensureQuake(next, e);
  return applySoil(next, QStringLiteral("Set %1 of element %2").arg(fieldName(field)).arg(e + 1));
}

bool InspectionSession::nudge(int e, ResistanceField field, double fraction) {
  if (!validElement(e) || !std::isfinite(fraction) || fraction <= -1.0) return false;
  SoilParameters next = soil();
  fieldOf(next, field)(e) *= 1.0 + fraction;
  const int key = 3 * e + static_cast<int>(field);
  return applySoil(next, QStringLiteral("Nudge %1 of element %2").arg(fieldName(field)).arg(e + 1), key);
}

bool InspectionSession::dragUltimate(int e, double ultimate_N) {
  if (!validElement(e) || isLocked(e) || !std::isfinite(ultimate_N) || ultimate_N < 0.0) return false;
  SoilParameters next = soil();
  next.ultimate_N(e) = ultimate_N;
  ensureQuake(next, e);
  return applySoil(next, QStringLiteral("Drag S0 of element %1").arg(e + 1));
}

bool InspectionSession::moveShear(int from, int to, double amount_N) {
  if (!validElement(from) || !validElement(to) || from == to || isLocked(from) || isLocked(to)) return false;
  if (!std::isfinite(amount_N) || amount_N <= 0.0 || amount_N > soil().ultimate_N(from)) return false;
  SoilParameters next = soil();
  next.ultimate_N(from) -= amount_N;
  next.ultimate_N(to) += amount_N;
  if (next.quake_m(to) <= 0.0) next.quake_m(to) = next.quake_m(from);
  ensureQuake(next, to);
  return applySoil(
      next,
      QStringLiteral("Move %1 kN from element %2 to %3").arg(amount_N / 1e3, 0, 'f', 1).arg(from + 1).arg(to + 1));
}

bool InspectionSession::applySoil(const SoilParameters& next, const QString& text, int mergeKey) {
  if (!m_model || next.size() != m_model->elements()) return false;
  try {
    next.validate();
  } catch (const std::invalid_argument&) {
    return false;
  }
  if (EditResistanceCommand::identical(next, soil())) return false;
  m_stack->push(new EditResistanceCommand(this, soil(), next, text, mergeKey));
  return true;
}

bool InspectionSession::applyEffects(const ModelEffects& next, const QString& text, int mergeKey) {
  if (!m_model) return false;
  try {
    for (const ModelEffect& e : next.effects()) e.validate(m_model->pileLength());
  } catch (const std::invalid_argument&) {
    return false;
  }
  if (EditEffectsCommand::identical(next, effects())) return false;
  m_stack->push(new EditEffectsCommand(this, effects(), next, text, mergeKey));
  return true;
}

void InspectionSession::restoreEffects(const ModelEffects& next) {
  if (!m_model) throw std::logic_error("InspectionSession: no blow");
  m_model->setEffects(next);
  Q_EMIT effectsChanged();
  Q_EMIT solutionChanged();
}

void InspectionSession::restore(const SoilParameters& next) {
  if (!m_model) throw std::logic_error("InspectionSession: no blow");
  m_model->setSoil(next);
  Q_EMIT solutionChanged();
}

}  // namespace dm
