#include "BlowEditCommand.h"

#include <utility>

#include "ProjectDocument.h"

namespace dm {

BlowEditCommand::BlowEditCommand(ProjectDocument* document, int index, BlowState before, BlowState after,
                                 unsigned changes, const QString& text, int mergeKey)
    : QUndoCommand(text),
      m_document(document),
      m_index(index),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_changes(changes),
      m_mergeKey(mergeKey < 0 ? -1 : mergeKey) {}

void BlowEditCommand::undo() { m_document->applyBlowState(m_index, m_before, m_changes); }
void BlowEditCommand::redo() { m_document->applyBlowState(m_index, m_after, m_changes); }

bool BlowEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const BlowEditCommand*>(other);
  if (!next || m_mergeKey < 0 || next->m_mergeKey != m_mergeKey || next->m_index != m_index) return false;
  m_after = next->m_after;
  m_changes |= next->m_changes;
  return true;
}

}  // namespace dm
