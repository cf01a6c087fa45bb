#pragma once
//! \file EditEffectsCommand.h
//! One undoable change of the model effects of a fit by inspection: the whole ModelEffects before and after.

#include <QString>
#include <QUndoCommand>

#include "diagnose/ModelEffects.h"

namespace dm {

class InspectionSession;

//! Stores the complete old and new ModelEffects (kinds and SI values), so undo restores the previous
//! effects bit for bit and the re-run reproduces the previous computed force exactly. Commands with the
//! same merge key >= 0 (one parameter stepped with the spin box arrows) merge when pushed one after the other.
class EditEffectsCommand : public QUndoCommand {
 public:
  //! The id() of mergeable commands; differs from EditResistanceCommand's, so soil and effect edits never merge.
  static constexpr int kMergeableId = 0x4445;

  //! A change of \p session's effects from \p before to \p after. Does not apply it: QUndoStack::push
  //! calls redo().
  EditEffectsCommand(InspectionSession* session, ModelEffects before, ModelEffects after, const QString& text,
                     int mergeKey = -1, QUndoCommand* parent = nullptr);

  void undo() override;  //!< restores the old effects
  void redo() override;  //!< applies the new effects
  //! kMergeableId for commands with a merge key, -1 (never merge) otherwise.
  [[nodiscard]] int id() const override;
  //! Takes over \p other's new effects when it has the same merge key; a change back to the old effects
  //! becomes obsolete (removed from the stack).
  bool mergeWith(const QUndoCommand* other) override;

  //! True when \p a and \p b hold the same effects in the same order with equal values.
  [[nodiscard]] static bool identical(const ModelEffects& a, const ModelEffects& b);

  [[nodiscard]] int mergeKey() const { return m_mergeKey; }              //!< -1 when not mergeable
  [[nodiscard]] const ModelEffects& before() const { return m_before; }  //!< effects before the change
  [[nodiscard]] const ModelEffects& after() const { return m_after; }    //!< effects after the change

 private:
  InspectionSession* m_session;
  ModelEffects m_before;
  ModelEffects m_after;
  int m_mergeKey;
};

}  // namespace dm
