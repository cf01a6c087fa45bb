#pragma once
//! \file EditResistanceCommand.h
//! One undoable edit of the soil of a fit by inspection: the whole SoilParameters before and after.

#include <QString>
#include <QUndoCommand>

#include "soil/SoilModel.h"

namespace dm {

class InspectionSession;

//! Stores the complete old and new SoilParameters (a few vectors of n doubles), so undo restores the exact
//! previous values bit for bit and the re-run reproduces the previous computed force exactly.
//! Commands with the same merge key >= 0 (a nudged cell) merge when pushed one after the other.
class EditResistanceCommand : public QUndoCommand {
 public:
  //! The id() of mergeable commands (QUndoStack only merges commands with equal ids != -1).
  static constexpr int kMergeableId = 0x444D;

  //! An edit of \p session's soil from \p before to \p after. Does not apply it: QUndoStack::push
  //! calls redo().
  EditResistanceCommand(InspectionSession* session, SoilParameters before, SoilParameters after, const QString& text,
                        int mergeKey = -1, QUndoCommand* parent = nullptr);

  void undo() override;  //!< restores the old soil
  void redo() override;  //!< applies the new soil
  //! kMergeableId for commands with a merge key, -1 (never merge) otherwise.
  [[nodiscard]] int id() const override;
  //! Takes over \p other's new soil when it has the same merge key; an edit back to the old values
  //! becomes obsolete (removed from the stack).
  bool mergeWith(const QUndoCommand* other) override;

  //! True when \p a and \p b have the same sizes and equal values coefficient by coefficient.
  [[nodiscard]] static bool identical(const SoilParameters& a, const SoilParameters& b);

  [[nodiscard]] int mergeKey() const { return m_mergeKey; }                //!< -1 when not mergeable
  [[nodiscard]] const SoilParameters& before() const { return m_before; }  //!< soil before the edit
  [[nodiscard]] const SoilParameters& after() const { return m_after; }    //!< soil after the edit

 private:
  InspectionSession* m_session;
  SoilParameters m_before;
  SoilParameters m_after;
  int m_mergeKey;
};

}  // namespace dm
