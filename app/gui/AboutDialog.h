#pragma once
//! \file AboutDialog.h
//! Help \u2192 About DeltaMatch: the version (from project() in CMake), the licence, the thesis the
//! method follows, and the Qt (run time and compile time) and Qwt versions; Help \u2192 About Qt.

#include <QDialog>
#include <QString>

class QMainWindow;

namespace dm {

class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(QWidget* parent = nullptr);

  //! The text of the dialog (rich text, as shown).
  [[nodiscard]] QString text() const { return m_text; }

  //! Adds the Help menu (About DeltaMatch, About Qt) to \p window's menu bar.
  static void addHelpMenu(QMainWindow* window);

 private:
  QString m_text;
};

}  // namespace dm
