#include "SettingsEditCommand.h"

#include <utility>

#include "ProjectDocument.h"

namespace dm {

SettingsEditCommand::SettingsEditCommand(ProjectDocument* document, ProjectSettings before, ProjectSettings after,
                                         const QString& text)
    : QUndoCommand(text), m_document(document), m_before(std::move(before)), m_after(std::move(after)) {}

void SettingsEditCommand::undo() { m_document->applySettings(m_before); }
void SettingsEditCommand::redo() { m_document->applySettings(m_after); }

}  // namespace dm
