#pragma once
//! \file EffectsPanel.h
//! The model effects of the discrepancy workflow (issue 6 §1) by hand in the resistance editor: one row per
//! catalogue effect with a check box (on = added to the model) and a spin box per parameter.

#include <vector>

#include <QString>
#include <QWidget>

#include "diagnose/ModelEffects.h"
#include "units/Units.h"

class QCheckBox;
class QDoubleSpinBox;
class QToolButton;

namespace dm {

class InspectionSession;

//! Rows in catalogue order. Ticking a box, or changing a value of a ticked effect, pushes an
//! EditEffectsCommand on the session's undo stack, which re-runs the model at once. Values of an unticked
//! effect are only kept in the panel (the model does not change, so there is nothing to undo) and are used
//! when it is ticked. Start values (a new blow resets them): each parameter's neutral value moved 20 % of the
//! way towards its farther bound (tau 0.1 ms, r 0.76, C 0.82, h 0.2, g 2 mm, ratio 1.4, rho 0.18), except
//! depths, which start at their neutral value (mid-pile): a depth has no "strength" to start small with.
//! Display units: lags in ms, gaps in mm, depths in m or ft by the unit system, forces in kN or kip,
//! ratios without a unit; the spin box ranges are the EffectInfo::bounds for the pile length.
class EffectsPanel : public QWidget {
  Q_OBJECT

 public:
  //! A panel editing \p session's effects; it follows the session's blow, edits, undo and redo.
  explicit EffectsPanel(InspectionSession* session, QWidget* parent = nullptr);
  ~EffectsPanel() override;

  //! Shows depths in m (SI) or ft (US); the SI values do not change.
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }

  //! The check box of \p kind.
  [[nodiscard]] QCheckBox* checkBox(EffectKind kind) const;
  //! The spin box of parameter \p parameter of \p kind (nullptr when there is no such parameter).
  [[nodiscard]] QDoubleSpinBox* spinBox(EffectKind kind, int parameter) const;
  //! The panel's SI value of parameter \p parameter of \p kind (the model's value when it is ticked).
  [[nodiscard]] double value(EffectKind kind, int parameter) const;
  //! Shows or hides the rows (the header with the toggle stays).
  void setExpanded(bool expanded);
  [[nodiscard]] bool isExpanded() const;

  //! Start value of \p p for a pile \p length_m long, SI (see the class comment).
  [[nodiscard]] static double startValue(const EffectParameter& p, double length_m);
  //! SI per display unit of \p p in \p system (1e-3 for ms and mm, 0.3048 for ft depths, ...).
  [[nodiscard]] static double displayFactor(const EffectParameter& p, units::System system);
  //! The display unit of \p p in \p system ("ms", "mm", "m", "ft", "kN", "kip" or empty).
  [[nodiscard]] static QString displayUnit(const EffectParameter& p, units::System system);

 private:
  struct Row {
    EffectKind kind;
    QCheckBox* check = nullptr;
    std::vector<QDoubleSpinBox*> spins;
    std::vector<double> values;  //!< SI
  };

  void onBlowChanged();
  void syncFromSession();
  void refreshSpins();
  void onToggled(std::size_t row, bool on);
  void onValueChanged(std::size_t row, std::size_t parameter, double shown);
  [[nodiscard]] ModelEffects effectsFromRows() const;
  [[nodiscard]] double length() const;
  [[nodiscard]] const Row& rowOf(EffectKind kind) const;

  InspectionSession* m_session;
  std::vector<Row> m_rows;
  QToolButton* m_toggle = nullptr;
  QWidget* m_body = nullptr;
  QWidget* m_bodyScroll = nullptr;  //!< holds m_body; shown when expanded
  units::System m_system = units::System::SI;
};

}  // namespace dm
