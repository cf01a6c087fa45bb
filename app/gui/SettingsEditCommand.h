#pragma once
//! \file SettingsEditCommand.h
//! One undoable change of the project's settings (units, pile model, field load test).

#include <QUndoCommand>

#include "ProjectSettings.h"

namespace dm {

class ProjectDocument;

//! Keeps the whole ProjectSettings before and after: undo puts the old units, pile model and load test
//! back without reading the load test file again.
class SettingsEditCommand : public QUndoCommand {
 public:
  //! A change of \p document's settings from \p before to \p after; QUndoStack::push applies it.
  SettingsEditCommand(ProjectDocument* document, ProjectSettings before, ProjectSettings after, const QString& text);

  void undo() override;
  void redo() override;

 private:
  ProjectDocument* m_document;
  ProjectSettings m_before;
  ProjectSettings m_after;
};

}  // namespace dm
