#pragma once
//! \file CalculatorsDialog.h
//! The "Tools" menu's field calculators of Ch. IV and App. B, one tab each, in SI or US customary units.

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QDialog>
#include <QString>
#include <QStringList>

#include "units/Units.h"

class QComboBox;
class QTabWidget;

namespace dm {

class CalculatorForm;

//! The field calculators of `deltamatch-cli calc`, with the same inputs, results and display units:
//! - "frequencies": f1 (B.8), k_s (B.9), f2 (B.10), the hammer/cushion 2-DOF f3, f4 (B.11);
//! - "impact-velocity": free fall (B.5), Diesel precompression (B.6) from an impulse or a force record;
//! - "freefall-set": set from the cylinder free fall (B.7);
//! - "selection": pile and hammer selection (4.1)-(4.4);
//! - "damping": critical toe damping EA/c, (4.9), (4.10);
//! - "stresses": driving stresses (4.11)-(4.13) from entered Measured Delta values and a top velocity record
//!   (the CLI also takes them from a deltamatch-record).
//! The tabs are rendered from core's CalculatorSpec::all(), as the CLI's sub-commands are: the same inputs,
//! defaults, outputs and computation. A unit-system combo converts every input and relabels units; the
//! engine always works in SI.
//! Inputs are addressed by the CLI option name without "--" ("wave-speed"), results by the CLI's JSON key
//! ("f1_Hz", SI). Bad inputs never throw or open a message box: the message appears in red on the tab.
class CalculatorsDialog : public QDialog {
  Q_OBJECT

 public:
  //! Builds all six calculator tabs, SI units, empty inputs.
  explicit CalculatorsDialog(QWidget* parent = nullptr);
  ~CalculatorsDialog() override;

  //! Calculator ids in tab order: frequencies, impact-velocity, freefall-set, selection, damping, stresses.
  [[nodiscard]] QStringList calculators() const;
  //! Input keys of \p calculator in form order; empty for an unknown calculator.
  [[nodiscard]] QStringList fields(const QString& calculator) const;

  //! Switches the display units of all tabs (converts the inputs, relabels units, re-shows results).
  void setUnitSystem(units::System system);
  //! The current display unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

  //! Shows the tab of \p calculator. False if unknown.
  bool setCurrentCalculator(const QString& calculator);
  //! The calculator of the visible tab.
  [[nodiscard]] QString currentCalculator() const;

  //! Sets input \p field of \p calculator to \p valueInDisplayUnits (current unit system). False if unknown.
  bool setInput(const QString& calculator, const QString& field, double valueInDisplayUnits);
  //! Fills the pile inputs (length, wave-speed, area, modulus, density) of every calculator that has them and
  //! where they are still empty, from the open pile's top segment (SI values). Returns how many were filled.
  int fillPileInputs(double length_m, double waveSpeed_mps, double area_m2, double modulus_Pa, double density_kgpm3);
  //! Shows or hides the unit-system combo (the workstation hides it: View \u2192 Units sets every view's units).
  void setUnitsChoiceVisible(bool visible);
  //! Sets input \p field to \p text as if typed (record inputs: "t_ms, value" lines). False if unknown.
  bool setInputText(const QString& calculator, const QString& field, const QString& text);
  //! Fills record input \p field from \p t_s [s] and \p valuesSi [SI] (e.g. the loaded blow's v_A for
  //! "stresses"). False if unknown, not a record input, or the sizes differ.
  bool setRecord(const QString& calculator, const QString& field, const Eigen::Ref<const Eigen::VectorXd>& t_s,
                 const Eigen::Ref<const Eigen::VectorXd>& valuesSi);
  //! Text of an input; empty if unknown.
  [[nodiscard]] QString inputText(const QString& calculator, const QString& field) const;
  //! Unit label of an input in the current system ("ft", "kip/in"); empty if unknown or dimensionless.
  [[nodiscard]] QString unitLabel(const QString& calculator, const QString& field) const;

  //! Runs \p calculator on its inputs, as its Compute button does. True on success.
  bool compute(const QString& calculator);
  //! SI value of result \p key (CLI JSON key, e.g. "f2_Hz"; yes/no results as 1/0) of the last compute.
  [[nodiscard]] std::optional<double> resultSi(const QString& calculator, const QString& key) const;
  //! Result keys of the last compute of \p calculator, in table order.
  [[nodiscard]] QStringList resultKeys(const QString& calculator) const;
  //! Result \p key as shown in the table, value and unit ("0.562869 in"); empty if absent.
  [[nodiscard]] QString resultText(const QString& calculator, const QString& key) const;
  //! Error message of the last compute of \p calculator; empty after a success or if unknown.
  [[nodiscard]] QString errorText(const QString& calculator) const;

 Q_SIGNALS:
  //! The display unit system changed (combo or setUnitSystem()).
  void unitSystemChanged(dm::units::System system);

 private:
  [[nodiscard]] CalculatorForm* form(const QString& calculator) const;

  units::System m_system = units::System::SI;
  QComboBox* m_units = nullptr;
  QWidget* m_unitsRow = nullptr;
  QTabWidget* m_tabs = nullptr;
  std::vector<CalculatorForm*> m_forms;  // owned by m_tabs
};

}  // namespace dm
