#include "SolutionsController.h"

#include <algorithm>
#include <exception>
#include <utility>

#include <QDockWidget>
#include <QMainWindow>
#include <QStatusBar>

#include "ProjectDocument.h"
#include "match/SolutionSignals.h"
#include "widgets/ResultsView.h"
#include "widgets/SolutionListModel.h"
#include "widgets/SolutionsPanel.h"

namespace dm {

namespace {
constexpr double kCaseDamping = kDefaultCaseDamping;  // as MatchRequest's

//! The undo text of a change of the list from \p a to \p b.
QString editText(const std::vector<ProjectSolution>& a, const std::vector<ProjectSolution>& b) {
  if (b.size() > a.size()) return QStringLiteral("Duplicate solution");
  if (b.size() < a.size()) return QStringLiteral("Delete solution");
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].name != b[k].name) return QStringLiteral("Rename solution");
    if (a[k].preferred != b[k].preferred) return QStringLiteral("Mark preferred solution");
  }
  return QStringLiteral("Edit solutions");
}
}  // namespace

SolutionsController::SolutionsController(ProjectDocument* document, QMainWindow* window)
    : QObject(window), m_document(document), m_window(window) {
  m_panel = new SolutionsPanel;
  m_results = new ResultsView;
  m_solutionsDock = new QDockWidget(QStringLiteral("Solutions"), window);
  m_solutionsDock->setObjectName(QStringLiteral("solutionsDock"));
  m_solutionsDock->setWidget(m_panel);
  m_resultsDock = new QDockWidget(QStringLiteral("Results"), window);
  m_resultsDock->setObjectName(QStringLiteral("resultsDock"));
  m_resultsDock->setWidget(m_results);
  window->addDockWidget(Qt::RightDockWidgetArea, m_solutionsDock);
  window->addDockWidget(Qt::RightDockWidgetArea, m_resultsDock);

  connect(document, &ProjectDocument::projectReset, this, [this] { m_shown = -1; });
  connect(document, &ProjectDocument::currentBlowChanged, this, &SolutionsController::showBlowSolutions);
  // New markers come with the solutions' new MQ (solutionsChanged), which shows them again.
  connect(document, &ProjectDocument::solutionsChanged, this, [this](int index) {
    if (!m_updating && index == m_shown) showBlowSolutions(index);
  });
  connect(document, &ProjectDocument::matchAdded, this, &SolutionsController::matchAdded);
  connect(m_panel, &SolutionsPanel::solutionsEdited, this, &SolutionsController::panelEdited);
  connect(m_panel, &SolutionsPanel::currentSolutionChanged, this, [this](int row) {
    if (m_updating) return;
    const ProjectSolution* s = solution(row);
    m_document->setCurrentSolution(s ? s->name : std::string());
    showCurrent(row);
  });
  connect(m_panel, &SolutionsPanel::compareRequested, this, &SolutionsController::compareRequested);
}

void SolutionsController::setUnitSystem(units::System system) {
  m_panel->setUnitSystem(system);
  m_results->setUnitSystem(system);
}

void SolutionsController::setDataQuality(const QString& status, const QString& tooltip) {
  m_results->setDataQuality(status, tooltip);
}

void SolutionsController::panelEdited() {
  if (m_shown < 0 || m_updating) return;
  const auto& before = m_document->project().blows[static_cast<std::size_t>(m_shown)].solutions;
  const ProjectSolution* current = solution(m_panel->currentRow());
  m_updating = true;  // the panel already shows the new list
  m_document->editSolutions(m_shown, m_panel->solutions(), editText(before, m_panel->solutions()),
                            current ? current->name : std::string());
  m_updating = false;
  showCurrent(m_panel->currentRow());
}

bool SolutionsController::evaluateMissing(std::vector<ProjectSolution>& solutions) const {
  bool changed = false;
  for (ProjectSolution& s : solutions) {
    if (s.hasResults || !m_document->hasBlow()) continue;
    try {
      const ForwardModelParams fp = forwardParamsOf(s);
      s.precompression_N = m_document->blow().precompression_N;
      const SolutionSignals sig = simulateSolution(m_document->blow(), s, fp);
      s.quality = sig.quality;
      s.maxDamping_N = sig.maxDamping_N.sum();
      s.capacityRange_N = {0.0, 0.0};  // not known: no near-equivalent matches were searched
      s.hasResults = true;
      changed = true;
    } catch (const std::exception& e) {
      m_window->statusBar()->showMessage(
          QStringLiteral("Solution %1 cannot be evaluated: %2").arg(QString::fromStdString(s.name), e.what()), 10000);
    }
  }
  return changed;
}

void SolutionsController::showBlowSolutions(int index) {
  // The same blow listed again (an edit, undo or redo) keeps its compare ticks.
  std::vector<std::string> ticked;
  if (index == m_shown)
    for (const ProjectSolution& s : m_panel->model()->compared()) ticked.push_back(s.name);
  m_shown = index;
  if (index < 0 || index >= static_cast<int>(m_document->project().blows.size())) {
    m_shown = -1;
    m_panel->setSolutions({});
    showCurrent(-1);
    return;
  }
  std::vector<ProjectSolution> solutions = m_document->project().blows[static_cast<std::size_t>(index)].solutions;
  // Filling in what the soil yields is no user edit: the project is not marked modified.
  if (evaluateMissing(solutions)) m_document->fillInResults(index, solutions);
  const std::string current = m_document->currentSolution(index);
  m_updating = true;
  m_panel->setSolutions(std::move(solutions));
  const auto& listed = m_panel->solutions();
  for (std::size_t k = 0; k < listed.size(); ++k) {
    if (std::find(ticked.begin(), ticked.end(), listed[k].name) != ticked.end())
      m_panel->model()->setCompared(static_cast<int>(k), true);
    if (!current.empty() && listed[k].name == current) m_panel->setCurrentRow(static_cast<int>(k));
  }
  m_updating = false;
  showCurrent(m_panel->currentRow());
}

void SolutionsController::showCurrent(int row) {
  const ProjectSolution* s = solution(row);
  m_results->setSolution(s && s->hasResults ? std::optional<Solution>(*s) : std::nullopt);
  m_results->setPhases(m_shown >= 0 ? m_document->phases(m_shown) : std::nullopt, kCaseDamping);
  Q_EMIT solutionShown(m_shown, s && s->hasResults ? row : -1);
}

const ProjectSolution* SolutionsController::solution(int row) const {
  const auto& list = m_panel->solutions();
  if (row < 0 || row >= static_cast<int>(list.size())) return nullptr;
  return &list[static_cast<std::size_t>(row)];
}

}  // namespace dm
