#pragma once
//! \file BlowNavigator.h
//! The blow-by-blow navigator (issue §9): the project's blows with capacity, max D and MQ, previous and
//! next, and a batch "Match all" with its progress and Cancel.

#include <vector>

#include <QWidget>

#include "widgets/BlowListModel.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;

namespace dm {

//! Selecting a row (click, keys, previous/next) emits blowSelected(); setCurrent() does not. The
//! navigator only asks: matching is run by its owner, which reports back with setBatchProgress().
class BlowNavigator : public QWidget {
  Q_OBJECT

 public:
  //! An empty navigator.
  explicit BlowNavigator(QWidget* parent = nullptr);

  //! Replaces the list; keeps the current row when it still exists.
  void setBlows(std::vector<BlowSummary> blows);
  //! The table model.
  [[nodiscard]] BlowListModel* model() const { return m_model; }
  //! Unit system of the force columns.
  void setUnitSystem(units::System system);
  //! Marks row \p index as the shown blow without emitting blowSelected(); -1 clears.
  void setCurrent(int index);
  //! The shown blow (-1: none).
  [[nodiscard]] int current() const { return m_current; }
  //! The selected rows (0-based, ascending; Ctrl/Shift+click select several): the blows of a project report.
  [[nodiscard]] std::vector<int> selectedBlows() const;
  //! Selects rows \p rows (the shown blow stays current; no blowSelected()).
  void selectBlows(const std::vector<int>& rows);
  //! Selects the next / previous blow (emits blowSelected()); false at the end / start.
  bool next();
  bool previous();
  //! Shows the batch state: Match all is disabled and Cancel enabled while \p running; \p done of
  //! \p total blows and the overall fraction in [0, 1].
  void setBatchProgress(bool running, int done, int total, double fraction);
  //! Enables or disables changing the blow (while a single match runs).
  void setNavigationEnabled(bool enabled);

 Q_SIGNALS:
  //! The user chose blow \p index (0-based).
  void blowSelected(int index);
  //! The user asked to match every blow in order.
  void matchAllRequested();
  //! The user asked to stop the batch.
  void cancelRequested();

 private:
  void select(int index);
  void updateButtons();

  BlowListModel* m_model = nullptr;
  QTableView* m_table = nullptr;
  QPushButton* m_previous = nullptr;
  QPushButton* m_next = nullptr;
  QPushButton* m_matchAll = nullptr;
  QPushButton* m_cancel = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  int m_current = -1;
  bool m_running = false;
  bool m_navigation = true;
};

}  // namespace dm
