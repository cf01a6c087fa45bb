#include "AnalysisController.h"

#include <exception>

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "match/BlowMatcher.h"
#include "match/LoadTestCorrelation.h"
#include "record/RecordError.h"
#include "statics/FieldLoadTestReader.h"
#include "units/Units.h"
#include "widgets/CalculatorsDialog.h"
#include "widgets/MatchRunner.h"
#include "widgets/StaticView.h"

namespace dm {

AnalysisController::AnalysisController(QMainWindow* window) : QObject(window), m_window(window) {
  m_runner = new MatchRunner(this);
  m_static = new StaticView;
  m_dock = new QDockWidget(QStringLiteral("Static load test"), window);
  m_dock->setObjectName(QStringLiteral("staticDock"));
  m_dock->setWidget(m_static);
  window->addDockWidget(Qt::RightDockWidgetArea, m_dock);

  QMenu* analysis = window->menuBar()->addMenu(QStringLiteral("&Analysis"));
  m_matchAuto = analysis->addAction(QStringLiteral("Match blow (&auto)"));
  m_matchAuto->setShortcut(QKeySequence(QStringLiteral("Ctrl+M")));
  connect(m_matchAuto, &QAction::triggered, this, [this] { startMatch(QStringLiteral("auto")); });
  m_matchThesis = analysis->addAction(QStringLiteral("Match blow (&thesis routine)"));
  connect(m_matchThesis, &QAction::triggered, this, [this] { startMatch(QStringLiteral("thesis")); });
  m_cancel = analysis->addAction(QStringLiteral("&Cancel match"));
  m_cancel->setShortcut(QKeySequence(Qt::Key_Escape));
  connect(m_cancel, &QAction::triggered, m_runner, &MatchRunner::cancel);
  analysis->addSeparator();
  QAction* loadTest = analysis->addAction(QStringLiteral("Open field &load test\u2026"));
  connect(loadTest, &QAction::triggered, this, &AnalysisController::openLoadTestWithDialog);
  analysis->addAction(m_dock->toggleViewAction());

  QMenu* tools = window->menuBar()->addMenu(QStringLiteral("&Tools"));
  QAction* calculators = tools->addAction(QStringLiteral("Field &calculators\u2026"));
  connect(calculators, &QAction::triggered, this, &AnalysisController::showCalculators);

  connect(m_runner, &MatchRunner::progressChanged, this, [this](double fraction, const QString& message) {
    m_window->statusBar()->showMessage(
        QStringLiteral("Matching: %1 (%2 %)").arg(message).arg(100.0 * fraction, 0, 'f', 0));
  });
  connect(m_runner, &MatchRunner::finished, this, [this] {
    updateActions();
    if (m_runner->lastReport()) showReport(*m_runner->lastReport());
  });
  connect(m_runner, &MatchRunner::failed, this, [this](const QString& message) {
    updateActions();
    m_window->statusBar()->showMessage(QStringLiteral("Match failed: %1").arg(message));
  });
  updateActions();
}

AnalysisController::~AnalysisController() = default;

void AnalysisController::setBlow(const BlowSignals& blow) {
  m_blow = blow;
  m_report.reset();
  m_static->clear();
  if (m_loadTest) m_static->setLoadTest(*m_loadTest);
  updateActions();
}

bool AnalysisController::startMatch(const QString& method) {
  if (!m_blow || m_runner->isRunning()) return false;
  MatchRequest request;
  request.method = parseMatchMethod(method.toStdString());
  if (!m_runner->start(*m_blow, request)) return false;
  m_window->statusBar()->showMessage(QStringLiteral("Matching (%1)\u2026 Esc cancels.").arg(method));
  updateActions();
  return true;
}

void AnalysisController::showReport(const MatchReport& report) {
  m_report = std::make_shared<const MatchReport>(report);
  const Solution& s = report.solution;
  if (s.shearTotal() > 0.0) m_static->setPredicted(report.staticCurve);
  QString rd;
  if (m_loadTest && m_blow && s.shearTotal() > 0.0) {
    try {
      const CorrelationResult c = correlateWithLoadTest(report, *m_blow, *m_loadTest);
      m_static->setCorrelation(c);
      rd = c.rd_N ? QStringLiteral(", R_d = %1 kN").arg(*c.rd_N / units::kN, 0, 'f', 0)
                  : QStringLiteral(", max d_A outside the load test");
    } catch (const std::exception& e) {
      rd = QStringLiteral(", no R_d: %1").arg(QString::fromStdString(e.what()));
    }
  }
  m_window->statusBar()->showMessage(
      QStringLiteral("%1%2: R_o = %3 kN (range %4\u2013%5 kN), toe %6 kN, max D %7 kN, MQ %8%9")
          .arg(QString::fromStdString(toString(report.method)),
               report.cancelled ? QStringLiteral(" (cancelled)") : QString())
          .arg(s.capacity() / units::kN, 0, 'f', 0)
          .arg(s.capacityRange_N[0] / units::kN, 0, 'f', 0)
          .arg(s.capacityRange_N[1] / units::kN, 0, 'f', 0)
          .arg(s.toeCapacity() / units::kN, 0, 'f', 0)
          .arg(s.maxDamping_N / units::kN, 0, 'f', 0)
          .arg(s.quality.quality, 0, 'f', 4)
          .arg(rd));
  Q_EMIT matchShown();
}

bool AnalysisController::loadLoadTest(const QString& path, QString* error) {
  try {
    m_loadTest = FieldLoadTestReader().readFile(path.toStdString());
  } catch (const RecordError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  } catch (const std::exception& e) {
    if (error) *error = path + QStringLiteral(": ") + QString::fromStdString(e.what());
    return false;
  }
  m_static->setLoadTest(*m_loadTest);
  if (m_report) showReport(*m_report);  // R_d for the solution already shown
  return true;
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
  if (!m_calculators) m_calculators = new CalculatorsDialog(m_window);
  m_calculators->show();
  m_calculators->raise();
}

void AnalysisController::updateActions() {
  const bool running = m_runner->isRunning();
  m_matchAuto->setEnabled(m_blow.has_value() && !running);
  m_matchThesis->setEnabled(m_blow.has_value() && !running);
  m_cancel->setEnabled(running);
}

}  // namespace dm
