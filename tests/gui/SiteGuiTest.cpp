// Issue #19, section 1 in the GUI: a site file opened in the window. The Site dock shows the piles and
// their events; choosing an event lists its blows in the blow navigator; moving to a blow loads that blow
// alone into the document; a match is stored in the site at once, and the markers with every edit.
// DM_SCREENSHOT_DIR=... saves the window at 1366x768 as site-gui.png to look at.

#include <qwt_text.h>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QStatusBar>
#include <QTabWidget>
#include <QTreeWidget>
#include <QUndoStack>

#include "BlowController.h"
#include "GuiFixture.h"
#include "ProjectDocument.h"
#include "SiteChartsController.h"
#include "SiteController.h"
#include "SiteSession.h"
#include "SiteTestData.h"
#include "record/RecordReader.h"
#include "site/SiteDatabase.h"
#include "widgets/BlowListModel.h"
#include "widgets/BlowNavigator.h"
#include "widgets/RecentFiles.h"
#include "widgets/SiteDepthView.h"
#include "widgets/SiteSetupView.h"
#include "widgets/SiteTree.h"

namespace {

//! A blow of a bundled record (these condition and match, unlike the tiny seeded ones).
dm::SiteBlow bundledBlow(std::int64_t eventId, int number, const char* file, double depth_m) {
  dm::SiteBlow b;
  b.eventId = eventId;
  b.number = number;
  b.depth_m = depth_m;
  b.dataQuality = dm::QualityStatus::Pass;
  b.blow.record = dm::RecordReader().readFile(dm::test::sourcePath(file));
  return b;
}

class SiteGui : public dm::test::GuiFixture {
 protected:
  //! Three piles: P-1 with an end-of-drive event of three blows and a restrike of two, P-2 with one
  //! matched blow (a seeded solution with results), P-3 with one blow.
  void makeSite() {
    m_path = dir("harbour.dmsite");
    dm::SiteDatabase db = dm::SiteDatabase::create(m_path.toStdString(), {"Harbour wall", dm::units::System::SI, ""});
    auto pile = [&](const char* name, std::optional<double> required) {
      dm::SitePile p;
      p.name = name;
      p.requiredCapacity_N = required;
      return db.addPile(p);
    };
    auto event = [&](std::int64_t pileId, dm::SiteEventKind kind, const char* date) {
      dm::SiteEvent e;
      e.pileId = pileId;
      e.kind = kind;
      e.dateTime = date;
      return db.addEvent(e);
    };
    const std::int64_t p1 = pile("P-1", 1.8e6);
    const std::int64_t p2 = pile("P-2", std::nullopt);
    const std::int64_t p3 = pile("P-3", 9e5);
    m_eod = event(p1, dm::SiteEventKind::EndOfDrive, "2026-03-01T10:15");
    m_restrike = event(p1, dm::SiteEventKind::Restrike, "2026-03-08");
    db.addBlow(bundledBlow(m_eod, 1, "data/toledo_slow_rise.csv", 10.5));
    db.addBlow(bundledBlow(m_eod, 2, "data/steel10_toe.csv", 10.6));
    db.addBlow(bundledBlow(m_eod, 3, "data/f60_mixed.csv", 10.7));
    db.addBlow(bundledBlow(m_restrike, 1, "data/hpile30_friction.csv", 10.7));
    db.addBlow(bundledBlow(m_restrike, 2, "data/concrete20_cohesive.csv", 10.7));
    dm::SiteBlow matched =
        bundledBlow(event(p2, dm::SiteEventKind::EndOfDrive, "2026-03-02"), 1, "data/toledo_slow_rise.csv", 12.0);
    matched.blow.solutions.push_back(dm::test::siteSolution(7));
    db.addBlow(matched);
    db.addBlow(bundledBlow(event(p3, dm::SiteEventKind::EndOfDrive, "2026-03-03"), 1, "data/steel10_toe.csv", 9.0));
    m_names.clear();
    for (const char* f :
         {"data/toledo_slow_rise.csv", "data/steel10_toe.csv", "data/f60_mixed.csv", "data/hpile30_friction.csv"})
      m_names.push_back(dm::RecordReader().readFile(dm::test::sourcePath(f)).name);
  }
  [[nodiscard]] dm::ProjectDocument* doc() const { return m_window->document(); }
  [[nodiscard]] dm::BlowListModel* navigator() const { return m_window->blows()->navigator()->model(); }
  [[nodiscard]] QTreeWidget* tree() const { return m_window->sites()->tree()->tree(); }
  //! The tree item of event \p eventId.
  [[nodiscard]] QTreeWidgetItem* eventItem(std::int64_t eventId) const {
    for (int p = 0; p < tree()->topLevelItemCount(); ++p)
      for (int k = 0; k < tree()->topLevelItem(p)->childCount(); ++k)
        if (tree()->topLevelItem(p)->child(k)->data(0, Qt::UserRole).toLongLong() == eventId)
          return tree()->topLevelItem(p)->child(k);
    return nullptr;
  }

  QString m_path;
  std::int64_t m_eod = 0;
  std::int64_t m_restrike = 0;
  std::vector<std::string> m_names;
};

TEST_F(SiteGui, OpensTheTreeListsAnEventAndLoadsOneBlowAtATime) {
  makeSite();
  m_window->resize(1366, 768);  // shown first, as the program is, so that the docks get their sizes
  m_window->show();
  QCoreApplication::processEvents();
  QString error;
  ASSERT_TRUE(m_window->openFile(m_path, &error)) << error.toStdString();
  ASSERT_NE(doc()->site(), nullptr);
  ASSERT_NE(m_window->sites()->dock(), nullptr);
  EXPECT_FALSE(m_window->sites()->dock()->isHidden());
  EXPECT_TRUE(m_window->recentFiles()->files().contains(QFileInfo(m_path).absoluteFilePath()));

  // The tree: piles by name with their required capacity and events, each event with kind, date, counts.
  ASSERT_EQ(tree()->topLevelItemCount(), 3);
  const QTreeWidgetItem* p1 = tree()->topLevelItem(0);
  EXPECT_EQ(p1->data(dm::SiteTree::Name, Qt::UserRole + 1).toString(), QStringLiteral("P-1"));
  EXPECT_EQ(p1->text(dm::SiteTree::Name), QStringLiteral("P-1 \u00B7 2 events \u00B7 R_req 1800 kN"));
  EXPECT_EQ(tree()->topLevelItem(1)->text(dm::SiteTree::Name), QStringLiteral("P-2 \u00B7 1 event"));
  ASSERT_EQ(p1->childCount(), 2);
  EXPECT_EQ(p1->child(0)->text(dm::SiteTree::Name), QStringLiteral("EOD"));
  EXPECT_EQ(p1->child(0)->toolTip(dm::SiteTree::Name), QStringLiteral("end of drive"));
  EXPECT_EQ(p1->child(0)->text(dm::SiteTree::Date), QStringLiteral("2026-03-01"));
  EXPECT_EQ(p1->child(0)->toolTip(dm::SiteTree::Date), QStringLiteral("2026-03-01 10:15"));
  EXPECT_EQ(p1->child(0)->text(dm::SiteTree::Count), QStringLiteral("3"));
  EXPECT_EQ(p1->child(0)->text(dm::SiteTree::Matched), QStringLiteral("0"));
  EXPECT_EQ(p1->child(1)->text(dm::SiteTree::Name), QStringLiteral("restrike"));
  EXPECT_EQ(tree()->topLevelItem(1)->child(0)->text(dm::SiteTree::Matched), QStringLiteral("1"));
  // At 1366x768 every column of an event is in view (no scrolling to see the counts).
  for (int k = 0; k < 8; ++k) QCoreApplication::processEvents();
  const QHeaderView* header = tree()->header();
  EXPECT_LE(header->sectionViewportPosition(dm::SiteTree::Matched) + header->sectionSize(dm::SiteTree::Matched),
            tree()->viewport()->width());

  // The first event is listed in the navigator and its first blow shown: one blow in memory.
  EXPECT_EQ(tree()->currentItem(), eventItem(m_eod));
  ASSERT_EQ(navigator()->rowCount(), 3);
  EXPECT_EQ(navigator()->data(navigator()->index(2, dm::BlowListModel::Id)).toString(), QStringLiteral("3"));
  EXPECT_NEAR(navigator()->data(navigator()->index(1, dm::BlowListModel::Depth), Qt::UserRole).toDouble(), 10.6, 1e-12);
  EXPECT_FALSE(navigator()->data(navigator()->index(0, dm::BlowListModel::Capacity), Qt::UserRole).isValid());
  EXPECT_EQ(m_window->blows()->navigator()->current(), 0);
  EXPECT_EQ(doc()->project().blows.size(), 1U);
  EXPECT_EQ(doc()->record().name, m_names[0]);
  EXPECT_TRUE(
      m_window->windowTitle().contains(QStringLiteral("harbour.dmsite: P-1, end of drive 2026-03-01T10:15, blow 1")))
      << m_window->windowTitle().toStdString();

  // Another event from the tree: its blows in the navigator, its first blow shown.
  ASSERT_NE(eventItem(m_restrike), nullptr);
  tree()->setCurrentItem(eventItem(m_restrike));
  EXPECT_EQ(doc()->site()->event().id, m_restrike);
  ASSERT_EQ(navigator()->rowCount(), 2);
  EXPECT_EQ(doc()->record().name, m_names[3]);
  EXPECT_EQ(doc()->project().blows.size(), 1U);

  // Back, and the next blow (Blows \u2192 Next blow, PgDown): blow 2 is loaded in place of blow 1.
  tree()->setCurrentItem(eventItem(m_eod));
  ASSERT_EQ(navigator()->rowCount(), 3);
  EXPECT_FALSE(m_window->blows()->previousBlow()) << "at the first blow";
  ASSERT_TRUE(m_window->blows()->nextBlow());
  EXPECT_EQ(doc()->site()->row(), 1);
  EXPECT_EQ(doc()->site()->blows()[1].number, 2);
  EXPECT_EQ(m_window->blows()->navigator()->current(), 1);
  EXPECT_EQ(doc()->record().name, m_names[1]);
  EXPECT_EQ(doc()->project().blows.size(), 1U);
  EXPECT_TRUE(m_window->windowTitle().contains(QStringLiteral("blow 2"))) << m_window->windowTitle().toStdString();
  // The navigator's own next button path, to the end and back.
  EXPECT_TRUE(m_window->blows()->navigator()->next());
  EXPECT_EQ(doc()->record().name, m_names[2]);
  EXPECT_FALSE(m_window->blows()->nextBlow()) << "at the last blow";
  EXPECT_TRUE(m_window->blows()->previousBlow());
  EXPECT_EQ(doc()->site()->row(), 1);

  if (const QByteArray shots = qgetenv("DM_SCREENSHOT_DIR"); !shots.isEmpty()) {
    for (int k = 0; k < 8; ++k) QCoreApplication::processEvents();
    m_window->grab().save(QString::fromLocal8Bit(shots) + QStringLiteral("/site-gui.png"));
  }
}

TEST_F(SiteGui, AMatchAndMarkerEditsAreWrittenToTheSite) {
  makeSite();
  QString error;
  ASSERT_TRUE(m_window->openFile(m_path, &error)) << error.toStdString();
  ASSERT_TRUE(m_window->blows()->nextBlow());  // blow 2 of the end of drive
  const std::int64_t blowId = doc()->site()->blowId();

  // Markers: written with the edit, and again with its undo (the history of the blow stays).
  dm::ConditioningParams moved = doc()->conditioning();
  const double impact = doc()->blow().impactTime_s;
  moved.impactTime_s = impact + 2e-4;
  ASSERT_TRUE(doc()->setConditioning(moved, QStringLiteral("Move impact"), &error)) << error.toStdString();
  EXPECT_FALSE(doc()->modified()) << "stored: nothing to save";
  EXPECT_EQ(dm::SiteDatabase::open(m_path.toStdString()).loadBlow(blowId).blow.impactTime_s, moved.impactTime_s);
  doc()->undoStack()->undo();
  EXPECT_NE(dm::SiteDatabase::open(m_path.toStdString()).loadBlow(blowId).blow.impactTime_s, moved.impactTime_s);

  // A match: its solution and results in the file, the navigator's R_o and MQ and the tree's count.
  const int row = match(QStringLiteral("thesis"));
  ASSERT_GE(row, 0);
  const dm::ProjectSolution solution = doc()->current().solutions.at(static_cast<std::size_t>(row));
  EXPECT_FALSE(doc()->modified());
  {
    const dm::SiteDatabase db = dm::SiteDatabase::open(m_path.toStdString());
    const auto ids = db.solutionIds(blowId);
    ASSERT_EQ(ids.size(), 1U);
    const auto result = db.result(ids[0]);
    ASSERT_TRUE(result.has_value());
    EXPECT_DOUBLE_EQ(result->capacity_N, solution.capacity());
    EXPECT_DOUBLE_EQ(result->matchQuality, solution.quality.quality);
    EXPECT_TRUE(db.blowSummaries(m_eod).at(1).hasResult);
    EXPECT_FALSE(db.blowSummaries(m_eod).at(0).hasResult);
  }
  EXPECT_NEAR(navigator()->data(navigator()->index(1, dm::BlowListModel::Capacity), Qt::UserRole).toDouble(),
              solution.capacity() / dm::units::kN, 1e-9);
  EXPECT_NEAR(navigator()->data(navigator()->index(1, dm::BlowListModel::Quality), Qt::UserRole).toDouble(),
              solution.quality.quality, 1e-12);
  EXPECT_EQ(eventItem(m_eod)->text(dm::SiteTree::Matched), QStringLiteral("1"));
  m_window->setUnitSystem(dm::units::System::US);  // the tree's required capacity follows View \u2192 Units
  EXPECT_TRUE(tree()->topLevelItem(0)->text(dm::SiteTree::Name).endsWith(QStringLiteral("R_req 404.7 kip")))
      << tree()->topLevelItem(0)->text(dm::SiteTree::Name).toStdString();

  // Away and back: the blow is loaded again from the file, with its match.
  ASSERT_TRUE(m_window->blows()->previousBlow());
  EXPECT_TRUE(doc()->current().solutions.empty());
  ASSERT_TRUE(m_window->blows()->nextBlow());
  ASSERT_EQ(doc()->current().solutions.size(), 1U);
  EXPECT_EQ(doc()->current().solutions[0].name, solution.name);
  EXPECT_DOUBLE_EQ(doc()->current().solutions[0].capacity(), solution.capacity());

  // A hand edit of a solution is not stored: the document is modified until the user discards it.
  std::vector<dm::ProjectSolution> renamed = doc()->current().solutions;
  renamed[0].name = "renamed";
  doc()->editSolutions(0, renamed, QStringLiteral("Rename"));
  EXPECT_TRUE(doc()->modified());
  QString text;
  answer(QMessageBox::Cancel, &text);
  EXPECT_FALSE(m_window->blows()->nextBlow()) << "Cancel stays on the blow";
  EXPECT_TRUE(text.contains(QStringLiteral("blow 2"))) << text.toStdString();
  EXPECT_EQ(doc()->site()->row(), 1);
  answer(QMessageBox::Discard, &text);
  EXPECT_TRUE(m_window->blows()->nextBlow());
  EXPECT_EQ(doc()->site()->row(), 2);
}

//! Points of curve \p id of \p view (0 when it has none).
std::size_t points(const dm::PlotView* view, const QString& id) {
  const QwtPlotCurve* c = view->curve(id);
  return c ? c->dataSize() : 0U;
}

//! Matched blows with a depth of the first end-of-drive event of pile \p pileId, counted in the file itself.
std::size_t matchedDrivingBlows(const QString& path, std::int64_t pileId) {
  const dm::SiteDatabase db = dm::SiteDatabase::open(path.toStdString());
  for (const dm::SiteEvent& e : db.events(pileId)) {
    if (e.kind != dm::SiteEventKind::EndOfDrive) continue;
    std::size_t n = 0;
    for (const dm::SiteBlowSummary& b : db.blowSummaries(e.id))
      if (b.hasResult && b.depth_m) ++n;
    return n;
  }
  return 0;
}

TEST_F(SiteGui, TheSiteChartsFollowThePileListedAndEveryMatchStored) {
  makeSite();
  m_window->resize(1366, 768);
  m_window->show();
  QCoreApplication::processEvents();
  QString error;
  ASSERT_TRUE(m_window->openFile(m_path, &error)) << error.toStdString();
  dm::SiteChartsController* charts = m_window->sites()->charts();
  ASSERT_NE(charts->dock(), nullptr);
  EXPECT_TRUE(charts->dock()->isVisible());
  ASSERT_EQ(charts->tabs()->count(), 2);
  EXPECT_EQ(charts->tabs()->tabText(0), QStringLiteral("Capacity vs depth"));
  EXPECT_EQ(charts->tabs()->tabText(1), QStringLiteral("Setup"));
  const dm::SiteDepthView* depth = charts->depthView();
  const dm::SiteSetupView* setup = charts->setupView();
  const std::int64_t p1 = doc()->site()->event().pileId;

  // P-1: no blow matched yet, an empty depth chart with the required capacity of 1800 kN.
  ASSERT_TRUE(dm::test::waitFor([&] { return charts->pileId() == p1; }, 2000));
  EXPECT_EQ(matchedDrivingBlows(m_path, p1), 0U);
  EXPECT_EQ(points(depth, dm::SiteDepthView::kCapacity), 0U);
  ASSERT_TRUE(depth->markerValue(dm::SiteDepthView::kRequired).has_value());
  EXPECT_NEAR(*depth->markerValue(dm::SiteDepthView::kRequired), 1800.0, 1e-9);
  ASSERT_TRUE(setup->markerValue(dm::SiteSetupView::kRequired).has_value());
  EXPECT_NEAR(*setup->markerValue(dm::SiteSetupView::kRequired), 1800.0, 1e-9);
  EXPECT_TRUE(depth->title().text().startsWith(QStringLiteral("Pile P-1:"))) << depth->title().text().toStdString();

  // Another pile from the tree: P-2 and its one matched blow at 12 m; it has no required capacity.
  tree()->setCurrentItem(tree()->topLevelItem(1)->child(0));
  const std::int64_t p2 = doc()->site()->event().pileId;
  ASSERT_NE(p2, p1);
  ASSERT_TRUE(dm::test::waitFor([&] { return charts->pileId() == p2; }, 2000));
  EXPECT_EQ(matchedDrivingBlows(m_path, p2), 1U);
  ASSERT_EQ(points(depth, dm::SiteDepthView::kCapacity), 1U);
  EXPECT_NEAR(depth->curve(dm::SiteDepthView::kCapacity)->sample(0).y(), 12.0, 1e-9);
  EXPECT_NEAR(depth->curve(dm::SiteDepthView::kCapacity)->sample(0).x(), dm::test::siteSolution(7).capacity() / 1e3,
              1e-6);
  EXPECT_FALSE(depth->hasMarker(dm::SiteDepthView::kRequired));
  EXPECT_EQ(points(setup, dm::SiteSetupView::kCapacity), 1U) << "the end of drive";
  EXPECT_FALSE(setup->hasMarker(dm::SiteSetupView::kRequired));
  EXPECT_TRUE(setup->title().text().startsWith(QStringLiteral("Pile P-2:"))) << setup->title().text().toStdString();

  // Back to P-1, blow 2 matched: stored in the site at once, and a point at its depth in the chart.
  tree()->setCurrentItem(eventItem(m_eod));
  ASSERT_TRUE(dm::test::waitFor([&] { return charts->pileId() == p1; }, 2000));
  EXPECT_EQ(points(depth, dm::SiteDepthView::kCapacity), 0U);
  ASSERT_TRUE(m_window->blows()->nextBlow());
  const int row = match(QStringLiteral("thesis"));
  ASSERT_GE(row, 0);
  const double capacity_kN = doc()->current().solutions.at(static_cast<std::size_t>(row)).capacity() / 1e3;
  EXPECT_EQ(matchedDrivingBlows(m_path, p1), 1U);
  ASSERT_TRUE(dm::test::waitFor([&] { return points(depth, dm::SiteDepthView::kCapacity) == 1U; }, 2000));
  EXPECT_NEAR(depth->curve(dm::SiteDepthView::kCapacity)->sample(0).y(), 10.6, 1e-9);
  EXPECT_NEAR(depth->curve(dm::SiteDepthView::kCapacity)->sample(0).x(), capacity_kN, 1e-6);
  EXPECT_EQ(points(setup, dm::SiteSetupView::kCapacity), 1U);
  EXPECT_TRUE(setup->setupText().contains(QStringLiteral("no matched restrike"))) << setup->setupText().toStdString();
  // View \u2192 Units: the charts follow.
  m_window->setUnitSystem(dm::units::System::US);
  EXPECT_NEAR(depth->curve(dm::SiteDepthView::kCapacity)->sample(0).y(), 10.6 / dm::units::ft, 1e-9);
  EXPECT_NEAR(*setup->markerValue(dm::SiteSetupView::kRequired), 1.8e6 / dm::units::kip, 1e-9);

  // Out of site mode the charts go with the Site dock.
  ASSERT_TRUE(openToledo());
  EXPECT_FALSE(charts->dock()->isVisible());
  EXPECT_EQ(charts->pileId(), 0);
}

TEST_F(SiteGui, ASiteOpenedBeforeTheWindowIsShownLeavesNoMessageOverTheBlowSummary) {
  // As `deltamatch SITE.dmsite --screenshot ...` does: open first, show after. The "Opened site" message was
  // drawn over the blow summary, which QStatusBar had not hidden (it was not visible yet).
  makeSite();
  QString error;
  ASSERT_TRUE(m_window->openFile(m_path, &error)) << error.toStdString();
  m_window->resize(1366, 768);
  m_window->show();
  for (int k = 0; k < 5; ++k) QCoreApplication::processEvents();
  QStatusBar* bar = m_window->statusBar();
  bool summaryShown = false;
  for (QLabel* label : bar->findChildren<QLabel*>())
    if (label->isVisible() && label->text().startsWith(QStringLiteral("Blow "))) summaryShown = true;
  EXPECT_FALSE(summaryShown && !bar->currentMessage().isEmpty())
      << "message '" << bar->currentMessage().toStdString() << "' over the blow summary";
}

TEST_F(SiteGui, AFileThatIsNoSiteIsReportedByName) {
  makeSite();
  QString error;
  ASSERT_TRUE(m_window->openFile(m_path, &error)) << error.toStdString();
  const QString bad = dir("notes.dmsite");
  {
    QFile f(bad);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("these are my notes, not a site\n");
  }
  EXPECT_FALSE(m_window->openFile(bad, &error));
  EXPECT_TRUE(error.contains(bad)) << error.toStdString();
  EXPECT_EQ(QString::fromStdString(doc()->site()->path()), m_path) << "the site shown stays";

  // Through File \u2192 Open (and Open recent): a message box naming the file, no crash.
  QString informative;
  auto* timer = new QTimer(m_window.get());
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, &informative] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    informative = box->text() + QLatin1Char('\n') + box->informativeText();
    timer->stop();
    box->button(QMessageBox::Ok)->click();
  });
  timer->start();
  m_window->openRecord(bad);
  EXPECT_TRUE(informative.contains(QStringLiteral("Cannot open site"))) << informative.toStdString();
  EXPECT_TRUE(informative.contains(bad)) << informative.toStdString();

  // A project opened afterwards leaves site mode: the Site dock goes, the navigator lists the project.
  ASSERT_TRUE(openToledo());
  EXPECT_EQ(doc()->site(), nullptr);
  EXPECT_TRUE(m_window->sites()->dock()->isHidden());
  EXPECT_EQ(navigator()->rowCount(), 1);
}

}  // namespace
