#include "widgets/EditResistanceCommand.h"

#include <utility>

#include "widgets/InspectionSession.h"

namespace dm {

EditResistanceCommand::EditResistanceCommand(InspectionSession* session, SoilParameters before, SoilParameters after,
                                             const QString& text, int mergeKey, QUndoCommand* parent)
    : QUndoCommand(text, parent),
      m_session(session),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_mergeKey(mergeKey < 0 ? -1 : mergeKey) {}

void EditResistanceCommand::undo() { m_session->restore(m_before); }

void EditResistanceCommand::redo() { m_session->restore(m_after); }

int EditResistanceCommand::id() const { return m_mergeKey < 0 ? -1 : kMergeableId; }

bool EditResistanceCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const EditResistanceCommand*>(other);
  if (next == nullptr || m_mergeKey < 0 || next->m_mergeKey != m_mergeKey || next->m_session != m_session) return false;
  m_after = next->m_after;
  setObsolete(identical(m_before, m_after));
  return true;
}

bool EditResistanceCommand::identical(const SoilParameters& a, const SoilParameters& b) {
  return a.size() == b.size() && a.quake_m.size() == b.quake_m.size() &&
         a.damping_Nspm.size() == b.damping_Nspm.size() && a.ultimate_N == b.ultimate_N && a.quake_m == b.quake_m &&
         a.damping_Nspm == b.damping_Nspm;
}

}  // namespace dm
