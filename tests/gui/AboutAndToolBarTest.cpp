// Help -> About DeltaMatch and the main toolbar, offscreen: the About dialog names the version of
// project() (DeltaMatchVersion.h), Rausche's thesis, the Qt version at run time and at compile time and
// the Qwt version, and Help -> About DeltaMatch opens it; the toolbar holds the seven main actions in
// order, each with an icon that renders (theme icon or the qrc fallback), and the window has its icon.
// DM_ABOUT_SCREENSHOT=path writes the About dialog as shown.

#include <cstdlib>

#include <gtest/gtest.h>
#include <qwt_global.h>
#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QPixmap>
#include <QTimer>
#include <QToolBar>
#include <QtGlobal>

#include "AboutDialog.h"
#include "DeltaMatchVersion.h"
#include "GuiFixture.h"
#include "MainToolBar.h"
#include "MainWindow.h"

namespace {

using dm::test::GuiFixture;
using dm::test::waitFor;

using AboutDialogTest = GuiFixture;
using MainToolBarTest = GuiFixture;

TEST_F(AboutDialogTest, NamesTheVersionTheThesisAndTheQtAndQwtVersions) {
  dm::AboutDialog dialog(m_window.get());
  dialog.show();
  QCoreApplication::processEvents();
  const QString text = dialog.text();
  EXPECT_TRUE(text.contains(QStringLiteral("DeltaMatch " DM_VERSION_STRING))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("Rausche, F. (1970)"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("Soil Response from Dynamic Analysis and Measurements on Piles")));
  EXPECT_TRUE(text.contains(QStringLiteral("Case Western Reserve University")));
  EXPECT_TRUE(text.contains(QStringLiteral("MIT")));
  EXPECT_TRUE(text.contains(QStringLiteral("Qt %1 (run time").arg(QString::fromLatin1(qVersion()))))
      << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("built with Qt " QT_VERSION_STR))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("Qwt " QWT_VERSION_STR))) << text.toStdString();

  if (const char* path = std::getenv("DM_ABOUT_SCREENSHOT"); path && *path) {
    QCoreApplication::processEvents();
    EXPECT_TRUE(dialog.grab().save(QString::fromLocal8Bit(path), "PNG")) << path;
  }
}

TEST_F(AboutDialogTest, HelpMenuOpensItAndAboutQt) {
  auto* about = m_window->findChild<QAction*>(QStringLiteral("actionAbout"));
  auto* aboutQt = m_window->findChild<QAction*>(QStringLiteral("actionAboutQt"));
  ASSERT_NE(about, nullptr);
  ASSERT_NE(aboutQt, nullptr);
  bool help = false;
  for (QAction* menu : m_window->menuBar()->actions())
    if (menu->text() == QStringLiteral("&Help")) help = menu->menu()->actions().contains(about);
  EXPECT_TRUE(help) << "About DeltaMatch is not in the Help menu";

  // The dialog is modal: close it from the event loop once it is up.
  QString shownText;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (auto* dialog = qobject_cast<dm::AboutDialog*>(QApplication::activeModalWidget())) {
      shownText = dialog->text();
      dialog->reject();
    }
  });
  poll.start(20);
  about->trigger();
  poll.stop();
  EXPECT_TRUE(shownText.contains(QStringLiteral(DM_VERSION_STRING)));
}

TEST_F(MainToolBarTest, HoldsTheSevenMainActionsEachWithAnIcon) {
  auto* bar = m_window->findChild<QToolBar*>(QStringLiteral("mainToolBar"));
  ASSERT_NE(bar, nullptr);
  QList<QAction*> actions;
  for (QAction* a : bar->actions())
    if (!a->isSeparator()) actions.append(a);
  const auto& entries = dm::mainToolBarEntries();
  ASSERT_EQ(actions.size(), static_cast<int>(entries.size()));
  const QStringList expected{QStringLiteral("actionOpen"),        QStringLiteral("actionImport"),
                             QStringLiteral("actionSave"),        QStringLiteral("actionMatchAuto"),
                             QStringLiteral("actionMatchThesis"), QStringLiteral("actionDiagnose"),
                             QStringLiteral("actionExportReport")};
  for (int i = 0; i < actions.size(); ++i) {
    QAction* a = actions[i];
    EXPECT_EQ(a->objectName(), expected[i]);
    EXPECT_FALSE(a->icon().isNull()) << a->objectName().toStdString();
    const QPixmap pixmap = a->icon().pixmap(24, 24);
    EXPECT_FALSE(pixmap.isNull()) << a->objectName().toStdString() << ": the icon does not render";
    EXPECT_FALSE(a->text().isEmpty());
  }
  // Every fallback in the qrc renders (also where the desktop theme would provide the icon).
  for (const dm::ToolBarEntry& e : entries)
    EXPECT_FALSE(QIcon(QString::fromLatin1(e.fallback)).pixmap(24, 24).isNull()) << e.fallback;
  EXPECT_FALSE(m_window->windowIcon().isNull());
  EXPECT_FALSE(dm::applicationIcon().pixmap(64, 64).isNull());
}

}  // namespace
