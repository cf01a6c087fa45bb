#include "widgets/SolutionListModel.h"

#include <algorithm>
#include <utility>

#include <QFont>

namespace dm {

SolutionListModel::SolutionListModel(QObject* parent) : QAbstractTableModel(parent) {}

void SolutionListModel::setSolutions(std::vector<ProjectSolution> solutions) {
  beginResetModel();
  m_solutions = std::move(solutions);
  m_compared.assign(m_solutions.size(), false);
  endResetModel();
  Q_EMIT compareChanged();
}

void SolutionListModel::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  Q_EMIT headerDataChanged(Qt::Horizontal, Capacity, Capacity);
  if (!m_solutions.empty()) Q_EMIT dataChanged(index(0, Capacity), index(rowCount() - 1, Capacity));
}

std::string SolutionListModel::uniqueName(const std::string& base) const {
  auto taken = [this](const std::string& n) {
    return std::any_of(m_solutions.begin(), m_solutions.end(), [&](const ProjectSolution& s) { return s.name == n; });
  };
  if (!taken(base)) return base;
  for (int k = 2;; ++k)
    if (const std::string n = base + " " + std::to_string(k); !taken(n)) return n;
}

int SolutionListModel::duplicate(int row) {
  if (!valid(row)) return -1;
  ProjectSolution copy = m_solutions[static_cast<std::size_t>(row)];
  std::string name;
  for (int k = 1;; ++k)
    if (name = "by inspection " + std::to_string(k); uniqueName(name) == name) break;
  copy.name = name;
  copy.method = "inspection";
  copy.preferred = false;
  const int at = row + 1;
  beginInsertRows({}, at, at);
  m_solutions.insert(m_solutions.begin() + at, std::move(copy));
  m_compared.insert(m_compared.begin() + at, false);
  endInsertRows();
  Q_EMIT solutionsEdited();
  return at;
}

bool SolutionListModel::rename(int row, const QString& name) {
  const std::string n = name.trimmed().toStdString();
  if (!valid(row) || n.empty()) return false;
  auto& s = m_solutions[static_cast<std::size_t>(row)];
  if (s.name == n) return true;
  if (uniqueName(n) != n) return false;
  s.name = n;
  Q_EMIT dataChanged(index(row, Name), index(row, Name));
  Q_EMIT solutionsEdited();
  return true;
}

bool SolutionListModel::remove(int row) {
  if (!valid(row)) return false;
  const bool wasCompared = m_compared[static_cast<std::size_t>(row)];
  beginRemoveRows({}, row, row);
  m_solutions.erase(m_solutions.begin() + row);
  m_compared.erase(m_compared.begin() + row);
  endRemoveRows();
  Q_EMIT solutionsEdited();
  if (wasCompared) Q_EMIT compareChanged();
  return true;
}

bool SolutionListModel::setPreferred(int row) {
  if (!valid(row)) return false;
  for (std::size_t k = 0; k < m_solutions.size(); ++k) m_solutions[k].preferred = static_cast<int>(k) == row;
  Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
  Q_EMIT solutionsEdited();
  return true;
}

int SolutionListModel::append(ProjectSolution solution) {
  solution.name = uniqueName(solution.name.empty() ? std::string("solution") : solution.name);
  const auto engine = [](const ProjectSolution& s) { return s.method == "auto" || s.method == "thesis"; };
  const auto preferred =
      std::find_if(m_solutions.begin(), m_solutions.end(), [](const ProjectSolution& s) { return s.preferred; });
  solution.preferred =
      preferred == m_solutions.end() || (engine(*preferred) && engine(solution) && preferred->hasResults &&
                                         solution.hasResults && solution.quality.quality < preferred->quality.quality);
  if (solution.preferred && preferred != m_solutions.end()) {
    preferred->preferred = false;
    const int row = static_cast<int>(preferred - m_solutions.begin());
    Q_EMIT dataChanged(index(row, 0), index(row, columnCount() - 1));
  }
  const int at = rowCount();
  beginInsertRows({}, at, at);
  m_solutions.push_back(std::move(solution));
  m_compared.push_back(false);
  endInsertRows();
  Q_EMIT solutionsEdited();
  return at;
}

void SolutionListModel::setCompared(int row, bool on) {
  if (!valid(row) || m_compared[static_cast<std::size_t>(row)] == on) return;
  m_compared[static_cast<std::size_t>(row)] = on;
  Q_EMIT dataChanged(index(row, Compare), index(row, Compare), {Qt::CheckStateRole});
  Q_EMIT compareChanged();
}

std::vector<ProjectSolution> SolutionListModel::compared() const {
  std::vector<ProjectSolution> out;
  for (std::size_t k = 0; k < m_solutions.size(); ++k)
    if (m_compared[k]) out.push_back(m_solutions[k]);
  return out;
}

int SolutionListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_solutions.size());
}

int SolutionListModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant SolutionListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || !valid(index.row())) return {};
  const auto row = static_cast<std::size_t>(index.row());
  const ProjectSolution& s = m_solutions[row];
  const double unit = m_system == units::System::US ? units::kip : units::kN;
  switch (index.column()) {
    case Compare:
      if (role == Qt::CheckStateRole) return m_compared[row] ? Qt::Checked : Qt::Unchecked;
      if (role == Qt::ToolTipRole) return QStringLiteral("Compare as an overlay");
      return {};
    case Name:
      if (role == Qt::DisplayRole)
        return s.preferred ? QStringLiteral("\u2605 %1").arg(QString::fromStdString(s.name))
                           : QString::fromStdString(s.name);
      if (role == Qt::EditRole) return QString::fromStdString(s.name);
      if (role == Qt::FontRole && s.preferred) {
        QFont f;
        f.setBold(true);
        return f;
      }
      if (role == Qt::ToolTipRole && s.preferred) return QStringLiteral("Preferred solution of the blow");
      return {};
    case Method:
      return role == Qt::DisplayRole ? QVariant(QString::fromStdString(s.method)) : QVariant();
    case Capacity:
      if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
      if (!s.hasResults) return role == Qt::DisplayRole ? QVariant(QStringLiteral("\u2014")) : QVariant();
      if (role == Qt::UserRole) return s.capacity() / unit;
      if (role == Qt::DisplayRole)
        return QString::number(s.capacity() / unit, 'f', m_system == units::System::US ? 1 : 0);
      return {};
    case Quality:
      if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
      if (!s.hasResults) return role == Qt::DisplayRole ? QVariant(QStringLiteral("\u2014")) : QVariant();
      if (role == Qt::UserRole) return s.quality.quality;
      if (role == Qt::DisplayRole) return QString::number(s.quality.quality, 'f', 4);
      return {};
    default:
      return {};
  }
}

bool SolutionListModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || !valid(index.row())) return false;
  if (index.column() == Compare && role == Qt::CheckStateRole) {
    setCompared(index.row(), value.toInt() == Qt::Checked);
    return true;
  }
  if (index.column() == Name && role == Qt::EditRole) return rename(index.row(), value.toString());
  return false;
}

Qt::ItemFlags SolutionListModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.column() == Compare) f |= Qt::ItemIsUserCheckable;
  if (index.column() == Name) f |= Qt::ItemIsEditable;
  return f;
}

QVariant SolutionListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole || orientation != Qt::Horizontal) return {};
  switch (section) {
    case Compare:
      return QStringLiteral("Show");  // overlaid on the plots; "Overlay" squeezed the names at 1366 x 768
    case Name:
      return QStringLiteral("Solution");
    case Method:
      return QStringLiteral("Method");
    case Capacity:
      return QStringLiteral("R_o (%1)")
          .arg(m_system == units::System::US ? QStringLiteral("kip") : QStringLiteral("kN"));
    case Quality:
      return QStringLiteral("MQ");
    default:
      return {};
  }
}

}  // namespace dm
