#include "AnalysisController.h"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <utility>

#include <QDate>
#include <QInputDialog>
#include <QMenu>

#include <QAction>
#include <QActionGroup>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabWidget>

#include "ProjectDocument.h"
#include "match/BlowMatcher.h"
#include "match/LoadTestCorrelation.h"
#include "match/SolutionReport.h"
#include "record/RecordError.h"
#include "report/BlowReportData.h"
#include "report/MatchDataCsv.h"
#include "report/ResistanceTableCsv.h"
#include "units/Units.h"
#include "widgets/CalculatorsDialog.h"
#include "widgets/DoctorView.h"
#include "widgets/ExtremaView.h"
#include "widgets/FigureExporter.h"
#include "widgets/MatchRunner.h"
#include "widgets/ReportDocument.h"
#include "widgets/ResultsTableView.h"
#include "widgets/RunMonitorView.h"
#include "widgets/StandardFigures.h"
#include "widgets/StaticView.h"
#include "widgets/ViewUnits.h"

namespace dm {

AnalysisController::AnalysisController(ProjectDocument* document, QMainWindow* window, QTabWidget* tabs,
                                       QMenu* fileMenu, QAction* before)
    : QObject(window), m_document(document), m_window(window), m_tabs(tabs) {
  m_runner = new MatchRunner(this);
  m_static = new StaticView;
  m_dock = new QDockWidget(QStringLiteral("Load test"), window);
  m_dock->setObjectName(QStringLiteral("staticDock"));
  m_dock->setWidget(m_static);
  window->addDockWidget(Qt::RightDockWidgetArea, m_dock);
  m_extrema = new ExtremaView;
  m_extremaDock = new QDockWidget(QStringLiteral("Extrema along the pile"), window);
  m_extremaDock->setObjectName(QStringLiteral("extremaDock"));
  m_extremaDock->setWidget(m_extrema);
  // A floating dock is a window of its own: explicit limits, set before it floats, keep its layout from setting
  // them (the off-screen platform warned "does not support propagateSizeHints()"; QWIDGETSIZE_MAX counts as unset).
  m_extremaDock->setMinimumSize(520, 380);
  m_extremaDock->setMaximumSize(16000, 16000);
  m_extremaDock->setFloating(true);
  m_extremaDock->hide();
  m_resultsTable = new ResultsTableView;
  m_resultsTableDock = new QDockWidget(QStringLiteral("Results table"), window);
  m_resultsTableDock->setObjectName(QStringLiteral("resultsTableDock"));
  m_resultsTableDock->setWidget(m_resultsTable);
  m_resultsTableDock->setMinimumSize(640, 380);
  m_resultsTableDock->setMaximumSize(16000, 16000);
  m_resultsTableDock->setFloating(true);
  m_resultsTableDock->hide();
  m_monitor = new RunMonitorView;
  m_monitor->attach(m_runner);
  tabs->addTab(m_monitor, QStringLiteral("Run monitor"));
  m_doctor = new DoctorView;
  m_doctorDock = new QDockWidget(QStringLiteral("Diagnose"), window);
  m_doctorDock->setObjectName(QStringLiteral("doctorDock"));
  // In a scroll area: a dock that asked for the doctor's full side-by-side size grew the main window past a
  // smaller screen, pushing the status bar off it (issue #20). Narrow, the view turns its plots and result into
  // tabs (DoctorView::arrange); the scroll area is only for a window smaller than that. Floated, it can be
  // made as large as the screen.
  auto* doctorScroll = new QScrollArea;
  doctorScroll->setObjectName(QStringLiteral("doctorScroll"));
  doctorScroll->setWidgetResizable(true);
  doctorScroll->setFrameShape(QFrame::NoFrame);
  // Below that even the tabbed arrangement (DoctorView::kSideBySideWidth_px) overlaps axes and columns.
  m_doctor->setMinimumSize(340, 300);
  doctorScroll->setWidget(m_doctor);
  m_doctorDock->setWidget(doctorScroll);
  window->addDockWidget(Qt::RightDockWidgetArea, m_doctorDock);
  m_doctorDock->hide();  // wide: shown on demand (Analysis \u2192 Diagnose)

  QMenu* analysis = window->menuBar()->addMenu(QStringLiteral("&Analysis"));
  m_matchAuto = analysis->addAction(QStringLiteral("Match blow (&auto)"));
  m_matchAuto->setObjectName(QStringLiteral("actionMatchAuto"));
  m_matchAuto->setShortcut(QKeySequence(QStringLiteral("Ctrl+M")));
  connect(m_matchAuto, &QAction::triggered, this, [this] { startMatch(QStringLiteral("auto")); });
  m_matchThesis = analysis->addAction(QStringLiteral("Match blow (&thesis routine)"));
  m_matchThesis->setObjectName(QStringLiteral("actionMatchThesis"));
  connect(m_matchThesis, &QAction::triggered, this, [this] { startMatch(QStringLiteral("thesis")); });
  m_cancel = analysis->addAction(QStringLiteral("&Cancel match"));
  m_cancel->setShortcut(QKeySequence(Qt::Key_Escape));
  connect(m_cancel, &QAction::triggered, m_runner, &MatchRunner::cancel);
  m_diagnose = analysis->addAction(QStringLiteral("&Diagnose (model doctor)"));
  m_diagnose->setObjectName(QStringLiteral("actionDiagnose"));
  connect(m_diagnose, &QAction::triggered, this, [this] {
    m_doctorDock->show();
    m_doctorDock->raise();
    m_doctor->startDiagnosis();  // it runs on its own worker
  });
  QMenu* pileModels = analysis->addMenu(QStringLiteral("&Pile model"));
  m_pileModelActions = new QActionGroup(this);
  for (const auto& [kind, label] :
       {std::pair{PileModelKind::Characteristics, QStringLiteral("&Characteristics (no numerical dispersion)")},
        std::pair{PileModelKind::Lumped, QStringLiteral("&Lumped masses (App. A1)")}}) {
    QAction* a = pileModels->addAction(label);
    a->setCheckable(true);
    a->setChecked(kind == m_document->project().pileModel);
    a->setData(static_cast<int>(kind));
    m_pileModelActions->addAction(a);
    connect(a, &QAction::triggered, this, [this, k = kind] { setPileModel(k); });
  }
  QAction* embedment = analysis->addAction(QStringLiteral("&Embedment\u2026"));
  embedment->setObjectName(QStringLiteral("actionEmbedment"));
  embedment->setStatusTip(QStringLiteral("Length of the pile in the soil, for automatic matches"));
  connect(embedment, &QAction::triggered, this, &AnalysisController::editEmbedmentWithDialog);
  analysis->addSeparator();
  QAction* loadTest = analysis->addAction(QStringLiteral("Open field &load test\u2026"));
  connect(loadTest, &QAction::triggered, this, &AnalysisController::openLoadTestWithDialog);
  analysis->addAction(m_dock->toggleViewAction());

  m_exportFigure = new QAction(QStringLiteral("Export &standard figure\u2026"), this);
  connect(m_exportFigure, &QAction::triggered, this, &AnalysisController::exportFigureWithDialog);
  m_exportReport = new QAction(QStringLiteral("Export &report (PDF)\u2026"), this);
  m_exportReport->setObjectName(QStringLiteral("actionExportReport"));
  connect(m_exportReport, &QAction::triggered, this, &AnalysisController::exportReportWithDialog);
  m_exportMatchCsv = new QAction(QStringLiteral("Export &match data (CSV)\u2026"), this);
  m_exportMatchCsv->setObjectName(QStringLiteral("actionExportMatchCsv"));
  m_exportMatchCsv->setStatusTip(QStringLiteral("t, F measured and computed, Z\u00b7v and WU of the shown solution"));
  connect(m_exportMatchCsv, &QAction::triggered, this, [this] {
    exportCsvWithDialog(QStringLiteral("Export match data"), QStringLiteral("-match.csv"),
                        &AnalysisController::exportMatchDataCsv);
  });
  m_exportResistanceCsv = new QAction(QStringLiteral("Export resistance &table (CSV)\u2026"), this);
  m_exportResistanceCsv->setObjectName(QStringLiteral("actionExportResistanceCsv"));
  m_exportResistanceCsv->setStatusTip(
      QStringLiteral("Depth, S0, quake and damping per soil element of the shown solution"));
  connect(m_exportResistanceCsv, &QAction::triggered, this, [this] {
    exportCsvWithDialog(QStringLiteral("Export resistance table"), QStringLiteral("-resistance.csv"),
                        &AnalysisController::exportResistanceTableCsv);
  });
  fileMenu->insertAction(before, m_exportFigure);
  fileMenu->insertAction(before, m_exportReport);
  fileMenu->insertAction(before, m_exportMatchCsv);
  fileMenu->insertAction(before, m_exportResistanceCsv);

  QMenu* tools = window->menuBar()->addMenu(QStringLiteral("&Tools"));
  QAction* calculators = tools->addAction(QStringLiteral("Field &calculators\u2026"));
  connect(calculators, &QAction::triggered, this, &AnalysisController::showCalculators);

  connect(m_runner, &MatchRunner::progressChanged, this, [this](double fraction, const QString& message) {
    m_window->statusBar()->showMessage(
        QStringLiteral("Matching: %1 (%2 %)").arg(message).arg(100.0 * fraction, 0, 'f', 0));
  });
  connect(m_runner, &MatchRunner::finished, this, [this] {
    updateActions();
    // The run that just ended: lastReport() would be the previous complete run after a cancel.
    const auto& report = m_runner->lastRunReport();
    if (!report) return;
    if (report->cancelled) {
      // A cancelled run keeps what was shown before: its partial result is not a solution.
      m_window->statusBar()->showMessage(m_report ? QStringLiteral("Match cancelled; the previous result is kept.")
                                                  : QStringLiteral("Match cancelled."));
      return;
    }
    m_monitor->setProgress(1.0, QStringLiteral("finished"));
    // A solution of the blow it ran on (an undo step); the Solutions dock then shows it, and showSolution()
    // presents this run's report (its iterations and stop) rather than a re-analysis.
    m_runReport = std::make_shared<const MatchReport>(*report);
    const int blow = m_matchBlow >= 0 ? m_matchBlow : m_document->currentBlow();
    m_matchBlow = -1;
    m_document->addMatch(blow, *report);
    Q_EMIT matchShown();
  });
  connect(m_runner, &MatchRunner::failed, this, [this](const QString& message) {
    updateActions();
    m_window->statusBar()->showMessage(QStringLiteral("Match failed: %1").arg(message));
  });
  // The doctor's refit with its effects becomes a solution (issue #20: the doctor's result is adoptable).
  connect(m_doctor, &DoctorView::adoptRequested, this, [this](const std::shared_ptr<const Diagnosis>& d) {
    if (!d || !m_document->hasBlow()) return;
    ProjectSolution s;
    static_cast<Solution&>(s) = d->final;
    s.name = d->chosen.empty() ? "doctor (no effect)" : "doctor";
    s.method = "doctor";
    s.hasResults = true;
    m_document->addSolution(m_document->currentBlow(), std::move(s), d->chosen,
                            QStringLiteral("Adopt the doctor's solution"));
    m_window->statusBar()->showMessage(QStringLiteral("Adopted the doctor's solution: %1, MQ %2")
                                           .arg(QString::fromStdString(d->chosen.describe()))
                                           .arg(d->finalQuality(), 0, 'f', 4));
  });
  connect(m_document, &ProjectDocument::currentBlowChanged, this, &AnalysisController::blowChanged);
  connect(m_document, &ProjectDocument::signalsChanged, this, &AnalysisController::blowChanged);
  connect(m_document, &ProjectDocument::loadTestChanged, this, &AnalysisController::loadTestChanged);
  connect(m_document, &ProjectDocument::pileModelChanged, this, [this](PileModelKind kind) {
    for (QAction* a : m_pileModelActions->actions()) a->setChecked(a->data().toInt() == static_cast<int>(kind));
    DiagnoseParams doctor = m_doctor->params();  // the doctor follows the same setting
    doctor.pileModel = kind;
    m_doctor->setParams(doctor);
  });
  updateActions();
}

AnalysisController::~AnalysisController() = default;

QString AnalysisController::loadTestPath() const {
  const auto& path = m_document->project().loadTestPath;
  return path ? QString::fromStdString(*path) : QString();
}

PileModelKind AnalysisController::pileModel() const { return m_document->project().pileModel; }

std::optional<double> AnalysisController::embedment() const {
  return m_document->hasBlow() ? m_document->current().embedment_m : std::nullopt;
}

void AnalysisController::setUnitSystem(units::System system) {
  const bool lineShown = m_report && !m_resultLine.isEmpty() && m_window->statusBar()->currentMessage() == m_resultLine;
  m_units = system;
  m_static->setUnitSystem(system);
  m_extrema->setUnitSystem(system);
  m_resultsTable->setUnitSystem(system);
  m_monitor->setUnitSystem(system);
  m_doctor->setUnitSystem(system);
  if (m_calculators) m_calculators->setUnitSystem(system);
  if (lineShown) present();  // the result line on screen follows the units (it stayed in kN, issue #20)
}

void AnalysisController::blowChanged() {
  // The shown solution and the last run belonged to the previous blow or markers.
  if (m_document->hasBlow()) m_doctor->setBlow(m_document->blow());
  if (!m_runner->isRunning()) m_monitor->reset();
  m_report.reset();
  m_runReport.reset();
  m_reportData.reset();
  clearStaticView();
  updateActions();
}

void AnalysisController::clearStaticView() {
  m_static->clear();
  m_extrema->clear();
  m_resultsTable->clearTable();
  if (const auto& test = m_document->loadTest()) m_static->setLoadTest(*test);
}

void AnalysisController::loadTestChanged() {
  clearStaticView();
  m_reportData.reset();
  if (m_report) present();  // R_d for the solution already shown
  updateActions();
}

void AnalysisController::showSolution(int blow, int row) {
  m_reportData.reset();
  const auto& blows = m_document->project().blows;
  const ProjectSolution* s = nullptr;
  if (blow >= 0 && blow == m_document->currentBlow() && blow < static_cast<int>(blows.size()) && row >= 0 &&
      row < static_cast<int>(blows[static_cast<std::size_t>(blow)].solutions.size()))
    s = &blows[static_cast<std::size_t>(blow)].solutions[static_cast<std::size_t>(row)];
  if (!s || !s->hasResults) {
    m_report.reset();
    clearStaticView();
    updateActions();
    return;
  }
  const auto sameSoil = [](const SoilParameters& a, const SoilParameters& b) {
    return a.size() == b.size() && a.ultimate_N == b.ultimate_N && a.quake_m == b.quake_m &&
           a.damping_Nspm == b.damping_Nspm;
  };
  MatchMethod method = MatchMethod::Auto;
  if (s->method == "thesis") method = MatchMethod::Thesis;
  if (m_runReport && sameSoil(m_runReport->solution.soil, s->soil)) {
    m_report = m_runReport;  // the run just finished: its own report
    m_reportRequest = m_request;
  } else {
    try {
      m_report = std::make_shared<const MatchReport>(solutionReport(m_document->blow(), *s, method));
    } catch (const std::exception& e) {
      m_report.reset();
      m_window->statusBar()->showMessage(
          QStringLiteral("No report for %1: %2").arg(QString::fromStdString(s->name), e.what()));
      updateActions();
      return;
    }
    m_reportRequest = MatchRequest{};
    m_reportRequest.method = method;
    m_reportRequest.elements = s->soil.size();
    m_reportRequest.pileModel = s->pileModel;
  }
  // The report names the solution, as the Solutions dock does.
  auto named = std::make_shared<MatchReport>(*m_report);
  named->solution.name = s->name;
  named->solution.method = s->method;
  m_report = std::move(named);
  present();
}

void AnalysisController::setPileModel(PileModelKind kind) { m_document->setPileModel(kind); }

void AnalysisController::setEmbedment(std::optional<double> embedment_m) { m_document->setEmbedment(embedment_m); }

void AnalysisController::editEmbedmentWithDialog() {
  const bool us = m_units == units::System::US;
  const double unit = us ? units::ft : 1.0;
  const double length = m_document->hasBlow() ? m_document->blow().pile.length() : 0.0;
  bool ok = false;
  const double value =
      QInputDialog::getDouble(m_window, QStringLiteral("Embedment"),
                              QStringLiteral("Length of the pile in the soil (%1; pile below the gauges: %2 %1).\n"
                                             "0: not given, the soil acts from the second element down (thesis, A3.6).")
                                  .arg(us ? QStringLiteral("ft") : QStringLiteral("m"))
                                  .arg(length / unit, 0, 'f', 2),
                              embedment().value_or(0.0) / unit, 0.0, 1e4, 2, &ok);
  if (!ok) return;
  const std::optional<double> e = value > 0.0 ? std::optional<double>(value * unit) : std::nullopt;
  if (e == embedment()) return;
  setEmbedment(e);
  Q_EMIT embedmentEdited(e);
}

bool AnalysisController::startMatch(const QString& method) {
  MatchRequest request;
  request.pileModel = pileModel();
  try {
    request.method = parseMatchMethod(method.toStdString());
  } catch (const std::invalid_argument&) {
    return false;
  }
  // The embedment shapes the optimizer's soil (BlowMatcher); the thesis routine keeps the thesis's soil.
  if (request.method == MatchMethod::Auto) {
    request.embedment_m = embedment();
    // The effects of the shown solution (ticked by hand or adopted from the doctor) stay in the model and are
    // fitted with the soil, as the CLI's --effect ... --fit-effects; Match auto used to drop them (issue #20).
    // The optimizer takes effects only without an embedment (MatchRequest::effects).
    const int blow = m_document->currentBlow();
    ModelEffects effects = m_document->effects(blow, m_document->currentSolution(blow));
    if (!effects.empty() && !request.embedment_m) {
      request.effects = std::move(effects);
      request.fitEffects = true;
    }
  }
  return startMatch(request);
}

bool AnalysisController::startMatch(const MatchRequest& request) {
  if (!m_document->hasBlow() || m_runner->isRunning()) return false;
  const BlowSignals& blow = m_document->blow();
  try {
    request.validate();
  } catch (const std::invalid_argument& e) {
    m_window->statusBar()->showMessage(QStringLiteral("Cannot match: %1").arg(e.what()));
    return false;
  }
  try {
    ForwardModelParams fp;
    fp.elements = request.elements;
    fp.pileModel = request.method == MatchMethod::Thesis ? PileModelKind::Lumped : request.pileModel;
    if (request.embedment_m) fp.soilTop_m = std::max(0.0, blow.pile.length() - *request.embedment_m);
    m_monitor->setBlow(blow, fp);
  } catch (const std::invalid_argument& e) {
    m_window->statusBar()->showMessage(QStringLiteral("Cannot match: %1").arg(e.what()));
    return false;
  }
  if (!m_runner->start(blow, request)) return false;
  m_tabs->setCurrentWidget(m_monitor);
  m_request = request;
  m_matchBlow = m_document->currentBlow();
  m_window->statusBar()->showMessage(QStringLiteral("Matching (%1%2)\u2026 Esc cancels.")
                                         .arg(QString::fromLatin1(toString(request.method)),
                                              request.start ? QStringLiteral(", warm start") : QString()));
  updateActions();
  Q_EMIT matchStarted();
  return true;
}

void AnalysisController::present() {
  const MatchReport& report = *m_report;
  const Solution& s = report.solution;
  clearStaticView();
  if (s.shearTotal() > 0.0 && !report.staticCurve.points.empty()) m_static->setPredicted(report.staticCurve);
  if (!report.upliftCurve.points.empty()) m_static->setUplift(report.upliftCurve);
  m_extrema->setExtrema(report.extrema);
  if (m_document->hasBlow()) {
    try {
      m_resultsTable->setTable(resultsTableOf(report, m_document->blow()));
    } catch (const std::invalid_argument&) {
      m_resultsTable->clearTable();  // a report without element depths: nothing to tabulate
    }
  }
  updateActions();
  const ViewUnits u(m_units);  // the status line in the window's units (issue #20)
  QString rd;
  const auto& loadTest = m_document->loadTest();
  if (loadTest && m_document->hasBlow() && s.shearTotal() > 0.0) {
    try {
      const CorrelationResult c = correlateWithLoadTest(report, m_document->blow(), *loadTest);
      m_static->setCorrelation(c);
      rd = c.rd_N ? QStringLiteral(", R_d = %1").arg(u.forceText(*c.rd_N, m_units == units::System::US ? 1 : 0))
                  : QStringLiteral(", max d_A outside the load test");
    } catch (const std::exception& e) {
      rd = QStringLiteral(", no R_d: %1").arg(QString::fromStdString(e.what()));
    }
  }
  const int digits = m_units == units::System::US ? 1 : 0;
  const bool range = Solution::knownRange(s.capacityRange_N);
  m_resultLine =
      QStringLiteral("%1 (%2): R_o = %3%4, toe %5, max D %6, MQ %7%8")
          .arg(QString::fromStdString(s.name.empty() ? std::string(toString(report.method)) : s.name),
               QString::fromStdString(s.method.empty() ? std::string(toString(report.method)) : s.method))
          .arg(u.forceText(s.capacity(), digits))
          .arg(range ? QStringLiteral(" (range %1\u2013%2)")
                           .arg(u.forceText(s.capacityRange_N[0], digits), u.forceText(s.capacityRange_N[1], digits))
                     : QString())
          .arg(u.forceText(s.toeCapacity(), digits))
          .arg(u.forceText(s.maxDamping_N, digits))
          .arg(s.quality.quality, 0, 'f', 4)
          .arg(rd);
  m_window->statusBar()->showMessage(m_resultLine);
}

bool AnalysisController::loadLoadTest(const QString& path, QString* error) {
  return m_document->loadLoadTest(path, error);  // loadTestChanged() shows it
}

void AnalysisController::openLoadTestWithDialog() {
  const QString path = QFileDialog::getOpenFileName(m_window, QStringLiteral("Open field load test"), QString(),
                                                    QStringLiteral("deltamatch load tests (*.csv);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!loadLoadTest(path, &error)) {
    QMessageBox box(QMessageBox::Warning, QStringLiteral("Cannot open load test"),
                    QStringLiteral("Cannot open load test."), QMessageBox::Ok, m_window);
    box.setInformativeText(error);
    box.exec();
  }
}

void AnalysisController::showCalculators() {
  if (!m_calculators) {
    m_calculators = new CalculatorsDialog(m_window);
    m_calculators->setUnitsChoiceVisible(false);  // View \u2192 Units sets every view's units (issue #20)
  }
  m_calculators->setUnitSystem(m_units);
  if (m_document->hasBlow() && !m_document->blow().pile.empty()) {
    // The open pile's data, where the user has not typed a value (the top segment: the gauges' section).
    const PileModel& pile = m_document->blow().pile;
    const PileSegment& top = pile.segments().front();
    m_calculators->fillPileInputs(pile.length(), top.waveSpeed(), top.area_m2, top.modulus_Pa, top.density_kgpm3);
  }
  m_calculators->show();
  m_calculators->raise();
}

const BlowReportData* AnalysisController::reportData(QString* error) {
  if (!m_report || !m_document->hasBlow()) {
    if (error) *error = QStringLiteral("match the blow first (Analysis \u2192 Match blow)");
    return nullptr;
  }
  if (!m_reportData) {
    try {
      m_reportData = std::make_shared<const BlowReportData>(completeBlowReport(
          m_document->record(), m_document->recordPath().toStdString(), m_document->conditioning(), m_document->blow(),
          m_request, *m_report, m_document->loadTest(), QDate::currentDate().toString(Qt::ISODate).toStdString()));
    } catch (const std::exception& e) {
      if (error) *error = QString::fromStdString(e.what());
      return nullptr;
    }
  }
  return m_reportData.get();
}

bool AnalysisController::exportReport(const QString& path, QString* error) {
  const BlowReportData* d = reportData(error);
  if (!d) return false;
  BlowReportData titled = *d;  // the title block's site data and the blow's notes as they are now
  titled.site = m_document->project().site;
  titled.notes = m_document->current().notes;
  ReportDocument doc({&titled}, m_units);  // the report in the units the window shows (View \u2192 Units)
  const auto status = doc.renderPdf(path);
  if (status != ReportDocument::Status::Ok) {
    if (error) *error = path + QStringLiteral(": ") + ReportDocument::statusText(status);
    return false;
  }
  return true;
}

bool AnalysisController::exportFigure(const QString& key, const QString& path, QString* error) {
  const BlowReportData* d = reportData(error);
  if (!d) return false;
  for (const StandardFigureInfo& info : standardFigures()) {
    if (QString::fromLatin1(info.key) != key) continue;
    QString why;
    auto fig = makeStandardFigure(info.id, {d}, m_units, &why);  // in the window's units (issue #20)
    if (!fig) {
      if (error) *error = QString::fromUtf8(info.title) + QStringLiteral(": ") + why;
      return false;
    }
    const auto status = FigureExporter::renderTo(fig.get(), path, QSizeF(160.0, 100.0), 300);
    if (status != FigureExporter::Status::Ok) {
      if (error) *error = path + QStringLiteral(": ") + FigureExporter::statusText(status);
      return false;
    }
    return true;
  }
  if (error) *error = QStringLiteral("no standard figure '%1'").arg(key);
  return false;
}

bool AnalysisController::exportMatchDataCsv(const QString& path, QString* error) {
  const BlowReportData* d = reportData(error);
  if (!d) return false;
  try {
    MatchDataCsv::writeFile(path.toStdString(), d->signals, m_units);
  } catch (const std::exception& e) {
    if (error) *error = path + QStringLiteral(": ") + QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool AnalysisController::exportResistanceTableCsv(const QString& path, QString* error) {
  const BlowReportData* d = reportData(error);
  if (!d) return false;
  try {
    ResistanceTableCsv::writeFile(path.toStdString(), d->match.solution, d->signals, m_units);
  } catch (const std::exception& e) {
    if (error) *error = path + QStringLiteral(": ") + QString::fromStdString(e.what());
    return false;
  }
  return true;
}

QString AnalysisController::defaultExportPath(const QString& suffix) const {
  // "<record>-<solution>.pdf" in the record's folder, not a generic "report.pdf" (issue #20).
  const QFileInfo record(m_document->recordPath());
  QString name = record.completeBaseName();
  if (m_report && !m_report->solution.name.empty())
    name += QStringLiteral("-") +
            QString::fromStdString(m_report->solution.name).replace(QLatin1Char(' '), QLatin1Char('_'));
  if (name.isEmpty()) name = QStringLiteral("report");
  return QDir(record.absolutePath()).filePath(name + suffix);
}

void AnalysisController::exportFigureWithDialog() {
  QStringList titles;
  QStringList keys;
  for (const StandardFigureInfo& info : standardFigures()) {
    titles << QString::fromUtf8(info.title);
    keys << QString::fromLatin1(info.key);
  }
  bool ok = false;
  const QString which = QInputDialog::getItem(m_window, QStringLiteral("Export standard figure"),
                                              QStringLiteral("Figure:"), titles, 1, false, &ok);
  if (!ok) return;
  const QString key = keys.value(titles.indexOf(which));
  const QString path =
      QFileDialog::getSaveFileName(m_window, QStringLiteral("Export standard figure"),
                                   defaultExportPath(QStringLiteral("-") + key + QStringLiteral(".png")),
                                   QStringLiteral("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
  if (path.isEmpty()) return;
  QString error;
  if (exportFigure(key, path, &error))
    m_window->statusBar()->showMessage(QStringLiteral("Exported %1").arg(path), 5000);
  else
    QMessageBox::warning(m_window, QStringLiteral("Export failed"), error);
}

void AnalysisController::exportReportWithDialog() {
  const QString path =
      QFileDialog::getSaveFileName(m_window, QStringLiteral("Export report"), defaultExportPath(QStringLiteral(".pdf")),
                                   QStringLiteral("PDF (*.pdf)"));
  if (path.isEmpty()) return;
  QString error;
  if (exportReport(path, &error))
    m_window->statusBar()->showMessage(QStringLiteral("Exported %1").arg(path), 5000);
  else
    QMessageBox::warning(m_window, QStringLiteral("Export failed"), error);
}

void AnalysisController::exportCsvWithDialog(const QString& title, const QString& suffix,
                                             bool (AnalysisController::*write)(const QString&, QString*)) {
  const QString path =
      QFileDialog::getSaveFileName(m_window, title, defaultExportPath(suffix), QStringLiteral("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if ((this->*write)(path, &error))
    m_window->statusBar()->showMessage(QStringLiteral("Exported %1").arg(path), 5000);
  else
    QMessageBox::warning(m_window, QStringLiteral("Export failed"), error);
}

void AnalysisController::updateActions() {
  const bool running = m_runner->isRunning();
  for (QAction* a : {m_exportFigure, m_exportReport, m_exportMatchCsv, m_exportResistanceCsv})
    a->setEnabled(m_report != nullptr && !running);
  const bool blow = m_document->hasBlow();
  m_matchAuto->setEnabled(blow && !running);
  m_matchThesis->setEnabled(blow && !running);
  m_diagnose->setEnabled(blow);
  m_cancel->setEnabled(running);
}

}  // namespace dm
