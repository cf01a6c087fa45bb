#pragma once
//! \file ResultsTableView.h
//! The standard results table (ResultsTable, issue #18) in the user's units: one row per soil element, then
//! the shaft and toe totals (R_u, R_s, R_b, J_s, J_t, J_c, Q_s, Q_t, max and final displacement).

#include <QTableWidget>

#include "statics/ResultsTable.h"
#include "units/Units.h"

namespace dm {

class ResultsTableView : public QTableWidget {
  Q_OBJECT

 public:
  explicit ResultsTableView(QWidget* parent = nullptr);
  void setUnitSystem(units::System system);  //!< redraws what is shown
  void setTable(const ResultsTable& table);
  void clearTable();  //!< no solution shown

 private:
  void redraw();
  units::System m_system = units::System::SI;
  ResultsTable m_table;
};

}  // namespace dm
