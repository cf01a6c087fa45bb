#include "widgets/ImportPreviewModel.h"

#include <algorithm>

#include <QBrush>
#include <QColor>
#include <QFont>

#include "widgets/Palette.h"

namespace dm {

ImportPreviewModel::ImportPreviewModel(QObject* parent) : QAbstractTableModel(parent) {}

void ImportPreviewModel::setLines(std::vector<std::vector<std::string>> lines, int skipLines, bool hasHeader) {
  beginResetModel();
  m_lines = std::move(lines);
  m_skip = skipLines;
  m_header = hasHeader;
  m_columns = 0;
  for (const auto& l : m_lines) m_columns = std::max(m_columns, static_cast<int>(l.size()));
  endResetModel();
}

QString ImportPreviewModel::cell(int line, int column) const {
  if (line < 0 || line >= static_cast<int>(m_lines.size()) || column < 0) return {};
  const auto& l = m_lines[static_cast<std::size_t>(line)];
  return column < static_cast<int>(l.size()) ? QString::fromStdString(l[static_cast<std::size_t>(column)]) : QString();
}

QStringList ImportPreviewModel::columnNames() const {
  // Data lines may be wider than the header (a trailing delimiter), so count the widest data line too.
  int n = 0;
  for (int i = std::max(0, m_skip); i < static_cast<int>(m_lines.size()); ++i)
    n = std::max(n, static_cast<int>(m_lines[static_cast<std::size_t>(i)].size()));
  QStringList names;
  for (int c = 0; c < n; ++c) {
    const QString h = m_header ? cell(m_skip, c) : QString();
    names << (h.isEmpty() ? QStringLiteral("Column %1").arg(c + 1) : h);
  }
  return names;
}

QStringList ImportPreviewModel::firstDataRow() const {
  const int line = m_skip + (m_header ? 1 : 0);
  QStringList cells;
  if (line < static_cast<int>(m_lines.size()))
    for (const auto& c : m_lines[static_cast<std::size_t>(line)]) cells << QString::fromStdString(c);
  return cells;
}

int ImportPreviewModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_lines.size());
}

int ImportPreviewModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : m_columns; }

QVariant ImportPreviewModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  if (role == Qt::DisplayRole) return cell(index.row(), index.column());
  if (role == Qt::ForegroundRole && index.row() < m_skip) return QBrush(palette::kBound);
  if (role == Qt::FontRole && m_header && index.row() == m_skip) {
    QFont f;
    f.setBold(true);
    return f;
  }
  return {};
}

QVariant ImportPreviewModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;  // the file's line number, as errors give it
  return QStringLiteral("%1").arg(section + 1);
}

}  // namespace dm
