#pragma once
//! \file InspectionController.h
//! Fit by inspection in the main window (issue 4 §4-6): the match view of the shown solution and the
//! resistance editor (tabs of the central area; the editor needs the full height for its table, chart and
//! E1-E3 panel), the Error, Reduced and Resistance Delta curves and E1-E3 windows of the solution in the Delta
//! view, and the overlay
//! of a compared solution. Each edit in the editor is an undo step of the document.

#include <string>
#include <vector>

#include <QObject>

#include "match/ForwardModel.h"
#include "project/Project.h"
#include "units/Units.h"

class QMainWindow;
class QMenu;
class QTabWidget;

namespace dm {

class DeltaView;
class MatchView;
class ProjectDocument;
class ResistanceEditor;

//! Shows the solution named by showSolution() in the match view, the Delta view and the editor. An edit
//! in the editor is stored in the document at once (one undo step, consecutive nudges of one cell merged);
//! when the shown solution is an "automatic" or "thesis routine" result, the first edit makes a "by
//! inspection N" copy (made current) and edits the copy, so the engine's solution is kept as it was (data
//! set 12). Undo and redo put the document's state back, and the solution is shown again from it.
class InspectionController : public QObject {
  Q_OBJECT

 public:
  //! Adds the match view and the editor as tabs of \p tabs and Fit by inspection to \p editMenu; the
  //! editor's Undo / Redo buttons trigger the document's.
  InspectionController(ProjectDocument* document, QMainWindow* window, DeltaView* delta, QTabWidget* tabs,
                       QMenu* editMenu);

  //! The match view (measured vs computed force, overlay, pile forces, displacements).
  [[nodiscard]] MatchView* matchView() const { return m_match; }
  //! The resistance editor.
  [[nodiscard]] ResistanceEditor* editor() const { return m_editor; }
  //! Unit system of the match view and the editor.
  void setUnitSystem(units::System system);
  //! Shows solution \p row of blow \p blow (-1: none); SolutionsController::solutionShown.
  void showSolution(int blow, int row);
  //! The ticked solutions (SolutionsController::compareRequested): the first other one is overlaid.
  void setCompared(const std::vector<ProjectSolution>& solutions);

 private:
  void applyEdit();
  void updateOverlay();
  void clearSolution();
  [[nodiscard]] const ProjectSolution* solution(int row) const;
  void showMessage(const QString& text);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  MatchView* m_match = nullptr;
  ResistanceEditor* m_editor = nullptr;
  DeltaView* m_delta = nullptr;
  QTabWidget* m_tabs = nullptr;
  int m_blow = -1;                      //!< blow of the shown solution
  int m_row = -1;                       //!< row of the shown solution (-1: none)
  std::vector<std::string> m_compared;  //!< names of the ticked solutions
  bool m_applying = false;              //!< an edit is being stored or a solution set up: ignore the echoes
};

}  // namespace dm
