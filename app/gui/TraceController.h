#pragma once
//! \file TraceController.h
//! The trace view's channels and the Markers dock (issue §2): marker drags in the trace view, numeric
//! marker entry, "Auto" (reset to automatic), the per-channel show / average switches and the time axis. Every
//! change of a marker or a channel switch is an undo step of the document.

#include <QObject>
#include <QString>

#include "record/Conditioning.h"
#include "units/Units.h"

class QDockWidget;
class QMainWindow;
class QMenu;

namespace dm {

class MarkerPanel;
class ProjectDocument;
class TraceView;

//! Draws the single-channel traces of every blow shown and keeps the MarkerPanel in step with it.
class TraceController : public QObject {
  Q_OBJECT

 public:
  //! Adds the Markers dock to \p window and its toggle and the time-axis entries to \p viewMenu.
  TraceController(ProjectDocument* document, QMainWindow* window, TraceView* trace, QMenu* viewMenu);

  //! The panel and its dock.
  [[nodiscard]] MarkerPanel* panel() const { return m_panel; }
  [[nodiscard]] QDockWidget* dock() const { return m_dock; }
  //! Force units of the panel.
  void setUnitSystem(units::System system);
  //! The blow (or a moved t_m) is shown in the trace view: its channels and the panel follow.
  void blowShown();

 private:
  //! Conditions the blow shown with \p params as one undo step \p text; a message box when it cannot be.
  void recondition(const ConditioningParams& params, const QString& text);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  TraceView* m_trace;
  MarkerPanel* m_panel = nullptr;
  QDockWidget* m_dock = nullptr;
};

}  // namespace dm
