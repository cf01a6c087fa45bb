#pragma once
//! \file SolutionsController.h
//! The Solutions and Results docks: the shown blow's solutions (SolutionsPanel) stored in the project,
//! finished matches added as new solutions ("automatic", "thesis routine"), and the results of the
//! current solution with the blow's simplified methods (ResultsView).

#include <map>
#include <optional>
#include <vector>

#include <QObject>

#include "match/BlowMatcher.h"
#include "project/Project.h"
#include "units/Units.h"

class QDockWidget;

namespace dm {

class AnalysisController;
class MainWindow;
class ProjectController;
class ResultsView;
class SolutionsPanel;

//! Keeps the panel and the project's solutions of the shown blow in step.
class SolutionsController : public QObject {
  Q_OBJECT

 public:
  //! Adds the two docks to \p window and their toggles to \p viewMenu.
  SolutionsController(MainWindow* window, ProjectController* projects, AnalysisController* analysis);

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
  //! Replaces solution \p row of the shown blow (an edit by inspection): stores it in the project, keeps
  //! the row current and the compare ticks, and shows its results. False for a bad row.
  bool replaceSolution(int row, const ProjectSolution& solution);

 Q_SIGNALS:
  //! A finished match of blow \p index was added as solution \p row.
  void matchAdded(int index, int row);
  //! The ticked solutions of the shown blow (for the overlay of the match view).
  void compareRequested(const std::vector<dm::ProjectSolution>& solutions);
  //! Solution \p row of blow \p blow is now the one shown (-1: none, or one without results).
  void solutionShown(int blow, int row);

 private:
  void showBlowSolutions(int index);
  void addMatch(const MatchReport& report);
  void showCurrent(int row);
  //! Gives solutions without results (migrated from schema < 3) their S_p, quality and max D on the
  //! shown blow; true when any changed.
  bool evaluateMissing(std::vector<ProjectSolution>& solutions) const;
  [[nodiscard]] std::optional<PhaseSummary> phases(int index);

  MainWindow* m_window;
  ProjectController* m_projects;
  AnalysisController* m_analysis;
  SolutionsPanel* m_panel = nullptr;
  ResultsView* m_results = nullptr;
  QDockWidget* m_solutionsDock = nullptr;
  QDockWidget* m_resultsDock = nullptr;
  int m_shown = -1;      //!< blow whose solutions the panel holds
  int m_matchBlow = -1;  //!< blow the running match belongs to
  bool m_updating = false;
  std::map<int, PhaseSummary> m_phases;  //!< simplified methods per blow (this session)
};

}  // namespace dm
