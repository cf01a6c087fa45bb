#include "widgets/SiteTree.h"

#include <algorithm>

#include <QHeaderView>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "site/SiteEventKind.h"

namespace dm {

namespace {
constexpr int kEventRole = Qt::UserRole;     //!< an event's id (a pile item has none)
constexpr int kPileRole = Qt::UserRole + 1;  //!< a pile's name

//! The abbreviations of pile testing (the tooltip says it in full): EOD, BOR, restrike.
std::string kindLabel(SiteEventKind kind) {
  switch (kind) {
    case SiteEventKind::EndOfDrive:
      return "EOD";
    case SiteEventKind::BeginningOfRestrike:
      return "BOR";
    case SiteEventKind::Restrike:
      return "restrike";
  }
  return "EOD";
}
}  // namespace

SiteTree::SiteTree(QWidget* parent) : QWidget(parent) {
  m_tree = new QTreeWidget;
  m_tree->setObjectName(QStringLiteral("siteTree"));
  m_tree->setColumnCount(ColumnCount);
  m_tree->setAlternatingRowColors(true);
  m_tree->setUniformRowHeights(true);
  m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_tree->header()->setStretchLastSection(false);
  // The first column is as wide as an event's kind: a pile's line spans the columns, and sized to it the
  // first column pushed the counts out of a 300 px dock.
  m_tree->setIndentation(14);
  m_tree->header()->setSectionResizeMode(Name, QHeaderView::Fixed);
  connect(m_tree, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* now, QTreeWidgetItem*) {
    if (!now) return;
    const std::int64_t id = now->data(Name, kEventRole).toLongLong();
    if (id == 0 || id == m_current) return;  // a pile: its events are below it
    m_current = id;
    Q_EMIT eventSelected(id);
  });
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(m_tree);
  fill();
}

void SiteTree::setSite(std::vector<PileEvents> piles) {
  m_piles = std::move(piles);
  fill();
}

void SiteTree::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  fill();
}

void SiteTree::fill() {
  const QSignalBlocker block(m_tree);
  m_tree->clear();
  const bool us = m_system == units::System::US;
  m_tree->setHeaderLabels(
      {QStringLiteral("Event"), QStringLiteral("Date"), QStringLiteral("Blows"), QStringLiteral("Matched")});
  for (const auto& [pile, events] : m_piles) {
    // A pile is one line over the columns ("P-1 \u00B7 2 events \u00B7 R_req 1800 kN"): the dock is narrow
    // at 1366 px, and the events' columns say what they count.
    auto* p = new QTreeWidgetItem(m_tree);
    QString text = QStringLiteral("%1 \u00B7 %2 %3")
                       .arg(QString::fromStdString(pile.name))
                       .arg(pile.eventCount)
                       .arg(pile.eventCount == 1 ? QStringLiteral("event") : QStringLiteral("events"));
    if (pile.requiredCapacity_N)
      text += QStringLiteral(" \u00B7 R_req %1 %2")
                  .arg(*pile.requiredCapacity_N / (us ? units::kip : units::kN), 0, 'f', us ? 1 : 0)
                  .arg(us ? QStringLiteral("kip") : QStringLiteral("kN"));
    p->setText(Name, text);
    p->setData(Name, kPileRole, QString::fromStdString(pile.name));
    const QString hammer =
        pile.hammer.empty() ? QString() : QStringLiteral("; hammer %1").arg(QString::fromStdString(pile.hammer));
    p->setToolTip(Name, QStringLiteral("%1 events, %2 blows%3").arg(pile.eventCount).arg(pile.blowCount).arg(hammer));
    p->setFirstColumnSpanned(true);
    for (const SiteEvent& e : events) {
      auto* item = new QTreeWidgetItem(p);
      item->setText(Name, QString::fromStdString(kindLabel(e.kind)));
      item->setToolTip(Name, QString::fromStdString(describe(e.kind) + (e.notes.empty() ? "" : ": " + e.notes)));
      // The day in the column (the width of a 1366 px screen's dock), the time of day in its tooltip.
      item->setText(Date, QString::fromStdString(e.dateTime.substr(0, 10)));
      item->setToolTip(Date, QString::fromStdString(e.dateTime).replace(QLatin1Char('T'), QLatin1Char(' ')));
      item->setText(Count, QString::number(e.blowCount));
      item->setText(Matched, QString::number(e.matchedCount));
      item->setData(Name, kEventRole, QVariant::fromValue<qlonglong>(e.id));
      item->setTextAlignment(Count, Qt::AlignRight | Qt::AlignVCenter);
      item->setTextAlignment(Matched, Qt::AlignRight | Qt::AlignVCenter);
    }
  }
  m_tree->expandAll();
  int kind = m_tree->fontMetrics().horizontalAdvance(QStringLiteral("Event"));
  for (SiteEventKind k : {SiteEventKind::EndOfDrive, SiteEventKind::Restrike, SiteEventKind::BeginningOfRestrike})
    kind = std::max(kind, m_tree->fontMetrics().horizontalAdvance(QString::fromStdString(kindLabel(k))));
  m_tree->header()->resizeSection(Name, m_tree->indentation() + kind + 20);
  updateMinimumWidth();
  if (QTreeWidgetItem* item = itemOf(m_current))
    m_tree->setCurrentItem(item);
  else
    m_current = 0;
}

void SiteTree::updateMinimumWidth() {
  // The four columns of an event and a pile's line beside the vertical scroll bar, measured in the tree's font:
  // a fixed 370 px cut the Matched column at the font of the off-screen platform (#19 at 1366 x 768).
  const QHeaderView* header = m_tree->header();
  int columns = header->sectionSize(Name);
  for (int c = Date; c < ColumnCount; ++c)
    columns +=
        std::max(header->sectionSizeHint(c), static_cast<const QAbstractItemView*>(m_tree)->sizeHintForColumn(c));
  int pileLine = 0;
  for (int p = 0; p < m_tree->topLevelItemCount(); ++p)
    pileLine = std::max(pileLine, m_tree->fontMetrics().horizontalAdvance(m_tree->topLevelItem(p)->text(Name)) +
                                      m_tree->indentation() + 12);
  const QMargins margins = layout()->contentsMargins();
  setMinimumWidth(std::max(columns, pileLine) + m_tree->verticalScrollBar()->sizeHint().width() +
                  2 * m_tree->frameWidth() + margins.left() + margins.right() + 2);
}

QTreeWidgetItem* SiteTree::itemOf(std::int64_t eventId) const {
  if (eventId == 0) return nullptr;
  for (int p = 0; p < m_tree->topLevelItemCount(); ++p) {
    QTreeWidgetItem* pile = m_tree->topLevelItem(p);
    for (int k = 0; k < pile->childCount(); ++k)
      if (pile->child(k)->data(Name, kEventRole).toLongLong() == eventId) return pile->child(k);
  }
  return nullptr;
}

void SiteTree::setCurrentEvent(std::int64_t eventId) {
  m_current = eventId;
  const QSignalBlocker block(m_tree);
  if (QTreeWidgetItem* item = itemOf(eventId))
    m_tree->setCurrentItem(item);
  else
    m_tree->setCurrentItem(nullptr);
}

}  // namespace dm
