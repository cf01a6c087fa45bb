#include "InspectionController.h"

#include <algorithm>
#include <exception>

#include <QAction>
#include <QMenu>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QUndoStack>

#include "MainWindow.h"
#include "SolutionsController.h"
#include "match/InspectionModel.h"
#include "widgets/DeltaView.h"
#include "widgets/InspectionSession.h"
#include "widgets/MatchView.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/SolutionListModel.h"
#include "widgets/SolutionsPanel.h"

namespace dm {

InspectionController::InspectionController(MainWindow* window, SolutionsController* solutions, QTabWidget* tabs,
                                           QMenu* editMenu)
    : QObject(window), m_window(window), m_solutions(solutions), m_delta(window->deltaView()), m_tabs(tabs) {
  m_match = new MatchView;
  tabs->addTab(m_match, QStringLiteral("Match"));
  m_editor = new ResistanceEditor;
  m_editor->setEnabled(false);
  // Its tool row (with the key hint) asks for ~1300 px; between the docks the hint is clipped instead of
  // widening the window.
  m_editor->setMinimumWidth(640);
  tabs->addTab(m_editor, QStringLiteral("Resistance editor"));

  editMenu->addAction(m_editor->undoAction());
  editMenu->addAction(m_editor->redoAction());
  editMenu->addSeparator();
  QAction* fit = editMenu->addAction(QStringLiteral("&Fit by inspection"));
  fit->setShortcut(QKeySequence(QStringLiteral("Ctrl+E")));
  connect(fit, &QAction::triggered, this, [this] {
    m_tabs->setCurrentWidget(m_editor);
    m_editor->tableView()->setFocus();
  });

  connect(solutions, &SolutionsController::solutionShown, this, &InspectionController::showSolution);
  connect(solutions, &SolutionsController::compareRequested, this, &InspectionController::setCompared);
  connect(m_editor, &ResistanceEditor::solutionEdited, this, &InspectionController::applyEdit);
}

ForwardModelParams InspectionController::forwardParams(const Solution& s) {
  return forwardParamsOf(s);  // as matched: its pile model and soil top
}

void InspectionController::setUnitSystem(units::System system) {
  m_match->setUnitSystem(system);
  m_editor->setUnitSystem(system);
}

void InspectionController::refresh() { showSolution(m_solutions->shownBlow(), m_row); }

void InspectionController::clearSolution() {
  m_row = -1;
  m_match->clear();
  m_delta->clearDerivedCurves();
  m_delta->clearMatchWindows();
  m_editor->session()->undoStack()->clear();  // its edits belonged to the previous solution
  m_editor->setEnabled(false);
}

void InspectionController::showSolution(int /*blow*/, int row) {
  if (m_applying) return;  // the edited solution is already shown
  const ProjectSolution* s = m_solutions->solution(row);
  if (!s || !s->hasResults || !m_window->hasRecord()) {
    clearSolution();
    return;
  }
  try {
    const ForwardModelParams fp = forwardParams(*s);
    m_match->setSolution(m_window->blow(), *s, fp);
    m_delta->setSolutionSignals(*m_match->solutionSignals());
    InspectionModelParams ip;
    ip.forward = fp;
    m_editor->setBlow(m_window->blow(), s->soil, s->precompression_N, ip);
    m_editor->setEnabled(true);
    m_row = row;
  } catch (const std::exception& e) {
    clearSolution();
    m_window->statusBar()->showMessage(
        QStringLiteral("Solution %1 cannot be shown: %2").arg(QString::fromStdString(s->name), e.what()), 10000);
    return;
  }
  updateOverlay();
}

void InspectionController::applyEdit() {
  const ProjectSolution* shown = m_solutions->solution(m_row);
  if (m_applying || !shown || !m_window->hasRecord()) return;
  int row = m_row;
  m_applying = true;
  if (shown->method != "inspection") {
    // The engine's result stays as it was; the edit goes to a "by inspection N" copy (data set 12).
    const int copy = m_solutions->panel()->model()->duplicate(row);
    if (copy < 0) {
      m_applying = false;
      return;
    }
    m_solutions->panel()->setCurrentRow(copy);
    row = copy;
  }
  ProjectSolution edited = *m_solutions->solution(row);
  edited.soil = m_editor->soil();
  edited.quality = m_editor->quality();
  edited.maxDamping_N = m_editor->session()->model().maxDamping().sum();
  // The engine's S_p share and ranges belonged to the matched soil; no near-equivalent search was made.
  edited.precompressionShare_N.resize(0);
  edited.capacityRange_N = {0.0, 0.0};
  edited.toeRange_N = {0.0, 0.0};
  edited.shaftRange_N = {0.0, 0.0};
  edited.hasResults = true;
  m_solutions->replaceSolution(row, edited);
  m_row = row;
  m_applying = false;
  try {
    m_match->setSolution(m_window->blow(), edited, forwardParams(edited));
    m_delta->setSolutionSignals(*m_match->solutionSignals());
  } catch (const std::exception& e) {
    m_window->statusBar()->showMessage(QStringLiteral("Edited solution cannot be analysed: %1").arg(e.what()), 10000);
  }
  updateOverlay();
}

void InspectionController::setCompared(const std::vector<ProjectSolution>& solutions) {
  if (m_applying) return;  // ticks put back after an edit
  m_compared.clear();
  for (const ProjectSolution& s : solutions) m_compared.push_back(s.name);
  updateOverlay();
}

void InspectionController::updateOverlay() {
  const ProjectSolution* shown = m_solutions->solution(m_row);
  if (!shown || !m_match->solutionSignals()) return;
  // The first ticked solution other than the shown one is drawn over it.
  const auto it =
      std::find_if(m_compared.begin(), m_compared.end(), [&](const std::string& name) { return name != shown->name; });
  const ProjectSolution* other = nullptr;
  if (it != m_compared.end())
    for (int r = 0; m_solutions->solution(r); ++r)
      if (m_solutions->solution(r)->name == *it) other = m_solutions->solution(r);
  if (!other || !other->hasResults) {
    m_match->clearOverlay();
    return;
  }
  try {
    m_match->setOverlay(QString::fromStdString(other->name), m_window->blow(), *other, forwardParams(*other));
  } catch (const std::exception& e) {
    m_match->clearOverlay();
    m_window->statusBar()->showMessage(QStringLiteral("No overlay: %1").arg(e.what()), 10000);
  }
}

}  // namespace dm
