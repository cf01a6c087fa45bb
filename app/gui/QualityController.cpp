#include "QualityController.h"

#include <exception>

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QStatusBar>

#include "ProjectDocument.h"
#include "quality/QualityScreen.h"
#include "widgets/DataQualityPanel.h"
#include "widgets/StatusLight.h"
#include "widgets/TraceView.h"

namespace dm {

QualityController::QualityController(ProjectDocument* document, QMainWindow* window, TraceView* trace, QMenu* viewMenu)
    : QObject(window), m_document(document), m_window(window), m_trace(trace) {
  m_panel = new DataQualityPanel;
  m_dock = new QDockWidget(QStringLiteral("Quality"), window);
  m_dock->setObjectName(QStringLiteral("dataQualityDock"));
  m_dock->setWidget(m_panel);
  window->addDockWidget(Qt::RightDockWidgetArea, m_dock);
  viewMenu->addAction(m_dock->toggleViewAction());
  m_status = new QLabel;
  m_status->setObjectName(QStringLiteral("dataQualityStatus"));
  window->statusBar()->addPermanentWidget(m_status);
  connect(m_panel, &DataQualityPanel::checkSelected, this, &QualityController::checkSelected);
}

QString QualityController::statusText(const QualityReport& report) {
  const QString status = QString::fromStdString(toString(report.overall()));
  const std::string flagged = report.summary(report.overall());
  return flagged.empty() ? QStringLiteral("Data quality: %1").arg(status)
                         : QStringLiteral("Data quality: %1 (%2)").arg(status, QString::fromStdString(flagged));
}

void QualityController::blowShown() {
  m_trace->clearFaultSpan();
  if (!m_document->hasBlow()) {
    m_report = QualityReport{};
    m_panel->clear();
    m_status->clear();
    return;
  }
  try {
    ScreenOptions options;
    options.conditioning = m_document->conditioning();
    options.finalSet_m = options.conditioning.finalSet_m;
    m_report = QualityScreen().screen(m_document->record(), m_document->blow(), options);
  } catch (const std::exception& e) {
    m_report = QualityReport{};
    m_panel->clear();
    m_status->setText(QStringLiteral("Data quality: not screened"));
    m_status->setToolTip(QString::fromUtf8(e.what()));
    return;
  }
  const Record& r = m_document->record();
  const QString name = r.name.empty() ? m_document->recordPath() : QString::fromStdString(r.name);
  const QString text = statusText(m_report);
  m_panel->setReport(
      m_report,
      QStringLiteral("<b>%1%2</b>: %3")
          .arg(name.toHtmlEscaped(),
               r.blow.empty() ? QString() : QStringLiteral(", blow ") + QString::fromStdString(r.blow).toHtmlEscaped(),
               text.toHtmlEscaped()));
  const QualityStatus overall = m_report.overall();
  const QColor color = statusColor(overall);
  m_status->setText(
      QStringLiteral("<span style=\"color:%1\">\u25CF</span> %2").arg(color.name(), text.toHtmlEscaped()));
  m_status->setToolTip(QStringLiteral("Data-quality screening of this blow (View \u2192 Data quality)"));
  Q_EMIT statusChanged(QString::fromStdString(toString(overall)) +
                           (m_report.summary(overall).empty()
                                ? QString()
                                : QStringLiteral(" (%1)").arg(QString::fromStdString(m_report.summary(overall)))),
                       text);
}

void QualityController::checkSelected(const QString& name) {
  const QualityCheck* c = m_report.find(name.toStdString());
  if (!c || !c->faultStart_s || !c->faultEnd_s) {
    m_trace->clearFaultSpan();
    return;
  }
  m_trace->setFaultSpan(*c->faultStart_s, *c->faultEnd_s, name);
  Q_EMIT tracesRequested();
}

bool QualityController::showWorst() {
  m_dock->show();
  m_dock->raise();
  const QualityStatus overall = m_report.overall();
  if (overall == QualityStatus::Pass) return false;
  for (const QualityCheck& c : m_report.checks())
    if (c.status == overall) return m_panel->selectCheck(QString::fromStdString(c.name));
  return false;
}

}  // namespace dm
