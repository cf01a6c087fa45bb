#include "SiteEditCommand.h"

#include <array>
#include <utility>

#include "NotesEditCommand.h"
#include "ProjectDocument.h"

namespace dm {

namespace {

//! The one field in which \p a and \p b differ, -1 when none or several do.
int changedField(const SiteInfo& a, const SiteInfo& b) {
  const std::array<bool, 6> differs{a.site != b.site,         a.pile != b.pile,
                                    a.testDate != b.testDate, a.operatorName != b.operatorName,
                                    a.hammer != b.hammer,     a.instrument != b.instrument};
  int field = -1;
  for (int i = 0; i < static_cast<int>(differs.size()); ++i) {
    if (!differs[static_cast<std::size_t>(i)]) continue;
    if (field >= 0) return -1;
    field = i;
  }
  return field;
}

}  // namespace

SiteEditCommand::SiteEditCommand(ProjectDocument* document, SiteInfo before, SiteInfo after)
    : QUndoCommand(QStringLiteral("Edit site data")),
      m_document(document),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_field(changedField(m_before, m_after)),
      m_last(std::chrono::steady_clock::now()) {}

void SiteEditCommand::undo() { m_document->applySite(m_before); }
void SiteEditCommand::redo() { m_document->applySite(m_after); }

bool SiteEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const SiteEditCommand*>(other);
  if (!next || m_field < 0 || next->m_field != m_field || next->m_last - m_last > NotesEditCommand::kBurst)
    return false;
  m_after = next->m_after;
  m_last = next->m_last;
  setObsolete(m_after == m_before);
  return true;
}

}  // namespace dm
