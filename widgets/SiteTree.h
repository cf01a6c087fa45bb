#pragma once
//! \file SiteTree.h
//! The piles of a site and their testing events as a tree (issue #19): a pile with its required capacity
//! and number of events, under it each event with its kind, date, number of blows and of matched blows.
//! The blows themselves are not in the tree (an event may have 10^4): the blow navigator lists those of
//! the event chosen.

#include <cstdint>
#include <utility>
#include <vector>

#include <QWidget>

#include "site/SiteEvent.h"
#include "site/SitePileSummary.h"
#include "units/Units.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace dm {

//! Choosing an event (click, keys) emits eventSelected(); setCurrentEvent() does not.
class SiteTree : public QWidget {
  Q_OBJECT

 public:
  //! A pile with its events, as listed (no record read).
  using PileEvents = std::pair<SitePileSummary, std::vector<SiteEvent>>;
  //! Columns.
  //! Columns of an event (a pile spans them: name, number of events, required capacity; its name in
  //! Qt::UserRole + 1 of column Name, an event's id in Qt::UserRole).
  enum Column { Name, Date, Count, Matched, ColumnCount };

  explicit SiteTree(QWidget* parent = nullptr);

  //! Replaces the tree; the event shown stays current when it is still there.
  void setSite(std::vector<PileEvents> piles);
  //! Unit system of the required capacity.
  void setUnitSystem(units::System system);
  //! Marks event \p eventId as the one listed (0: none), without eventSelected().
  void setCurrentEvent(std::int64_t eventId);
  [[nodiscard]] std::int64_t currentEvent() const { return m_current; }
  //! The tree (for tests: its items).
  [[nodiscard]] QTreeWidget* tree() const { return m_tree; }

 Q_SIGNALS:
  //! The user chose event \p eventId.
  void eventSelected(std::int64_t eventId);

 private:
  void fill();
  //! The width that shows every column without a sideways scroll bar.
  void updateMinimumWidth();
  [[nodiscard]] QTreeWidgetItem* itemOf(std::int64_t eventId) const;

  QTreeWidget* m_tree = nullptr;
  std::vector<PileEvents> m_piles;
  units::System m_system = units::System::SI;
  std::int64_t m_current = 0;
};

}  // namespace dm
