#pragma once
//! \file MainToolBar.h
//! The main toolbar of the window and the icons of its actions: the desktop's theme icon when it has
//! one, else the fallback compiled in from resources/deltamatch.qrc (":/icons/...").

#include <array>

#include <QIcon>

class QMainWindow;
class QToolBar;

namespace dm {

//! One toolbar action: the objectName its creator gave it, its freedesktop theme icon name and the
//! fallback icon in the qrc.
struct ToolBarEntry {
  const char* action;
  const char* theme;
  const char* fallback;
};

//! The actions of the main toolbar in order: open, import, save, match auto, thesis routine, diagnose,
//! export report.
const std::array<ToolBarEntry, 7>& mainToolBarEntries();

//! QIcon::fromTheme(\p theme, QIcon(\p fallback)) with the qrc resources registered.
QIcon themedIcon(const char* theme, const char* fallback);

//! The application icon: "io.github.deltamatch.DeltaMatch" from the theme (installed in hicolor) or
//! the SVG in the qrc.
QIcon applicationIcon();

//! Gives the actions of mainToolBarEntries() (found by objectName among \p window's children) their
//! icons, puts them into a toolbar "mainToolBar" at the top of \p window and sets the window icon.
//! An action that does not exist is skipped.
QToolBar* addMainToolBar(QMainWindow* window);

}  // namespace dm
