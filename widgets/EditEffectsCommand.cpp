#include "widgets/EditEffectsCommand.h"

#include <utility>

#include "widgets/InspectionSession.h"

namespace dm {

EditEffectsCommand::EditEffectsCommand(InspectionSession* session, ModelEffects before, ModelEffects after,
                                       const QString& text, int mergeKey, QUndoCommand* parent)
    : QUndoCommand(text, parent),
      m_session(session),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_mergeKey(mergeKey < 0 ? -1 : mergeKey) {}

void EditEffectsCommand::undo() { m_session->restoreEffects(m_before); }

void EditEffectsCommand::redo() { m_session->restoreEffects(m_after); }

int EditEffectsCommand::id() const { return m_mergeKey < 0 ? -1 : kMergeableId; }

bool EditEffectsCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const EditEffectsCommand*>(other);
  if (next == nullptr || m_mergeKey < 0 || next->m_mergeKey != m_mergeKey || next->m_session != m_session) return false;
  m_after = next->m_after;
  setObsolete(identical(m_before, m_after));
  return true;
}

bool EditEffectsCommand::identical(const ModelEffects& a, const ModelEffects& b) {
  const auto& x = a.effects();
  const auto& y = b.effects();
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].kind != y[i].kind || x[i].values != y[i].values) return false;
  return true;
}

}  // namespace dm
