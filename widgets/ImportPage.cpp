#include "widgets/ImportPage.h"

#include <QLabel>
#include <QVBoxLayout>

namespace dm {

ImportPage::ImportPage(QWidget* parent) : QWizardPage(parent), m_status(new QLabel(this)) {
  m_status->setObjectName(QStringLiteral("status"));
  m_status->setWordWrap(true);
  m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
}

void ImportPage::addStatusLine(QVBoxLayout* layout) { layout->addWidget(m_status); }

void ImportPage::setStatus(const QString& text, bool isError) {
  m_status->setStyleSheet(isError ? QStringLiteral("color: #b00020;") : QString());
  m_status->setText(text);
}

QString ImportPage::status() const { return m_status->text(); }

}  // namespace dm
