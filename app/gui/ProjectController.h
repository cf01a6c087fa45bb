#pragma once
//! \file ProjectController.h
//! Projects in the workstation: open (with the offer to recover unsaved changes), save and save as
//! (atomic), and an autosave timer writing the recovery file (core/project/ProjectAutosave).

#include <memory>

#include <QObject>
#include <QString>

#include "project/Project.h"

class QAction;
class QMenu;
class QTimer;

namespace dm {

class MainWindow;

//! A project file is only ever written by an explicit save: a project that failed to open is never
//! the current one, so its file cannot be overwritten.
class ProjectController : public QObject {
  Q_OBJECT

 public:
  //! Adds Open project, Save project and Save project as to \p fileMenu before \p before.
  ProjectController(MainWindow* window, QMenu* fileMenu, QAction* before);
  ~ProjectController() override;

  //! Opens \p path and shows its first blow. With \p offerRecovery and a newer recovery file, asks
  //! whether to restore it. Returns false and fills \p error (nothing changes) when the project or its
  //! first blow cannot be read.
  bool openProject(const QString& path, QString* error, bool offerRecovery);
  //! Saves the current state (the shown blow replaces the project's first blow, with its markers, the
  //! shown match as a solution and the load test) to \p path. Returns false and fills \p error.
  bool saveProject(const QString& path, QString* error);
  //! At start without a file: when an autosave of an untitled session exists (a crash), asks whether to
  //! restore it. Returns true when it was restored.
  bool offerUntitledRecovery();
  //! Writes the recovery file now (also done by the timer while there are unsaved changes).
  bool autosave(QString* error);
  //! The project file being edited (empty: none yet).
  [[nodiscard]] const QString& projectPath() const { return m_path; }
  //! Unsaved changes since the last open or save.
  [[nodiscard]] bool modified() const { return m_modified; }
  //! Recovery file of the current project (or of the untitled one).
  [[nodiscard]] QString recoveryPath() const;

 private:
  void markModified();
  void saveWithDialog(bool askPath);
  void openWithDialog();
  [[nodiscard]] Project currentProject() const;

  MainWindow* m_window;
  QTimer* m_timer = nullptr;
  QString m_path;
  Project m_project;  //!< as opened (its other blows are kept on save)
  bool m_modified = false;
};

}  // namespace dm
