#pragma once
//! \file GapSummaryTable.h
//! The gap of a diagnosis before and after the chosen effects: MQ, E1-E3, capacity and the residual per window.

#include <memory>

#include <QTableWidget>

#include "diagnose/Diagnosis.h"
#include "units/Units.h"

namespace dm {

//! Short caption of a disagreement window in display units: "impact: signals", "skin at 7.5 m", "toe (2L/c)",
//! "unloading" (DisagreementWindow::meaning has the long form, in SI).
QString windowCaption(const DisagreementWindow& window, units::System system);

//! A read-only table with the columns kBefore (the thesis's model), kAfter (with the chosen effects) and kChange.
//! Rows: kRowQuality (MQ), kRowE1..kRowE3 (mean Error Delta, A3.74, with the limits CR1-CR3), kRowCapacity
//! (R_o = S_o + S_p), kRowShaft and kRowToe (its split), then one row per disagreement window from kFirstWindowRow on
//! (mean |measured - computed| over the window). Forces in kN (SI) or kip (US).
class GapSummaryTable : public QTableWidget {
  Q_OBJECT

 public:
  //! Columns (the row titles are the vertical header).
  enum Column { kBefore, kAfter, kChange, kColumnCount };
  //! Fixed rows.
  enum FixedRow { kRowQuality, kRowE1, kRowE2, kRowE3, kRowCapacity, kRowShaft, kRowToe, kFirstWindowRow };

  //! An empty table.
  explicit GapSummaryTable(QWidget* parent = nullptr);

  //! Shows \p diagnosis (may be null: no rows).
  void setDiagnosis(std::shared_ptr<const Diagnosis> diagnosis);
  //! Shows forces in kN (SI) or kip (US).
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! Text of a cell ("" when empty or out of range).
  [[nodiscard]] QString cellText(int row, int column) const;

 private:
  void rebuild();
  void setRow(int row, const QString& title, const QString& before, const QString& after, const QString& change,
              const QString& tip = {});

  std::shared_ptr<const Diagnosis> m_diagnosis;
  units::System m_system = units::System::SI;
};

}  // namespace dm
