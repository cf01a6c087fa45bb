#pragma once
//! \file ImportPreviewModel.h
//! The first lines of a generic CSV file as a table, with skipped lines and the header row marked.

#include <string>
#include <vector>

#include <QAbstractTableModel>

namespace dm {

//! Read-only table of the first lines of a file split into cells (dm::previewCsv). Vertical headers are the
//! file's line numbers; skipped lines are shown grey and the header row bold, so the settings can be checked.
class ImportPreviewModel : public QAbstractTableModel {
 public:
  explicit ImportPreviewModel(QObject* parent = nullptr);

  //! Replaces the table; \p skipLines and \p hasHeader only change how lines are marked.
  void setLines(std::vector<std::vector<std::string>> lines, int skipLines, bool hasHeader);
  //! Cell text of line \p line (0-based), column \p column; empty outside the table.
  [[nodiscard]] QString cell(int line, int column) const;
  //! Names of the data columns: the header row's cells (or "Column k" where missing or without header).
  [[nodiscard]] QStringList columnNames() const;
  //! Cells of the first data line (after skipped lines and header), for the column page.
  [[nodiscard]] QStringList firstDataRow() const;

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<std::vector<std::string>> m_lines;
  int m_columns = 0;
  int m_skip = 0;
  bool m_header = true;
};

}  // namespace dm
