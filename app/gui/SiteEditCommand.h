#pragma once
//! \file SiteEditCommand.h
//! One undoable edit of the project's site data (site, pile, test date, operator, hammer, instrument).

#include <chrono>

#include <QUndoCommand>

#include "project/SiteInfo.h"

namespace dm {

class ProjectDocument;

//! Keeps the whole SiteInfo before and after. Edits of the same field merge while they come less than
//! NotesEditCommand::kBurst apart (one typing burst, one undo step).
class SiteEditCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0x53697465;  // "Site"

  //! A change of \p document's site data from \p before to \p after; QUndoStack::push applies it.
  SiteEditCommand(ProjectDocument* document, SiteInfo before, SiteInfo after);

  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ProjectDocument* m_document;
  SiteInfo m_before;
  SiteInfo m_after;
  int m_field;  //!< the field this edit changed (-1: several)
  std::chrono::steady_clock::time_point m_last;
};

}  // namespace dm
