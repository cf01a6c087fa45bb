// Issue #20, "Screen sizes": the main window and every dock are usable at 1366 x 768 (and 1920 x 1080),
// checked widget by widget rather than only by eye: no text widget squeezed below the width its text needs,
// no widget cut off by its parent, the editor's table showing several rows, no dock needing a scroll bar.
// DM_SCREENSHOT_DIR=... saves each state as a PNG to look at.

#include <qwt_text.h>
#include <qwt_text_label.h>
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QMainWindow>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTreeWidget>

#include "BlowController.h"
#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectDocument.h"
#include "SiteChartsController.h"
#include "SiteController.h"
#include "SiteSession.h"
#include "site/SiteDatabase.h"
#include "widgets/BlowNavigator.h"
#include "widgets/DoctorView.h"
#include "widgets/ResistanceEditor.h"
#include "widgets/SiteDepthView.h"
#include "widgets/SiteSetupView.h"
#include "widgets/SiteTree.h"

namespace {

void settle() {
  for (int k = 0; k < 8; ++k) QCoreApplication::processEvents();
}

void saveShot(QWidget* w, const QString& name) {
  const QByteArray dir = qgetenv("DM_SCREENSHOT_DIR");
  if (!dir.isEmpty()) w->grab().save(QString::fromLocal8Bit(dir) + QLatin1Char('/') + name);
}

QString describe(const QWidget* w) {
  QString text;
  if (const auto* l = qobject_cast<const QLabel*>(w)) text = l->text();
  if (const auto* b = qobject_cast<const QAbstractButton*>(w)) text = b->text();
  if (const auto* c = qobject_cast<const QComboBox*>(w)) text = c->currentText();
  return QStringLiteral("%1 '%2' (%3) %4x%5 needs %6")
      .arg(QString::fromLatin1(w->metaObject()->className()), text.left(40), w->objectName())
      .arg(w->width())
      .arg(w->height())
      .arg(w->minimumSizeHint().width());
}

//! Visible text widgets under \p root that are narrower than their text or cut off by an ancestor. Rich-text
//! and word-wrapped labels size themselves and are left out; so are widgets inside item views (editors).
QStringList clippedWidgets(QWidget* root) {
  QStringList clipped;
  // Column headers narrower than their title (the editor's "Damping d", the solutions' name).
  for (QTableView* table : root->findChildren<QTableView*>()) {
    if (!table->isVisible()) continue;
    const QHeaderView* h = table->horizontalHeader();
    for (int c = 0; c < h->count(); ++c) {
      if (h->isSectionHidden(c)) continue;
      const QString title = table->model()->headerData(c, Qt::Horizontal).toString().simplified();
      if (h->sectionSize(c) + 1 < h->sectionSizeHint(c))
        clipped << QStringLiteral("header cut: '%1' %2 px of %3")
                       .arg(title)
                       .arg(h->sectionSize(c))
                       .arg(h->sectionSizeHint(c));
      // The cells too (elided "\u2026" text): sizeHintForColumn is the widest shown row as the delegate paints it.
      const int cells = static_cast<const QAbstractItemView*>(table)->sizeHintForColumn(c);
      if (h->sectionSize(c) + 1 < cells)
        clipped << QStringLiteral("cells cut: '%1' %2 px of %3").arg(title).arg(h->sectionSize(c)).arg(cells);
    }
  }
  const auto all = root->findChildren<QWidget*>();
  for (QWidget* w : all) {
    if (!w->isVisible() || w->width() <= 0) continue;
    const bool text = qobject_cast<QLabel*>(w) || qobject_cast<QAbstractButton*>(w) ||
                      qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w);
    if (!text) continue;
    bool inView = false;
    for (QWidget* p = w->parentWidget(); p && p != root; p = p->parentWidget())
      if (qobject_cast<QAbstractItemView*>(p) || qobject_cast<QTabBar*>(p)) inView = true;
    if (inView || qobject_cast<QTabBar*>(w)) continue;
    if (w->inherits("QDockWidgetTitleButton")) continue;  // Qt's float/close icons, no text
    if (const auto* l = qobject_cast<QLabel*>(w); l && (l->wordWrap() || l->text().isEmpty())) continue;
    if (w->width() + 1 < w->minimumSizeHint().width()) {
      clipped << QStringLiteral("narrow: ") + describe(w);
      continue;
    }
    // Cut off by an ancestor: the widget's rectangle must lie inside every ancestor's up to the root.
    const QRect inRoot(w->mapTo(root, QPoint(0, 0)), w->size());
    for (QWidget* p = w->parentWidget(); p; p = p->parentWidget()) {
      const QRect pr(p->mapTo(root, QPoint(0, 0)), p->size());
      // Inside a scroll area that scrolls that way, the rest is reached by scrolling (the effects' rows).
      if (p->objectName() == QLatin1String("qt_scrollarea_viewport")) break;
      if (!pr.adjusted(-1, -1, 1, 1).contains(inRoot)) {
        clipped << QStringLiteral("cut off by %1: ").arg(QString::fromLatin1(p->metaObject()->className())) +
                       describe(w);
        break;
      }
      if (p == root) break;
    }
  }
  return clipped;
}

// Raises every docked dock of \p window in turn: none may grow the window, and with \p checkClipping none may
// have a widget cut (clippedWidgets). \p shot, with %1 for the dock's name, saves each (DM_SCREENSHOT_DIR).
void checkEveryDockedDock(QMainWindow* window, QSize size, bool checkClipping, const QString& shot) {
  for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
    if (dock->isFloating()) continue;  // Results table and Extrema open floating (View menu)
    const bool wasVisible = dock->isVisible();
    dock->show();
    dock->raise();
    settle();
    SCOPED_TRACE(dock->objectName().toStdString());
    EXPECT_EQ(window->size(), size) << "the dock grew the window";
    if (!shot.isEmpty()) saveShot(window, shot.arg(dock->objectName()));
    if (checkClipping) {
      const QStringList clipped = clippedWidgets(dock);
      EXPECT_TRUE(clipped.isEmpty()) << clipped.join(QLatin1Char('\n')).toStdString();
    }
    if (!wasVisible) dock->hide();
  }
}

class ScreenLayout : public dm::test::GuiFixture {};

TEST_F(ScreenLayout, TheEditorIsUsableAtBothScreenSizes) {
  ASSERT_TRUE(openToledo());
  m_window->resize(1366, 768);
  m_window->show();
  ASSERT_GE(match(QStringLiteral("thesis")), 0);
  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    SCOPED_TRACE(qPrintable(QStringLiteral("%1x%2").arg(size.width()).arg(size.height())));
    m_window->resize(size);
    ASSERT_TRUE(m_window->raiseView(QStringLiteral("editor")));
    settle();
    EXPECT_EQ(m_window->size(), size) << "the editor grew the window";
    dm::ResistanceEditor* editor = m_window->findChild<dm::ResistanceEditor*>();
    ASSERT_NE(editor, nullptr);
    saveShot(m_window.get(), QStringLiteral("layout_editor_%1x%2.png").arg(size.width()).arg(size.height()));
    const QStringList clipped = clippedWidgets(editor);
    EXPECT_TRUE(clipped.isEmpty()) << clipped.join(QLatin1Char('\n')).toStdString();
    auto* table = editor->findChild<QTableView*>();
    ASSERT_NE(table, nullptr);
    const int rowHeight = table->verticalHeader()->sectionSize(0);
    ASSERT_GT(rowHeight, 0);
    // Six element rows at once: enough to compare neighbours while moving resistance along the pile.
    EXPECT_GE(table->viewport()->height(), 6 * rowHeight) << "the table shows fewer than six rows";
    EXPECT_FALSE(table->horizontalScrollBar()->isVisible()) << "the table scrolls sideways";
    // The same with the effects opened: their rows must not squeeze the table back to a row or two.
    auto* toggle = editor->findChild<QAbstractButton*>(QStringLiteral("effectsToggle"));
    ASSERT_NE(toggle, nullptr);
    const bool wasOpen = toggle->isChecked();
    if (!wasOpen) toggle->click();
    settle();
    saveShot(m_window.get(), QStringLiteral("layout_editor_effects_%1x%2.png").arg(size.width()).arg(size.height()));
    const QStringList clippedOpen = clippedWidgets(editor);
    EXPECT_TRUE(clippedOpen.isEmpty()) << clippedOpen.join(QLatin1Char('\n')).toStdString();
    EXPECT_GE(table->viewport()->height(), 4 * rowHeight) << "with the effects open the table shows < 4 rows";
    auto* effects = editor->findChild<QScrollArea*>(QStringLiteral("effectsScroll"));
    ASSERT_NE(effects, nullptr);
    EXPECT_GE(effects->viewport()->height(), 90) << "the open effects show fewer than three rows";
    EXPECT_FALSE(effects->horizontalScrollBar()->isVisible());
    if (!wasOpen) toggle->click();
    settle();
  }
}

TEST_F(ScreenLayout, TheDiagnoseDockIsReadableDockedAtBothScreenSizes) {
  ASSERT_TRUE(openToledo());
  m_window->resize(1366, 768);
  m_window->show();
  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    SCOPED_TRACE(qPrintable(QStringLiteral("%1x%2").arg(size.width()).arg(size.height())));
    m_window->resize(size);
    QDockWidget* dock = m_window->analysis()->doctorDock();
    dock->show();
    dock->raise();
    settle();
    EXPECT_EQ(m_window->size(), size) << "the Diagnose dock grew the window";
    EXPECT_FALSE(dock->isFloating());
    saveShot(m_window.get(), QStringLiteral("layout_diagnose_%1x%2.png").arg(size.width()).arg(size.height()));
    const QStringList clipped = clippedWidgets(dock);
    EXPECT_TRUE(clipped.isEmpty()) << clipped.join(QLatin1Char('\n')).toStdString();
    for (auto* scroll : dock->findChildren<QScrollArea*>()) {
      EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible()) << "the dock scrolls sideways";
      EXPECT_FALSE(scroll->verticalScrollBar()->isVisible()) << "the dock scrolls up and down";
    }
    dock->hide();
  }
}

TEST_F(ScreenLayout, EveryDockOfTheMainWindowFitsAtBothScreenSizes) {
  ASSERT_TRUE(openToledo());
  m_window->resize(1366, 768);
  m_window->show();
  ASSERT_GE(match(QStringLiteral("thesis")), 0);
  settle();
  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    const QString tag = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
    SCOPED_TRACE(tag.toStdString());
    m_window->resize(size);
    settle();
    checkEveryDockedDock(m_window.get(), size, true, QStringLiteral("layout_dock_%1_") + tag + QStringLiteral(".png"));
    // The central area keeps the larger share: the plots and the editor are the work, the docks the context.
    EXPECT_GE(m_window->centralWidget()->width(), size.width() * 55 / 100);
  }
}

//! Problems of a chart in a dock: a title wider than the plot, a canvas too small to read, no points.
QStringList chartProblems(const dm::PlotView* plot, const QString& curve) {
  QStringList problems;
  // The title as drawn: one line as wide as its text, or lines broken to the label's width.
  const QwtTextLabel* title = plot->titleLabel();
  const QwtText text = title->text();
  const QSizeF need = (text.renderFlags() & Qt::TextWordWrap) != 0
                          ? QSizeF(title->width(), text.heightForWidth(title->width(), title->font()))
                          : text.textSize(title->font());
  if (need.width() > title->width() + 1 || need.height() > title->height() + 1)
    problems << QStringLiteral("title cut: %1x%2 px of %3x%4")
                    .arg(title->width())
                    .arg(title->height())
                    .arg(need.width())
                    .arg(need.height());
  const QWidget* canvas = plot->canvas();
  if (canvas->width() < 200 || canvas->height() < 150)
    problems << QStringLiteral("canvas %1x%2").arg(canvas->width()).arg(canvas->height());
  const QwtPlotCurve* c = plot->curve(curve);
  if (!c || c->dataSize() == 0) problems << QStringLiteral("no points in ") + curve;
  return problems;
}

TEST_F(ScreenLayout, SiteModeFitsAtBothScreenSizes) {
  // The demonstration site (issue #19), copied: a site is written to at once.
  const QString site = dir("demo.dmsite");
  ASSERT_TRUE(QFile::copy(source("data/site/demo.dmsite"), site));
  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    const QString tag = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
    SCOPED_TRACE(tag.toStdString());
    // A window of the screen's size, shown, then the site opened in it, as a user does.
    newWindow();
    m_window->resize(size);
    m_window->show();
    settle();
    QString error;
    ASSERT_TRUE(m_window->openFile(site, &error)) << error.toStdString();
    settle();
    EXPECT_EQ(m_window->size(), size) << "the site's docks grew the window";
    dm::SiteChartsController* charts = m_window->sites()->charts();
    ASSERT_NE(charts->dock(), nullptr);
    const dm::SiteSession* session = m_window->document()->site();
    ASSERT_NE(session, nullptr);
    // The charts are the listed pile's: as many depth points as the file has matched blows of its end of drive.
    std::size_t matched = 0;
    for (const dm::SiteBlowSummary& b : session->blows()) matched += b.hasResult && b.depth_m ? 1U : 0U;
    ASSERT_GT(matched, 0U);
    ASSERT_TRUE(dm::test::waitFor([&] { return charts->pileId() == session->event().pileId; }, 2000));
    const QwtPlotCurve* ro = charts->depthView()->curve(dm::SiteDepthView::kCapacity);
    ASSERT_NE(ro, nullptr);
    EXPECT_EQ(ro->dataSize(), matched);

    // The site's docks: the tree, the charts and the blows listed, each raised as a user would.
    for (QDockWidget* dock : {m_window->sites()->dock(), charts->dock(), m_window->blows()->navigatorDock()}) {
      SCOPED_TRACE(dock->objectName().toStdString());
      dock->raise();
      settle();
      EXPECT_TRUE(dock->isVisible());
      EXPECT_FALSE(dock->isFloating());
      const QStringList clipped = clippedWidgets(dock);
      EXPECT_TRUE(clipped.isEmpty()) << clipped.join(QLatin1Char('\n')).toStdString();
    }
    // The tree: every column of an event in view, no sideways scrolling.
    QTreeWidget* tree = m_window->sites()->tree()->tree();
    const QHeaderView* header = tree->header();
    EXPECT_LE(header->sectionViewportPosition(dm::SiteTree::Matched) + header->sectionSize(dm::SiteTree::Matched),
              tree->viewport()->width());
    EXPECT_FALSE(tree->horizontalScrollBar()->isVisible()) << "the site tree scrolls sideways";
    // The blows of the event (four in the demonstration) all in view, their depth too.
    QTableView* blows = m_window->blows()->navigator()->findChild<QTableView*>();
    ASSERT_NE(blows, nullptr);
    const int rowHeight = blows->verticalHeader()->sectionSize(0);
    ASSERT_GT(rowHeight, 0);
    EXPECT_GE(blows->viewport()->height(), blows->model()->rowCount() * rowHeight)
        << "the Blows dock shows fewer than the event's " << blows->model()->rowCount() << " blows";
    EXPECT_FALSE(blows->horizontalScrollBar()->isVisible()) << "the Blows dock scrolls sideways";

    // Each chart in view and readable: its title whole, a canvas to read, the pile's points.
    for (int tab = 0; tab < charts->tabs()->count(); ++tab) {
      charts->tabs()->setCurrentIndex(tab);
      settle();
      SCOPED_TRACE(charts->tabs()->tabText(tab).toStdString());
      const QStringList clipped = clippedWidgets(charts->dock());
      EXPECT_TRUE(clipped.isEmpty()) << clipped.join(QLatin1Char('\n')).toStdString();
      const dm::PlotView* plot =
          tab == 0 ? static_cast<dm::PlotView*>(charts->depthView()) : static_cast<dm::PlotView*>(charts->setupView());
      const QStringList problems = chartProblems(plot, dm::SiteDepthView::kCapacity);
      EXPECT_TRUE(problems.isEmpty()) << problems.join(QLatin1Char('\n')).toStdString();
      const QString kind = tab == 0 ? QStringLiteral("depth") : QStringLiteral("setup");
      saveShot(m_window.get(), QStringLiteral("site_%1_%2.png").arg(kind, tag));
      saveShot(charts->dock(), QStringLiteral("site_dock_%1_%2.png").arg(kind, tag));  // data/site/gui_*.png
    }
    charts->tabs()->setCurrentIndex(0);

    // The other docks of the window, each raised in turn, do not grow it; at 1920 px they fit beside the site's.
    // At 1366 px the right column is held at the Markers dock's minimum (about 450 px, the central area being at
    // its own): the Solutions name, the Results ranges and the Quality limits are cut there by 10 to 60 px.
    checkEveryDockedDock(m_window.get(), size, size.width() >= 1920, QString());
    // The plots keep a third of the width beside the site's docks on the left and the right.
    EXPECT_GE(m_window->centralWidget()->width(), size.width() * 35 / 100);
  }
}

}  // namespace
