#include "widgets/DataQualityPanel.h"

#include <algorithm>
#include <cmath>

#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include "quality/QualityCheckText.h"
#include "widgets/Palette.h"
#include "widgets/StatusLight.h"

namespace dm {

namespace {

//! A round traffic light; grey when the check could not judge (NaN value).
QIcon light(QualityStatus s, bool judged) { return statusLight(judged ? statusColor(s) : palette::kGrey, 14); }

//! What the limit column means for this check.
QString limitToolTip(const QualityCheck& c) {
  const QString which = c.status == QualityStatus::Fail ? QStringLiteral("fail") : QStringLiteral("warn");
  switch (c.rule) {
    case LimitRule::AtMost:
      return QStringLiteral("The %1 limit: the value may be at most this.").arg(which);
    case LimitRule::AtLeast:
      return QStringLiteral("The %1 limit: the value must be at least this.").arg(which);
    case LimitRule::Within:
      return QStringLiteral("The %1 band: the value must lie within it.").arg(which);
  }
  return {};
}

}  // namespace

DataQualityPanel::DataQualityPanel(QWidget* parent) : QWidget(parent) {
  m_title = new QLabel;
  m_title->setWordWrap(true);
  m_table = new QTableWidget(0, ColumnCount);
  m_table->setHorizontalHeaderLabels(
      {QString(), QStringLiteral("Check"), QStringLiteral("Status"), QStringLiteral("Value"), QStringLiteral("Limit")});
  m_table->verticalHeader()->setVisible(false);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(true);
  // The light is a 14 px icon: a narrow fixed column leaves the limits their width in a 1366 px screen's dock.
  m_table->horizontalHeader()->setMinimumSectionSize(20);
  m_table->horizontalHeader()->setSectionResizeMode(Light, QHeaderView::Fixed);
  m_table->horizontalHeader()->resizeSection(Light, 24);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_message = new QLabel;
  m_message->setWordWrap(true);
  m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_message->setMinimumHeight(64);
  m_message->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_title);
  layout->addWidget(m_table, 1);
  layout->addWidget(m_message);
  connect(m_table, &QTableWidget::itemSelectionChanged, this, &DataQualityPanel::rowSelected);
  clear();
}

void DataQualityPanel::clear() {
  m_report = QualityReport{};
  m_table->setRowCount(0);
  m_title->setText(QStringLiteral("No blow shown."));
  m_message->clear();
}

void DataQualityPanel::setReport(const QualityReport& report, const QString& title) {
  const QSignalBlocker block(m_table);
  m_report = report;
  m_title->setText(title);
  m_table->setRowCount(static_cast<int>(report.checks().size()));
  int row = 0;
  for (const QualityCheck& c : report.checks()) {
    const bool judged = std::isfinite(c.value);
    auto* lamp = new QTableWidgetItem(light(c.status, judged), QString());
    m_table->setItem(row, Light, lamp);
    QString name = QString::fromStdString(c.name);
    for (std::size_t i = 0; i < c.channels.size(); ++i)
      name += (i == 0 ? QStringLiteral(" (") : QStringLiteral(", ")) + QString::fromStdString(c.channels[i]);
    if (!c.channels.empty()) name += QLatin1Char(')');
    auto* check = new QTableWidgetItem(name);
    check->setData(Qt::UserRole, QString::fromStdString(c.name));
    check->setToolTip(QString::fromStdString(c.message));
    m_table->setItem(row, Check, check);
    auto* status =
        new QTableWidgetItem(judged || c.status != QualityStatus::Pass ? QString::fromStdString(toString(c.status))
                                                                       : QStringLiteral("not judged"));
    status->setForeground(judged ? statusColor(c.status) : palette::kGrey);
    m_table->setItem(row, Status, status);
    // One wording with `deltamatch-cli check` and the report: value and limit are the same kind of number.
    auto* value = new QTableWidgetItem(QString::fromStdString(checkValueText(c)));
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_table->setItem(row, Value, value);
    auto* limit = new QTableWidgetItem(QString::fromStdString(checkLimitText(c)));
    limit->setToolTip(limitToolTip(c));
    limit->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_table->setItem(row, Limit, limit);
    ++row;
  }
  // The style's margins around the icon differ (Qt 6's Fusion needs 27 px): at least 24, as much as it asks.
  m_table->resizeColumnToContents(Light);
  QHeaderView* header = m_table->horizontalHeader();
  header->resizeSection(Light, std::max(24, header->sectionSize(Light)));
  m_message->setText(report.checks().empty()
                         ? QString()
                         : QStringLiteral("Select a check to see what it means and where the record is at fault."));
}

QString DataQualityPanel::messageText() const { return m_message->text(); }

bool DataQualityPanel::selectCheck(const QString& name) {
  for (int r = 0; r < m_table->rowCount(); ++r)
    if (m_table->item(r, Check)->data(Qt::UserRole).toString() == name) {
      m_table->selectRow(r);
      return true;
    }
  return false;
}

void DataQualityPanel::rowSelected() {
  const QList<QTableWidgetItem*> items = m_table->selectedItems();
  if (items.isEmpty()) return;
  const int row = items.front()->row();
  if (row < 0 || row >= static_cast<int>(m_report.checks().size())) return;
  const QualityCheck& c = m_report.checks()[static_cast<std::size_t>(row)];
  QString text = QStringLiteral("<b>%1: %2.</b> %3")
                     .arg(QString::fromStdString(c.name), QString::fromStdString(toString(c.status)),
                          QString::fromStdString(c.message).toHtmlEscaped());
  if (c.faultStart_s && c.faultEnd_s)
    text += QStringLiteral(" <i>At fault: t = %1 \u2026 %2 ms (shaded in the traces).</i>")
                .arg(*c.faultStart_s * 1e3, 0, 'f', 2)
                .arg(*c.faultEnd_s * 1e3, 0, 'f', 2);
  m_message->setText(text);
  Q_EMIT checkSelected(QString::fromStdString(c.name));
}

}  // namespace dm
