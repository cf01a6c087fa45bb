#include "widgets/ResistanceTableModel.h"

#include <cmath>

#include <QBrush>
#include <QColor>

#include "widgets/Palette.h"

namespace dm {

namespace {

constexpr bool isUS(units::System s) { return s == units::System::US; }

}  // namespace

ResistanceTableModel::ResistanceTableModel(InspectionSession* session, QObject* parent)
    : QAbstractTableModel(parent), m_session(session) {
  connect(m_session, &InspectionSession::blowChanged, this, &ResistanceTableModel::refreshAll);
  connect(m_session, &InspectionSession::solutionChanged, this, &ResistanceTableModel::refreshValues);
  connect(m_session, &InspectionSession::lockChanged, this,
          [this](int e) { Q_EMIT dataChanged(index(e, 0), index(e, ColumnCount - 1)); });
}

int ResistanceTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : m_session->elements();
}

int ResistanceTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

std::optional<ResistanceField> ResistanceTableModel::fieldOf(int column) {
  switch (column) {
    case UltimateColumn:
      return ResistanceField::Ultimate;
    case QuakeColumn:
      return ResistanceField::Quake;
    case DampingColumn:
      return ResistanceField::Damping;
    default:
      return std::nullopt;
  }
}

int ResistanceTableModel::columnOf(ResistanceField field) {
  switch (field) {
    case ResistanceField::Quake:
      return QuakeColumn;
    case ResistanceField::Damping:
      return DampingColumn;
    case ResistanceField::Ultimate:
      break;
  }
  return UltimateColumn;
}

double ResistanceTableModel::factor(int column) const {
  const bool us = isUS(m_system);
  switch (column) {
    case DepthColumn:
      return us ? units::ft : 1.0;
    case UltimateColumn:
      return us ? units::kip : units::kN;
    case QuakeColumn:
      return us ? units::inch : 1.0e-3;
    case DampingColumn:
      switch (m_damping) {
        case DampingDisplay::SmithJ:
          return us ? 1.0 / units::ft : 1.0;  // SI J (s/m) of one s/ft
        case DampingDisplay::Dimensionless:
          return m_session->hasBlow() ? m_session->model().forward().blow().impedance_Nspm : 1.0;  // d = (dc/EA) EA/c
        case DampingDisplay::Coefficient:
          break;
      }
      return us ? units::kipPerFtPerS : units::kN;
    default:
      return 1.0;
  }
}

QString ResistanceTableModel::unitLabel(int column) const {
  const bool us = isUS(m_system);
  switch (column) {
    case DepthColumn:
      return us ? QStringLiteral("ft") : QStringLiteral("m");
    case UltimateColumn:
      return us ? QStringLiteral("kip") : QStringLiteral("kN");
    case QuakeColumn:
      return us ? QStringLiteral("in") : QStringLiteral("mm");
    case DampingColumn:
      switch (m_damping) {
        case DampingDisplay::SmithJ:
          return us ? QStringLiteral("s/ft") : QStringLiteral("s/m");
        case DampingDisplay::Dimensionless:
          return QString();
        case DampingDisplay::Coefficient:
          break;
      }
      return us ? QStringLiteral("kip\u00B7s/ft") : QStringLiteral("kN\u00B7s/m");
    default:
      return QString();
  }
}

std::optional<double> ResistanceTableModel::displayValue(int row, int column) const {
  const InspectionModel& m = m_session->model();
  const SoilParameters& s = m.soil();
  switch (column) {
    case DepthColumn:
      return m.elementDepth(row) / factor(column);
    case UltimateColumn:
      return s.ultimate_N(row) / factor(column);
    case QuakeColumn:
      return s.quake_m(row) / factor(column);
    case DampingColumn:
      if (m_damping == DampingDisplay::SmithJ) {
        if (!(s.ultimate_N(row) > 0.0)) return std::nullopt;  // J = d / S0 is undefined without S0
        return s.damping_Nspm(row) / s.ultimate_N(row) / factor(column);
      }
      return s.damping_Nspm(row) / factor(column);
    default:
      return std::nullopt;
  }
}

QVariant ResistanceTableModel::data(const QModelIndex& idx, int role) const {
  if (!idx.isValid() || !m_session->hasBlow() || idx.row() >= rowCount()) return {};
  const int row = idx.row();
  const int col = idx.column();
  if (col == LockColumn) {
    if (role == Qt::CheckStateRole) return m_session->isLocked(row) ? Qt::Checked : Qt::Unchecked;
    if (role == Qt::ToolTipRole) return tr("Locked elements are not changed by bar drags or moves of resistance");
    return {};
  }
  if (role == Qt::BackgroundRole && m_session->isLocked(row)) return QBrush(palette::kLockedRow);
  if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role == kSIRole) {
    const SoilParameters& s = m_session->soil();
    switch (col) {
      case DepthColumn:
        return m_session->model().elementDepth(row);
      case UltimateColumn:
        return s.ultimate_N(row);
      case QuakeColumn:
        return s.quake_m(row);
      case DampingColumn:
        return s.damping_Nspm(row);
      default:
        return {};
    }
  }
  const std::optional<double> v = displayValue(row, col);
  if (role == Qt::EditRole) return v ? QVariant(*v) : QVariant();
  if (role != Qt::DisplayRole) return {};
  if (!v) return QStringLiteral("\u2013");
  const bool us = isUS(m_system);
  int decimals = 2;
  switch (col) {
    case DepthColumn:
      decimals = us ? 1 : 2;
      break;
    case UltimateColumn:
      decimals = us ? 2 : 1;
      break;
    case QuakeColumn:
      decimals = us ? 3 : 2;
      break;
    case DampingColumn:
      decimals = m_damping == DampingDisplay::Coefficient ? (us ? 3 : 2) : 3;
      break;
    default:
      break;
  }
  return QString::number(*v, 'f', decimals);
}

bool ResistanceTableModel::setData(const QModelIndex& idx, const QVariant& value, int role) {
  if (!idx.isValid() || !m_session->hasBlow() || idx.row() >= rowCount()) return false;
  const int row = idx.row();
  if (idx.column() == LockColumn) {
    if (role != Qt::CheckStateRole) return false;
    m_session->setLocked(row, value.toInt() == Qt::Checked);
    return true;
  }
  const std::optional<ResistanceField> field = fieldOf(idx.column());
  if (!field || role != Qt::EditRole) return false;
  bool ok = false;
  const double v = value.toDouble(&ok);
  if (!ok || !std::isfinite(v) || v < 0.0) return false;
  double si = v * factor(idx.column());
  if (*field == ResistanceField::Damping && m_damping == DampingDisplay::SmithJ) {
    const double s0 = m_session->soil().ultimate_N(row);
    if (!(s0 > 0.0)) return false;
    si *= s0;  // d = J S0
  }
  return m_session->setValue(row, *field, si);  // the session signals the change
}

Qt::ItemFlags ResistanceTableModel::flags(const QModelIndex& idx) const {
  if (!idx.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (idx.column() == LockColumn) return f | Qt::ItemIsUserCheckable;
  if (!fieldOf(idx.column())) return f;
  if (idx.column() == DampingColumn && m_damping == DampingDisplay::SmithJ && m_session->hasBlow() &&
      !(m_session->soil().ultimate_N(idx.row()) > 0.0))
    return f;
  return f | Qt::ItemIsEditable;
}

QVariant ResistanceTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation == Qt::Vertical) {
    if (role == Qt::DisplayRole) {
      const bool toe = section == rowCount() - 1;
      return toe ? tr("%1 toe").arg(section + 1) : QString::number(section + 1);
    }
    if (role == Qt::ToolTipRole) return tr("Soil element %1 (thesis numbering, 1 = top)").arg(section + 1);
    return {};
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case DepthColumn:
        return tr("Depth of the element's lower end below the gauges");
      case UltimateColumn:
        return tr("Static ultimate resistance S0 (dynamic shear, S_p excluded)");
      case QuakeColumn:
        return tr("Quake q: displacement at which S0 is reached");
      case DampingColumn:
        return tr("Damping: coefficient d, Smith J = d/S0 or dimensionless d\u00B7c/EA");
      case LockColumn:
        return tr("Lock against bar drags and moves of resistance");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  QString name;
  switch (section) {
    case DepthColumn:
      name = tr("Depth");
      break;
    case UltimateColumn:
      name = tr("S\u2080");
      break;
    case QuakeColumn:
      name = tr("Quake");
      break;
    case DampingColumn:
      name = m_damping == DampingDisplay::SmithJ          ? tr("Smith J")
             : m_damping == DampingDisplay::Dimensionless ? tr("d\u00B7c/EA")
                                                          : tr("Damping d");
      break;
    case LockColumn:
      return tr("Lock");
    default:
      return {};
  }
  // Name and unit on two lines: "Damping d (kN\u00B7s/m)" on one line was clipped in the editor at 1366x768,
  // and widening that column clipped the others (issue #20).
  const QString unit = unitLabel(section);
  return unit.isEmpty() ? tr("%1\n(\u2013)").arg(name) : tr("%1\n(%2)").arg(name, unit);
}

void ResistanceTableModel::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  Q_EMIT headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
  refreshValues();
}

void ResistanceTableModel::setDampingDisplay(DampingDisplay mode) {
  if (mode == m_damping) return;
  m_damping = mode;
  Q_EMIT headerDataChanged(Qt::Horizontal, DampingColumn, DampingColumn);
  if (rowCount() > 0) Q_EMIT dataChanged(index(0, DampingColumn), index(rowCount() - 1, DampingColumn));
}

void ResistanceTableModel::refreshValues() {
  if (rowCount() > 0) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

void ResistanceTableModel::refreshAll() {
  beginResetModel();
  endResetModel();
}

}  // namespace dm
