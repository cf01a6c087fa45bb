#pragma once
//! \file NotesPanel.h
//! The Notes dock's panel (issue #20): the site form, the project's notes and the notes of the blow shown.

#include <QString>
#include <QWidget>

class QGroupBox;
class QPlainTextEdit;

namespace dm {

class SiteForm;

//! Typing emits projectNotesEdited() / blowNotesEdited() (and SiteForm::edited()); the setters do not, so
//! that the document can show its state (after undo, on another blow) without it coming back as an edit.
class NotesPanel : public QWidget {
  Q_OBJECT

 public:
  explicit NotesPanel(QWidget* parent = nullptr);

  [[nodiscard]] SiteForm* siteForm() const { return m_site; }
  [[nodiscard]] QPlainTextEdit* projectNotes() const { return m_project; }
  [[nodiscard]] QPlainTextEdit* blowNotes() const { return m_blow; }
  //! Shows the project's notes.
  void setProjectNotes(const QString& text);
  //! Shows the notes of the blow titled \p blowTitle; \p enabled false: no blow (the field is disabled).
  void setBlowNotes(const QString& text, const QString& blowTitle, bool enabled = true);

 protected:
  //! Leaves Undo and Redo (Ctrl+Z, Ctrl+Shift+Z) to the window's Edit menu while a field has the focus.
  bool eventFilter(QObject* watched, QEvent* event) override;

 Q_SIGNALS:
  void projectNotesEdited(const QString& text);
  void blowNotesEdited(const QString& text);

 private:
  SiteForm* m_site = nullptr;
  QPlainTextEdit* m_project = nullptr;
  QPlainTextEdit* m_blow = nullptr;
  QGroupBox* m_blowBox = nullptr;
  bool m_setting = false;  //!< a setter is changing a text
};

}  // namespace dm
