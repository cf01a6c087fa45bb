#pragma once
//! \file CalculatorForm.h
//! One field calculator as a form: inputs with unit labels, a Compute button and a results table.

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <QWidget>

#include "units/Units.h"
#include "widgets/CalculatorField.h"
#include "widgets/DisplayQuantity.h"

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace dm {

//! One tab of CalculatorsDialog. Each input is a line edit (or, for records, a small text box) with its
//! unit label; Compute (or Enter in a line edit) runs the calculation and fills a read-only table with
//! quantity, value and unit. Inputs are read and results shown in the current unit system; the
//! calculation itself sees SI only. Empty or non-numeric inputs and the engine's std::invalid_argument
//! messages are shown in red above the table (no message box, nothing thrown to the caller).
class CalculatorForm : public QWidget {
  Q_OBJECT

 public:
  //! The calculation: reads inputs with has(), si(), recordSi() and adds results with report(), note().
  //! It throws std::invalid_argument for inputs it cannot use; the message is shown as the error.
  using Compute = std::function<void(CalculatorForm&)>;

  //! Builds the form for calculator \p name with \p description shown above the inputs.
  CalculatorForm(const QString& name, const QString& description, std::vector<CalculatorField> fields,
                 Compute calculation, QWidget* parent = nullptr);
  ~CalculatorForm() override;

  //! The calculator id ("frequencies").
  [[nodiscard]] QString name() const { return m_name; }
  //! Keys of the inputs, in form order.
  [[nodiscard]] QStringList fieldKeys() const;

  //! Switches the display units: converts the numbers in all inputs, relabels units and results.
  //! Inputs that are not numbers are left as they are.
  void setUnitSystem(units::System system);
  //! The unit system inputs are read and results are shown in.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

  //! Writes \p value (display units) into input \p key. False for an unknown key or a record input.
  bool setInput(const QString& key, double value);
  //! Sets input \p key to \p siValue [SI], shown in the current units. False if unknown or a record input.
  bool setInputSi(const QString& key, double siValue);
  //! Writes \p text into input \p key as if typed (records: "t_ms, value" lines). False for an unknown key.
  bool setInputText(const QString& key, const QString& text);
  //! Fills record input \p key from samples \p t_s [s] and \p valuesSi [SI]. False for an unknown key,
  //! a number input or arrays of different length.
  bool setRecord(const QString& key, const Eigen::Ref<const Eigen::VectorXd>& t_s,
                 const Eigen::Ref<const Eigen::VectorXd>& valuesSi);
  //! The text of input \p key; empty for an unknown key.
  [[nodiscard]] QString inputText(const QString& key) const;
  //! The unit label of input \p key in the current system (value column for records); empty if unknown.
  [[nodiscard]] QString unitLabel(const QString& key) const;

  //! Runs the calculation on the current inputs and shows the results or the error. True on success.
  bool compute();
  //! SI value of result \p key of the last successful compute() (yes/no results as 1/0); empty otherwise.
  [[nodiscard]] std::optional<double> resultSi(const QString& key) const;
  //! Keys of the results of the last compute(), in table order; empty after an error.
  [[nodiscard]] QStringList resultKeys() const;
  //! Result \p key as shown, value and unit ("70.2479 cps"); empty if there is no such result.
  [[nodiscard]] QString resultText(const QString& key) const;
  //! The error message of the last compute(); empty after a success.
  [[nodiscard]] QString errorText() const { return m_error; }

  // ---- For the Compute function (valid while it runs) ----------------------------------------------------

  //! True if input \p key was filled in.
  [[nodiscard]] bool has(const QString& key) const;
  //! SI value of number input \p key, or its default when empty. Throws std::invalid_argument naming the
  //! input when it is empty and has no default.
  [[nodiscard]] double si(const QString& key) const;
  //! Record input \p key in SI: \p t_s [s] and \p valuesSi. Throws std::invalid_argument when it is empty.
  void recordSi(const QString& key, Eigen::VectorXd& t_s, Eigen::VectorXd& valuesSi) const;
  //! Adds the result row "what  value unit" and stores \p siValue under \p key.
  void report(const QString& what, const QString& key, double siValue, const DisplayQuantity& quantity);
  //! Adds a yes/no result row; resultSi() gives 1 or 0.
  void note(const QString& what, const QString& key, bool value);

 Q_SIGNALS:
  //! Emitted after every compute(), with its outcome.
  void computed(bool ok);

 private:
  struct Input;
  struct Result;

  [[nodiscard]] Input* input(const QString& key);
  [[nodiscard]] const Input* input(const QString& key) const;
  [[nodiscard]] QString text(const Input& in) const;
  void setText(Input& in, const QString& text);
  void readInputs();
  void updatePlaceholders();
  void showResults();

  QString m_name;
  Compute m_compute;
  units::System m_system = units::System::SI;
  std::vector<Input> m_inputs;
  std::vector<Result> m_results;
  QString m_error;
  // SI values read at the start of compute(): numbers and records.
  std::map<QString, double> m_values;
  std::map<QString, std::pair<Eigen::VectorXd, Eigen::VectorXd>> m_records;

  QLabel* m_errorLabel = nullptr;
  QTableWidget* m_table = nullptr;
  QPushButton* m_computeButton = nullptr;
};

}  // namespace dm
