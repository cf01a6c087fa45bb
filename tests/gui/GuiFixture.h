#pragma once
// Shared set-up of the main-window tests: settings, app data (the untitled autosave) and files in a
// temporary folder, a 1600 x 1000 window, and helpers to open the bundled slow-rise record and to run a
// match to its end through the window's own controllers.

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <qwt_series_data.h>
#include <QAbstractButton>
#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include "AnalysisController.h"
#include "MainWindow.h"
#include "SolutionsController.h"
#include "TestHelpers.h"
#include "widgets/MatchRunner.h"
#include "widgets/PlotView.h"

namespace dm::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

//! The y values of curve \p id of \p plot (display units); empty when there is no such curve.
inline std::vector<double> curveY(const PlotView* plot, const QString& id) {
  std::vector<double> y;
  const QwtPlotCurve* c = plot->curve(id);
  if (!c) return y;
  for (size_t k = 0; k < c->dataSize(); ++k) y.push_back(c->sample(static_cast<int>(k)).y());
  return y;
}

inline bool waitFor(const std::function<bool()>& done, int timeoutMs) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  return done();
}

class GuiFixture : public ::testing::Test {
 protected:
  //! Answers the next message box with \p button once it is up; \p text gets its text ("" when none came).
  void answer(QMessageBox::StandardButton button, QString* text) {
    text->clear();
    auto* timer = new QTimer(m_window.get());
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, button, text] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      *text = box->text();
      timer->stop();
      timer->deleteLater();
      box->button(button)->click();
    });
    timer->start();
  }
  void SetUp() override {
    ASSERT_TRUE(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("DeltaMatchTests"));
    QCoreApplication::setApplicationName(QStringLiteral("dm_gui_tests"));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_tmp.filePath(QStringLiteral("settings")));
    QSettings().clear();
    newWindow();
  }
  void TearDown() override { m_window.reset(); }

  void newWindow() {
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1600, 1000);
  }
  QString dir(const char* name) const { return m_tmp.filePath(QString::fromLatin1(name)); }
  static QString source(const char* rel) { return QString::fromStdString(sourcePath(rel)); }

  //! Opens data/toledo_slow_rise.csv (the bundled slow-rise record, like thesis data set 12).
  bool openToledo() {
    QString error;
    const bool ok = m_window->openFile(source("data/toledo_slow_rise.csv"), &error);
    EXPECT_TRUE(ok) << error.toStdString();
    return ok;
  }
  //! Runs \p method ("auto" with the optimizer's fixed seed, or "thesis") and waits until its result was
  //! added as a solution; returns its row (-1 on failure or timeout).
  int match(const QString& method) {
    int row = -1;
    const auto c =
        QObject::connect(m_window->solutions(), &SolutionsController::matchAdded, [&](int, int r) { row = r; });
    bool failed = false;
    const auto f = QObject::connect(m_window->analysis()->runner(), &MatchRunner::failed, [&] { failed = true; });
    EXPECT_TRUE(m_window->analysis()->startMatch(method));
    EXPECT_TRUE(waitFor([&] { return row >= 0 || failed; }, 120000)) << "match did not finish";
    QObject::disconnect(c);
    QObject::disconnect(f);
    QCoreApplication::processEvents();
    return row;
  }

  QTemporaryDir m_tmp;
  std::unique_ptr<MainWindow> m_window;
};

}  // namespace dm::test
