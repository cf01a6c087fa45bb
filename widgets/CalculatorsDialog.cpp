#include "widgets/CalculatorsDialog.h"

#include <utility>

#include <QAbstractButton>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSize>
#include <QTabWidget>
#include <QVBoxLayout>

#include "calc/CalculatorSpec.h"
#include "widgets/CalculatorField.h"
#include "widgets/CalculatorForm.h"
#include "widgets/DisplayQuantity.h"

namespace dm {

namespace {

//! The form field of spec input \p in: the same key, label, unit kind, default and help.
CalculatorField formField(const CalculatorInput& in) {
  return {QString::fromStdString(in.key),
          QString::fromStdString(in.label),
          DisplayQuantity::of(in.quantity),
          in.required,
          in.defaultSi,
          QString::fromStdString(in.help),
          in.kind == CalculatorInput::Kind::Record ? CalculatorField::Kind::Record : CalculatorField::Kind::Value};
}

//! Runs \p spec on the form's inputs (SI, defaults left to the spec) and shows its results.
void computeFromSpec(const CalculatorSpec& spec, CalculatorForm& form) {
  CalculatorValues values;
  for (const auto& in : spec.inputs()) {
    const QString key = QString::fromStdString(in.key);
    if (!form.has(key)) continue;
    if (in.kind == CalculatorInput::Kind::Record) {
      Eigen::VectorXd t, v;
      form.recordSi(key, t, v);
      values.setRecord(in.key, std::move(t), std::move(v));
    } else {
      values.set(in.key, form.si(key));
    }
  }
  for (const auto& r : spec.evaluate(values)) {
    const CalculatorOutput* out = spec.output(r.key);
    const QString label = QString::fromStdString(out->label), key = QString::fromStdString(r.key);
    if (out->yesNo)
      form.note(label, key, r.valueSi != 0.0);
    else
      form.report(label, key, r.valueSi, DisplayQuantity::of(out->quantity));
  }
}

}  // namespace

CalculatorsDialog::CalculatorsDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Field calculators"));
  auto* top = new QVBoxLayout(this);

  m_unitsRow = new QWidget(this);
  auto* unitsRow = new QHBoxLayout(m_unitsRow);
  unitsRow->setContentsMargins(0, 0, 0, 0);
  auto* unitsLabel = new QLabel(tr("&Units:"), m_unitsRow);
  m_units = new QComboBox(m_unitsRow);
  m_units->setObjectName(QStringLiteral("units"));
  m_units->addItem(tr("SI (m, kN, MPa)"), static_cast<int>(units::System::SI));
  m_units->addItem(tr("US customary (ft, kip, ksi)"), static_cast<int>(units::System::US));
  unitsLabel->setBuddy(m_units);
  unitsRow->addWidget(unitsLabel);
  unitsRow->addWidget(m_units);
  unitsRow->addStretch(1);
  top->addWidget(m_unitsRow);

  m_tabs = new QTabWidget(this);
  m_tabs->setObjectName(QStringLiteral("calculators"));
  m_tabs->setUsesScrollButtons(false);  // all six titles stay visible
  top->addWidget(m_tabs, 1);
  for (const CalculatorSpec& spec : CalculatorSpec::all()) {
    std::vector<CalculatorField> fields;
    for (const auto& in : spec.inputs()) fields.push_back(formField(in));
    auto* form = new CalculatorForm(QString::fromStdString(spec.id()), QString::fromStdString(spec.description()),
                                    std::move(fields), [&spec](CalculatorForm& f) { computeFromSpec(spec, f); });
    m_forms.push_back(form);
    // A single '&' in a tab title would mark a shortcut.
    m_tabs->addTab(form, QString::fromStdString(spec.title()).replace(QLatin1Char('&'), QStringLiteral("&&")));
  }

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  // Enter belongs to the calculators (compute), not to closing the dialog.
  for (QAbstractButton* b : buttons->buttons())
    if (auto* push = qobject_cast<QPushButton*>(b)) {
      push->setAutoDefault(false);
      push->setDefault(false);
    }
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  top->addWidget(buttons);

  connect(m_units, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int index) { setUnitSystem(static_cast<units::System>(m_units->itemData(index).toInt())); });
  resize(sizeHint().expandedTo(QSize(1100, 600)));
}

CalculatorsDialog::~CalculatorsDialog() = default;

QStringList CalculatorsDialog::calculators() const {
  QStringList names;
  for (const auto* f : m_forms) names << f->name();
  return names;
}

QStringList CalculatorsDialog::fields(const QString& calculator) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QStringList() : f->fieldKeys();
}

void CalculatorsDialog::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  {
    const QSignalBlocker block(m_units);
    m_units->setCurrentIndex(m_units->findData(static_cast<int>(system)));
  }
  for (auto* f : m_forms) f->setUnitSystem(system);
  Q_EMIT unitSystemChanged(system);
}

bool CalculatorsDialog::setCurrentCalculator(const QString& calculator) {
  CalculatorForm* f = form(calculator);
  if (f == nullptr) return false;
  m_tabs->setCurrentWidget(f);
  return true;
}

QString CalculatorsDialog::currentCalculator() const {
  const auto* f = qobject_cast<const CalculatorForm*>(m_tabs->currentWidget());
  return f == nullptr ? QString() : f->name();
}

int CalculatorsDialog::fillPileInputs(double length_m, double waveSpeed_mps, double area_m2, double modulus_Pa,
                                      double density_kgpm3) {
  const std::pair<QString, double> values[] = {{QStringLiteral("length"), length_m},
                                               {QStringLiteral("wave-speed"), waveSpeed_mps},
                                               {QStringLiteral("area"), area_m2},
                                               {QStringLiteral("modulus"), modulus_Pa},
                                               {QStringLiteral("density"), density_kgpm3}};
  int filled = 0;
  for (auto* f : m_forms)
    for (const auto& [key, value] : values)
      if (value > 0.0 && f->fieldKeys().contains(key) && f->inputText(key).trimmed().isEmpty() &&
          f->setInputSi(key, value))
        ++filled;
  return filled;
}

void CalculatorsDialog::setUnitsChoiceVisible(bool visible) { m_unitsRow->setVisible(visible); }

bool CalculatorsDialog::setInput(const QString& calculator, const QString& field, double valueInDisplayUnits) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->setInput(field, valueInDisplayUnits);
}

bool CalculatorsDialog::setInputText(const QString& calculator, const QString& field, const QString& text) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->setInputText(field, text);
}

bool CalculatorsDialog::setRecord(const QString& calculator, const QString& field,
                                  const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                  const Eigen::Ref<const Eigen::VectorXd>& valuesSi) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->setRecord(field, t_s, valuesSi);
}

QString CalculatorsDialog::inputText(const QString& calculator, const QString& field) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->inputText(field);
}

QString CalculatorsDialog::unitLabel(const QString& calculator, const QString& field) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->unitLabel(field);
}

bool CalculatorsDialog::compute(const QString& calculator) {
  CalculatorForm* f = form(calculator);
  return f != nullptr && f->compute();
}

std::optional<double> CalculatorsDialog::resultSi(const QString& calculator, const QString& key) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? std::nullopt : f->resultSi(key);
}

QStringList CalculatorsDialog::resultKeys(const QString& calculator) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QStringList() : f->resultKeys();
}

QString CalculatorsDialog::resultText(const QString& calculator, const QString& key) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->resultText(key);
}

QString CalculatorsDialog::errorText(const QString& calculator) const {
  const CalculatorForm* f = form(calculator);
  return f == nullptr ? QString() : f->errorText();
}

CalculatorForm* CalculatorsDialog::form(const QString& calculator) const {
  for (auto* f : m_forms)
    if (f->name() == calculator) return f;
  return nullptr;
}

}  // namespace dm
