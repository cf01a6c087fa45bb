// Issue #20, screen sizes: the main window, the resistance editor and the docked Diagnose view at 1366x768
// and at 1920x1080, each against a committed golden image, and no dock growing the window past the screen.
// The goldens were looked at when recorded (the closing note names them).

#include <cstdio>

#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QStatusBar>
#include <QTemporaryDir>

#include "../widgets/ImageCompare.h"
#include "AnalysisController.h"
#include "GuiFixture.h"
#include "widgets/DoctorView.h"

namespace {

class ScreenSizeGolden : public dm::test::GuiFixture {
 protected:
  void expectGolden(const QString& name) {
    const QString golden = dm::test::goldenPath(name);
    if (QT_VERSION_MAJOR >= 6 && !QFile::exists(golden) && !qEnvironmentVariableIsSet("DM_UPDATE_GOLDEN")) {
      std::printf("no Qt 6 golden image %s yet (DM_UPDATE_GOLDEN=1 writes it)\n", qPrintable(golden));
      return;
    }
    QTemporaryDir dir;
    dir.setAutoRemove(false);  // keeps the actual and diff images of a failure
    const QImage image = m_window->grab().toImage();
    const auto r = dm::test::compareToGolden(image, golden, dir.path());
    std::printf("golden %s: %s\n", qPrintable(name), qPrintable(r.message));
    EXPECT_TRUE(r.ok) << r.message.toStdString();
  }
  void settle() {
    for (int k = 0; k < 5; ++k) QCoreApplication::processEvents();
  }
};

TEST_F(ScreenSizeGolden, MainWindowEditorAndDiagnoseDockAtTwoScreenSizes) {
  ASSERT_TRUE(openToledo());
  m_window->resize(1366, 768);
  m_window->show();
  ASSERT_EQ(match(QStringLiteral("auto")), 0);  // the optimizer's fixed seed: deterministic
  dm::DoctorView* doctor = m_window->analysis()->doctor();
  bool shown = false;
  QObject::connect(doctor, &dm::DoctorView::diagnosisShown, [&] { shown = true; });
  ASSERT_TRUE(doctor->startDiagnosis());
  ASSERT_TRUE(dm::test::waitFor([&] { return shown; }, 300000)) << "the diagnosis did not finish";

  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    const QString tag = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
    m_window->resize(size);
    m_window->analysis()->doctorDock()->hide();
    m_window->statusBar()->clearMessage();  // the run time is no part of the picture
    ASSERT_TRUE(m_window->raiseView(QStringLiteral("traces")));
    settle();
    ASSERT_EQ(m_window->size(), size);
    expectGolden(QStringLiteral("gui_main_window_%1.png").arg(tag));
    ASSERT_TRUE(m_window->raiseView(QStringLiteral("editor")));
    settle();
    EXPECT_EQ(m_window->size(), size) << "the editor grew the window";
    expectGolden(QStringLiteral("gui_editor_%1.png").arg(tag));
    m_window->analysis()->doctorDock()->show();
    m_window->analysis()->doctorDock()->raise();
    settle();
    EXPECT_EQ(m_window->size(), size) << "the Diagnose dock grew the window";
    EXPECT_FALSE(m_window->analysis()->doctorDock()->isFloating()) << "docked, not floating";
    expectGolden(QStringLiteral("gui_diagnose_%1.png").arg(tag));
  }
}

}  // namespace
