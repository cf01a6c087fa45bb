#include "widgets/CalculatorForm.h"

#include <cmath>
#include <exception>
#include <stdexcept>
#include <utility>

#include <QBrush>
#include <QColor>
#include <QFontMetrics>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSizePolicy>
#include <QTableWidget>
#include <QTableWidgetItem>
#include <QVBoxLayout>

#include "calc/TimeValueLines.h"
#include "widgets/Palette.h"

namespace dm {

namespace {

constexpr int kRecordLines = 5;  // visible lines of a record box

//! Inputs: 7 significant digits; conversions keep the exact SI value separately (see Input::shownSi).
QString formatInput(double v) { return QString::number(v, 'g', 7); }
//! Results: 6 significant digits, as `deltamatch-cli calc` prints them.
// Four significant digits: field data (blow counts, gauges, pile data) are not known better (issue #20).
QString formatResult(double v) { return QString::number(v, 'g', 4); }
//! Record samples: enough digits that a few unit switches do not move the values visibly.
QString formatSample(double v) { return QString::number(v, 'g', 10); }

//! The numbers of one record line ("1.5, 20" or "1.5;20" or "1.5 20"); empty for blank lines.
QStringList recordTokens(QString line) {
  line.replace(QLatin1Char(','), QLatin1Char(' '));
  line.replace(QLatin1Char(';'), QLatin1Char(' '));
  line.replace(QLatin1Char('\t'), QLatin1Char(' '));
  return line.split(QLatin1Char(' '), Qt::SkipEmptyParts);
}

bool isNumber(const QString& token) {
  bool ok = false;
  (void)token.toDouble(&ok);
  return ok;
}

std::invalid_argument inputError(const CalculatorField& field, const QString& what) {
  return std::invalid_argument((field.label + what).toStdString());
}

//! Rescales the value column of every data line by \p scale; other lines are kept as they are.
QString rescaleRecordText(const QString& text, double scale) {
  QStringList lines = text.split(QLatin1Char('\n'));
  for (QString& line : lines) {
    const QStringList tokens = recordTokens(line);
    if (tokens.size() != 2 || !isNumber(tokens[0]) || !isNumber(tokens[1])) continue;
    line = tokens[0] + QStringLiteral(", ") + formatSample(tokens[1].toDouble() * scale);
  }
  return lines.join(QLatin1Char('\n'));
}

}  // namespace

//! One input: its description and widgets. A number converted by a unit switch keeps its exact SI value
//! in shownSi while the text is unchanged, so switching systems does not round the inputs.
struct CalculatorForm::Input {
  CalculatorField field;
  QLabel* name = nullptr;
  QLineEdit* line = nullptr;         // Kind::Value
  QPlainTextEdit* record = nullptr;  // Kind::Record
  QLabel* unit = nullptr;
  QString shownText;
  std::optional<double> shownSi;
};

//! One row of the results table.
struct CalculatorForm::Result {
  QString what;
  QString key;
  double si = 0.0;
  DisplayQuantity quantity;
  bool isNote = false;
};

CalculatorForm::CalculatorForm(const QString& name, const QString& description, std::vector<CalculatorField> fields,
                               Compute calculation, QWidget* parent)
    : QWidget(parent), m_name(name), m_compute(std::move(calculation)) {
  auto* top = new QVBoxLayout(this);
  auto* intro = new QLabel(description, this);
  intro->setWordWrap(true);
  top->addWidget(intro);

  auto* columns = new QHBoxLayout;
  top->addLayout(columns, 1);

  auto* inputsBox = new QGroupBox(tr("Inputs"), this);
  // The inputs keep their natural width; the results table takes the rest (its quantity texts are long).
  inputsBox->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Preferred);
  auto* grid = new QGridLayout(inputsBox);
  m_inputs.reserve(fields.size());
  for (auto& field : fields) {
    Input in;
    in.field = std::move(field);
    const int row = static_cast<int>(m_inputs.size());
    in.name = new QLabel(in.field.label, inputsBox);
    in.unit = new QLabel(inputsBox);
    in.unit->setMinimumWidth(in.unit->fontMetrics().horizontalAdvance(QStringLiteral("kN s/m ")));
    QWidget* editor = nullptr;
    if (in.field.kind == CalculatorField::Kind::Record) {
      in.record = new QPlainTextEdit(inputsBox);
      in.record->setTabChangesFocus(true);
      // Two short columns; a wide box would squeeze the results table.
      in.record->setMaximumWidth(in.record->fontMetrics().horizontalAdvance(QStringLiteral("00000000000000000000000")));
      in.record->setFixedHeight(in.record->fontMetrics().lineSpacing() * kRecordLines + 2 * in.record->frameWidth() +
                                8);
      editor = in.record;
      grid->addWidget(in.name, row, 0, Qt::AlignTop);
      grid->addWidget(in.unit, row, 2, Qt::AlignTop);
    } else {
      in.line = new QLineEdit(inputsBox);
      in.line->setMinimumWidth(in.line->fontMetrics().horizontalAdvance(QStringLiteral("0000000000000")));
      connect(in.line, &QLineEdit::returnPressed, this, [this] { compute(); });
      editor = in.line;
      grid->addWidget(in.name, row, 0);
      grid->addWidget(in.unit, row, 2);
    }
    editor->setObjectName(name + QLatin1Char('/') + in.field.key);
    editor->setToolTip(in.field.hint);
    in.name->setToolTip(in.field.hint);
    in.name->setBuddy(editor);
    grid->addWidget(editor, row, 1);
    m_inputs.push_back(std::move(in));
  }
  const int buttonRow = static_cast<int>(m_inputs.size());
  grid->setRowStretch(buttonRow, 1);
  m_computeButton = new QPushButton(tr("Compute"), inputsBox);
  m_computeButton->setObjectName(name + QStringLiteral("/compute"));
  // Enter in a line edit computes; it must not also press a dialog default button.
  m_computeButton->setAutoDefault(false);
  connect(m_computeButton, &QPushButton::clicked, this, [this] { compute(); });
  grid->addWidget(m_computeButton, buttonRow + 1, 0, 1, 3, Qt::AlignRight);
  columns->addWidget(inputsBox, 0);

  auto* resultsBox = new QGroupBox(tr("Results"), this);
  auto* resultsLayout = new QVBoxLayout(resultsBox);
  m_errorLabel = new QLabel(resultsBox);
  m_errorLabel->setObjectName(name + QStringLiteral("/error"));
  m_errorLabel->setWordWrap(true);
  m_errorLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
  QPalette palette = m_errorLabel->palette();
  palette.setColor(QPalette::WindowText, dm::palette::kFieldError);
  m_errorLabel->setPalette(palette);
  m_errorLabel->hide();
  resultsLayout->addWidget(m_errorLabel);
  m_table = new QTableWidget(0, 3, resultsBox);
  m_table->setObjectName(name + QStringLiteral("/results"));
  m_table->setHorizontalHeaderLabels({tr("Quantity"), tr("Value"), tr("Unit")});
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setAlternatingRowColors(true);
  m_table->verticalHeader()->hide();
  // Long quantity texts wrap instead of being elided.
  m_table->setWordWrap(true);
  m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  resultsLayout->addWidget(m_table);
  columns->addWidget(resultsBox, 1);

  setUnitSystem(m_system);
}

CalculatorForm::~CalculatorForm() = default;

QStringList CalculatorForm::fieldKeys() const {
  QStringList keys;
  for (const auto& in : m_inputs) keys << in.field.key;
  return keys;
}

CalculatorForm::Input* CalculatorForm::input(const QString& key) {
  for (auto& in : m_inputs)
    if (in.field.key == key) return &in;
  return nullptr;
}

const CalculatorForm::Input* CalculatorForm::input(const QString& key) const {
  for (const auto& in : m_inputs)
    if (in.field.key == key) return &in;
  return nullptr;
}

QString CalculatorForm::text(const Input& in) const {
  return in.line != nullptr ? in.line->text() : in.record->toPlainText();
}

void CalculatorForm::setText(Input& in, const QString& value) {
  if (in.line != nullptr)
    in.line->setText(value);
  else
    in.record->setPlainText(value);
}

void CalculatorForm::setUnitSystem(units::System system) {
  const units::System old = m_system;
  m_system = system;
  for (auto& in : m_inputs) {
    const double oldFactor = in.field.quantity.factor(old), newFactor = in.field.quantity.factor(system);
    in.unit->setText(in.field.kind == CalculatorField::Kind::Record
                         ? QStringLiteral("ms, ") + in.field.quantity.label(system)
                         : in.field.quantity.label(system));
    if (old == system) continue;
    const QString current = text(in);
    if (in.record != nullptr) {
      setText(in, rescaleRecordText(current, oldFactor / newFactor));
      continue;
    }
    std::optional<double> si;
    if (in.shownSi && current == in.shownText) {
      si = in.shownSi;
    } else {
      bool ok = false;
      const double v = current.trimmed().toDouble(&ok);
      if (ok && std::isfinite(v)) si = v * oldFactor;
    }
    if (!si) continue;  // not a number: nothing to convert
    in.shownText = formatInput(*si / newFactor);
    in.shownSi = si;
    setText(in, in.shownText);
  }
  updatePlaceholders();
  showResults();
}

void CalculatorForm::updatePlaceholders() {
  for (auto& in : m_inputs) {
    QString placeholder;
    if (in.field.kind == CalculatorField::Kind::Record)
      placeholder = tr("one sample per line: t (ms), value (%1)").arg(in.field.quantity.label(m_system));
    else if (in.field.required)
      placeholder = tr("required");
    else if (in.field.defaultSi)
      placeholder = tr("default %1").arg(formatInput(*in.field.defaultSi / in.field.quantity.factor(m_system)));
    else
      placeholder = tr("optional");
    if (in.line != nullptr)
      in.line->setPlaceholderText(placeholder);
    else
      in.record->setPlaceholderText(placeholder);
  }
}

bool CalculatorForm::setInput(const QString& key, double value) {
  Input* in = input(key);
  if (in == nullptr || in->line == nullptr) return false;
  in->shownText = QString::number(value, 'g', 12);
  in->shownSi = value * in->field.quantity.factor(m_system);
  setText(*in, in->shownText);
  return true;
}

bool CalculatorForm::setInputSi(const QString& key, double siValue) {
  Input* in = input(key);
  if (in == nullptr || in->line == nullptr) return false;
  in->shownText = formatInput(siValue / in->field.quantity.factor(m_system));
  in->shownSi = siValue;
  setText(*in, in->shownText);
  return true;
}

bool CalculatorForm::setInputText(const QString& key, const QString& value) {
  Input* in = input(key);
  if (in == nullptr) return false;
  setText(*in, value);
  return true;
}

bool CalculatorForm::setRecord(const QString& key, const Eigen::Ref<const Eigen::VectorXd>& t_s,
                               const Eigen::Ref<const Eigen::VectorXd>& valuesSi) {
  Input* in = input(key);
  if (in == nullptr || in->record == nullptr || t_s.size() != valuesSi.size()) return false;
  const double factor = in->field.quantity.factor(m_system);
  QStringList lines;
  for (Eigen::Index i = 0; i < t_s.size(); ++i)
    lines << formatSample(t_s[i] / units::ms) + QStringLiteral(", ") + formatSample(valuesSi[i] / factor);
  setText(*in, lines.join(QLatin1Char('\n')));
  return true;
}

QString CalculatorForm::inputText(const QString& key) const {
  const Input* in = input(key);
  return in == nullptr ? QString() : text(*in);
}

QString CalculatorForm::unitLabel(const QString& key) const {
  const Input* in = input(key);
  return in == nullptr ? QString() : in->field.quantity.label(m_system);
}

void CalculatorForm::readInputs() {
  m_values.clear();
  m_records.clear();
  for (const auto& in : m_inputs) {
    const QString raw = text(in);
    const QString value = raw.trimmed();
    if (value.isEmpty()) {
      if (in.field.required) throw inputError(in.field, QStringLiteral(" is required"));
      continue;
    }
    const double factor = in.field.quantity.factor(m_system);
    if (in.record != nullptr) {
      auto& rec = m_records[in.field.key];
      parseTimeValueLines(value.toStdString(), factor, in.field.label.toStdString(), rec.first, rec.second);
      continue;
    }
    double v = 0.0;
    if (in.shownSi && raw == in.shownText) {
      v = *in.shownSi;
    } else {
      bool ok = false;
      v = value.toDouble(&ok) * factor;
      if (!ok) throw inputError(in.field, QStringLiteral(": '%1' is not a number").arg(value));
    }
    if (!std::isfinite(v)) throw inputError(in.field, QStringLiteral(" must be finite"));
    m_values[in.field.key] = v;
  }
}

bool CalculatorForm::compute() {
  m_results.clear();
  m_error.clear();
  try {
    readInputs();
    m_compute(*this);
  } catch (const std::exception& e) {
    // std::invalid_argument from the inputs or the engine; anything else is reported the same way
    // rather than escaping into the Qt event loop.
    m_results.clear();
    m_error = QString::fromStdString(e.what());
  }
  showResults();
  Q_EMIT computed(m_error.isEmpty());
  return m_error.isEmpty();
}

bool CalculatorForm::has(const QString& key) const { return m_values.count(key) > 0 || m_records.count(key) > 0; }

double CalculatorForm::si(const QString& key) const {
  if (const auto it = m_values.find(key); it != m_values.end()) return it->second;
  const Input* in = input(key);
  if (in == nullptr) throw std::logic_error("CalculatorForm: unknown input " + key.toStdString());
  if (in->field.defaultSi) return *in->field.defaultSi;
  throw inputError(in->field, QStringLiteral(" is required here"));
}

void CalculatorForm::recordSi(const QString& key, Eigen::VectorXd& t_s, Eigen::VectorXd& valuesSi) const {
  if (const auto it = m_records.find(key); it != m_records.end()) {
    t_s = it->second.first;
    valuesSi = it->second.second;
    return;
  }
  const Input* in = input(key);
  if (in == nullptr) throw std::logic_error("CalculatorForm: unknown input " + key.toStdString());
  throw inputError(in->field, QStringLiteral(" is required here"));
}

void CalculatorForm::report(const QString& what, const QString& key, double siValue, const DisplayQuantity& quantity) {
  m_results.push_back({what, key, siValue, quantity, false});
}

void CalculatorForm::note(const QString& what, const QString& key, bool value) {
  m_results.push_back({what, key, value ? 1.0 : 0.0, DisplayQuantity{}, true});
}

std::optional<double> CalculatorForm::resultSi(const QString& key) const {
  for (const auto& r : m_results)
    if (r.key == key) return r.si;
  return std::nullopt;
}

QStringList CalculatorForm::resultKeys() const {
  QStringList keys;
  for (const auto& r : m_results) keys << r.key;
  return keys;
}

QString CalculatorForm::resultText(const QString& key) const {
  for (int row = 0; row < m_table->rowCount(); ++row) {
    if (m_table->item(row, 0)->data(Qt::UserRole).toString() != key) continue;
    const QString unit = m_table->item(row, 2)->text();
    return unit.isEmpty() ? m_table->item(row, 1)->text() : m_table->item(row, 1)->text() + QLatin1Char(' ') + unit;
  }
  return {};
}

void CalculatorForm::showResults() {
  m_errorLabel->setText(m_error);
  m_errorLabel->setVisible(!m_error.isEmpty());
  m_table->setRowCount(static_cast<int>(m_results.size()));
  for (int row = 0; row < m_table->rowCount(); ++row) {
    const Result& r = m_results[static_cast<std::size_t>(row)];
    auto* what = new QTableWidgetItem(r.what);
    what->setData(Qt::UserRole, r.key);
    what->setToolTip(r.what + QStringLiteral(" [") + r.key + QLatin1Char(']'));
    const QString value =
        r.isNote ? (r.si != 0.0 ? tr("yes") : tr("no")) : formatResult(r.si / r.quantity.factor(m_system));
    auto* valueItem = new QTableWidgetItem(value);
    valueItem->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_table->setItem(row, 0, what);
    m_table->setItem(row, 1, valueItem);
    m_table->setItem(row, 2, new QTableWidgetItem(r.isNote ? QString() : r.quantity.label(m_system)));
  }
}

}  // namespace dm
