#include "AboutDialog.h"

#include <qwt_global.h>
#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QVBoxLayout>
#include <QtGlobal>

#include "DeltaMatchVersion.h"
#include "MainToolBar.h"

namespace dm {

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("aboutDialog"));
  setWindowTitle(QStringLiteral("About DeltaMatch"));
  m_text = QStringLiteral(
               "<h2>DeltaMatch %1</h2>"
               "<p>A workstation for dynamic pile testing: from the force and acceleration measured at the pile head "
               "under a hammer blow it finds the soil resistance along the pile and the static capacity.</p>"
               "<p>The method follows Rausche, F. (1970), <i>\u201CSoil Response from Dynamic Analysis and "
               "Measurements on Piles\u201D</i>, PhD thesis, Case Western Reserve University, Cleveland, Ohio.</p>"
               "<p>Licence: MIT. Copyright \u00A9 DeltaMatch developers.</p>"
               "<p>Qt %2 (run time; built with Qt %3), Qwt %4.</p>")
               .arg(QStringLiteral(DM_VERSION_STRING), QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR),
                    QStringLiteral(QWT_VERSION_STR));

  auto* icon = new QLabel;
  icon->setPixmap(applicationIcon().pixmap(96, 96));
  icon->setAlignment(Qt::AlignTop);
  auto* label = new QLabel(m_text);
  label->setObjectName(QStringLiteral("aboutText"));
  label->setTextFormat(Qt::RichText);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setMinimumWidth(480);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* row = new QHBoxLayout;
  row->addWidget(icon);
  row->addWidget(label, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(buttons);
  // Fixed here, before the window exists: the layout would otherwise set it on the shown dialog, which
  // the off-screen platform cannot pass on ("does not support propagateSizeHints()").
  setMinimumSize(minimumSizeHint());
}

void AboutDialog::addHelpMenu(QMainWindow* window) {
  QMenu* help = window->menuBar()->addMenu(QStringLiteral("&Help"));
  QAction* about = help->addAction(QStringLiteral("&About DeltaMatch"));
  about->setObjectName(QStringLiteral("actionAbout"));
  about->setMenuRole(QAction::AboutRole);
  connect(about, &QAction::triggered, window, [window] {
    AboutDialog dialog(window);
    dialog.exec();
  });
  QAction* aboutQt = help->addAction(QStringLiteral("About &Qt"));
  aboutQt->setObjectName(QStringLiteral("actionAboutQt"));
  aboutQt->setMenuRole(QAction::AboutQtRole);
  connect(aboutQt, &QAction::triggered, qApp, &QApplication::aboutQt);
}

}  // namespace dm
