#include "widgets/CandidateTableModel.h"

#include <cmath>
#include <cstddef>
#include <utility>

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QStringList>

#include "widgets/Palette.h"
#include "widgets/ViewUnits.h"

namespace dm {

namespace {

//! Display factor (SI per display unit) and unit name of an effect parameter.
std::pair<double, QString> displayUnit(const EffectParameter& p, const ViewUnits& u) {
  if (p.unit == "s") return {units::ms, QStringLiteral("ms")};
  // Depths along the pile in m (ft), small lengths such as a toe gap in mm (in).
  if (p.unit == "m")
    return p.depthFraction ? std::make_pair(u.depth, u.depthName) : std::make_pair(u.small, u.smallName);
  return {1.0, QString::fromStdString(p.unit)};
}

}  // namespace

CandidateTableModel::CandidateTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void CandidateTableModel::setDiagnosis(std::shared_ptr<const Diagnosis> diagnosis) {
  beginResetModel();
  m_diagnosis = std::move(diagnosis);
  m_rows.clear();
  if (m_diagnosis)
    for (std::size_t r = 0; r < m_diagnosis->rounds.size(); ++r)
      for (std::size_t i = 0; i < m_diagnosis->rounds[r].candidates.size(); ++i)
        m_rows.push_back({static_cast<int>(r), static_cast<int>(i)});
  endResetModel();
}

void CandidateTableModel::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  if (!m_rows.empty()) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
  Q_EMIT headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
}

const CandidateResult* CandidateTableModel::candidate(int row) const {
  if (!m_diagnosis || row < 0 || row >= rowCount()) return nullptr;
  const Row& r = m_rows[static_cast<std::size_t>(row)];
  return &m_diagnosis->rounds[static_cast<std::size_t>(r.round)].candidates[static_cast<std::size_t>(r.index)];
}

int CandidateTableModel::roundOf(int row) const {
  if (row < 0 || row >= rowCount()) return 0;
  return m_rows[static_cast<std::size_t>(row)].round + 1;
}

bool CandidateTableModel::isChosen(int row) const {
  if (!m_diagnosis || row < 0 || row >= rowCount()) return false;
  const Row& r = m_rows[static_cast<std::size_t>(row)];
  return m_diagnosis->rounds[static_cast<std::size_t>(r.round)].chosen == r.index;
}

QString CandidateTableModel::parameterText(const ModelEffect& effect, units::System system) {
  const EffectInfo& info = effectInfo(effect.kind);
  if (info.parameters.empty()) return tr("(none)");
  const ViewUnits u(system);
  QStringList parts;
  for (std::size_t k = 0; k < info.parameters.size() && k < effect.values.size(); ++k) {
    const EffectParameter& p = info.parameters[k];
    const auto [factor, unit] = displayUnit(p, u);
    const double v = effect.values[k] / factor;
    // Three significant digits, without exponent for the usual magnitudes.
    const int decimals = std::fabs(v) >= 100.0 ? 0 : std::fabs(v) >= 10.0 ? 1 : std::fabs(v) >= 1.0 ? 2 : 3;
    QString text = QStringLiteral("%1 = %2").arg(QString::fromStdString(p.name)).arg(v, 0, 'f', decimals);
    if (!unit.isEmpty()) text += QLatin1Char(' ') + unit;
    parts << text;
  }
  return parts.join(QStringLiteral(", "));
}

QString CandidateTableModel::effectsText(const ModelEffects& effects, units::System system) {
  if (effects.empty()) return tr("none");
  QStringList parts;
  for (const ModelEffect& e : effects.effects()) {
    QString text = QString::fromLatin1(toString(e.kind));
    if (!effectInfo(e.kind).parameters.empty()) text += QStringLiteral(" (%1)").arg(parameterText(e, system));
    parts << text;
  }
  return parts.join(QStringLiteral(" + "));
}

int CandidateTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int CandidateTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumnCount; }

QVariant CandidateTableModel::data(const QModelIndex& index, int role) const {
  const CandidateResult* c = index.isValid() ? candidate(index.row()) : nullptr;
  if (!c) return {};
  const bool chosen = isChosen(index.row());
  switch (role) {
    case kChosenRole:
      return chosen;
    case kRoundRole:
      return roundOf(index.row());
    case kIndexRole:
      return m_rows[static_cast<std::size_t>(index.row())].index;
    case Qt::FontRole:
      if (chosen) {
        QFont f;
        f.setBold(true);
        return f;
      }
      return {};
    case Qt::BackgroundRole:
      return chosen ? QVariant(QBrush(palette::kChosenRow)) : QVariant();
    case Qt::TextAlignmentRole:
      return index.column() == kEffect || index.column() == kParameters ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                                                        : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole: {
      const EffectInfo& info = effectInfo(c->effect.kind);
      QString tip = QString::fromStdString(info.name + ": " + info.description);
      for (const EffectParameter& p : info.parameters)
        tip += QStringLiteral("\n") + QString::fromStdString(p.plausible);
      tip += tr("\nFitted: %1").arg(parameterText(c->effect, m_system));
      tip += tr("\nMQ after the refit %1; removes %2 % of this round's gap.")
                 .arg(c->matchQuality, 0, 'f', 4)
                 .arg(100.0 * c->roundImprovement, 0, 'f', 1);
      if (chosen) tip += tr("\nAdded to the model in round %1.").arg(roundOf(index.row()));
      return tip;
    }
    case Qt::DisplayRole:
      break;
    default:
      return {};
  }
  const ViewUnits u(m_system);
  switch (index.column()) {
    case kRound:
      return roundOf(index.row());
    case kEffect:
      return QString::fromLatin1(toString(c->effect.kind));
    case kParameters:
      return parameterText(c->effect, m_system);
    case kImprovement:
      return QStringLiteral("%1 %").arg(100.0 * c->improvement, 0, 'f', 1);
    case kScore:
      return QString::number(c->score, 'f', 1);
    case kSignificant:
      return chosen ? tr("added") : c->significant ? tr("yes") : tr("no");
    case kCapacity:
      return QString::number(c->solution.capacity() / u.force, 'f', 0);
    default:
      return {};
  }
}

QVariant CandidateTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return QAbstractTableModel::headerData(section, orientation, role);
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case kImprovement:
        return tr("Removed: share of the baseline gap removed: 1 \u2212 MQ / MQ baseline");
      case kScore:
        return tr("Score: BIC gain over the round's model, with a penalty per added parameter (> 10: strong evidence)");
      case kCapacity:
        return tr("Capacity R_o = S_o + S_p of the refit");
      case kSignificant:
        return tr("Significant: score above the threshold and enough of the round's gap removed");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  const ViewUnits u(m_system);
  switch (section) {
    case kRound:
      return tr("Round");
    case kEffect:
      return tr("Effect");
    case kParameters:
      return tr("Fitted parameters");
    case kImprovement:
      return tr("Removed");
    case kScore:
      return tr("BIC gain");
    case kSignificant:
      return tr("Signif.");
    case kCapacity:
      return tr("R_o (%1)").arg(u.forceName);
    default:
      return {};
  }
}

}  // namespace dm
