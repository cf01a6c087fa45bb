#pragma once
//! \file TraceController.h
//! The trace view's channels and the Markers dock (issue §2): numeric marker entry, "Reset to automatic",
//! the per-channel show / average switches and the time axis, all through MainWindow::recondition().

#include <QObject>

#include "units/Units.h"

class QDockWidget;
class QMenu;

namespace dm {

class MainWindow;
class MarkerPanel;

//! Draws the single-channel traces of every blow shown and keeps the MarkerPanel in step with it.
class TraceController : public QObject {
  Q_OBJECT

 public:
  //! Adds the Markers dock to \p window and its toggle and the time-axis entries to \p viewMenu.
  TraceController(MainWindow* window, QMenu* viewMenu);

  //! The panel and its dock.
  [[nodiscard]] MarkerPanel* panel() const { return m_panel; }
  [[nodiscard]] QDockWidget* dock() const { return m_dock; }
  //! Force units of the panel.
  void setUnitSystem(units::System system);

 private:
  void blowShown();

  MainWindow* m_window;
  MarkerPanel* m_panel = nullptr;
  QDockWidget* m_dock = nullptr;
};

}  // namespace dm
