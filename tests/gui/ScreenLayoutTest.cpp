// Issue #20, "Screen sizes": the main window and every dock are usable at 1366 x 768 (and 1920 x 1080),
// checked widget by widget rather than only by eye: no text widget squeezed below the width its text needs,
// no widget cut off by its parent, the editor's table showing several rows, no dock needing a scroll bar.
// DM_SCREENSHOT_DIR=... saves each state as a PNG to look at.

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>

#include "GuiFixture.h"
#include "InspectionController.h"
#include "widgets/DoctorView.h"
#include "widgets/ResistanceEditor.h"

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
    for (QDockWidget* dock : m_window->findChildren<QDockWidget*>()) {
      if (dock->isFloating()) continue;  // Results table and Extrema open floating (View menu)
      const bool wasVisible = dock->isVisible();
      dock->show();
      dock->raise();
      settle();
      SCOPED_TRACE(dock->objectName().toStdString());
      EXPECT_EQ(m_window->size(), size) << "the dock grew the window";
      saveShot(m_window.get(), QStringLiteral("layout_dock_%1_%2.png").arg(dock->objectName(), tag));
      const QStringList clipped = clippedWidgets(dock);
      EXPECT_TRUE(clipped.isEmpty()) << clipped.join(QLatin1Char('\n')).toStdString();
      if (!wasVisible) dock->hide();
    }
    // The central area keeps the larger share: the plots and the editor are the work, the docks the context.
    EXPECT_GE(m_window->centralWidget()->width(), size.width() * 55 / 100);
  }
}

}  // namespace
