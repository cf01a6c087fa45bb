#include "MainWindow.h"

#include <exception>
#include <stdexcept>
#include <utility>
#include <vector>

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>

#include "AboutDialog.h"
#include "AnalysisController.h"
#include "BlowController.h"
#include "InspectionController.h"
#include "MainToolBar.h"
#include "ProjectController.h"
#include "QualityController.h"
#include "SolutionsController.h"
#include "TraceController.h"
#include "delta/DeltaCurves.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "units/Units.h"
#include "widgets/DeltaView.h"
#include "widgets/FigureExporter.h"
#include "widgets/MatchView.h"
#include "widgets/RecentFiles.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/RunMonitorView.h"
#include "widgets/SolutionsPanel.h"
#include "widgets/StaticView.h"
#include "widgets/TraceView.h"

namespace dm {

namespace {

QString recordErrorText(const RecordError& e) {
  QString text = QStringLiteral("File: %1\n").arg(QString::fromStdString(e.file()));
  if (e.line() > 0) text += QStringLiteral("Line: %1\n").arg(e.line());
  return text + QStringLiteral("Reason: %1").arg(QString::fromStdString(e.reason()));
}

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
  connect(m_trace, &TraceView::impactMoved, this, [this](double t_s) {
    // The marker sits on the current blow axis; the override is on the record's own axis.
    ConditioningParams params = m_params;
    params.impactTime_s = m_blow.impactTime_s + t_s;
    recondition(params);
  });
  connect(m_trace, &TraceView::tMaxVelocityMoved, this, &MainWindow::setTMaxVelocity);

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
    a->setChecked(system == m_units);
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
  // Analysis and Tools follow View; the project and report actions go into File above Quit.
  m_projects = new ProjectController(this, file, separator);
  m_analysis = new AnalysisController(this, m_tabs, file, separator);
  m_solutions = new SolutionsController(this, m_projects, m_analysis);
  m_blows = new BlowController(this, m_projects, m_analysis, m_solutions);
  m_inspection = new InspectionController(this, m_solutions, m_tabs, edit);
  // One toggle for the waves in the traces and in the match view (issue #15).
  connect(waves, &QAction::toggled, m_inspection->matchView(), &MatchView::setShowWaves);
  connect(m_projects, &ProjectController::fileUsed, m_recent, &RecentFiles::add);
  // The shown blow's embedment reaches new automatic matches; edits go back into the project.
  connect(m_projects, &ProjectController::currentBlowChanged, m_analysis, [this](int index) {
    const auto& blows = m_projects->project().blows;
    m_analysis->setEmbedment(index >= 0 && index < static_cast<int>(blows.size())
                                 ? blows[static_cast<std::size_t>(index)].embedment_m
                                 : std::nullopt);
  });
  connect(m_analysis, &AnalysisController::embedmentEdited, m_projects, &ProjectController::setEmbedment);
  connect(this, &MainWindow::blowEdited, m_inspection, &InspectionController::refresh);
  m_traces = new TraceController(this, view);
  m_quality = new QualityController(this, view);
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
  m_solutions->resultsDock()->raise();
  resizeDocks({m_solutions->solutionsDock()}, {430}, Qt::Horizontal);

  // Every view follows View \u2192 Units at once.
  connect(this, &MainWindow::unitsChanged, m_trace, &TraceView::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_delta, &DeltaView::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_analysis, &AnalysisController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_solutions, &SolutionsController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_blows, &BlowController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_inspection, &InspectionController::setUnitSystem);
  connect(this, &MainWindow::unitsChanged, m_traces, &TraceController::setUnitSystem);

  AboutDialog::addHelpMenu(this);
  addMainToolBar(this);  // open, import, save, match auto, thesis routine, diagnose, export report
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

bool MainWindow::loadRecord(const QString& path, QString* error) {
  Record record;
  try {
    record = RecordReader().readFile(path.toStdString());
  } catch (const RecordError& e) {
    if (error) *error = recordErrorText(e);
    return false;
  } catch (const std::exception& e) {
    if (error) *error = QStringLiteral("File: %1\nReason: %2").arg(path, QString::fromStdString(e.what()));
    return false;
  }
  if (!showRecord(std::move(record), path, ConditioningParams{}, error)) return false;  // automatic impact and S_p
  m_projects->startFromShownRecord();
  m_recent->add(path);
  return true;
}

bool MainWindow::openFile(const QString& path, QString* error) {
  if (path.endsWith(QStringLiteral(".dmproj"), Qt::CaseInsensitive)) return m_projects->openProject(path, error, false);
  return loadRecord(path, error);
}

void MainWindow::setUnitSystem(units::System system) {
  for (QAction* a : m_unitActions->actions()) a->setChecked(a->data().toInt() == static_cast<int>(system));
  if (system == m_units) return;
  m_units = system;
  Q_EMIT unitsChanged(system);
  if (m_hasRecord) updateSummary();
}

bool MainWindow::showRecord(Record record, const QString& path, const ConditioningParams& params, QString* error) {
  BlowSignals blow;
  MeasuredDelta delta;
  try {
    blow = condition(record, params);
    delta = measuredDelta(blow);
  } catch (const RecordError& e) {
    if (error) *error = recordErrorText(e);
    return false;
  } catch (const std::exception& e) {
    if (error) *error = QStringLiteral("File: %1\nReason: %2").arg(path, QString::fromStdString(e.what()));
    return false;
  }
  if (!showSignals(blow, std::move(delta), error)) return false;
  m_record = std::move(record);
  m_blow = std::move(blow);
  m_params = params;
  m_path = path;
  m_hasRecord = true;
  showBlow();
  return true;
}

bool MainWindow::showSignals(const BlowSignals& blow, MeasuredDelta delta, QString* error) {
  try {
    m_trace->setBlow(blow);
    m_delta->setDelta(std::move(delta), blow);
    return true;
  } catch (const std::exception& e) {
    // Each view throws before changing itself, but the other one may already show the new blow.
    if (m_hasRecord) {
      m_trace->setBlow(m_blow);
      m_delta->setDelta(measuredDelta(m_blow), m_blow);
    } else {
      m_trace->clear();
      m_delta->clear();
    }
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void MainWindow::openRecord(const QString& path) {
  QString error;
  if (path.endsWith(QStringLiteral(".dmproj"), Qt::CaseInsensitive)) {
    if (!m_projects->openProject(path, &error, true)) showError(QStringLiteral("Cannot open project"), error);
    return;
  }
  if (!loadRecord(path, &error)) showError(QStringLiteral("Cannot open record"), error);
}

void MainWindow::openWithDialog() {
  const QString dir = m_path.isEmpty() ? QString() : QFileInfo(m_path).absolutePath();
  const QString path = QFileDialog::getOpenFileName(
      this, QStringLiteral("Open record or project"), dir,
      QStringLiteral(
          "Records and projects (*.csv *.dmproj);;deltamatch records (*.csv);;projects (*.dmproj);;All files (*)"));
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

void MainWindow::showBlow() {
  m_delta->setGuideDepths(quarterPoints(m_blow.pile));
  m_analysis->setBlow(m_record, m_path, m_params, m_blow);
  m_exportAction->setEnabled(true);
  statusBar()->clearMessage();
  updateSummary();
  Q_EMIT blowShown();
}

void MainWindow::updateSummary() {
  const bool us = m_units == units::System::US;
  m_summary->setText(
      QStringLiteral("Blow %1   L = %2 %8   Z = %3 %9\u00B7s/%8   2L/c = %4 ms   t_m = %5 ms   "
                     "S_p = %6 %9   %7 samples")
          .arg(QString::fromStdString(m_record.blow))
          .arg(m_blow.pile.length() / (us ? units::ft : 1.0), 0, 'f', 2)
          .arg(m_blow.impedance_Nspm / (us ? units::kipPerFtPerS : units::kN), 0, 'f', 1)
          .arg(m_blow.twoLoverC() / units::ms, 0, 'f', 2)
          .arg(m_blow.tMaxVelocity_s / units::ms, 0, 'f', 2)
          .arg(m_blow.precompression_N / (us ? units::kip : units::kN), 0, 'f', 1)
          .arg(m_blow.size())
          .arg(us ? QStringLiteral("ft") : QStringLiteral("m"), us ? QStringLiteral("kip") : QStringLiteral("kN")));
}

void MainWindow::updateDelta() {
  // Only the Delta view changes: the trace keeps its zoom and already shows the dropped t_m.
  try {
    m_delta->setDelta(measuredDelta(m_blow), m_blow);
    showBlow();
  } catch (const std::exception& e) {
    showError(QStringLiteral("Cannot compute the Delta curve"), QString::fromStdString(e.what()));
  }
}

void MainWindow::setTMaxVelocity(double t_s) {
  if (!m_hasRecord) return;
  m_blow.tMaxVelocity_s = t_s;
  m_trace->setTMaxVelocity(t_s);  // numeric entry: the marker follows; a drag already put it there
  updateDelta();
}

void MainWindow::recondition(const ConditioningParams& params) {
  if (!m_hasRecord) return;
  QString error;
  try {
    BlowSignals blow = condition(m_record, params);
    if (showSignals(blow, measuredDelta(blow), &error)) {
      m_blow = std::move(blow);
      m_params = params;
      showBlow();
      Q_EMIT blowEdited();
      return;
    }
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
    m_trace->setBlow(m_blow);  // put the dragged marker back
  }
  showError(QStringLiteral("Cannot condition the record"), error);
}

void MainWindow::showError(const QString& title, const QString& text) {
  QMessageBox box(QMessageBox::Warning, title, title + QLatin1Char('.'), QMessageBox::Ok, this);
  box.setInformativeText(text);
  box.exec();
}

}  // namespace dm
