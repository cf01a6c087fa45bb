#include "widgets/NotesPanel.h"

#include <initializer_list>

#include <QGroupBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

#include "widgets/SiteForm.h"

namespace dm {

namespace {

//! Replaces the text only when it differs, so that the cursor stays where the user types.
void setText(QPlainTextEdit* edit, const QString& text) {
  if (edit->toPlainText() != text) edit->setPlainText(text);
}

}  // namespace

NotesPanel::NotesPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* siteBox = new QGroupBox(QStringLiteral("Site and test"));
  auto* siteLayout = new QVBoxLayout(siteBox);
  m_site = new SiteForm;
  siteLayout->addWidget(m_site);
  layout->addWidget(siteBox);

  auto* projectBox = new QGroupBox(QStringLiteral("Project notes"));
  auto* projectLayout = new QVBoxLayout(projectBox);
  m_project = new QPlainTextEdit;
  m_project->setObjectName(QStringLiteral("projectNotes"));
  // The document's undo stack holds these edits (Edit \u2192 Undo); a second history in the field would
  // disagree with it.
  m_project->setUndoRedoEnabled(false);
  projectLayout->addWidget(m_project);
  layout->addWidget(projectBox, 1);

  m_blowBox = new QGroupBox(QStringLiteral("Blow notes"));
  auto* blowLayout = new QVBoxLayout(m_blowBox);
  m_blow = new QPlainTextEdit;
  m_blow->setObjectName(QStringLiteral("blowNotes"));
  m_blow->setUndoRedoEnabled(false);
  blowLayout->addWidget(m_blow);
  layout->addWidget(m_blowBox, 1);

  connect(m_project, &QPlainTextEdit::textChanged, this, [this] {
    if (!m_setting) Q_EMIT projectNotesEdited(m_project->toPlainText());
  });
  connect(m_blow, &QPlainTextEdit::textChanged, this, [this] {
    if (!m_setting) Q_EMIT blowNotesEdited(m_blow->toPlainText());
  });
  setBlowNotes(QString(), QString(), false);
  for (QWidget* w : std::initializer_list<QWidget*>{m_project, m_blow}) w->installEventFilter(this);
  for (QLineEdit* w : m_site->findChildren<QLineEdit*>()) w->installEventFilter(this);
}

bool NotesPanel::eventFilter(QObject* watched, QEvent* event) {
  // A text field takes Ctrl+Z for its own history; these fields' history is the document's undo stack.
  if (event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo)) {
      event->ignore();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void NotesPanel::setProjectNotes(const QString& text) {
  m_setting = true;
  setText(m_project, text);
  m_setting = false;
}

void NotesPanel::setBlowNotes(const QString& text, const QString& blowTitle, bool enabled) {
  m_setting = true;
  setText(m_blow, text);
  m_setting = false;
  m_blow->setEnabled(enabled);
  m_blowBox->setTitle(blowTitle.isEmpty() ? QStringLiteral("Blow notes")
                                          : QStringLiteral("Notes of %1").arg(blowTitle));
}

}  // namespace dm
