#pragma once
//! \file BlowEditCommand.h
//! One undoable edit of one blow of the document: its whole editable state before and after.

#include <QUndoCommand>

#include "BlowState.h"

namespace dm {

class ProjectDocument;

//! Undo restores the blow's BlowState bit for bit (markers, channels, t_m, solutions, effects, the
//! solution shown). Commands with the same merge key >= 0 on the same blow merge when pushed one after
//! the other (nudges of one cell in the resistance editor); an edit merged back to where it started
//! becomes obsolete.
class BlowEditCommand : public QUndoCommand {
 public:
  //! QUndoStack merges only commands with equal ids != -1.
  static constexpr int kMergeableId = 0x426c6f77;  // "Blow"

  //! A change of blow \p index of \p document from \p before to \p after; QUndoStack::push applies it.
  //! \p changes: BlowChange flags.
  BlowEditCommand(ProjectDocument* document, int index, BlowState before, BlowState after, unsigned changes,
                  const QString& text, int mergeKey = -1);

  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return m_mergeKey < 0 ? -1 : kMergeableId; }
  bool mergeWith(const QUndoCommand* other) override;

  [[nodiscard]] int blowIndex() const { return m_index; }

 private:
  ProjectDocument* m_document;
  int m_index;
  BlowState m_before;
  BlowState m_after;
  unsigned m_changes;
  int m_mergeKey;
};

}  // namespace dm
