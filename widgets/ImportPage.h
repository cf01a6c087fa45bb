#pragma once
//! \file ImportPage.h
//! Base of the import wizard's pages: a status line at the bottom for messages and errors.

#include <QString>
#include <QWizardPage>

class QLabel;
class QVBoxLayout;

namespace dm {

//! A QWizardPage with a status line (messages of Save/Load mapping and import errors); no dialogs.
class ImportPage : public QWizardPage {
  Q_OBJECT

 public:
  explicit ImportPage(QWidget* parent = nullptr);
  //! Shows \p text in the status line, in red when \p isError.
  void setStatus(const QString& text, bool isError);
  //! The status line text.
  [[nodiscard]] QString status() const;

 protected:
  //! Adds the status line below the page content; call once at the end of the page's constructor.
  void addStatusLine(QVBoxLayout* layout);

 private:
  QLabel* m_status = nullptr;
};

}  // namespace dm
