#pragma once
//! \file ResultsView.h
//! The results of the shown solution (issue §8): R_o, the capacity range, S_p, toe and shaft, max D,
//! MQ and E1-E3 against the CR limits (A3.74), and the simplified methods of the blow: Phase I, II, IIA
//! and III and the Case RSP (App. D).

#include <optional>

#include <QString>
#include <QWidget>

#include "match/BlowMatcher.h"
#include "match/Solution.h"
#include "units/Units.h"

class QTableWidget;

namespace dm {

//! A two-column table "quantity | value"; forces in kN or kip. Values that do not apply are shown as a
//! dash with the reason in the tooltip.
class ResultsView : public QWidget {
  Q_OBJECT

 public:
  //! Rows of the table.
  enum Row {
    SolutionName,
    Capacity,
    CapacityRange,
    Precompression,
    Toe,
    ToeRange,
    Shaft,
    ShaftRange,
    MaxDamping,
    Quality,
    E1,
    E2,
    E3,
    PhaseI,
    PhaseII,
    PhaseIIA,
    PhaseIII,
    PhaseIIIDamping,
    Case,
    DataQuality,
    RowCount
  };

  //! An empty view.
  explicit ResultsView(QWidget* parent = nullptr);

  //! Shows \p solution (none: dashes).
  void setSolution(const std::optional<Solution>& solution);
  //! Shows the simplified methods of the blow with Case damping \p jc (none: dashes).
  void setPhases(const std::optional<PhaseSummary>& phases, double jc = 0.4);
  //! The blow's data-quality status ("warn (velocity_drift)"), \p tip the longer text.
  void setDataQuality(const QString& status, const QString& tip);
  //! Unit system of the forces.
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! The value text of \p row ("1234 kN").
  [[nodiscard]] QString text(Row row) const;
  //! The label of \p row ("R_o = S_o + S_p").
  [[nodiscard]] QString label(Row row) const;

 private:
  void redraw();
  void set(Row row, const QString& value, const QString& tip = {});
  [[nodiscard]] QString force(double n) const;
  //! force(n), or a dash when \p n is NaN (the method does not apply).
  [[nodiscard]] QString optionalForce(double n) const;

  QTableWidget* m_table = nullptr;
  std::optional<Solution> m_solution;
  std::optional<PhaseSummary> m_phases;
  double m_jc = 0.4;
  units::System m_system = units::System::SI;
  QString m_quality;
  QString m_qualityTip;
};

}  // namespace dm
