#include "AppendBlowsCommand.h"

#include <utility>

#include "ProjectDocument.h"

namespace dm {

AppendBlowsCommand::AppendBlowsCommand(ProjectDocument* document, std::vector<ProjectBlow> blows, int shownBefore)
    : QUndoCommand(QStringLiteral("Import %1 blow(s)").arg(blows.size())),
      m_document(document),
      m_blows(std::move(blows)),
      m_shownBefore(shownBefore) {}

void AppendBlowsCommand::redo() {
  const int first = static_cast<int>(m_document->project().blows.size());
  m_document->insertBlows(m_blows);
  (void)m_document->setCurrentBlow(first, nullptr);  // conditioned before the import was pushed
}

void AppendBlowsCommand::undo() {
  m_document->removeLastBlows(static_cast<int>(m_blows.size()));
  (void)m_document->setCurrentBlow(m_shownBefore, nullptr);
}

}  // namespace dm
