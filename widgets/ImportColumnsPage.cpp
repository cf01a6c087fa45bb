#include "widgets/ImportColumnsPage.h"

#include <cmath>
#include <map>

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/ImportPlotPreview.h"

namespace dm {

namespace {

enum Col { kName, kFirst, kRole, kUnit, kScale, kColumns };

//! Spec unit string and its label, per role kind (the first is the default).
const std::map<QChar, std::vector<std::pair<QString, QString>>>& unitTable() {
  static const std::map<QChar, std::vector<std::pair<QString, QString>>> t = {
      {'t', {{"ms", "ms"}, {"s", "s"}}},
      {'F', {{"kN", "kN"}, {"N", "N"}, {"kip", "kip"}, {"lbf", "lbf"}}},
      {'A', {{"g", "g"}, {"mps2", "m/s²"}, {"ftps2", "ft/s²"}}},
      {'V', {{"mps", "m/s"}, {"ftps", "ft/s"}}},
  };
  return t;
}

QChar kindOf(const QString& role) { return role == QStringLiteral("time") ? QChar('t') : role.at(0); }

ColumnRole columnRole(const QString& code) {
  if (code == QStringLiteral("time")) return ColumnRole::Time;
  if (code.startsWith('F')) return ColumnRole::Force;
  if (code.startsWith('A')) return ColumnRole::Acceleration;
  if (code.startsWith('V')) return ColumnRole::Velocity;
  return ColumnRole::Ignore;
}

}  // namespace

ImportColumnsPage::ImportColumnsPage(QWidget* parent)
    : ImportPage(parent),
      m_table(new QTableWidget(0, kColumns, this)),
      m_samplingRate(new QLineEdit(this)),
      m_plot(new ImportPlotPreview(this)) {
  setTitle(tr("Columns"));
  setSubTitle(
      tr("Roles and units are guessed from the column names; check them, and give a scale factor for a "
         "calibration (it multiplies the value before the unit conversion). Channels of a kind are averaged "
         "later. The plots show the mapped columns in SI."));
  m_table->setObjectName(QStringLiteral("columns"));
  m_table->setHorizontalHeaderLabels({tr("Column"), tr("First value"), tr("Role"), tr("Unit"), tr("Scale")});
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_table->verticalHeader()->setDefaultSectionSize(26);
  m_samplingRate->setObjectName(QStringLiteral("samplingRate"));
  m_samplingRate->setPlaceholderText(tr("only without a time column"));
  auto* form = new QFormLayout;
  form->addRow(tr("Sampling rate (Hz):"), m_samplingRate);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_table, 1);
  layout->addWidget(m_plot, 1);
  layout->addLayout(form);
  addStatusLine(layout);
  updateSamplingRateEnabled();
  connect(m_samplingRate, &QLineEdit::textChanged, this, [this] { refreshPlot(); });
}

QStringList ImportColumnsPage::roleCodes() {
  return {"ignore", "time", "F1", "F2", "F3", "F4", "A1", "A2", "A3", "A4", "V1", "V2", "V3", "V4"};
}

QStringList ImportColumnsPage::unitsFor(const QString& role) {
  if (!roleCodes().contains(role) || role == QStringLiteral("ignore")) return {};
  QStringList list;
  for (const auto& [unit, label] : unitTable().at(kindOf(role))) list << unit;
  return list;
}

void ImportColumnsPage::setColumns(const QStringList& names, const QStringList& firstValues) {
  std::vector<Row> rows;
  for (int r = 0; r < m_table->rowCount(); ++r) rows.push_back(rowState(r));
  rebuild(names, firstValues, rows);
}

int ImportColumnsPage::columnCount() const { return m_table->rowCount(); }

void ImportColumnsPage::rebuild(const QStringList& names, const QStringList& firstValues,
                                const std::vector<Row>& rows) {
  m_rebuilding = true;
  m_table->setRowCount(0);
  m_table->setRowCount(static_cast<int>(names.size()));
  for (int r = 0; r < names.size(); ++r) {
    auto* name = new QTableWidgetItem(names[r]);
    name->setFlags(Qt::ItemIsEnabled);
    m_table->setItem(r, kName, name);
    auto* first = new QTableWidgetItem(r < firstValues.size() ? firstValues[r] : QString());
    first->setFlags(Qt::ItemIsEnabled);
    m_table->setItem(r, kFirst, first);
    auto* role = new QComboBox(m_table);
    role->addItems(roleCodes());
    m_table->setCellWidget(r, kRole, role);
    m_table->setCellWidget(r, kUnit, new QComboBox(m_table));
    auto* scale = new QLineEdit(m_table);
    m_table->setCellWidget(r, kScale, scale);
    const Row state = r < static_cast<int>(rows.size()) ? rows[static_cast<std::size_t>(r)] : Row{};
    scale->setText(state.scale);
    setRowRole(r, state.role, state.unit);
    connect(role, &QComboBox::currentTextChanged, this, [this, role](const QString& code) {
      for (int i = 0; i < m_table->rowCount(); ++i)
        if (m_table->cellWidget(i, kRole) == role) setRowRole(i, code, QString());
    });
    connect(static_cast<QComboBox*>(m_table->cellWidget(r, kUnit)), qOverload<int>(&QComboBox::currentIndexChanged),
            this, [this] { refreshPlot(); });
    connect(scale, &QLineEdit::textChanged, this, [this] { refreshPlot(); });
  }
  m_rebuilding = false;
  updateSamplingRateEnabled();
  refreshPlot();
}

void ImportColumnsPage::setRowRole(int row, const QString& role, const QString& unit) {
  auto* roleBox = static_cast<QComboBox*>(m_table->cellWidget(row, kRole));
  auto* unitBox = static_cast<QComboBox*>(m_table->cellWidget(row, kUnit));
  {
    const QSignalBlocker block(roleBox);
    roleBox->setCurrentText(role);
  }
  unitBox->clear();
  if (role != QStringLiteral("ignore")) {
    for (const auto& [u, label] : unitTable().at(kindOf(role))) unitBox->addItem(label, u);
    const int i = unitBox->findData(unit);
    unitBox->setCurrentIndex(i >= 0 ? i : 0);
  }
  unitBox->setEnabled(role != QStringLiteral("ignore"));
  m_table->cellWidget(row, kScale)->setEnabled(role != QStringLiteral("ignore"));
  updateSamplingRateEnabled();
  refreshPlot();
}

ImportColumnsPage::Row ImportColumnsPage::rowState(int row) const {
  Row s;
  if (m_table->cellWidget(row, kScale) == nullptr) return s;  // a row being built by rebuild()
  s.role = static_cast<QComboBox*>(m_table->cellWidget(row, kRole))->currentText();
  s.unit = static_cast<QComboBox*>(m_table->cellWidget(row, kUnit))->currentData().toString();
  s.scale = static_cast<QLineEdit*>(m_table->cellWidget(row, kScale))->text();
  return s;
}

bool ImportColumnsPage::setColumn(int column, const QString& role, const QString& unit, double scale) {
  if (column < 0 || column >= m_table->rowCount() || !roleCodes().contains(role)) return false;
  if (!unit.isEmpty() && !unitsFor(role).contains(unit)) return false;
  setRowRole(column, role, unit);
  static_cast<QLineEdit*>(m_table->cellWidget(column, kScale))->setText(QString::number(scale, 'g', 17));
  return true;
}

QString ImportColumnsPage::role(int column) const {
  return column >= 0 && column < m_table->rowCount() ? rowState(column).role : QStringLiteral("ignore");
}

QString ImportColumnsPage::unit(int column) const {
  return column >= 0 && column < m_table->rowCount() ? rowState(column).unit : QString();
}

void ImportColumnsPage::setSamplingRate(double hz) { m_samplingRate->setText(QString::number(hz, 'g', 17)); }

void ImportColumnsPage::updateSamplingRateEnabled() {
  bool hasTime = false;
  for (int r = 0; r < m_table->rowCount(); ++r) hasTime = hasTime || rowState(r).role == QStringLiteral("time");
  m_samplingRate->setEnabled(!hasTime);
}

bool ImportColumnsPage::applyTo(CsvImportSpec& spec, QString* error) const {
  const auto fail = [error](const QString& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  std::map<QString, int> columnOf;  // role code -> 0-based column
  std::map<int, double> scaleOf;
  for (int r = 0; r < m_table->rowCount(); ++r) {
    const Row s = rowState(r);
    if (s.role == QStringLiteral("ignore")) continue;
    if (const auto it = columnOf.find(s.role); it != columnOf.end())
      return fail(tr("%1 is assigned to columns %2 and %3").arg(s.role).arg(it->second + 1).arg(r + 1));
    bool ok = false;
    const double scale = s.scale.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(scale) || scale == 0.0)
      return fail(tr("the scale of column %1 must be a non-zero number, got '%2'").arg(r + 1).arg(s.scale));
    columnOf[s.role] = r;
    scaleOf[r] = scale;
  }
  std::vector<ColumnMapping> columns;
  for (const QString& code : roleCodes()) {
    const auto it = columnOf.find(code);
    if (it == columnOf.end()) continue;
    const int channel = code.size() == 2 ? code.at(1).digitValue() : 0;
    if (channel > 1 && columnOf.count(QString(code.at(0)) + QString::number(channel - 1)) == 0)
      return fail(tr("%1 is mapped but %2%3 is not: number the channels from 1 without gaps")
                      .arg(code)
                      .arg(code.at(0))
                      .arg(channel - 1));
    columns.push_back({it->second, columnRole(code), rowState(it->second).unit.toStdString(), scaleOf[it->second]});
  }
  std::optional<double> rate;
  if (columnOf.count(QStringLiteral("time")) == 0) {
    bool ok = false;
    const double hz = m_samplingRate->text().trimmed().toDouble(&ok);
    if (!ok || !(hz > 0.0) || !std::isfinite(hz))
      return fail(tr("no time column: enter a positive sampling rate in Hz"));
    rate = hz;
  }
  spec.columns = std::move(columns);
  spec.samplingRate_Hz = rate;
  return true;
}

void ImportColumnsPage::setPreviewSource(const QString& file, const CsvImportSpec& layout) {
  m_previewFile = file;
  m_previewLayout = layout;
  refreshPlot();
}

void ImportColumnsPage::refreshPlot() {
  if (m_rebuilding) return;
  // Every mapped row with a number as scale, even while the mapping is incomplete (the plot helps finish it).
  std::vector<ImportPlotPreview::Channel> channels;
  for (int r = 0; r < m_table->rowCount(); ++r) {
    const Row s = rowState(r);
    bool ok = false;
    const double scale = s.scale.trimmed().toDouble(&ok);
    if (s.role == QStringLiteral("ignore") || !ok || !std::isfinite(scale) || scale == 0.0) continue;
    channels.push_back({s.role, {r, columnRole(s.role), s.unit.toStdString(), scale}});
  }
  bool ok = false;
  const double hz = m_samplingRate->text().trimmed().toDouble(&ok);
  m_plot->showChannels(m_previewFile, m_previewLayout, channels, ok && std::isfinite(hz) && hz > 0.0 ? hz : 0.0);
}

void ImportColumnsPage::load(const CsvImportSpec& spec) {
  QStringList names, first;
  for (int r = 0; r < m_table->rowCount(); ++r) {
    names << m_table->item(r, kName)->text();
    first << m_table->item(r, kFirst)->text();
  }
  for (const ColumnMapping& c : spec.columns)
    while (names.size() <= c.column) names << tr("Column %1").arg(names.size() + 1);
  std::vector<Row> rows(static_cast<std::size_t>(names.size()));
  std::map<ColumnRole, int> count;
  for (const ColumnMapping& c : spec.columns) {
    Row& row = rows[static_cast<std::size_t>(c.column)];
    const int k = ++count[c.role];
    switch (c.role) {
      case ColumnRole::Ignore:
        continue;
      case ColumnRole::Time:
        row.role = QStringLiteral("time");
        break;
      case ColumnRole::Force:
        row.role = QStringLiteral("F%1").arg(k);
        break;
      case ColumnRole::Acceleration:
        row.role = QStringLiteral("A%1").arg(k);
        break;
      case ColumnRole::Velocity:
        row.role = QStringLiteral("V%1").arg(k);
        break;
    }
    row.unit = QString::fromStdString(c.unit);
    row.scale = QString::number(c.scale, 'g', 17);
  }
  rebuild(names, first, rows);
  m_samplingRate->setText(spec.samplingRate_Hz ? QString::number(*spec.samplingRate_Hz, 'g', 17) : QString());
}

}  // namespace dm
