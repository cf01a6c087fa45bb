#pragma once
//! \file SnapshotCommand.h
//! The shape of the inspection session's undo commands: the whole state before and after an edit.

#include <QString>
#include <QUndoCommand>

#include <utility>

namespace dm {

class InspectionSession;

//! An undoable edit of one part of an InspectionSession kept as the complete old and new \p State, so undo
//! restores it bit for bit and the re-run reproduces the previous computed force exactly. Commands with the
//! same merge key >= 0 (a value stepped several times) merge when pushed one after the other; an edit
//! merged back to the old state becomes obsolete. \p Derived (CRTP) provides kMergeableId, static
//! apply(InspectionSession*, const State&) and static identical(const State&, const State&).
template <class Derived, class State>
class SnapshotCommand : public QUndoCommand {
 public:
  void undo() override { Derived::apply(m_session, m_before); }  //!< restores the old state
  void redo() override { Derived::apply(m_session, m_after); }   //!< applies the new state
  //! Derived::kMergeableId for commands with a merge key, -1 (never merge) otherwise.
  [[nodiscard]] int id() const override { return m_mergeKey < 0 ? -1 : Derived::kMergeableId; }
  //! Takes over \p other's new state when it has the same merge key and session.
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = dynamic_cast<const Derived*>(other);
    if (next == nullptr) return false;
    const SnapshotCommand& n = *next;
    if (m_mergeKey < 0 || n.m_mergeKey != m_mergeKey || n.m_session != m_session) return false;
    m_after = n.m_after;
    setObsolete(Derived::identical(m_before, m_after));
    return true;
  }

  [[nodiscard]] int mergeKey() const { return m_mergeKey; }       //!< -1 when not mergeable
  [[nodiscard]] const State& before() const { return m_before; }  //!< state before the edit
  [[nodiscard]] const State& after() const { return m_after; }    //!< state after the edit

 protected:
  //! A change of \p session from \p before to \p after. Does not apply it: QUndoStack::push calls redo().
  SnapshotCommand(InspectionSession* session, State before, State after, const QString& text, int mergeKey,
                  QUndoCommand* parent)
      : QUndoCommand(text, parent),
        m_session(session),
        m_before(std::move(before)),
        m_after(std::move(after)),
        m_mergeKey(mergeKey < 0 ? -1 : mergeKey) {}

 private:
  InspectionSession* m_session;
  State m_before;
  State m_after;
  int m_mergeKey;
};

}  // namespace dm
