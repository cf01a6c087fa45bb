#pragma once
//! \file AppendBlowsCommand.h
//! One undoable import: blows appended to the end of the project.

#include <vector>

#include <QUndoCommand>

#include "project/Project.h"

namespace dm {

class ProjectDocument;

//! Redo appends the imported blows and shows the first of them; undo removes them again and shows the
//! blow that was shown before.
class AppendBlowsCommand : public QUndoCommand {
 public:
  //! Appending \p blows to \p document, which showed blow \p shownBefore; QUndoStack::push applies it.
  AppendBlowsCommand(ProjectDocument* document, std::vector<ProjectBlow> blows, int shownBefore);

  void undo() override;
  void redo() override;

 private:
  ProjectDocument* m_document;
  std::vector<ProjectBlow> m_blows;
  int m_shownBefore;
};

}  // namespace dm
