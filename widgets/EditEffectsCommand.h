#pragma once
//! \file EditEffectsCommand.h
//! One undoable change of the model effects of a fit by inspection: the whole ModelEffects before and after.

#include "diagnose/ModelEffects.h"
#include "widgets/SnapshotCommand.h"

namespace dm {

//! A SnapshotCommand of the session's ModelEffects (kinds and SI values); one parameter stepped with the
//! spin box arrows passes a merge key, so the steps are one undo step.
class EditEffectsCommand : public SnapshotCommand<EditEffectsCommand, ModelEffects> {
 public:
  //! The id() of mergeable commands; differs from EditResistanceCommand's, so soil and effect edits never merge.
  static constexpr int kMergeableId = 0x4445;

  //! A change of \p session's effects from \p before to \p after. Does not apply it: QUndoStack::push
  //! calls redo().
  EditEffectsCommand(InspectionSession* session, ModelEffects before, ModelEffects after, const QString& text,
                     int mergeKey = -1, QUndoCommand* parent = nullptr)
      : SnapshotCommand(session, std::move(before), std::move(after), text, mergeKey, parent) {}

  //! Sets \p effects on \p session (InspectionSession::restoreEffects).
  static void apply(InspectionSession* session, const ModelEffects& effects);
  //! True when \p a and \p b hold the same effects in the same order with equal values.
  [[nodiscard]] static bool identical(const ModelEffects& a, const ModelEffects& b);
};

}  // namespace dm
