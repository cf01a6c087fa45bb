#include "ProjectReportController.h"

#include <exception>
#include <utility>

#include <QAction>
#include <QApplication>
#include <QDate>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>

#include "ProjectDocument.h"
#include "report/ProjectReportData.h"
#include "widgets/ReportDocument.h"

namespace dm {

ProjectReportController::ProjectReportController(ProjectDocument* document, QMainWindow* window, QMenu* fileMenu,
                                                 QAction* before, SelectedBlows selectedBlows)
    : QObject(window), m_document(document), m_window(window), m_selectedBlows(std::move(selectedBlows)) {
  m_action = new QAction(QStringLiteral("Export &project report (PDF)\u2026"), this);
  m_action->setObjectName(QStringLiteral("actionExportProjectReport"));
  m_action->setStatusTip(QStringLiteral("One PDF of every blow (or of the blows selected in the Blows dock)"));
  connect(m_action, &QAction::triggered, this, &ProjectReportController::exportWithDialog);
  fileMenu->insertAction(before, m_action);
  const auto update = [this] { m_action->setEnabled(m_document->hasBlow()); };
  connect(m_document, &ProjectDocument::projectReset, this, update);
  connect(m_document, &ProjectDocument::blowsChanged, this, update);
  update();
}

bool ProjectReportController::exportProjectReport(const QString& path, const std::vector<int>& blows, QString* error) {
  m_pages = 0;
  ProjectReportData data;
  try {
    data = prepareProjectReport(m_document->project(), blows, m_document->loadTest(),
                                QDate::currentDate().toString(Qt::ISODate).toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  if (data.blows.empty()) {
    if (error) *error = QStringLiteral("no blow has a solution: match the blows first (Blows \u2192 Match all)");
    return false;
  }
  ReportDocument doc(data, m_document->unitSystem());  // the units the window shows (View \u2192 Units)
  const auto status = doc.renderProjectPdf(path);
  if (status != ReportDocument::Status::Ok) {
    if (error) *error = path + QStringLiteral(": ") + ReportDocument::statusText(status);
    return false;
  }
  m_pages = doc.pageCount();
  return true;
}

void ProjectReportController::exportWithDialog() {
  std::vector<int> blows = m_selectedBlows ? m_selectedBlows() : std::vector<int>{};
  if (blows.size() >= 2) {
    const QStringList choices{QStringLiteral("The %1 selected blows").arg(blows.size()), QStringLiteral("Every blow")};
    bool ok = false;
    const QString which = QInputDialog::getItem(m_window, QStringLiteral("Export project report"),
                                                QStringLiteral("Report:"), choices, 0, false, &ok);
    if (!ok) return;
    if (which != choices.front()) blows.clear();
  } else {
    blows.clear();
  }
  const QString projectPath = m_document->path();
  const QString suggested =
      projectPath.isEmpty()
          ? QDir(QFileInfo(m_document->recordPath()).absolutePath()).filePath(QStringLiteral("project-report.pdf"))
          : QFileInfo(projectPath)
                .absoluteDir()
                .filePath(QFileInfo(projectPath).completeBaseName() + QStringLiteral("-report.pdf"));
  const QString path = QFileDialog::getSaveFileName(m_window, QStringLiteral("Export project report"), suggested,
                                                    QStringLiteral("PDF (*.pdf)"));
  if (path.isEmpty()) return;
  QString error;
  QApplication::setOverrideCursor(Qt::WaitCursor);  // every blow is analysed again
  const bool ok = exportProjectReport(path, blows, &error);
  QApplication::restoreOverrideCursor();
  if (ok)
    m_window->statusBar()->showMessage(QStringLiteral("Exported %1 (%2 pages)").arg(path).arg(m_pages), 5000);
  else
    QMessageBox::warning(m_window, QStringLiteral("Export failed"), error);
}

}  // namespace dm
