#pragma once
//! \file DataQualityPanel.h
//! The Data quality dock's contents (issue #15): one row per check of a blow's QualityReport with a traffic
//! light, the value and the limit (core QualityCheckText: "1.510" against "0.80 \u2013 1.20", as the CLI and the
//! report show them), and the selected check's sentence below the table.

#include <QString>
#include <QWidget>

#include "quality/QualityReport.h"

class QLabel;
class QTableWidget;

namespace dm {

//! Shows a QualityReport. Selecting a row shows its message and emits checkSelected() with the check's name,
//! so the trace view can shade the part of the record at fault.
class DataQualityPanel : public QWidget {
  Q_OBJECT

 public:
  enum Column { Light, Check, Status, Value, Limit, ColumnCount };

  explicit DataQualityPanel(QWidget* parent = nullptr);

  //! Shows \p report (rows in the report's order) with \p title above it ("blow 3: data quality warn").
  void setReport(const QualityReport& report, const QString& title);
  //! No blow: an empty table and a note.
  void clear();
  [[nodiscard]] const QualityReport& report() const { return m_report; }
  //! The table (tests read its cells).
  [[nodiscard]] QTableWidget* table() const { return m_table; }
  //! The message of the selected check (tests).
  [[nodiscard]] QString messageText() const;
  //! Selects the row of check \p name; false when the report has no such check.
  bool selectCheck(const QString& name);

 Q_SIGNALS:
  //! The user selected the row of check \p name.
  void checkSelected(const QString& name);

 private:
  void rowSelected();

  QualityReport m_report;
  QLabel* m_title = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_message = nullptr;
};

}  // namespace dm
