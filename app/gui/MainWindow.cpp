#include "MainWindow.h"

#include <exception>
#include <stdexcept>
#include <utility>
#include <vector>

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>

#include "AnalysisController.h"
#include "ProjectController.h"
#include "delta/DeltaCurves.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
#include "units/Units.h"
#include "widgets/DeltaView.h"
#include "widgets/FigureExporter.h"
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

  m_trace = new TraceView;
  m_delta = new DeltaView;
  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(m_trace);
  splitter->addWidget(m_delta);
  splitter->setChildrenCollapsible(false);
  setCentralWidget(splitter);

  m_summary = new QLabel;
  m_readout = new QLabel;
  statusBar()->addWidget(m_summary, 1);
  statusBar()->addPermanentWidget(m_readout);
  connect(m_trace, &PlotView::cursorMoved, this,
          [this](double x, double y) { m_readout->setText(m_trace->readoutText(QPointF(x, y))); });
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
  connect(m_trace, &TraceView::tMaxVelocityMoved, this, [this](double t_s) {
    m_blow.tMaxVelocity_s = t_s;
    updateDelta();
  });

  createActions();
  statusBar()->showMessage(QStringLiteral("Open a deltamatch-record file with File \u2192 Open."));
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
  // addAction(text) plus connect(): QMenu's receiver overloads are deprecated in Qt 6.
  QAction* open = file->addAction(QStringLiteral("&Open\u2026"));
  open->setShortcut(QKeySequence::Open);
  connect(open, &QAction::triggered, this, &MainWindow::openWithDialog);
  m_exportAction = file->addAction(QStringLiteral("&Export figure\u2026"));
  m_exportAction->setEnabled(false);
  connect(m_exportAction, &QAction::triggered, this, &MainWindow::exportWithDialog);
  QAction* separator = file->addSeparator();
  QAction* quit = file->addAction(QStringLiteral("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
  m_rawForceAction = view->addAction(QStringLiteral("Measured force and S_p"));
  m_rawForceAction->setCheckable(true);
  connect(m_rawForceAction, &QAction::toggled, m_trace, &TraceView::setShowRawForce);
  m_guidesAction = view->addAction(QStringLiteral("t_i guides at L/4, L/2, 3L/4"));
  m_guidesAction->setCheckable(true);
  connect(m_guidesAction, &QAction::toggled, m_delta, &DeltaView::setShowGuides);
  view->addSeparator();
  QAction* reset = view->addAction(QStringLiteral("Reset zoom"));
  reset->setShortcut(QKeySequence(QStringLiteral("Ctrl+0")));
  connect(reset, &QAction::triggered, this, [this] {
    m_trace->rescale();
    m_delta->rescale();
  });
  // Analysis and Tools follow View; the project and report actions go into File above Quit.
  m_projects = new ProjectController(this, file, separator);
  m_analysis = new AnalysisController(this, file, separator);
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
  return showRecord(std::move(record), path, ConditioningParams{}, error);  // automatic impact and S_p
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
  const QString name =
      m_record.name.empty() ? QFileInfo(m_path).completeBaseName() : QString::fromStdString(m_record.name);
  setWindowTitle(QStringLiteral("DeltaMatch \u2014 %1").arg(name));
  m_delta->setGuideDepths(quarterPoints(m_blow.pile));
  m_analysis->setBlow(m_record, m_path, m_params, m_blow);
  m_exportAction->setEnabled(true);
  statusBar()->clearMessage();
  m_summary->setText(QStringLiteral("Blow %1   L = %2 m   Z = %3 kN\u00B7s/m   2L/c = %4 ms   t_m = %5 ms   "
                                    "S_p = %6 kN   %7 samples")
                         .arg(QString::fromStdString(m_record.blow))
                         .arg(m_blow.pile.length(), 0, 'f', 2)
                         .arg(m_blow.impedance_Nspm / units::kN, 0, 'f', 1)
                         .arg(m_blow.twoLoverC() / units::ms, 0, 'f', 2)
                         .arg(m_blow.tMaxVelocity_s / units::ms, 0, 'f', 2)
                         .arg(m_blow.precompression_N / units::kN, 0, 'f', 1)
                         .arg(m_blow.size()));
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
