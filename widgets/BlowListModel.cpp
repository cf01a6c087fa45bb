#include "widgets/BlowListModel.h"

#include <algorithm>
#include <exception>
#include <utility>

#include <QFileInfo>

#include "quality/QualityScreen.h"
#include "record/Conditioning.h"
#include "widgets/StatusLight.h"

namespace dm {

namespace {
double forceUnit(units::System s) { return s == units::System::US ? units::kip : units::kN; }
QString forceName(units::System s) { return s == units::System::US ? QStringLiteral("kip") : QStringLiteral("kN"); }

}  // namespace

BlowSummary BlowSummary::of(const ProjectBlow& blow, int index) {
  BlowSummary s;
  s.id = QString::fromStdString(blow.record.blow);
  if (s.id.isEmpty()) s.id = QString::fromStdString(blow.record.name);
  if (s.id.isEmpty()) s.id = QFileInfo(QString::fromStdString(blow.recordPath)).completeBaseName();
  if (s.id.isEmpty()) s.id = QStringLiteral("blow %1").arg(index + 1);
  s.solutions = static_cast<int>(blow.solutions.size());
  if (const ProjectSolution* p = blow.preferredSolution(); p && p->hasResults) {
    s.capacity_N = p->capacity();
    if (Solution::knownRange(
            p->capacityRange_N)) {  // a range is known only where near-equivalent matches were searched
      s.rangeLow_N = p->capacityRange_N[0];
      s.rangeHigh_N = p->capacityRange_N[1];
    }
    s.maxDamping_N = p->maxDamping_N;
    s.quality = p->quality.quality;
  }
  // The screening is a few milliseconds per blow (QualityBench); a blow that cannot be conditioned is not
  // screened (its markers are reported where it is shown).
  try {
    const ConditioningParams cp = blow.conditioning();
    ScreenOptions so;
    so.conditioning = cp;
    so.finalSet_m = cp.finalSet_m;
    const QualityReport r = QualityScreen().screen(blow.record, condition(blow.record, cp), so);
    s.dataQuality = r.overall();
    const std::string flagged = r.summary(r.overall());
    s.dataQualityText = QString::fromStdString(toString(r.overall())) +
                        (flagged.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(flagged)));
  } catch (const std::exception&) {
    s.dataQuality.reset();
  }
  return s;
}

BlowSummary BlowSummary::of(const SiteBlowSummary& blow) {
  BlowSummary s;
  s.id = QString::number(blow.number);
  s.capacity_N = blow.capacity_N;
  s.quality = blow.matchQuality;
  s.solutions = blow.hasResult ? 1 : 0;  // at least; the listing counts no solutions
  s.dataQuality = blow.dataQuality;
  if (blow.dataQuality) s.dataQualityText = QString::fromStdString(toString(*blow.dataQuality));
  s.depth_m = blow.depth_m;
  return s;
}

BlowListModel::BlowListModel(QObject* parent) : QAbstractTableModel(parent) {}

void BlowListModel::setBlows(std::vector<BlowSummary> blows) {
  beginResetModel();
  m_blows = std::move(blows);
  m_hasDepths = std::any_of(m_blows.begin(), m_blows.end(), [](const BlowSummary& b) { return b.depth_m.has_value(); });
  m_hasMaxDamping =
      std::any_of(m_blows.begin(), m_blows.end(), [](const BlowSummary& b) { return b.maxDamping_N.has_value(); });
  endResetModel();
}

void BlowListModel::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  Q_EMIT headerDataChanged(Qt::Horizontal, Capacity, Depth);
  if (!m_blows.empty()) Q_EMIT dataChanged(index(0, Capacity), index(rowCount() - 1, Depth));
}

int BlowListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_blows.size());
}

int BlowListModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant BlowListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const BlowSummary& b = m_blows[static_cast<std::size_t>(index.row())];
  if (role == Qt::TextAlignmentRole)
    return index.column() == Id ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (index.column() == Id) {
    if (role == Qt::DisplayRole) return b.id;
    const bool flagged = b.dataQuality && *b.dataQuality != QualityStatus::Pass;
    if (role == Qt::DecorationRole && flagged) return statusLight(statusColor(*b.dataQuality), 12);
    if (role == Qt::ToolTipRole && b.dataQuality) return QStringLiteral("Data quality: %1").arg(b.dataQualityText);
    return {};
  }
  std::optional<double> v;
  int digits = 0;
  switch (index.column()) {
    case Capacity:
      if (b.capacity_N) v = *b.capacity_N / forceUnit(m_system);
      digits = m_system == units::System::US ? 1 : 0;
      break;
    case MaxDamping:
      if (b.maxDamping_N) v = *b.maxDamping_N / forceUnit(m_system);
      digits = m_system == units::System::US ? 1 : 0;
      break;
    case Quality:
      v = b.quality;
      digits = 4;
      break;
    case Depth:
      if (b.depth_m) v = *b.depth_m / (m_system == units::System::US ? units::ft : 1.0);
      digits = 2;
      break;
    default:
      break;
  }
  if (role == Qt::UserRole) return v ? QVariant(*v) : QVariant();
  if (role == Qt::DisplayRole)
    return v ? QVariant(QString::number(*v, 'f', digits)) : QVariant(QStringLiteral("\u2014"));
  return {};
}

QVariant BlowListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case Id:
      return QStringLiteral("Blow");
    case Capacity:
      return QStringLiteral("R_o (%1)").arg(forceName(m_system));
    case MaxDamping:
      return QStringLiteral("max D (%1)").arg(forceName(m_system));
    case Quality:
      return QStringLiteral("MQ");
    case Depth:
      return m_system == units::System::US ? QStringLiteral("depth (ft)") : QStringLiteral("depth (m)");
    default:
      return {};
  }
}

}  // namespace dm
