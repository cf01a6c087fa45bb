#pragma once
//! \file NotesController.h
//! Notes and site data in the workstation (issue #20): the Notes dock with the site form (the report's
//! title block), the project's notes and the notes of the blow shown. Every edit is an undo command on the
//! document's stack (a typing burst is one step); undo, redo, opening and changing the blow show the
//! document's state again.

#include <QObject>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace dm {

class NotesPanel;
class ProjectDocument;

class NotesController : public QObject {
  Q_OBJECT

 public:
  //! Adds the Notes dock to \p window (its toggle to \p viewMenu); the caller tabifies it.
  NotesController(ProjectDocument* document, QMainWindow* window, QMenu* viewMenu);

  [[nodiscard]] NotesPanel* panel() const { return m_panel; }
  [[nodiscard]] QDockWidget* dock() const { return m_dock; }

 private:
  //! Shows the document's site data and notes.
  void refresh();

  ProjectDocument* m_document;
  NotesPanel* m_panel = nullptr;
  QDockWidget* m_dock = nullptr;
};

}  // namespace dm
