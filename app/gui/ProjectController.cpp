#include "ProjectController.h"

#include <exception>
#include <utility>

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
#include "record/Conditioning.h"
#include "record/RecordError.h"
#include "widgets/ImportBatch.h"
#include "widgets/ImportWizard.h"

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
  save->setObjectName(QStringLiteral("actionSave"));
  save->setShortcut(QKeySequence::Save);
  connect(save, &QAction::triggered, this, [this] { saveWithDialog(false); });
  auto* saveAs = new QAction(QStringLiteral("Save project &as\u2026"), this);
  saveAs->setShortcut(QKeySequence::SaveAs);
  connect(saveAs, &QAction::triggered, this, [this] { saveWithDialog(true); });
  auto* import = new QAction(QStringLiteral("&Import CSV/ASCII\u2026"), this);
  import->setObjectName(QStringLiteral("actionImport"));
  import->setShortcut(QKeySequence(QStringLiteral("Ctrl+I")));
  connect(import, &QAction::triggered, this, &ProjectController::importWithDialog);
  fileMenu->insertAction(before, import);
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
  connect(m_window, &MainWindow::blowEdited, this, [this] {
    syncMarkers();
    markModified();
  });
  connect(m_window, &MainWindow::unitsChanged, this, [this](units::System s) {
    if (m_project.units == s) return;
    m_project.units = s;
    markModified();
  });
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
  if (m_current >= 0) m_modified = true;
}

void ProjectController::syncMarkers() {
  if (m_current < 0 || !m_window->hasRecord()) return;
  ProjectBlow& b = m_project.blows[static_cast<std::size_t>(m_current)];
  b.impactTime_s = m_window->conditioning().impactTime_s;
  b.precompression_N = m_window->conditioning().precompression_N;
  b.timeShift_s = m_window->conditioning().timeShift_s;
  b.useForceChannel = m_window->conditioning().useForceChannel;
  b.useMotionChannel = m_window->conditioning().useMotionChannel;
}

void ProjectController::startFromShownRecord() {
  Project p;
  p.name = QFileInfo(m_window->recordPath()).completeBaseName().toStdString();
  p.units = m_window->unitSystem();
  ProjectBlow b;
  b.recordPath = m_window->recordPath().toStdString();
  b.record = m_window->record();
  p.blows.push_back(std::move(b));
  m_project = std::move(p);
  m_path.clear();
  m_current = 0;
  m_modified = false;
  syncMarkers();
  updateTitle();
  Q_EMIT projectReset();
  Q_EMIT currentBlowChanged(0);
}

bool ProjectController::showBlow(int index, QString* error) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) {
    if (error) *error = QStringLiteral("no blow %1 in the project").arg(index + 1);
    return false;
  }
  if (index == m_current) return true;
  const ProjectBlow& b = m_project.blows[static_cast<std::size_t>(index)];
  if (!m_window->showRecord(b.record, QString::fromStdString(b.recordPath), b.conditioning(), error)) return false;
  m_current = index;
  updateTitle();
  Q_EMIT currentBlowChanged(index);
  return true;
}

void ProjectController::setSolutions(int index, std::vector<ProjectSolution> solutions, bool userEdit) {
  if (index < 0 || index >= static_cast<int>(m_project.blows.size())) return;
  m_project.blows[static_cast<std::size_t>(index)].solutions = std::move(solutions);
  if (userEdit) markModified();
  Q_EMIT solutionsChanged(index);
}

void ProjectController::setEmbedment(std::optional<double> embedment_m) {
  if (m_current < 0 || m_current >= static_cast<int>(m_project.blows.size())) return;
  std::optional<double>& e = m_project.blows[static_cast<std::size_t>(m_current)].embedment_m;
  if (e == embedment_m) return;
  e = embedment_m;
  markModified();
}

Project ProjectController::savedProject() const {
  Project p = m_project;
  if (p.name.empty()) p.name = QFileInfo(m_window->recordPath()).completeBaseName().toStdString();
  p.units = m_window->unitSystem();
  p.pileModel = m_window->analysis()->pileModel();
  if (!m_window->analysis()->loadTestPath().isEmpty())
    p.loadTestPath = m_window->analysis()->loadTestPath().toStdString();
  return p;
}

bool ProjectController::adopt(Project p, const QString& path, bool modified, QString* error) {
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
  const units::System system = p.units;
  m_window->analysis()->setPileModel(p.pileModel);
  m_project = std::move(p);
  m_path = path;
  m_current = 0;
  m_modified = modified;
  m_window->setUnitSystem(system);
  updateTitle();
  Q_EMIT projectReset();
  Q_EMIT currentBlowChanged(0);
  return true;
}

void ProjectController::updateTitle() {
  QString name = m_path.isEmpty() ? QString::fromStdString(m_project.name) : QFileInfo(m_path).completeBaseName();
  if (m_path.isEmpty() && m_window->hasRecord() && !m_window->record().name.empty())
    name = QString::fromStdString(m_window->record().name);
  m_window->setWindowTitle(name.isEmpty() ? QStringLiteral("DeltaMatch")
                                          : QStringLiteral("DeltaMatch \u2014 %1").arg(name));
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
  if (!adopt(std::move(p), path, recovered, error)) return false;
  Q_EMIT fileUsed(path);
  return true;
}

bool ProjectController::saveProject(const QString& path, QString* error) {
  if (m_current < 0) {
    if (error) *error = QStringLiteral("nothing to save: open a record first");
    return false;
  }
  try {
    const Project p = savedProject();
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
  updateTitle();
  Q_EMIT fileUsed(path);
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
    auto p = autosave.recover();
    // Recovered work is unsaved until the user saves it.
    if (!p || !adopt(std::move(*p), QString(), true, &error)) {
      if (!error.isEmpty()) QMessageBox::warning(m_window, QStringLiteral("Cannot recover"), error);
      return false;
    }
  } catch (const std::exception& e) {
    QMessageBox::warning(m_window, QStringLiteral("Cannot recover"), QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool ProjectController::autosave(QString* error) {
  if (m_current < 0) return true;
  try {
    ProjectAutosave((m_path.isEmpty() ? untitledPath() : m_path).toStdString()).save(savedProject());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool ProjectController::importBlows(const std::vector<ImportedBlow>& blows, QString* error) {
  if (blows.empty()) {
    if (error) *error = QStringLiteral("nothing to import");
    return false;
  }
  std::vector<ProjectBlow> added;
  for (const ImportedBlow& b : blows) {
    ProjectBlow pb;
    pb.recordPath = b.file.toStdString();
    pb.record = b.record;
    try {
      (void)condition(pb.record, pb.conditioning());  // a blow the project cannot show is not added
    } catch (const RecordError& e) {
      if (error) *error = QString::fromStdString(e.what());
      return false;
    } catch (const std::exception& e) {
      if (error) *error = b.file + QStringLiteral(": ") + QString::fromStdString(e.what());
      return false;
    }
    added.push_back(std::move(pb));
  }
  if (m_current < 0) {
    Project p;
    p.name = added.front().record.name;
    p.units = m_window->unitSystem();
    p.blows = std::move(added);
    return adopt(std::move(p), QString(), true, error);  // imported work is unsaved
  }
  const int first = static_cast<int>(m_project.blows.size());
  for (ProjectBlow& b : added) m_project.blows.push_back(std::move(b));
  markModified();
  Q_EMIT blowsAdded(first, static_cast<int>(m_project.blows.size()) - first);
  QString showError;
  if (!showBlow(first, &showError))
    m_window->statusBar()->showMessage(QStringLiteral("Imported blow not shown: %1").arg(showError), 10000);
  return true;
}

void ProjectController::importWithDialog() {
  ImportWizard wizard(m_window);
  useImportFileDialogs(wizard);
  if (wizard.exec() != QDialog::Accepted) return;
  QString error;
  if (importBlows(wizard.importedBlows(), &error))
    m_window->statusBar()->showMessage(QStringLiteral("Imported %1 blow(s).").arg(wizard.importedBlows().size()), 5000);
  else
    QMessageBox::warning(m_window, QStringLiteral("Cannot import"), error);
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
