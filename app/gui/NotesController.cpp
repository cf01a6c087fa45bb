#include "NotesController.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>

#include "ProjectDocument.h"
#include "widgets/NotesPanel.h"
#include "widgets/SiteForm.h"

namespace dm {

NotesController::NotesController(ProjectDocument* document, QMainWindow* window, QMenu* viewMenu)
    : QObject(window), m_document(document) {
  m_panel = new NotesPanel;
  m_dock = new QDockWidget(QStringLiteral("Notes"), window);
  m_dock->setObjectName(QStringLiteral("notesDock"));
  m_dock->setWidget(m_panel);
  window->addDockWidget(Qt::RightDockWidgetArea, m_dock);
  m_dock->hide();  // shown on demand (View \u2192 Notes), so the window looks as before until then
  viewMenu->addAction(m_dock->toggleViewAction());

  connect(m_panel, &NotesPanel::projectNotesEdited, this,
          [this](const QString& text) { m_document->setNotes(-1, text.toStdString()); });
  connect(m_panel, &NotesPanel::blowNotesEdited, this, [this](const QString& text) {
    if (m_document->hasBlow()) m_document->setNotes(m_document->currentBlow(), text.toStdString());
  });
  connect(m_panel->siteForm(), &SiteForm::edited, this, [this](const SiteInfo& site) { m_document->setSite(site); });

  connect(m_document, &ProjectDocument::projectReset, this, &NotesController::refresh);
  connect(m_document, &ProjectDocument::currentBlowChanged, this, &NotesController::refresh);
  connect(m_document, &ProjectDocument::blowsChanged, this, &NotesController::refresh);
  connect(m_document, &ProjectDocument::notesChanged, this, &NotesController::refresh);
  connect(m_document, &ProjectDocument::siteChanged, this, &NotesController::refresh);
  refresh();
}

void NotesController::refresh() {
  const Project& p = m_document->project();
  m_panel->siteForm()->setSite(p.site);
  m_panel->setProjectNotes(QString::fromStdString(p.notes));
  if (m_document->hasBlow()) {
    const int index = m_document->currentBlow();
    const std::string& label = m_document->current().record.blow;
    m_panel->setBlowNotes(
        QString::fromStdString(m_document->notes(index)),
        QStringLiteral("blow %1").arg(label.empty() ? QString::number(index + 1) : QString::fromStdString(label)));
  } else {
    m_panel->setBlowNotes(QString(), QString(), false);
  }
}

}  // namespace dm
