#pragma once
//! \file EditResistanceCommand.h
//! One undoable edit of the soil of a fit by inspection: the whole SoilParameters before and after.

#include "soil/SoilModel.h"
#include "widgets/SnapshotCommand.h"

namespace dm {

//! A SnapshotCommand of the session's SoilParameters (a few vectors of n doubles); a nudged cell passes a
//! merge key, so repeated nudges are one undo step.
class EditResistanceCommand : public SnapshotCommand<EditResistanceCommand, SoilParameters> {
 public:
  //! The id() of mergeable commands (QUndoStack only merges commands with equal ids != -1).
  static constexpr int kMergeableId = 0x444D;

  //! An edit of \p session's soil from \p before to \p after. Does not apply it: QUndoStack::push
  //! calls redo().
  EditResistanceCommand(InspectionSession* session, SoilParameters before, SoilParameters after, const QString& text,
                        int mergeKey = -1, QUndoCommand* parent = nullptr)
      : SnapshotCommand(session, std::move(before), std::move(after), text, mergeKey, parent) {}

  //! Sets \p soil on \p session (InspectionSession::restore).
  static void apply(InspectionSession* session, const SoilParameters& soil);
  //! True when \p a and \p b have the same sizes and equal values coefficient by coefficient.
  [[nodiscard]] static bool identical(const SoilParameters& a, const SoilParameters& b);
};

}  // namespace dm
