#include "MainToolBar.h"

#include <QAction>
#include <QMainWindow>
#include <QString>
#include <QToolBar>

// In the global namespace, as Q_INIT_RESOURCE requires (not even an anonymous one). The qrc is compiled
// into the static dm_gui library, whose resource initializer the linker would otherwise drop.
static void initResources() {
  static const bool done = [] {
    Q_INIT_RESOURCE(deltamatch);
    return true;
  }();
  (void)done;
}

namespace dm {

const std::array<ToolBarEntry, 7>& mainToolBarEntries() {
  static const std::array<ToolBarEntry, 7> entries{{
      {"actionOpen", "document-open", ":/icons/open.svg"},
      {"actionImport", "document-import", ":/icons/import.svg"},
      {"actionSave", "document-save", ":/icons/save.svg"},
      {"actionMatchAuto", "deltamatch-match-auto", ":/icons/match-auto.svg"},
      {"actionMatchThesis", "deltamatch-thesis-routine", ":/icons/thesis-routine.svg"},
      {"actionDiagnose", "deltamatch-diagnose", ":/icons/diagnose.svg"},
      {"actionExportReport", "document-export", ":/icons/export-report.svg"},
  }};
  return entries;
}

QIcon themedIcon(const char* theme, const char* fallback) {
  initResources();
  return QIcon::fromTheme(QString::fromLatin1(theme), QIcon(QString::fromLatin1(fallback)));
}

QIcon applicationIcon() { return themedIcon("io.github.deltamatch.DeltaMatch", ":/icons/deltamatch.svg"); }

QToolBar* addMainToolBar(QMainWindow* window) {
  window->setWindowIcon(applicationIcon());
  auto* bar = new QToolBar(QStringLiteral("Main toolbar"), window);
  bar->setObjectName(QStringLiteral("mainToolBar"));
  bar->setMovable(false);
  for (const ToolBarEntry& e : mainToolBarEntries()) {
    auto* action = window->findChild<QAction*>(QString::fromLatin1(e.action));
    if (!action) continue;
    action->setIcon(themedIcon(e.theme, e.fallback));
    // Groups: files | matching | doctor and report.
    const QString name = QString::fromLatin1(e.action);
    if (name == QStringLiteral("actionMatchAuto") || name == QStringLiteral("actionDiagnose")) bar->addSeparator();
    bar->addAction(action);
  }
  window->addToolBar(Qt::TopToolBarArea, bar);
  return bar;
}

}  // namespace dm
