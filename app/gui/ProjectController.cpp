#include "ProjectController.h"

#include <exception>
#include <utility>

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

#include "ErrorText.h"
#include "ProjectDocument.h"
#include "SiteSession.h"
#include "project/ProjectAutosave.h"
#include "project/ProjectFile.h"
#include "record/Conditioning.h"
#include "record/RecordError.h"
#include "record/RecordReader.h"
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

ProjectController::ProjectController(ProjectDocument* document, QMainWindow* window, QMenu* fileMenu, QAction* before)
    : QObject(window), m_document(document), m_window(window) {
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
    if (m_document->modified() && !autosave(&error)) showMessage(QStringLiteral("Autosave failed: %1").arg(error));
  });
  m_timer->start();
  connect(m_document, &ProjectDocument::modifiedChanged, this, &ProjectController::updateTitle);
  connect(m_document, &ProjectDocument::pathChanged, this, &ProjectController::updateTitle);
  connect(m_document, &ProjectDocument::projectReset, this, &ProjectController::updateTitle);
  connect(m_document, &ProjectDocument::siteBlowsChanged, this, &ProjectController::updateTitle);
  connect(m_document, &ProjectDocument::loadTestFailed, this,
          [this](const QString& error) { showMessage(QStringLiteral("Load test not loaded: %1").arg(error)); });
}

ProjectController::~ProjectController() = default;

void ProjectController::close() {
  // A normal close with nothing unsaved leaves no recovery file behind; unsaved work keeps its last
  // autosave, so that the next start can offer it.
  const QString& path = m_document->path();
  if (!m_document->modified()) ProjectAutosave((path.isEmpty() ? untitledPath() : path).toStdString()).discard();
}

const Project& ProjectController::project() const { return m_document->project(); }
int ProjectController::currentBlow() const { return m_document->currentBlow(); }
const QString& ProjectController::projectPath() const { return m_document->path(); }
bool ProjectController::modified() const { return m_document->modified(); }

void ProjectController::showMessage(const QString& text) {
  if (QStatusBar* bar = m_window->statusBar()) bar->showMessage(text, 10000);
}

QString ProjectController::recoveryPath() const {
  const QString& path = m_document->path();
  return QString::fromStdString(ProjectAutosave((path.isEmpty() ? untitledPath() : path).toStdString()).recoveryPath());
}

bool ProjectController::openRecord(const QString& path, QString* error) {
  Record record;
  try {
    record = RecordReader().readFile(path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = recordErrorText(e, path);
    return false;
  }
  Project p;
  p.name = QFileInfo(path).completeBaseName().toStdString();
  p.units = m_document->unitSystem();
  p.pileModel = m_document->project().pileModel;
  ProjectBlow b;
  b.recordPath = path.toStdString();
  b.record = std::move(record);
  p.blows.push_back(std::move(b));
  if (!m_document->reset(std::move(p), QString(), false, error)) return false;  // automatic impact and S_p
  Q_EMIT fileUsed(path);
  return true;
}

void ProjectController::startFromShownRecord() {
  if (!m_document->hasBlow()) return;
  Project p;
  p.name = QFileInfo(m_document->recordPath()).completeBaseName().toStdString();
  p.units = m_document->unitSystem();
  p.pileModel = m_document->project().pileModel;
  ProjectBlow b = m_document->current();
  b.solutions.clear();
  b.embedment_m.reset();
  p.blows.push_back(std::move(b));
  (void)m_document->reset(std::move(p), QString(), false, nullptr);  // the blow shown conditions
}

bool ProjectController::showBlow(int index, QString* error) { return m_document->setCurrentBlow(index, error); }

void ProjectController::updateTitle() {
  if (const SiteSession* site = m_document->site()) {  // the site file, the pile, the event and the blow
    const QString mark = m_document->modified() ? QStringLiteral("*") : QString();
    const int row = site->row();
    m_window->setWindowTitle(
        QStringLiteral("DeltaMatch \u2014 %1: %2, %3, blow %4%5")
            .arg(QFileInfo(QString::fromStdString(site->path())).fileName(), QString::fromStdString(site->pileName()),
                 QString::fromStdString(describe(site->event().kind) + " " + site->event().dateTime))
            .arg(row >= 0 ? site->blows()[static_cast<std::size_t>(row)].number : 0)
            .arg(mark));
    return;
  }
  const QString& path = m_document->path();
  QString name =
      path.isEmpty() ? QString::fromStdString(m_document->project().name) : QFileInfo(path).completeBaseName();
  if (path.isEmpty() && m_document->hasBlow() && !m_document->record().name.empty())
    name = QString::fromStdString(m_document->record().name);
  // "*" after the name while there are unsaved edits (the title a saved project shows has none).
  const QString mark = m_document->modified() ? QStringLiteral("*") : QString();
  m_window->setWindowTitle(name.isEmpty() ? QStringLiteral("DeltaMatch") + mark
                                          : QStringLiteral("DeltaMatch \u2014 %1%2").arg(name, mark));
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
  } catch (const std::exception& e) {
    if (error) *error = fileErrorText(e, path);
    return false;
  }
  if (!m_document->reset(std::move(p), path, recovered, error)) return false;
  Q_EMIT fileUsed(path);
  return true;
}

Project ProjectController::savedProject() const {
  Project p = m_document->project();
  if (p.name.empty()) p.name = QFileInfo(m_document->recordPath()).completeBaseName().toStdString();
  return p;
}

bool ProjectController::saveProject(const QString& path, QString* error) {
  if (!m_document->hasBlow()) {
    if (error) *error = QStringLiteral("nothing to save: open a record first");
    return false;
  }
  try {
    ProjectFile::write(savedProject(), path.toStdString());
    ProjectAutosave(path.toStdString()).discard();
    if (m_document->path().isEmpty()) ProjectAutosave(untitledPath().toStdString()).discard();
  } catch (const std::exception& e) {
    if (error) *error = path + QStringLiteral(": ") + QString::fromStdString(e.what());
    return false;
  }
  m_document->markSaved(path);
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
    if (!p || !m_document->reset(std::move(*p), QString(), true, &error)) {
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
  if (!m_document->hasBlow()) return true;
  const QString& path = m_document->path();
  try {
    ProjectAutosave((path.isEmpty() ? untitledPath() : path).toStdString()).save(savedProject());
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
    } catch (const std::exception& e) {
      if (error) *error = fileErrorText(e, b.file);
      return false;
    }
    added.push_back(std::move(pb));
  }
  if (!m_document->hasBlow()) {
    Project p;
    p.name = added.front().record.name;
    p.units = m_document->unitSystem();
    p.pileModel = m_document->project().pileModel;
    p.blows = std::move(added);
    return m_document->reset(std::move(p), QString(), true, error);  // imported work is unsaved
  }
  m_document->appendBlows(std::move(added));  // one undo step; shows the first imported blow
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
  if (!maybeSave()) return;
  const QString path = QFileDialog::getOpenFileName(m_window, QStringLiteral("Open project"), QString(),
                                                    QStringLiteral("DeltaMatch projects (*.dmproj)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openProject(path, &error, true)) QMessageBox::warning(m_window, QStringLiteral("Cannot open project"), error);
}

bool ProjectController::saveWithDialog(bool askPath) {
  QString path = m_document->path();
  if (askPath || path.isEmpty()) {
    // Named after the project (or the record) in the record's folder, not a generic "project.dmproj".
    const QString record = m_document->recordPath();
    const QString folder = record.isEmpty() ? QString() : QFileInfo(record).absolutePath();
    QString name = QString::fromStdString(savedProject().name);
    if (name.isEmpty()) name = QStringLiteral("project");
    path = QFileDialog::getSaveFileName(m_window, QStringLiteral("Save project"),
                                        QDir(folder).filePath(name + QStringLiteral(".dmproj")),
                                        QStringLiteral("DeltaMatch projects (*.dmproj)"));
    if (path.isEmpty()) return false;
  }
  QString error;
  if (saveProject(path, &error)) {
    m_window->statusBar()->showMessage(QStringLiteral("Saved %1").arg(path), 5000);
    return true;
  }
  QMessageBox::warning(m_window, QStringLiteral("Cannot save project"), error);
  return false;
}

bool ProjectController::maybeSave() {
  if (!m_document->modified()) return true;
  if (const SiteSession* site = m_document->site()) {
    // Everything else of the blow is in the site already; only hand edits of its solutions are not.
    QMessageBox box(QMessageBox::Warning, QStringLiteral("Edits not in the site"),
                    QStringLiteral("Discard the edits of the solutions of blow %1?")
                        .arg(site->blows()[static_cast<std::size_t>(site->row())].number),
                    QMessageBox::Discard | QMessageBox::Cancel, m_window);
    box.setObjectName(QStringLiteral("saveChangesBox"));
    box.setInformativeText(QStringLiteral(
        "A site stores matches, markers, channels, notes and the embedment at once; solutions renamed, deleted, "
        "marked preferred or edited by inspection are not stored. Save project as\u2026 keeps them in a project."));
    box.setDefaultButton(QMessageBox::Cancel);
    return box.exec() == QMessageBox::Discard;
  }
  const QString& path = m_document->path();
  const QString name = path.isEmpty() ? QStringLiteral("the untitled project") : QFileInfo(path).fileName();
  QMessageBox box(QMessageBox::Warning, QStringLiteral("Unsaved changes"),
                  QStringLiteral("Save the changes to %1?").arg(name),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_window);
  box.setObjectName(QStringLiteral("saveChangesBox"));
  box.setInformativeText(QStringLiteral("Your changes are lost if you do not save them."));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return saveWithDialog(false);
    case QMessageBox::Discard:
      // Discarded on purpose: the next start does not offer it back.
      ProjectAutosave((path.isEmpty() ? untitledPath() : path).toStdString()).discard();
      return true;
    default:
      return false;
  }
}

}  // namespace dm
