#include "ProjectController.h"

#include <exception>

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

#include "AnalysisController.h"
#include "MainWindow.h"
#include "project/ProjectAutosave.h"
#include "project/ProjectFile.h"
#include "record/RecordError.h"

namespace dm {

namespace {
constexpr int kAutosaveMs = 30000;

QString untitledPath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return QDir(dir).filePath(QStringLiteral("untitled.dmproj"));
}
}  // namespace

ProjectController::ProjectController(MainWindow* window, QMenu* fileMenu, QAction* before)
    : QObject(window), m_window(window) {
  auto* open = new QAction(QStringLiteral("Open &project\u2026"), this);
  connect(open, &QAction::triggered, this, &ProjectController::openWithDialog);
  auto* save = new QAction(QStringLiteral("&Save project"), this);
  save->setShortcut(QKeySequence::Save);
  connect(save, &QAction::triggered, this, [this] { saveWithDialog(false); });
  auto* saveAs = new QAction(QStringLiteral("Save project &as\u2026"), this);
  saveAs->setShortcut(QKeySequence::SaveAs);
  connect(saveAs, &QAction::triggered, this, [this] { saveWithDialog(true); });
  fileMenu->insertAction(before, open);
  fileMenu->insertAction(before, save);
  fileMenu->insertAction(before, saveAs);
  fileMenu->insertSeparator(before);

  m_timer = new QTimer(this);
  m_timer->setInterval(kAutosaveMs);
  connect(m_timer, &QTimer::timeout, this, [this] {
    QString error;
    if (m_modified && !autosave(&error))
      m_window->statusBar()->showMessage(QStringLiteral("Autosave failed: %1").arg(error), 10000);
  });
  m_timer->start();
  connect(m_window, &MainWindow::blowEdited, this, &ProjectController::markModified);
}

ProjectController::~ProjectController() {
  // A normal close with nothing unsaved leaves no recovery file behind; unsaved work keeps its last
  // autosave, so that the next start can offer it.
  if (!m_modified) ProjectAutosave((m_path.isEmpty() ? untitledPath() : m_path).toStdString()).discard();
}

QString ProjectController::recoveryPath() const {
  return QString::fromStdString(
      ProjectAutosave((m_path.isEmpty() ? untitledPath() : m_path).toStdString()).recoveryPath());
}

void ProjectController::markModified() {
  if (m_window->hasRecord()) m_modified = true;
}

Project ProjectController::currentProject() const {
  Project p = m_project;
  if (p.name.empty()) p.name = QFileInfo(m_window->recordPath()).completeBaseName().toStdString();
  ProjectBlow b;
  if (!p.blows.empty()) b = p.blows.front();  // notes and earlier solutions stay
  b.recordPath = m_window->recordPath().toStdString();
  b.record = m_window->record();
  b.fromEmbeddedCopy = false;
  b.impactTime_s = m_window->conditioning().impactTime_s;
  b.precompression_N = m_window->conditioning().precompression_N;
  b.timeShift_s = m_window->conditioning().timeShift_s;
  if (const auto& report = m_window->analysis()->shownReport()) {
    ProjectSolution s;
    s.method = toString(report->method);
    s.name = s.method;
    s.soil = report->solution.soil;
    std::erase_if(b.solutions, [&](const ProjectSolution& old) { return old.name == s.name; });
    b.solutions.push_back(s);
  }
  if (p.blows.empty())
    p.blows.push_back(b);
  else
    p.blows.front() = b;
  if (!m_window->analysis()->loadTestPath().isEmpty())
    p.loadTestPath = m_window->analysis()->loadTestPath().toStdString();
  return p;
}

bool ProjectController::openProject(const QString& path, QString* error, bool offerRecovery) {
  Project p;
  bool recovered = false;
  try {
    p = ProjectFile::read(path.toStdString());
    const ProjectAutosave autosave(path.toStdString());
    if (offerRecovery && autosave.recoveryAvailable()) {
      const auto answer = QMessageBox::question(
          m_window, QStringLiteral("Recover unsaved changes"),
          QStringLiteral("%1 has unsaved changes from %2 (autosave). Recover them?")
              .arg(QFileInfo(path).fileName(),
                   QFileInfo(QString::fromStdString(autosave.recoveryPath())).lastModified().toString()));
      if (answer == QMessageBox::Yes) {
        p = *autosave.recover();
        recovered = true;
      }
    }
  } catch (const RecordError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  } catch (const std::exception& e) {
    if (error) *error = path + QStringLiteral(": ") + QString::fromStdString(e.what());
    return false;
  }
  if (p.blows.empty()) {
    if (error) *error = path + QStringLiteral(": the project has no blows");
    return false;
  }
  const ProjectBlow& b = p.blows.front();
  if (!m_window->showRecord(b.record, QString::fromStdString(b.recordPath), b.conditioning(), error)) return false;
  if (p.loadTestPath) {
    QString ltError;
    if (!m_window->analysis()->loadLoadTest(QString::fromStdString(*p.loadTestPath), &ltError))
      m_window->statusBar()->showMessage(QStringLiteral("Load test not loaded: %1").arg(ltError), 10000);
  }
  m_project = std::move(p);
  m_path = path;
  m_modified = recovered;
  m_window->setWindowTitle(QStringLiteral("DeltaMatch \u2014 %1").arg(QFileInfo(path).completeBaseName()));
  return true;
}

bool ProjectController::saveProject(const QString& path, QString* error) {
  if (!m_window->hasRecord()) {
    if (error) *error = QStringLiteral("nothing to save: open a record first");
    return false;
  }
  try {
    const Project p = currentProject();
    ProjectFile::write(p, path.toStdString());
    ProjectAutosave(path.toStdString()).discard();
    if (m_path.isEmpty()) ProjectAutosave(untitledPath().toStdString()).discard();
    m_project = p;
  } catch (const std::exception& e) {
    if (error) *error = path + QStringLiteral(": ") + QString::fromStdString(e.what());
    return false;
  }
  m_path = path;
  m_modified = false;
  return true;
}

bool ProjectController::offerUntitledRecovery() {
  const ProjectAutosave autosave(untitledPath().toStdString());
  if (!autosave.recoveryAvailable()) return false;
  const auto answer = QMessageBox::question(
      m_window, QStringLiteral("Recover unsaved work"),
      QStringLiteral("DeltaMatch did not close normally. Restore the unsaved session from %1?")
          .arg(QFileInfo(QString::fromStdString(autosave.recoveryPath())).lastModified().toString()));
  if (answer != QMessageBox::Yes) {
    autosave.discard();
    return false;
  }
  QString error;
  try {
    const auto p = autosave.recover();
    if (!p || p->blows.empty()) return false;
    const ProjectBlow& b = p->blows.front();
    if (!m_window->showRecord(b.record, QString::fromStdString(b.recordPath), b.conditioning(), &error)) {
      QMessageBox::warning(m_window, QStringLiteral("Cannot recover"), error);
      return false;
    }
    m_project = *p;
  } catch (const std::exception& e) {
    QMessageBox::warning(m_window, QStringLiteral("Cannot recover"), QString::fromStdString(e.what()));
    return false;
  }
  m_modified = true;  // recovered work is unsaved until the user saves it
  return true;
}

bool ProjectController::autosave(QString* error) {
  if (!m_window->hasRecord()) return true;
  try {
    ProjectAutosave((m_path.isEmpty() ? untitledPath() : m_path).toStdString()).save(currentProject());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void ProjectController::openWithDialog() {
  const QString path = QFileDialog::getOpenFileName(m_window, QStringLiteral("Open project"), QString(),
                                                    QStringLiteral("DeltaMatch projects (*.dmproj)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openProject(path, &error, true)) QMessageBox::warning(m_window, QStringLiteral("Cannot open project"), error);
}

void ProjectController::saveWithDialog(bool askPath) {
  QString path = m_path;
  if (askPath || path.isEmpty()) {
    path = QFileDialog::getSaveFileName(m_window, QStringLiteral("Save project"), QStringLiteral("project.dmproj"),
                                        QStringLiteral("DeltaMatch projects (*.dmproj)"));
    if (path.isEmpty()) return;
  }
  QString error;
  if (saveProject(path, &error))
    m_window->statusBar()->showMessage(QStringLiteral("Saved %1").arg(path), 5000);
  else
    QMessageBox::warning(m_window, QStringLiteral("Cannot save project"), error);
}

}  // namespace dm
