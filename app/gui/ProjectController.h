#pragma once
//! \file ProjectController.h
//! The project being edited (the document): open (with the offer to recover unsaved changes), a record
//! opened on its own as a one-blow project, the shown blow, solutions per blow, save and save as
//! (atomic), and an autosave timer writing the recovery file (core/project/ProjectAutosave).

#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "project/Project.h"

class QAction;
class QMainWindow;
class QMenu;
class QTimer;

namespace dm {

class ProjectDocument;
struct ImportedBlow;

//! The file side of the document. A project file is only ever written by an explicit save: a project
//! that failed to open is never the current one, so its file cannot be overwritten.
class ProjectController : public QObject {
  Q_OBJECT

 public:
  //! Adds Open project, Save project and Save project as to \p fileMenu before \p before; reads and writes
  //! \p document, asks in dialogs over \p window and keeps its title.
  ProjectController(ProjectDocument* document, QMainWindow* window, QMenu* fileMenu, QAction* before);
  ~ProjectController() override;

  //! Opens \p path and shows its first blow. With \p offerRecovery and a newer recovery file, asks
  //! whether to restore it. Returns false and fills \p error (nothing changes) when the project or its
  //! first blow cannot be read.
  bool openProject(const QString& path, QString* error, bool offerRecovery);
  //! Reads and conditions the record \p path and makes it an untitled one-blow project. Returns false
  //! and fills \p error (file, line, reason) without any dialog; the document is then unchanged.
  bool openRecord(const QString& path, QString* error);
  //! Makes the blow shown (a record opened on its own) an untitled one-blow project.
  void startFromShownRecord();
  //! Shows blow \p index of the project. Returns false and fills \p error when it cannot be shown.
  bool showBlow(int index, QString* error);
  //! Saves the project (markers of the shown blow, units and load test as shown) to \p path. Returns
  //! false and fills \p error.
  bool saveProject(const QString& path, QString* error);
  //! At start without a file: when an autosave of an untitled session exists (a crash), asks whether to
  //! restore it. Returns true when it was restored.
  bool offerUntitledRecovery();
  //! Writes the recovery file now (also done by the timer while there are unsaved changes).
  bool autosave(QString* error);
  //! Adds \p blows (from the import wizard) to the project as new blows and shows the first of them;
  //! without a project they become a new untitled one. All or nothing: when any record cannot be
  //! conditioned, returns false with \p error naming the file and the project is left untouched.
  bool importBlows(const std::vector<ImportedBlow>& blows, QString* error);

  //! The project as edited (ProjectDocument::project()).
  [[nodiscard]] const Project& project() const;
  //! Index of the shown blow (-1: none).
  [[nodiscard]] int currentBlow() const;
  //! The project file being edited (empty: none yet).
  [[nodiscard]] const QString& projectPath() const;
  //! Unsaved changes since the last open or save (ProjectDocument::modified()).
  [[nodiscard]] bool modified() const;
  //! The window closes: removes the recovery file when nothing is unsaved (MainWindow's destructor).
  void close();
  //! Before unsaved edits would be lost (quit, open another record or project): asks "Save changes to
  //! X?" with Save, Discard and Cancel. True when the caller may go on: nothing unsaved, saved, or
  //! discarded (its recovery file too); false for Cancel or a failed save.
  bool maybeSave();
  //! Recovery file of the current project (or of the untitled one).
  [[nodiscard]] QString recoveryPath() const;

 Q_SIGNALS:
  //! A project or record file was opened or saved at \p path (for the recent files list).
  void fileUsed(const QString& path);

 private:
  void updateTitle();
  void showMessage(const QString& text);
  //! True when saved.
  bool saveWithDialog(bool askPath);
  void openWithDialog();
  void importWithDialog();
  [[nodiscard]] Project savedProject() const;

  ProjectDocument* m_document;
  QMainWindow* m_window;
  QTimer* m_timer = nullptr;
};

}  // namespace dm
