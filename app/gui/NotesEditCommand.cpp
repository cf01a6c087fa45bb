#include "NotesEditCommand.h"

#include <utility>

#include "ProjectDocument.h"

namespace dm {

NotesEditCommand::NotesEditCommand(ProjectDocument* document, int index, std::string before, std::string after)
    : QUndoCommand(index < 0 ? QStringLiteral("Edit project notes") : QStringLiteral("Edit blow notes")),
      m_document(document),
      m_index(index),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_last(std::chrono::steady_clock::now()) {}

void NotesEditCommand::undo() { m_document->applyNotes(m_index, m_before); }
void NotesEditCommand::redo() { m_document->applyNotes(m_index, m_after); }

bool NotesEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const NotesEditCommand*>(other);
  if (!next || next->m_index != m_index || next->m_last - m_last > kBurst) return false;
  m_after = next->m_after;
  m_last = next->m_last;
  setObsolete(m_after == m_before);
  return true;
}

}  // namespace dm
