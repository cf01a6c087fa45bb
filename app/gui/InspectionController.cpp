#include "InspectionController.h"

#include <algorithm>
#include <exception>

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QUndoStack>

#include "ProjectDocument.h"
#include "match/InspectionModel.h"
#include "widgets/DeltaView.h"
#include "widgets/InspectionSession.h"
#include "widgets/MatchView.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/SolutionListModel.h"

namespace dm {

InspectionController::InspectionController(ProjectDocument* document, QMainWindow* window, DeltaView* delta,
                                           QTabWidget* tabs, QMenu* editMenu)
    : QObject(window), m_document(document), m_window(window), m_delta(delta), m_tabs(tabs) {
  m_match = new MatchView;
  tabs->addTab(m_match, QStringLiteral("Match"));
  m_editor = new ResistanceEditor;
  m_editor->setEnabled(false);
  // Its tool row (with the key hint) asks for ~1300 px; between the docks the hint is clipped instead of
  // widening the window.
  m_editor->setMinimumWidth(640);
  tabs->addTab(m_editor, QStringLiteral("Resistance editor"));
  // One history for the project: the editor's buttons are the Edit menu's Undo and Redo.
  QAction* undo = editMenu->findChild<QAction*>(QStringLiteral("actionUndo"));
  QAction* redo = editMenu->findChild<QAction*>(QStringLiteral("actionRedo"));
  if (undo && redo) m_editor->useUndoActions(undo, redo);
  m_editor->setUnitsChoiceVisible(false);  // View \u2192 Units sets every view's units (issue #20)

  editMenu->addSeparator();
  QAction* fit = editMenu->addAction(QStringLiteral("&Fit by inspection"));
  fit->setShortcut(QKeySequence(QStringLiteral("Ctrl+E")));
  connect(fit, &QAction::triggered, this, [this] {
    m_tabs->setCurrentWidget(m_editor);
    m_editor->tableView()->setFocus();
  });
  connect(m_editor, &ResistanceEditor::solutionEdited, this, &InspectionController::applyEdit);
}

void InspectionController::setUnitSystem(units::System system) {
  m_match->setUnitSystem(system);
  m_editor->setUnitSystem(system);
}

void InspectionController::showMessage(const QString& text) { m_window->statusBar()->showMessage(text, 10000); }

const ProjectSolution* InspectionController::solution(int row) const {
  const auto& blows = m_document->project().blows;
  if (m_blow < 0 || m_blow >= static_cast<int>(blows.size())) return nullptr;
  const auto& list = blows[static_cast<std::size_t>(m_blow)].solutions;
  if (row < 0 || row >= static_cast<int>(list.size())) return nullptr;
  return &list[static_cast<std::size_t>(row)];
}

void InspectionController::clearSolution() {
  m_row = -1;
  m_match->clear();
  m_delta->clearDerivedCurves();
  m_delta->clearResistanceDeltaOverlays();
  m_delta->clearMatchWindows();
  m_editor->setEnabled(false);
}

void InspectionController::showSolution(int blow, int row) {
  if (m_applying) return;  // the edited solution is already shown
  m_blow = blow;
  const ProjectSolution* s = solution(row);
  if (!s || !s->hasResults || blow != m_document->currentBlow()) {
    clearSolution();
    return;
  }
  m_applying = true;  // putting the stored effects back is no edit
  try {
    const ForwardModelParams fp = forwardParamsOf(*s);  // as matched: its pile model and soil top
    m_match->setSolution(m_document->blow(), *s, fp);
    m_delta->setSolutionSignals(*m_match->solutionSignals());
    m_delta->showModelCurves(ForwardModel(m_document->blow(), fp), s->soil);
    InspectionModelParams ip;
    ip.forward = fp;
    m_editor->setBlow(m_document->blow(), s->soil, s->precompression_N, ip);
    const ModelEffects effects = m_document->effects(blow, s->name);
    if (!effects.empty()) m_editor->session()->restoreEffects(effects);
    m_editor->setEnabled(true);
    m_row = row;
  } catch (const std::exception& e) {
    m_applying = false;
    clearSolution();
    showMessage(QStringLiteral("Solution %1 cannot be shown: %2").arg(QString::fromStdString(s->name), e.what()));
    return;
  }
  m_applying = false;
  updateOverlay();
}

void InspectionController::applyEdit() {
  const ProjectSolution* shown = solution(m_row);
  if (m_applying || !shown || m_blow != m_document->currentBlow()) return;
  std::vector<ProjectSolution> list = m_document->project().blows[static_cast<std::size_t>(m_blow)].solutions;
  int row = m_row;
  if (shown->method != "inspection") {
    // The engine's result stays as it was; the edit goes to a "by inspection N" copy (data set 12).
    SolutionListModel model;  // the one naming rule for copies
    model.setSolutions(list);
    row = model.duplicate(row);
    if (row < 0) return;
    list = model.solutions();
  }
  ProjectSolution& edited = list[static_cast<std::size_t>(row)];
  edited.soil = m_editor->soil();
  edited.quality = m_editor->quality();
  edited.maxDamping_N = m_editor->session()->model().maxDamping().sum();
  // The engine's S_p share and ranges belonged to the matched soil; no near-equivalent search was made.
  edited.precompressionShare_N.resize(0);
  edited.capacityRange_N = {0.0, 0.0};
  edited.toeRange_N = {0.0, 0.0};
  edited.shaftRange_N = {0.0, 0.0};
  edited.hasResults = true;
  const ProjectSolution result = edited;
  m_applying = true;
  m_document->editSolutions(m_blow, std::move(list), m_editor->lastEditText(), result.name,
                            m_editor->session()->effects(), m_editor->lastEditMergeKey());
  m_row = row;
  m_applying = false;
  try {
    m_match->setSolution(m_document->blow(), result, forwardParamsOf(result));
    m_delta->setSolutionSignals(*m_match->solutionSignals());
    m_delta->showModelCurves(ForwardModel(m_document->blow(), forwardParamsOf(result)), result.soil);
  } catch (const std::exception& e) {
    showMessage(QStringLiteral("Edited solution cannot be analysed: %1").arg(e.what()));
  }
  updateOverlay();
}

void InspectionController::setCompared(const std::vector<ProjectSolution>& solutions) {
  m_compared.clear();
  for (const ProjectSolution& s : solutions) m_compared.push_back(s.name);
  if (!m_applying) updateOverlay();  // ticks put back after an edit: the edit updates the overlay
}

void InspectionController::updateOverlay() {
  const ProjectSolution* shown = solution(m_row);
  if (!shown || !m_match->solutionSignals()) return;
  // The first ticked solution other than the shown one is drawn over it.
  const auto it =
      std::find_if(m_compared.begin(), m_compared.end(), [&](const std::string& name) { return name != shown->name; });
  const ProjectSolution* other = nullptr;
  if (it != m_compared.end())
    for (int r = 0; solution(r); ++r)
      if (solution(r)->name == *it) other = solution(r);
  if (!other || !other->hasResults) {
    m_match->clearOverlay();
    return;
  }
  try {
    m_match->setOverlay(QString::fromStdString(other->name), m_document->blow(), *other, forwardParamsOf(*other));
  } catch (const std::exception& e) {
    m_match->clearOverlay();
    showMessage(QStringLiteral("No overlay: %1").arg(e.what()));
  }
}

}  // namespace dm
