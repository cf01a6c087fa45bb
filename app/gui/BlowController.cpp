#include "BlowController.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>

#include "ProjectDocument.h"
#include "SiteSession.h"
#include "match/WarmStart.h"
#include "widgets/BlowListModel.h"
#include "widgets/BlowNavigator.h"
#include "widgets/CapacityByBlowView.h"
#include "widgets/MatchRunner.h"

namespace dm {

BlowController::BlowController(ProjectDocument* document, QMainWindow* window, MatchRunner* runner,
                               StartMatch startMatch)
    : QObject(window), m_document(document), m_window(window), m_runner(runner), m_startMatch(std::move(startMatch)) {
  m_navigator = new BlowNavigator;
  m_chart = new CapacityByBlowView;
  m_navigatorDock = new QDockWidget(QStringLiteral("Blows"), window);
  m_navigatorDock->setObjectName(QStringLiteral("blowsDock"));
  m_navigatorDock->setWidget(m_navigator);
  m_chartDock = new QDockWidget(QStringLiteral("Capacity by blow"), window);
  m_chartDock->setObjectName(QStringLiteral("capacityDock"));
  m_chartDock->setWidget(m_chart);
  window->addDockWidget(Qt::LeftDockWidgetArea, m_navigatorDock);
  window->addDockWidget(Qt::LeftDockWidgetArea, m_chartDock);

  QMenu* menu = window->menuBar()->addMenu(QStringLiteral("&Blows"));
  m_previous = menu->addAction(QStringLiteral("&Previous blow"));
  m_previous->setShortcuts({QKeySequence(Qt::Key_PageUp), QKeySequence(QStringLiteral("Alt+Left"))});
  connect(m_previous, &QAction::triggered, this, &BlowController::previousBlow);
  m_next = menu->addAction(QStringLiteral("&Next blow"));
  m_next->setShortcuts({QKeySequence(Qt::Key_PageDown), QKeySequence(QStringLiteral("Alt+Right"))});
  connect(m_next, &QAction::triggered, this, &BlowController::nextBlow);
  menu->addSeparator();
  m_matchAll = menu->addAction(QStringLiteral("Match &all blows"));
  connect(m_matchAll, &QAction::triggered, this, &BlowController::matchAll);
  m_cancelAll = menu->addAction(QStringLiteral("&Cancel match all"));
  connect(m_cancelAll, &QAction::triggered, this, &BlowController::cancelMatchAll);
  m_skipFailing = menu->addAction(QStringLiteral("&Skip blows whose data quality fails"));
  m_skipFailing->setCheckable(true);
  m_skipFailing->setToolTip(
      QStringLiteral("Match all leaves out blows that fail a data-quality check; otherwise "
                     "they are matched and stay marked in the navigator"));
  menu->addSeparator();
  menu->addAction(m_navigatorDock->toggleViewAction());
  menu->addAction(m_chartDock->toggleViewAction());

  connect(m_navigator, &BlowNavigator::blowSelected, this, [this](int index) {
    if (!goTo(index)) m_navigator->setCurrent(shownRow());
  });
  connect(m_navigator, &BlowNavigator::matchAllRequested, this, &BlowController::matchAll);
  connect(m_navigator, &BlowNavigator::cancelRequested, this, &BlowController::cancelMatchAll);
  connect(document, &ProjectDocument::projectReset, this, [this] {
    // "21 of 21 blows matched" belonged to the previous project.
    if (!m_running) m_navigator->setBatchProgress(false, 0, 0, 0.0);
    if (!m_document->site()) refresh();  // a site's blows are listed once per event (siteBlowsChanged)
  });
  // A site lists what its file stores: edits of the one blow loaded change its rows only once stored.
  connect(document, &ProjectDocument::siteBlowsChanged, this, &BlowController::refresh);
  const auto projectOnly = [this] {
    if (!m_document->site()) refresh();
  };
  connect(document, &ProjectDocument::resultsFilledIn, this, projectOnly);
  connect(document, &ProjectDocument::blowsChanged, this, projectOnly);
  connect(document, &ProjectDocument::solutionsChanged, this, projectOnly);
  connect(document, &ProjectDocument::currentBlowChanged, this, [this] {
    m_navigator->setCurrent(shownRow());
    m_chart->setCurrent(shownRow());
    updateNavigation();
  });

  connect(runner, &MatchRunner::progressChanged, this, [this](double fraction, const QString&) {
    if (!m_running) return;
    const int total = static_cast<int>(m_document->project().blows.size());
    // The engine's fraction restarts per stage (thesis routine, optimizer): the bar never goes back.
    const double overall = std::max(m_fraction, (m_index + std::clamp(fraction, 0.0, 1.0)) / std::max(1, total));
    m_fraction = overall;
    m_navigator->setBatchProgress(true, m_index, total, overall);
    Q_EMIT batchProgress(m_index, total, overall);
  });
  connect(runner, &MatchRunner::started, this, &BlowController::updateNavigation);
  connect(runner, &MatchRunner::finished, this, [this] {
    updateNavigation();
    const auto& report = m_runner->lastRunReport();  // this run, complete or cancelled
    if (m_running && report && report->cancelled) finishBatch(true);
  });
  connect(runner, &MatchRunner::failed, this, [this](const QString& message) {
    updateNavigation();
    if (!m_running) return;
    showMessage(QStringLiteral("Blow %1 not matched: %2").arg(m_index + 1).arg(message));
    m_warmFrom = -1;  // the next blow starts cold
    startBlow(m_index + 1);
  });
  connect(document, &ProjectDocument::matchAdded, this, [this](int index, int row) {
    if (!m_running || index != m_index) return;
    ++m_matched;
    m_warmFrom = index;
    m_warmRow = row;
    startBlow(index + 1);
  });
  updateNavigation();
}

void BlowController::setRequestTemplate(const MatchRequest& request) {
  m_template = request;
  m_template.start.reset();  // set per blow
}

void BlowController::showMessage(const QString& text) { m_window->statusBar()->showMessage(text, 10000); }

void BlowController::setUnitSystem(units::System system) {
  m_navigator->setUnitSystem(system);
  m_chart->setUnitSystem(system);
}

void BlowController::refresh() {
  std::vector<BlowSummary> blows;
  if (const SiteSession* site = m_document->site()) {
    blows.reserve(site->blows().size());
    for (const SiteBlowSummary& b : site->blows()) blows.push_back(BlowSummary::of(b));
  } else {
    const auto& all = m_document->project().blows;
    for (std::size_t k = 0; k < all.size(); ++k) blows.push_back(BlowSummary::of(all[k], static_cast<int>(k)));
  }
  m_navigator->setBlows(blows);
  m_navigator->setCurrent(shownRow());
  m_chart->setBlows(std::move(blows));
  m_chart->setCurrent(shownRow());
  updateNavigation();
}

int BlowController::shownRow() const {
  const SiteSession* site = m_document->site();
  return site ? site->row() : m_document->currentBlow();
}

int BlowController::rowCount() const {
  const SiteSession* site = m_document->site();
  return static_cast<int>(site ? site->blows().size() : m_document->project().blows.size());
}

bool BlowController::goTo(int index) {
  if (m_running || m_runner->isRunning()) return false;
  QString error;
  if (m_document->site()) {
    if (index == shownRow()) return true;
    if (index < 0 || index >= rowCount() || (m_mayLeave && !m_mayLeave())) return false;
    if (!m_document->showSiteBlow(index, &error)) {
      showMessage(QStringLiteral("Cannot show blow %1: %2")
                      .arg(m_document->site()->blows()[static_cast<std::size_t>(index)].number)
                      .arg(error));
      return false;
    }
    return true;
  }
  if (!m_document->setCurrentBlow(index, &error)) {
    showMessage(QStringLiteral("Cannot show blow %1: %2").arg(index + 1).arg(error));
    return false;
  }
  return true;
}

bool BlowController::nextBlow() { return goTo(shownRow() + 1); }
bool BlowController::previousBlow() { return shownRow() > 0 && goTo(shownRow() - 1); }

void BlowController::setSkipFailingBlows(bool skip) { m_skipFailing->setChecked(skip); }
bool BlowController::skipFailingBlows() const { return m_skipFailing->isChecked(); }

bool BlowController::matchAll() {
  if (m_document->site()) {  // the batch walks the project's blows; a site's event is matched blow by blow
    showMessage(
        QStringLiteral("Match all works on a project: in a site, match the event with deltamatch-cli site "
                       "match (or export it as a project)."));
    return false;
  }
  if (m_running || m_runner->isRunning() || m_document->project().blows.empty()) return false;
  m_running = true;
  m_requests.clear();
  m_skipped.clear();
  m_matched = 0;
  m_warmFrom = -1;
  m_fraction = 0.0;
  updateNavigation();
  startBlow(0);
  return true;
}

void BlowController::startBlow(int index) {
  const auto& blows = m_document->project().blows;
  if (index >= static_cast<int>(blows.size())) {
    finishBatch(false);
    return;
  }
  m_index = index;
  if (skipFailingBlows()) {
    const BlowSummary summary = BlowSummary::of(blows[static_cast<std::size_t>(index)], index);
    if (summary.dataQuality && *summary.dataQuality == QualityStatus::Fail) {
      m_skipped.push_back(index);
      showMessage(QStringLiteral("Blow %1 skipped: data quality %2").arg(index + 1).arg(summary.dataQualityText));
      m_warmFrom = -1;
      startBlow(index + 1);
      return;
    }
  }
  QString error;
  if (!m_document->setCurrentBlow(index, &error)) {
    showMessage(QStringLiteral("Blow %1 skipped: %2").arg(index + 1).arg(error));
    m_warmFrom = -1;
    startBlow(index + 1);
    return;
  }
  std::optional<SoilParameters> start;
  if (m_warmFrom >= 0 && m_warmFrom == index - 1) {
    const ProjectBlow& previous = blows[static_cast<std::size_t>(m_warmFrom)];
    if (m_warmRow >= 0 && m_warmRow < static_cast<int>(previous.solutions.size()))
      start = warmStart(previous.record.pile, previous.solutions[static_cast<std::size_t>(m_warmRow)].soil,
                        blows[static_cast<std::size_t>(index)].record.pile, m_template.elements);
  }
  MatchRequest request = m_template;
  request.method = MatchMethod::Auto;  // the warm start applies to the optimizer only
  request.start = start;
  request.embedment_m = blows[static_cast<std::size_t>(index)].embedment_m;  // each blow's own
  m_requests.push_back(request);
  const int total = static_cast<int>(blows.size());
  m_fraction = std::max(m_fraction, static_cast<double>(index) / total);
  m_navigator->setBatchProgress(true, index, total, m_fraction);
  Q_EMIT batchProgress(index, total, m_fraction);
  if (!m_startMatch(request)) {
    m_warmFrom = -1;
    startBlow(index + 1);
  }
}

void BlowController::cancelMatchAll() {
  if (!m_running) return;
  if (m_runner->isRunning())
    m_runner->cancel();  // finishes the batch when the runner reports the cancelled match
  else
    finishBatch(true);
}

void BlowController::finishBatch(bool cancelled) {
  m_running = false;
  const int total = static_cast<int>(m_document->project().blows.size());
  m_navigator->setBatchProgress(false, m_matched, total, 1.0);
  updateNavigation();
  const QString skipped =
      m_skipped.empty()
          ? QString()
          : QStringLiteral(" %1 skipped for failing data quality.").arg(static_cast<int>(m_skipped.size()));
  m_window->statusBar()->showMessage(
      (cancelled ? QStringLiteral("Match all cancelled: %1 of %2 blows matched.").arg(m_matched).arg(total)
                 : QStringLiteral("Match all: %1 of %2 blows matched.").arg(m_matched).arg(total)) +
          skipped,
      10000);
  Q_EMIT batchFinished(m_matched, cancelled);
}

void BlowController::updateNavigation() {
  const bool busy = m_running || m_runner->isRunning();
  const int n = rowCount();
  const int cur = shownRow();
  m_navigator->setNavigationEnabled(!busy);
  m_previous->setEnabled(!busy && cur > 0);
  m_next->setEnabled(!busy && cur + 1 < n);
  m_matchAll->setEnabled(!busy && n > 0 && !m_document->site());
  m_cancelAll->setEnabled(m_running);
}

}  // namespace dm
