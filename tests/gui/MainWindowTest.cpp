// The main window driven in-process, offscreen: a bundled project lists its blows and the navigator
// steps through them; "Match all" on a 3-blow project adds one solution per blow with progress and a
// warm start on the blow that shares the previous blow's pile; solutions edited in the panel survive
// save -> close -> reopen byte for byte; switching units changes axis titles and table values by the
// exact factors; recent files; the window title; a failed autosave leaves the saved project intact.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "AnalysisController.h"
#include "BlowController.h"
#include "GuiFixture.h"
#include "MainWindow.h"
#include "ProjectController.h"
#include "SolutionsController.h"
#include "TestHelpers.h"
#include "project/ProjectFile.h"
#include "widgets/BlowListModel.h"
#include "widgets/BlowNavigator.h"
#include "widgets/CapacityByBlowView.h"
#include "widgets/MatchRunner.h"
#include "widgets/RecentFiles.h"
#include "widgets/ResultsView.h"
#include "widgets/SolutionListModel.h"
#include "widgets/SolutionsPanel.h"
#include "widgets/StaticView.h"

namespace {

namespace fs = std::filesystem;

using dm::test::slurp;
using dm::test::waitFor;

//! The shared sandbox of tests/gui/GuiFixture.h (settings, app data and files in a temporary folder) with
//! the 3-blow version 2 project.
class MainWindowTest : public dm::test::GuiFixture {
 protected:
  //! Paths resolve against the project's folder in the source tree.
  bool openRestrike() {
    QString error;
    const bool ok = m_window->openFile(source("tests/data/projects/v2_restrike3.dmproj"), &error);
    EXPECT_TRUE(ok) << error.toStdString();
    return ok;
  }
};

TEST_F(MainWindowTest, BundledProjectListsItsBlowsAndNavigates) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/twins/twins.dmproj"), &error)) << error.toStdString();
  EXPECT_EQ(m_window->windowTitle(), QStringLiteral("DeltaMatch \u2014 twins"));
  const dm::Project& p = m_window->projects()->project();
  ASSERT_EQ(p.blows.size(), 21U);
  dm::BlowNavigator* nav = m_window->blows()->navigator();
  ASSERT_EQ(nav->model()->rowCount(), 21);
  EXPECT_EQ(nav->model()->data(nav->model()->index(1, dm::BlowListModel::Id)).toString(), QStringLiteral("set 5"));
  EXPECT_EQ(nav->current(), 0);
  EXPECT_EQ(m_window->record().blow, "set 3");
  EXPECT_TRUE(m_window->blows()->nextBlow());
  EXPECT_EQ(m_window->projects()->currentBlow(), 1);
  EXPECT_EQ(nav->current(), 1);
  EXPECT_EQ(m_window->record().blow, "set 5");
  EXPECT_TRUE(nav->next());  // the navigator's own key path
  EXPECT_EQ(m_window->record().blow, "set 6");
  EXPECT_TRUE(m_window->blows()->previousBlow());
  EXPECT_TRUE(m_window->blows()->previousBlow());
  EXPECT_EQ(m_window->record().blow, "set 3");
  EXPECT_FALSE(m_window->blows()->previousBlow());
  EXPECT_EQ(m_window->projects()->currentBlow(), 0);
  EXPECT_FALSE(m_window->projects()->modified()) << "navigating is no edit";
}

TEST_F(MainWindowTest, RecordOnTheCommandLineOpensWithItsNameAsTitle) {
  QString error;
  ASSERT_TRUE(m_window->openFile(source("data/toledo_slow_rise.csv"), &error)) << error.toStdString();
  EXPECT_EQ(m_window->windowTitle(),
            QStringLiteral("DeltaMatch \u2014 ") + QString::fromStdString(m_window->record().name));
  EXPECT_EQ(m_window->projects()->project().blows.size(), 1U);
  EXPECT_EQ(m_window->blows()->navigator()->model()->rowCount(), 1);
  const QStringList recent = m_window->recentFiles()->files();
  ASSERT_FALSE(recent.isEmpty());
  EXPECT_EQ(recent.front(), QFileInfo(source("data/toledo_slow_rise.csv")).absoluteFilePath());
}

TEST_F(MainWindowTest, MatchAllGivesOneSolutionPerBlowWithWarmStarts) {
  ASSERT_TRUE(openRestrike());
  dm::MatchRequest quick;
  quick.optimizer.maxIterations = 8;  // a test needs the flow, not the best fit
  quick.optimizer.restarts = 0;
  quick.optimizer.computeRanges = false;
  m_window->blows()->setRequestTemplate(quick);
  int progress = 0;
  double lastFraction = -1.0;
  bool monotone = true;
  QObject::connect(m_window->blows(), &dm::BlowController::batchProgress, [&](int, int total, double f) {
    EXPECT_EQ(total, 3);
    ++progress;
    monotone = monotone && f >= lastFraction - 1e-12;
    lastFraction = f;
  });
  bool finished = false;
  int matched = -1;
  QObject::connect(m_window->blows(), &dm::BlowController::batchFinished, [&](int n, bool cancelled) {
    finished = true;
    matched = n;
    EXPECT_FALSE(cancelled);
  });
  ASSERT_TRUE(m_window->blows()->matchAll());
  EXPECT_FALSE(m_window->blows()->matchAll()) << "one batch at a time";
  ASSERT_TRUE(waitFor([&] { return finished; }, 300000));
  EXPECT_EQ(matched, 3);
  EXPECT_GE(progress, 3);
  EXPECT_TRUE(monotone);
  const auto& requests = m_window->blows()->batchRequests();
  ASSERT_EQ(requests.size(), 3U);
  EXPECT_FALSE(requests[0].start) << "the first blow starts cold";
  ASSERT_TRUE(requests[1].start) << "blow 2 shares blow 1's pile: warm start";
  const dm::Project& p = m_window->projects()->project();
  EXPECT_EQ(requests[1].start->ultimate_N, p.blows[0].solutions.back().soil.ultimate_N);
  EXPECT_FALSE(requests[2].start) << "blow 3 is another pile";
  // Blow 1 had two migrated solutions; each blow got one "automatic" solution.
  ASSERT_EQ(p.blows[0].solutions.size(), 3U);
  EXPECT_EQ(p.blows[0].solutions.back().name, "automatic");
  for (std::size_t k = 1; k < 3; ++k) {
    ASSERT_EQ(p.blows[k].solutions.size(), 1U);
    EXPECT_EQ(p.blows[k].solutions[0].name, "automatic");
    EXPECT_TRUE(p.blows[k].solutions[0].preferred);
    EXPECT_GT(p.blows[k].solutions[0].capacity(), 0.0);
  }
  // The navigator shows each blow's preferred capacity; the chart has the three points.
  const dm::BlowListModel* model = m_window->blows()->navigator()->model();
  EXPECT_TRUE(model->data(model->index(2, dm::BlowListModel::Capacity), Qt::UserRole).isValid());
  ASSERT_NE(m_window->blows()->chart()->curve(dm::CapacityByBlowView::kCapacity), nullptr);
  EXPECT_EQ(m_window->blows()->chart()->curve(dm::CapacityByBlowView::kCapacity)->dataSize(), 3U);
  EXPECT_TRUE(m_window->projects()->modified());
}

TEST_F(MainWindowTest, EditedSolutionsSurviveSaveCloseReopen) {
  ASSERT_TRUE(openRestrike());
  dm::SolutionsPanel* panel = m_window->solutions()->panel();
  ASSERT_EQ(panel->model()->rowCount(), 2);
  // Migrated solutions were evaluated on the blow: capacity and MQ are shown.
  EXPECT_TRUE(panel->solutions()[0].hasResults);
  EXPECT_GT(panel->solutions()[0].quality.quality, 0.0);
  EXPECT_FALSE(m_window->projects()->modified()) << "evaluating migrated solutions is no edit";
  EXPECT_EQ(m_window->solutions()->results()->text(dm::ResultsView::SolutionName), QStringLiteral("by inspection"));

  const int copy = panel->model()->duplicate(0);
  ASSERT_EQ(copy, 1);
  EXPECT_EQ(panel->solutions()[1].name, "by inspection 1");
  EXPECT_FALSE(panel->model()->rename(1, QStringLiteral("by inspection 2"))) << "names are unique";
  EXPECT_TRUE(panel->model()->rename(1, QStringLiteral("inspection, toe -10 %")));
  EXPECT_TRUE(panel->model()->setPreferred(1));
  EXPECT_TRUE(panel->model()->remove(2));  // the old "by inspection 2"
  std::vector<dm::ProjectSolution> ticked;
  QObject::connect(panel, &dm::SolutionsPanel::compareRequested,
                   [&](const std::vector<dm::ProjectSolution>& s) { ticked = s; });
  panel->model()->setCompared(0, true);
  panel->model()->setCompared(1, true);
  ASSERT_EQ(ticked.size(), 2U);
  EXPECT_EQ(ticked[1].name, "inspection, toe -10 %");
  EXPECT_TRUE(m_window->projects()->modified());

  const dm::Project edited = m_window->projects()->project();
  ASSERT_EQ(edited.blows[0].solutions.size(), 2U);
  EXPECT_TRUE(edited.blows[0].solutions[1].preferred);
  EXPECT_FALSE(edited.blows[0].solutions[0].preferred);

  const QString saved = dir("restrike.dmproj");
  QString error;
  ASSERT_TRUE(m_window->projects()->saveProject(saved, &error)) << error.toStdString();
  EXPECT_FALSE(m_window->projects()->modified());
  const std::string bytes = slurp(saved.toStdString());
  m_window.reset();  // close

  m_window = std::make_unique<dm::MainWindow>();
  ASSERT_TRUE(m_window->openFile(saved, &error)) << error.toStdString();
  EXPECT_EQ(m_window->windowTitle(), QStringLiteral("DeltaMatch \u2014 restrike"));
  EXPECT_EQ(m_window->unitSystem(), dm::units::System::US);
  const QString again = dir("again.dmproj");
  ASSERT_TRUE(m_window->projects()->saveProject(again, &error)) << error.toStdString();
  EXPECT_TRUE(bytes == slurp(again.toStdString())) << "reopened project differs from the saved one";
  const dm::Project& q = m_window->projects()->project();
  ASSERT_EQ(q.blows[0].solutions.size(), 2U);
  EXPECT_EQ(q.blows[0].solutions[1].name, "inspection, toe -10 %");
  EXPECT_TRUE(q.blows[0].solutions[1].preferred);
  EXPECT_EQ(q.blows[0].solutions[1].soil.ultimate_N, edited.blows[0].solutions[1].soil.ultimate_N);
  EXPECT_EQ(q.blows[0].solutions[1].quality.quality, edited.blows[0].solutions[1].quality.quality);
  const QStringList recent = m_window->recentFiles()->files();
  ASSERT_GE(recent.size(), 2);
  EXPECT_EQ(recent[0], QFileInfo(again).absoluteFilePath());  // saved last
  EXPECT_EQ(recent[1], QFileInfo(saved).absoluteFilePath());
}

TEST_F(MainWindowTest, UnitsSwitchEverythingAtOnceWithExactFactors) {
  ASSERT_TRUE(openRestrike());  // a US project
  ASSERT_EQ(m_window->unitSystem(), dm::units::System::US);
  int changes = 0;
  dm::units::System last = dm::units::System::US;
  QObject::connect(m_window.get(), &dm::MainWindow::unitsChanged, [&](dm::units::System s) {
    ++changes;
    last = s;
  });
  m_window->setUnitSystem(dm::units::System::SI);
  EXPECT_EQ(changes, 1);
  EXPECT_EQ(last, dm::units::System::SI);
  m_window->setUnitSystem(dm::units::System::SI);
  EXPECT_EQ(changes, 1) << "no signal without a change";

  const dm::SolutionListModel* sol = m_window->solutions()->panel()->model();
  const dm::BlowListModel* blows = m_window->blows()->navigator()->model();
  auto value = [](const QAbstractItemModel* m, int row, int col) {
    return m->data(m->index(row, col), Qt::UserRole).toDouble();
  };
  const double kN = value(sol, 0, dm::SolutionListModel::Capacity);
  const double blowKN = value(blows, 0, dm::BlowListModel::Capacity);
  EXPECT_GT(kN, 0.0);
  EXPECT_EQ(sol->headerData(dm::SolutionListModel::Capacity, Qt::Horizontal, Qt::DisplayRole).toString(),
            QStringLiteral("R_o (kN)"));
  const QString staticTitleSI = m_window->analysis()->staticView()->axisTitle(QwtPlot::xBottom).text();
  const QString chartTitleSI = m_window->blows()->chart()->axisTitle(QwtPlot::yLeft).text();
  EXPECT_TRUE(staticTitleSI.contains(QStringLiteral("kN"))) << staticTitleSI.toStdString();
  EXPECT_TRUE(chartTitleSI.contains(QStringLiteral("kN"))) << chartTitleSI.toStdString();
  EXPECT_TRUE(m_window->solutions()->results()->text(dm::ResultsView::Capacity).endsWith(QStringLiteral(" kN")));

  m_window->setUnitSystem(dm::units::System::US);
  EXPECT_EQ(changes, 2);
  const double kip = value(sol, 0, dm::SolutionListModel::Capacity);
  EXPECT_NEAR(kN * 1000.0 / 4448.2216152605, kip, 1e-12 * kip) << "kN -> kip by the exact factor";
  EXPECT_NEAR(blowKN * 1000.0 / 4448.2216152605, value(blows, 0, dm::BlowListModel::Capacity), 1e-12 * kip);
  EXPECT_EQ(sol->headerData(dm::SolutionListModel::Capacity, Qt::Horizontal, Qt::DisplayRole).toString(),
            QStringLiteral("R_o (kip)"));
  EXPECT_EQ(blows->headerData(dm::BlowListModel::MaxDamping, Qt::Horizontal, Qt::DisplayRole).toString(),
            QStringLiteral("max D (kip)"));
  EXPECT_TRUE(m_window->analysis()->staticView()->axisTitle(QwtPlot::xBottom).text().contains(QStringLiteral("kip")));
  EXPECT_TRUE(m_window->blows()->chart()->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("kip")));
  EXPECT_TRUE(m_window->solutions()->results()->text(dm::ResultsView::Capacity).endsWith(QStringLiteral(" kip")));
  // Stored in the project.
  m_window->setUnitSystem(dm::units::System::SI);
  EXPECT_TRUE(m_window->projects()->modified());
  QString error;
  const QString path = dir("si.dmproj");
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  EXPECT_EQ(dm::ProjectFile::read(path.toStdString()).units, dm::units::System::SI);
}

TEST_F(MainWindowTest, FailedAutosaveLeavesTheSavedProjectIntact) {
  ASSERT_TRUE(openRestrike());
  QString error;
  const QString path = dir("good.dmproj");
  ASSERT_TRUE(m_window->projects()->saveProject(path, &error)) << error.toStdString();
  const std::string good = slurp(path.toStdString());
  m_window->solutions()->panel()->model()->duplicate(0);  // unsaved work
  // The recovery file cannot be written (a folder is in its place): autosave reports it and neither the
  // project file nor that folder changes.
  ASSERT_TRUE(QDir().mkpath(m_window->projects()->recoveryPath()));
  EXPECT_FALSE(m_window->projects()->autosave(&error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_TRUE(good == slurp(path.toStdString()));
  EXPECT_NO_THROW((void)dm::ProjectFile::read(path.toStdString()));
  ASSERT_TRUE(QDir(m_window->projects()->recoveryPath()).removeRecursively());
  // A good autosave goes to the recovery file, still not to the project.
  EXPECT_TRUE(m_window->projects()->autosave(&error)) << error.toStdString();
  EXPECT_TRUE(good == slurp(path.toStdString()));
  EXPECT_EQ(dm::ProjectFile::read(m_window->projects()->recoveryPath().toStdString()).blows[0].solutions.size(), 3U);
}

}  // namespace
