#pragma once
//! \file SolutionsPanel.h
//! The solutions of the shown blow (issue §6): duplicate, rename, delete, mark preferred, and tick
//! solutions to compare as an overlay.

#include <vector>

#include <QWidget>

#include "project/Project.h"
#include "units/Units.h"
#include "widgets/SolutionListModel.h"

class QPushButton;
class QTableView;

namespace dm {

//! A table (SolutionListModel) with Duplicate, Rename, Delete and Preferred buttons acting on the
//! current row. The panel edits its own copy of the list and says so with solutionsEdited(); its owner
//! stores solutions() into the project. Ticks emit compareRequested() with the ticked solutions (the
//! overlay itself is drawn by the match view).
class SolutionsPanel : public QWidget {
  Q_OBJECT

 public:
  //! An empty panel.
  explicit SolutionsPanel(QWidget* parent = nullptr);

  //! Shows \p solutions of a blow; the current row becomes the preferred one (else the last).
  void setSolutions(std::vector<ProjectSolution> solutions);
  //! The solutions as edited.
  [[nodiscard]] const std::vector<ProjectSolution>& solutions() const { return m_model->solutions(); }
  //! The table model (duplicate, rename, remove, setPreferred, append, setCompared, compared).
  [[nodiscard]] SolutionListModel* model() const { return m_model; }
  //! Unit system of R_o.
  void setUnitSystem(units::System system);
  //! Current row (-1: none) and setting it (emits currentSolutionChanged()).
  [[nodiscard]] int currentRow() const;
  void setCurrentRow(int row);

 Q_SIGNALS:
  //! The list changed by the user (or through model()).
  void solutionsEdited();
  //! The ticked solutions changed; \p solutions are the ticked ones, in list order.
  void compareRequested(const std::vector<dm::ProjectSolution>& solutions);
  //! The current row changed (-1: none).
  void currentSolutionChanged(int row);

 protected:
  void changeEvent(QEvent* event) override;  // refits the columns to a new font

 private:
  void renameWithDialog();
  void updateButtons();
  void fitColumns();  //!< short columns as wide as their header and values

  SolutionListModel* m_model = nullptr;
  QTableView* m_table = nullptr;
  QPushButton* m_duplicate = nullptr;
  QPushButton* m_rename = nullptr;
  QPushButton* m_delete = nullptr;
  QPushButton* m_preferred = nullptr;
};

}  // namespace dm
