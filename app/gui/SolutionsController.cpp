#include "SolutionsController.h"

#include <exception>
#include <utility>

#include <QDockWidget>
#include <QMainWindow>
#include <QStatusBar>

#include "AnalysisController.h"
#include "MainWindow.h"
#include "ProjectController.h"
#include "match/SolutionSignals.h"
#include "widgets/MatchRunner.h"
#include "widgets/ResultsView.h"
#include "widgets/SolutionsPanel.h"

namespace dm {

namespace {
constexpr double kCaseDamping = kDefaultCaseDamping;  // as MatchRequest's

QString solutionName(MatchMethod m) {
  return m == MatchMethod::Thesis ? QStringLiteral("thesis routine") : QStringLiteral("automatic");
}
}  // namespace

SolutionsController::SolutionsController(MainWindow* window, ProjectController* projects, AnalysisController* analysis)
    : QObject(window), m_window(window), m_projects(projects), m_analysis(analysis) {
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

  connect(projects, &ProjectController::currentBlowChanged, this, &SolutionsController::showBlowSolutions);
  connect(projects, &ProjectController::projectReset, this, [this] {
    m_phases.clear();
    m_shown = -1;
  });
  connect(projects, &ProjectController::solutionsChanged, this, [this](int index) {
    if (!m_updating && index == m_shown) showBlowSolutions(index);
  });
  connect(m_panel, &SolutionsPanel::solutionsEdited, this, [this] {
    if (m_shown < 0) return;
    m_updating = true;
    m_projects->setSolutions(m_shown, m_panel->solutions());
    m_updating = false;
    showCurrent(m_panel->currentRow());
  });
  connect(m_panel, &SolutionsPanel::currentSolutionChanged, this, &SolutionsController::showCurrent);
  connect(m_panel, &SolutionsPanel::compareRequested, this, &SolutionsController::compareRequested);
  connect(analysis, &AnalysisController::matchStarted, this, [this] { m_matchBlow = m_projects->currentBlow(); });
  connect(analysis, &AnalysisController::matchShown, this, [this] {
    if (const auto& report = m_analysis->shownReport()) addMatch(*report);
  });
}

void SolutionsController::setUnitSystem(units::System system) {
  m_panel->setUnitSystem(system);
  m_results->setUnitSystem(system);
}

bool SolutionsController::evaluateMissing(std::vector<ProjectSolution>& solutions) const {
  bool changed = false;
  for (ProjectSolution& s : solutions) {
    if (s.hasResults || !m_window->hasRecord()) continue;
    try {
      const ForwardModelParams fp = forwardParamsOf(s);
      s.precompression_N = m_window->blow().precompression_N;
      const SolutionSignals sig = simulateSolution(m_window->blow(), s, fp);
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
  m_shown = index;
  if (index < 0) {
    m_panel->setSolutions({});
    return;
  }
  std::vector<ProjectSolution> solutions = m_projects->project().blows[static_cast<std::size_t>(index)].solutions;
  if (evaluateMissing(solutions)) {
    // Filling in what the soil yields is no user edit: the project is not marked modified.
    m_updating = true;
    m_projects->setSolutions(index, solutions, false);
    m_updating = false;
  }
  m_panel->setSolutions(std::move(solutions));
  showCurrent(m_panel->currentRow());
}

std::optional<PhaseSummary> SolutionsController::phases(int index) {
  if (const auto it = m_phases.find(index); it != m_phases.end()) return it->second;
  if (index != m_projects->currentBlow() || !m_window->hasRecord()) return std::nullopt;
  try {
    return m_phases[index] = simplifiedPhases(m_window->blow(), kCaseDamping);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void SolutionsController::showCurrent(int row) {
  const ProjectSolution* s = solution(row);
  m_results->setSolution(s && s->hasResults ? std::optional<Solution>(*s) : std::nullopt);
  m_results->setPhases(phases(m_shown), kCaseDamping);
  Q_EMIT solutionShown(m_shown, s && s->hasResults ? row : -1);
}

const ProjectSolution* SolutionsController::solution(int row) const {
  const auto& list = m_panel->solutions();
  if (row < 0 || row >= static_cast<int>(list.size())) return nullptr;
  return &list[static_cast<std::size_t>(row)];
}

bool SolutionsController::replaceSolution(int row, const ProjectSolution& s) {
  if (m_shown < 0 || !solution(row)) return false;
  std::vector<ProjectSolution> list = m_panel->solutions();
  list[static_cast<std::size_t>(row)] = s;
  // The panel's list is replaced as a whole, which clears the ticks: put them back.
  std::vector<bool> ticked;
  const SolutionListModel* model = m_panel->model();
  for (int k = 0; k < model->rowCount(); ++k)
    ticked.push_back(model->data(model->index(k, SolutionListModel::Compare), Qt::CheckStateRole).toInt() ==
                     Qt::Checked);
  m_updating = true;
  m_panel->setSolutions(list);
  for (std::size_t k = 0; k < ticked.size(); ++k)
    if (ticked[k]) m_panel->model()->setCompared(static_cast<int>(k), true);
  m_panel->setCurrentRow(row);
  m_projects->setSolutions(m_shown, std::move(list));
  m_updating = false;
  showCurrent(row);
  return true;
}

void SolutionsController::addMatch(const MatchReport& report) {
  const int index = m_matchBlow >= 0 ? m_matchBlow : m_projects->currentBlow();
  m_matchBlow = -1;
  if (index < 0 || index >= static_cast<int>(m_projects->project().blows.size())) return;
  m_phases[index] = report.phases;
  ProjectSolution s;
  static_cast<Solution&>(s) = report.solution;
  s.method = toString(report.method);
  s.name = solutionName(report.method).toStdString();
  s.hasResults = true;
  int row = -1;
  if (index == m_shown) {
    row = m_panel->model()->append(std::move(s));  // the panel stores it through solutionsEdited
    m_panel->setCurrentRow(row);
  } else {
    SolutionListModel other;
    other.setSolutions(m_projects->project().blows[static_cast<std::size_t>(index)].solutions);
    row = other.append(std::move(s));
    m_projects->setSolutions(index, other.solutions());
  }
  Q_EMIT matchAdded(index, row);
}

}  // namespace dm
