#include "widgets/SiteTree.h"

#include <QHeaderView>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "site/SiteEventKind.h"

namespace dm {

namespace {
constexpr int kEventRole = Qt::UserRole;  //!< an event's id (a pile item has none)
}  // namespace

SiteTree::SiteTree(QWidget* parent) : QWidget(parent) {
  m_tree = new QTreeWidget;
  m_tree->setObjectName(QStringLiteral("siteTree"));
  m_tree->setColumnCount(ColumnCount);
  m_tree->setAlternatingRowColors(true);
  m_tree->setUniformRowHeights(true);
  m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_tree->header()->setStretchLastSection(false);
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
  m_tree->setHeaderLabels({QStringLiteral("Pile / event"), QStringLiteral("Date"), QStringLiteral("Events / blows"),
                           QStringLiteral("Matched"),
                           us ? QStringLiteral("R required (kip)") : QStringLiteral("R required (kN)")});
  for (const auto& [pile, events] : m_piles) {
    auto* p = new QTreeWidgetItem(m_tree);
    p->setText(Name, QString::fromStdString(pile.name));
    p->setText(Count, QString::number(pile.eventCount));
    p->setToolTip(Count, QStringLiteral("%1 events, %2 blows").arg(pile.eventCount).arg(pile.blowCount));
    if (pile.requiredCapacity_N)
      p->setText(Required, QString::number(*pile.requiredCapacity_N / (us ? units::kip : units::kN), 'f', us ? 1 : 0));
    if (!pile.hammer.empty())
      p->setToolTip(Name, QStringLiteral("Hammer: %1").arg(QString::fromStdString(pile.hammer)));
    for (const SiteEvent& e : events) {
      auto* item = new QTreeWidgetItem(p);
      item->setText(Name, QString::fromStdString(describe(e.kind)));
      item->setText(Date, QString::fromStdString(e.dateTime).replace(QLatin1Char('T'), QLatin1Char(' ')));
      item->setText(Count, QString::number(e.blowCount));
      item->setText(Matched, QString::number(e.matchedCount));
      item->setData(Name, kEventRole, QVariant::fromValue<qlonglong>(e.id));
      if (!e.notes.empty()) item->setToolTip(Name, QString::fromStdString(e.notes));
    }
    for (int c = Count; c <= Required; ++c) p->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
    for (int k = 0; k < p->childCount(); ++k)
      for (int c = Count; c <= Required; ++c) p->child(k)->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
  }
  m_tree->expandAll();
  if (QTreeWidgetItem* item = itemOf(m_current))
    m_tree->setCurrentItem(item);
  else
    m_current = 0;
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
