#pragma once
//! \file SolutionsController.h
//! The Solutions and Results docks: the shown blow's solutions (SolutionsPanel) as the document holds
//! them, every change in the panel (duplicate, rename, delete, preferred) an undo step of the document,
//! and the results of the current solution with the blow's simplified methods (ResultsView).

#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "project/Project.h"
#include "units/Units.h"

class QDockWidget;
class QMainWindow;

namespace dm {

class ProjectDocument;
class ResultsView;
class SolutionsPanel;

//! Shows the document's solutions of the blow shown and writes the panel's edits back to it.
class SolutionsController : public QObject {
  Q_OBJECT

 public:
  //! Adds the two docks to \p window.
  SolutionsController(ProjectDocument* document, QMainWindow* window);

  //! The solutions panel (duplicate, rename, delete, preferred, compare ticks).
  [[nodiscard]] SolutionsPanel* panel() const { return m_panel; }
  //! The results table.
  [[nodiscard]] ResultsView* results() const { return m_results; }
  //! The docks (for the View menu).
  [[nodiscard]] QDockWidget* solutionsDock() const { return m_solutionsDock; }
  [[nodiscard]] QDockWidget* resultsDock() const { return m_resultsDock; }
  //! Unit system of both docks.
  void setUnitSystem(units::System system);
  //! Solution \p row of the shown blow as listed (nullptr for a bad row).
  [[nodiscard]] const ProjectSolution* solution(int row) const;
  //! Index of the blow whose solutions are listed (-1: none).
  [[nodiscard]] int shownBlow() const { return m_shown; }
  //! The data-quality line of the Results dock (QualityController::statusChanged).
  void setDataQuality(const QString& status, const QString& tooltip);

 Q_SIGNALS:
  //! A finished match of blow \p index was added as solution \p row.
  void matchAdded(int index, int row);
  //! The ticked solutions of the shown blow (for the overlay of the match view).
  void compareRequested(const std::vector<dm::ProjectSolution>& solutions);
  //! Solution \p row of blow \p blow is now the one shown (-1: none, or one without results).
  void solutionShown(int blow, int row);

 private:
  void showBlowSolutions(int index);
  void panelEdited();
  void showCurrent(int row);
  //! Gives solutions without results (migrated from schema < 3) their S_p, quality and max D on the
  //! shown blow; true when any changed.
  bool evaluateMissing(std::vector<ProjectSolution>& solutions) const;

  ProjectDocument* m_document;
  QMainWindow* m_window;
  SolutionsPanel* m_panel = nullptr;
  ResultsView* m_results = nullptr;
  QDockWidget* m_solutionsDock = nullptr;
  QDockWidget* m_resultsDock = nullptr;
  int m_shown = -1;  //!< blow whose solutions the panel holds
  bool m_updating = false;
};

}  // namespace dm
