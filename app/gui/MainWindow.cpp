#include "MainWindow.h"

#include <exception>
#include <utility>
#include <vector>

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QShowEvent>
#include <QSplitter>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>

#include "AboutDialog.h"
#include "AnalysisController.h"
#include "BlowController.h"
#include "InspectionController.h"
#include "MainToolBar.h"
#include "NotesController.h"
#include "ProjectController.h"
#include "ProjectDocument.h"
#include "ProjectReportController.h"
#include "QualityController.h"
#include "SiteController.h"
#include "SolutionsController.h"
#include "TraceController.h"
#include "delta/DeltaCurves.h"
#include "units/Units.h"
#include "widgets/BlowNavigator.h"
#include "widgets/DeltaView.h"
#include "widgets/FigureExporter.h"
#include "widgets/MatchRunner.h"
#include "widgets/MatchView.h"
#include "widgets/RecentFiles.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/ResultsView.h"
#include "widgets/RunMonitorView.h"
#include "widgets/SolutionsPanel.h"
#include "widgets/StaticView.h"
#include "widgets/TraceView.h"

namespace dm {

namespace {

//! t_i guides at the quarter points of the pile.
std::vector<double> quarterPoints(const PileModel& pile) {
  if (pile.empty()) return {};
  const double L = pile.length();
  return {0.25 * L, 0.5 * L, 0.75 * L};
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(QStringLiteral("DeltaMatch"));
  // An explicit minimum, so the layout does not set one on the shown window each time the docks change
  // (the off-screen platform cannot pass size hints on and warned "does not support propagateSizeHints()").
  setMinimumSize(640, 480);

  m_trace = new TraceView;
  m_delta = new DeltaView;
  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(m_trace);
  splitter->addWidget(m_delta);
  splitter->setChildrenCollapsible(false);
  splitter->setSizes({1, 1});  // equal halves: at 1366x768 the Delta plot (longer legend) was left 80 px (#20)
  m_tabs = new QTabWidget;
  m_tabs->setObjectName(QStringLiteral("viewTabs"));
  m_tabs->addTab(splitter, QStringLiteral("Traces && Delta"));
  setCentralWidget(m_tabs);

  m_summary = new QLabel;
  m_readout = new QLabel;
  statusBar()->addWidget(m_summary, 1);
  statusBar()->addPermanentWidget(m_readout);
  connect(m_trace, &PlotView::cursorMoved, this,
          [this](double x, double) { m_readout->setText(m_trace->cursorReadout(x)); });
  connect(m_delta, &PlotView::cursorMoved, this,
          [this](double x, double y) { m_readout->setText(m_delta->readoutText(QPointF(x, y))); });

  connect(m_trace, &PlotView::markerMoved, this, [this](const QString& id, double x) {
    m_readout->setText(QStringLiteral("%1 = %2 ms").arg(id).arg(x, 0, 'f', 3));
  });

  // The window shows the document's blow before any controller hears of it (connection order).
  m_document = new ProjectDocument(this);
  connect(m_document, &ProjectDocument::currentBlowChanged, this, &MainWindow::showSignals);
  connect(m_document, &ProjectDocument::signalsChanged, this, [this] {
    showSignals();
    Q_EMIT blowEdited();
  });
  connect(m_document, &ProjectDocument::tMaxChanged, this, &MainWindow::showTMax);
  connect(m_document, &ProjectDocument::unitSystemChanged, this, &MainWindow::unitSystemChanged);
  createActions();
  statusBar()->showMessage(QStringLiteral("Open a deltamatch-record file with File \u2192 Open."));
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
  // addAction(text) plus connect(): QMenu's receiver overloads are deprecated in Qt 6.
  QAction* open = file->addAction(QStringLiteral("&Open\u2026"));
  open->setObjectName(QStringLiteral("actionOpen"));
  open->setShortcut(QKeySequence::Open);
  connect(open, &QAction::triggered, this, &MainWindow::openWithDialog);
  m_recent = new RecentFiles(file->addMenu(QStringLiteral("Open &recent")), this);
  connect(m_recent, &RecentFiles::openRequested, this, &MainWindow::openRecord);
  m_exportAction = file->addAction(QStringLiteral("&Export figure\u2026"));
  m_exportAction->setEnabled(false);
  connect(m_exportAction, &QAction::triggered, this, &MainWindow::exportWithDialog);
  QAction* separator = file->addSeparator();
  QAction* quit = file->addAction(QStringLiteral("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(QStringLiteral("&Edit"));
  QAction* undo = m_document->undoStack()->createUndoAction(edit, QStringLiteral("&Undo"));
  undo->setObjectName(QStringLiteral("actionUndo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = m_document->undoStack()->createRedoAction(edit, QStringLiteral("&Redo"));
  redo->setObjectName(QStringLiteral("actionRedo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
  m_rawForceAction = view->addAction(QStringLiteral("Measured force and S_p"));
  m_rawForceAction->setCheckable(true);
  connect(m_rawForceAction, &QAction::toggled, m_trace, &TraceView::setShowRawForce);
  QAction* waves = view->addAction(QStringLiteral("Waves down and up (WD, WU)"));
  waves->setObjectName(QStringLiteral("actionWaves"));
  waves->setCheckable(true);
  waves->setStatusTip(QStringLiteral("Traces: WD and WU; Match: measured and computed WU"));
  connect(waves, &QAction::toggled, m_trace, &TraceView::setShowWaves);
  m_guidesAction = view->addAction(QStringLiteral("t_i guides at L/4, L/2, 3L/4"));
  m_guidesAction->setCheckable(true);
  connect(m_guidesAction, &QAction::toggled, m_delta, &DeltaView::setShowGuides);
  view->addSeparator();
  QMenu* unitsMenu = view->addMenu(QStringLiteral("&Units"));
  m_unitActions = new QActionGroup(this);
  for (const auto& [system, text] : {std::pair{units::System::SI, QStringLiteral("&SI (kN, m, mm)")},
                                     std::pair{units::System::US, QStringLiteral("&US customary (kip, ft, in)")}}) {
    QAction* a = unitsMenu->addAction(text);
    a->setCheckable(true);
    a->setChecked(system == units::System::SI);
    a->setData(static_cast<int>(system));
    m_unitActions->addAction(a);
    connect(a, &QAction::triggered, this, [this, system = system] { setUnitSystem(system); });
  }
  view->addSeparator();
  QAction* reset = view->addAction(QStringLiteral("Reset zoom"));
  reset->setShortcut(QKeySequence(QStringLiteral("Ctrl+0")));
  connect(reset, &QAction::triggered, this, [this] {
    m_trace->rescale();
    m_delta->rescale();
  });
  createControllers(file, edit, view, separator);
  // One toggle for the waves in the traces and in the match view (issue #15).
  connect(waves, &QAction::toggled, m_inspection->matchView(), &MatchView::setShowWaves);
  AboutDialog::addHelpMenu(this);
  addMainToolBar(this);  // open, import, save, match auto, thesis routine, diagnose, export report
}

void MainWindow::createControllers(QMenu* file, QMenu* edit, QMenu* view, QAction* before) {
  // Analysis and Tools follow View; the project and report actions go into File above Quit. Each
  // controller sees the document and its own widgets; what one tells another is wired here.
  m_projects = new ProjectController(m_document, this, file, before);
  m_sites = new SiteController(m_document, this, file, before, view);
  m_analysis = new AnalysisController(m_document, this, m_tabs, file, before);
  m_solutions = new SolutionsController(m_document, this);
  m_blows = new BlowController(m_document, this, m_analysis->runner(),
                               [this](const MatchRequest& request) { return m_analysis->startMatch(request); });
  m_inspection = new InspectionController(m_document, this, m_delta, m_tabs, edit);
  m_traces = new TraceController(m_document, this, m_trace, view);
  m_quality = new QualityController(m_document, this, m_trace, view);
  connect(m_projects, &ProjectController::fileUsed, m_recent, &RecentFiles::add);
  connect(m_sites, &SiteController::fileUsed, m_recent, &RecentFiles::add);
  // A site's blows are listed in the navigator: the site mode brings it to the front, above the results.
  m_sites->setRightDocks(m_blows->navigatorDock(), m_solutions->resultsDock());
  m_blows->setMayLeaveBlow([this] { return m_projects->maybeSave(); });
  m_sites->setMayLeaveBlow([this] { return m_projects->maybeSave(); });
  connect(m_solutions, &SolutionsController::solutionShown, m_inspection, &InspectionController::showSolution);
  connect(m_solutions, &SolutionsController::solutionShown, m_analysis, &AnalysisController::showSolution);
  connect(m_solutions, &SolutionsController::compareRequested, m_inspection, &InspectionController::setCompared);
  connect(m_analysis, &AnalysisController::matchStarted, m_blows, &BlowController::updateNavigation);
  connect(this, &MainWindow::blowShown, m_traces, &TraceController::blowShown);
  connect(this, &MainWindow::blowShown, m_quality, &QualityController::blowShown);
  connect(m_quality, &QualityController::statusChanged, m_solutions, &SolutionsController::setDataQuality);
  connect(m_quality, &QualityController::tracesRequested, this, [this] { raiseView(QStringLiteral("traces")); });
  view->addSeparator();
  view->addAction(m_solutions->solutionsDock()->toggleViewAction());
  view->addAction(m_solutions->resultsDock()->toggleViewAction());
  // Docks in one column on the right, so that the views (the resistance editor above all) get the width:
  // solutions with the blow navigator and the capacity chart behind them, results with the static view.
  addDockWidget(Qt::RightDockWidgetArea, m_blows->navigatorDock());
  addDockWidget(Qt::RightDockWidgetArea, m_blows->chartDock());
  tabifyDockWidget(m_solutions->solutionsDock(), m_blows->navigatorDock());
  tabifyDockWidget(m_blows->navigatorDock(), m_blows->chartDock());
  m_solutions->solutionsDock()->raise();
  tabifyDockWidget(m_solutions->resultsDock(), m_analysis->staticDock());
  tabifyDockWidget(m_solutions->resultsDock(), m_traces->dock());
  tabifyDockWidget(m_solutions->resultsDock(), m_quality->dock());
  tabifyDockWidget(m_solutions->resultsDock(), m_analysis->doctorDock());  // the doctor gets the Results' height
  // Issue #18: the Results table and Extrema docks are shown on demand (View); docked into the right area they
  // changed the window's layout even hidden (the main-window golden), so they open floating.
  view->addAction(m_analysis->resultsTableDock()->toggleViewAction());
  view->addAction(m_analysis->extremaDock()->toggleViewAction());
  // Notes behind the solutions: five tabs under the results already fill a 1366 px screen's dock area (#20).
  tabifyDockWidget(m_blows->chartDock(), (new NotesController(m_document, this, view))->dock());
  m_solutions->solutionsDock()->raise();
  new ProjectReportController(m_document, this, file, before, [this] { return m_blows->navigator()->selectedBlows(); });
  m_solutions->resultsDock()->raise();
  resizeDocks({m_solutions->solutionsDock()}, {490}, Qt::Horizontal);  // the solutions table in full (DataSet12)
  for (QTabBar* bar : findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
    bar->setElideMode(Qt::ElideNone);  // a tab's full name, and scroll arrows when they do not all fit
    bar->setUsesScrollButtons(true);
  }

  // Every view follows View \u2192 Units at once.
  connect(this, &MainWindow::unitsChanged, m_trace, &TraceView::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_delta, &DeltaView::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_analysis, &AnalysisController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_solutions, &SolutionsController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_blows, &BlowController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_inspection, &InspectionController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_traces, &TraceController::setUnitSystem);
}

bool MainWindow::raiseView(const QString& name) {
  if (name == QStringLiteral("quality")) {
    m_tabs->setCurrentIndex(0);
    m_quality->showWorst();
    return true;
  }
  QWidget* tab = name == QStringLiteral("traces")    ? m_tabs->widget(0)
                 : name == QStringLiteral("match")   ? static_cast<QWidget*>(m_inspection->matchView())
                 : name == QStringLiteral("editor")  ? static_cast<QWidget*>(m_inspection->editor())
                 : name == QStringLiteral("monitor") ? static_cast<QWidget*>(m_analysis->runMonitor())
                                                     : nullptr;
  if (!tab) return false;
  m_tabs->setCurrentWidget(tab);
  return true;
}

MainWindow::~MainWindow() { m_projects->close(); }

bool MainWindow::hasRecord() const { return m_document->hasBlow(); }
const Record& MainWindow::record() const { return m_document->record(); }
QString MainWindow::recordPath() const { return m_document->recordPath(); }
ConditioningParams MainWindow::conditioning() const { return m_document->conditioning(); }
const BlowSignals& MainWindow::blow() const { return m_document->blow(); }
units::System MainWindow::unitSystem() const { return m_document->unitSystem(); }

bool MainWindow::openFile(const QString& path, QString* error) {
  if (path.endsWith(QStringLiteral(".dmproj"), Qt::CaseInsensitive)) return m_projects->openProject(path, error, false);
  if (path.endsWith(QStringLiteral(".dmsite"), Qt::CaseInsensitive)) return m_sites->openSite(path, error);
  return m_projects->openRecord(path, error);
}

void MainWindow::setUnitSystem(units::System system) {
  for (QAction* a : m_unitActions->actions()) a->setChecked(a->data().toInt() == static_cast<int>(system));
  m_document->setUnitSystem(system);  // unitSystemChanged() tells the views
}

void MainWindow::unitSystemChanged(units::System system) {
  for (QAction* a : m_unitActions->actions()) a->setChecked(a->data().toInt() == static_cast<int>(system));
  Q_EMIT unitsChanged(system);
  if (m_document->hasBlow()) updateSummary();
}

void MainWindow::showSignals() {
  const BlowSignals& blow = m_document->blow();
  try {
    m_trace->setBlow(blow);
    m_delta->setDelta(measuredDelta(blow), blow);
  } catch (const std::exception& e) {
    showError(QStringLiteral("Cannot show the blow"), QString::fromStdString(e.what()));
    return;
  }
  blowChanged();
}

void MainWindow::showTMax() {
  // Only the Delta view changes: the trace keeps its zoom.
  const BlowSignals& blow = m_document->blow();
  m_trace->setTMaxVelocity(blow.tMaxVelocity_s);  // numeric entry and undo: the marker follows
  try {
    m_delta->setDelta(measuredDelta(blow), blow);
  } catch (const std::exception& e) {
    showError(QStringLiteral("Cannot compute the Delta curve"), QString::fromStdString(e.what()));
    return;
  }
  blowChanged();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // A message shown before the window (a file opened on the command line) left the blow summary drawn over it:
  // QStatusBar hides its normal widgets only while they are visible. Shown again once they are.
  QTimer::singleShot(0, this, [this] {
    if (const QString message = statusBar()->currentMessage(); !message.isEmpty()) {
      statusBar()->clearMessage();  // showMessage() ignores the message it already shows
      statusBar()->showMessage(message);
    }
  });
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (m_projects->maybeSave())
    event->accept();
  else
    event->ignore();
}

void MainWindow::openRecord(const QString& path) {
  if (!m_projects->maybeSave()) return;
  QString error;
  if (path.endsWith(QStringLiteral(".dmproj"), Qt::CaseInsensitive)) {
    if (!m_projects->openProject(path, &error, true)) showError(QStringLiteral("Cannot open project"), error);
    return;
  }
  if (path.endsWith(QStringLiteral(".dmsite"), Qt::CaseInsensitive)) {
    if (!m_sites->openSite(path, &error)) showError(QStringLiteral("Cannot open site"), error);
    return;
  }
  if (!m_projects->openRecord(path, &error)) showError(QStringLiteral("Cannot open record"), error);
}

void MainWindow::openWithDialog() {
  const QString recordPath = m_document->recordPath();
  const QString dir = recordPath.isEmpty() ? QString() : QFileInfo(recordPath).absolutePath();
  const QString path = QFileDialog::getOpenFileName(
      this, QStringLiteral("Open record, project or site"), dir,
      QStringLiteral("Records, projects and sites (*.csv *.dmproj *.dmsite);;deltamatch records (*.csv);;"
                     "projects (*.dmproj);;sites (*.dmsite);;All files (*)"));
  if (!path.isEmpty()) openRecord(path);
}

void MainWindow::exportWithDialog() {
  const QStringList views{QStringLiteral("Traces (F, Z\u00B7v)"), QStringLiteral("Measured Delta")};
  bool ok = false;
  const QString which =
      QInputDialog::getItem(this, QStringLiteral("Export figure"), QStringLiteral("Plot:"), views, 0, false, &ok);
  if (!ok) return;
  const QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Export figure"), QString(),
                                                    QStringLiteral("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
  if (path.isEmpty()) return;
  PlotView* plot = which == views.front() ? static_cast<PlotView*>(m_trace) : static_cast<PlotView*>(m_delta);
  const FigureExporter::Status status = FigureExporter::renderTo(plot, path, QSizeF(160.0, 100.0), 300);
  if (status != FigureExporter::Status::Ok)
    showError(QStringLiteral("Export failed"), path + QStringLiteral(": ") + FigureExporter::statusText(status));
  else
    statusBar()->showMessage(QStringLiteral("Exported %1").arg(path), 5000);
}

void MainWindow::blowChanged() {
  m_delta->setGuideDepths(quarterPoints(m_document->blow().pile));
  m_exportAction->setEnabled(true);
  statusBar()->clearMessage();
  updateSummary();
  Q_EMIT blowShown();
}

void MainWindow::updateSummary() {
  const bool us = m_document->unitSystem() == units::System::US;
  const BlowSignals& blow = m_document->blow();
  m_summary->setText(
      QStringLiteral("Blow %1   L = %2 %8   Z = %3 %9\u00B7s/%8   2L/c = %4 ms   t_m = %5 ms   "
                     "S_p = %6 %9   %7 samples")
          .arg(QString::fromStdString(m_document->record().blow))
          .arg(blow.pile.length() / (us ? units::ft : 1.0), 0, 'f', 2)
          .arg(blow.impedance_Nspm / (us ? units::kipPerFtPerS : units::kN), 0, 'f', 1)
          .arg(blow.twoLoverC() / units::ms, 0, 'f', 2)
          .arg(blow.tMaxVelocity_s / units::ms, 0, 'f', 2)
          .arg(blow.precompression_N / (us ? units::kip : units::kN), 0, 'f', 1)
          .arg(blow.size())
          .arg(us ? QStringLiteral("ft") : QStringLiteral("m"), us ? QStringLiteral("kip") : QStringLiteral("kN")));
}

void MainWindow::showError(const QString& title, const QString& text) {
  QMessageBox box(QMessageBox::Warning, title, title + QLatin1Char('.'), QMessageBox::Ok, this);
  box.setInformativeText(text);
  box.exec();
}

}  // namespace dm
