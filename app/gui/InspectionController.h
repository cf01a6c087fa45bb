#pragma once
//! \file InspectionController.h
//! Fit by inspection in the main window (issue 4 §4-6): the match view of the shown solution and the
//! resistance editor (tabs of the central area; the editor needs the full height for its table, chart and
//! E1-E3 panel) with Edit → Undo / Redo, the Error Delta curve and E1-E3 windows of the solution in the
//! Delta view, and the overlay of a compared solution.

#include <string>
#include <vector>

#include <QObject>

#include "match/ForwardModel.h"
#include "project/Project.h"
#include "units/Units.h"

class QMenu;
class QTabWidget;

namespace dm {

class DeltaView;
class MainWindow;
class MatchView;
class ResistanceEditor;
class SolutionsController;

//! Follows SolutionsController::solutionShown: the shown solution goes into the match view, the Delta
//! view and the editor. An edit in the editor is applied to the shown solution at once; when that is an
//! "automatic" or "thesis routine" result, the first edit makes a "by inspection N" copy (made current)
//! and edits the copy, so the engine's solution is kept as it was (data set 12).
class InspectionController : public QObject {
  Q_OBJECT

 public:
  //! Adds the match view and the editor as tabs of \p tabs and Undo / Redo to \p editMenu.
  InspectionController(MainWindow* window, SolutionsController* solutions, QTabWidget* tabs, QMenu* editMenu);

  //! The match view (measured vs computed force, overlay, pile forces, displacements).
  [[nodiscard]] MatchView* matchView() const { return m_match; }
  //! The resistance editor.
  [[nodiscard]] ResistanceEditor* editor() const { return m_editor; }
  //! Unit system of the match view and the editor.
  void setUnitSystem(units::System system);
  //! Shows the current solution again (e.g. after the blow's markers moved).
  void refresh();

 private:
  void showSolution(int blow, int row);
  void applyEdit();
  void setCompared(const std::vector<ProjectSolution>& solutions);
  void updateOverlay();
  void clearSolution();
  [[nodiscard]] static ForwardModelParams forwardParams(const Solution& s);

  MainWindow* m_window;
  SolutionsController* m_solutions;
  MatchView* m_match = nullptr;
  ResistanceEditor* m_editor = nullptr;
  DeltaView* m_delta = nullptr;
  QTabWidget* m_tabs = nullptr;
  int m_row = -1;                       //!< row of the shown solution (-1: none)
  std::vector<std::string> m_compared;  //!< names of the ticked solutions
  bool m_applying = false;              //!< an edit is being stored: ignore the echoes
};

}  // namespace dm
