#pragma once
//! \file QualityController.h
//! Data quality in the workstation (issue #15): the Data quality dock (traffic lights per check, value and
//! limit), the blow's quality status in the status bar and the Results dock, and the part of the record at
//! fault shaded in the trace view when a check is selected. The screening is core's QualityScreen, with the
//! conditioning the blow is shown with, so the GUI and `deltamatch-cli check` give the same verdict.

#include <QObject>
#include <QString>

#include "quality/QualityReport.h"

class QDockWidget;
class QLabel;
class QMainWindow;
class QMenu;

namespace dm {

class DataQualityPanel;
class ProjectDocument;
class TraceView;

class QualityController : public QObject {
  Q_OBJECT

 public:
  //! Adds the Data quality dock (toggle in \p viewMenu) and a permanent status-bar label to \p window.
  QualityController(ProjectDocument* document, QMainWindow* window, TraceView* trace, QMenu* viewMenu);

  [[nodiscard]] DataQualityPanel* panel() const { return m_panel; }
  [[nodiscard]] QDockWidget* dock() const { return m_dock; }
  [[nodiscard]] QLabel* statusLabel() const { return m_status; }
  //! The report of the blow shown (empty before the first blow).
  [[nodiscard]] const QualityReport& report() const { return m_report; }
  //! "Data quality: fail (clipping A1, A2)" or "Data quality: pass".
  [[nodiscard]] static QString statusText(const QualityReport& report);
  //! Raises the dock and selects the worst check (the first failed, else warned one), which shades its
  //! part of the record in the traces; false when the blow has no warned or failed check.
  bool showWorst();
  //! Screens the blow shown again (after it is shown in the traces).
  void blowShown();

 Q_SIGNALS:
  //! The blow's verdict for the Results dock: "fail (clipping A1)" and the status-bar text.
  void statusChanged(const QString& status, const QString& text);
  //! A check with a part of the record at fault was selected: its span is shaded in the traces.
  void tracesRequested();

 private:
  void checkSelected(const QString& name);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  TraceView* m_trace;
  DataQualityPanel* m_panel = nullptr;
  QDockWidget* m_dock = nullptr;
  QLabel* m_status = nullptr;
  QualityReport m_report;
};

}  // namespace dm
