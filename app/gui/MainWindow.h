#pragma once
//! \file MainWindow.h
//! The DeltaMatch main window: the traces and Measured Delta curve of the shown blow, with the
//! project, solutions, results, blow navigator and static docks around them.

#include <QMainWindow>
#include <QString>

#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "record/Record.h"
#include "units/Units.h"

class QAction;
class QActionGroup;
class QCloseEvent;
class QLabel;
class QMenu;
class QTabWidget;

namespace dm {

class AnalysisController;
class BlowController;
class InspectionController;
class ProjectController;
class ProjectDocument;
class QualityController;
class RecentFiles;
class SiteController;
class SolutionsController;
class TraceController;
class DeltaView;
class TraceView;

//! Thin main window: File (Open, Open recent, Export figure, Quit), Edit (Undo, Redo) and View actions
//! (units) around a tab with the TraceView and the DeltaView, showing the ProjectDocument's blow. The match
//! tab, the docks and their menus belong to the controllers (projects, analysis, solutions, inspection,
//! blows, traces, quality), which observe the document; the window only wires them together.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  //! An empty window titled "DeltaMatch".
  explicit MainWindow(QWidget* parent = nullptr);

  ~MainWindow() override;

  //! Opens a record, a project (.dmproj) through the ProjectController or a site (.dmsite) through the
  //! SiteController, after offering to save unsaved edits (Cancel opens nothing); a failure is reported in
  //! a message box naming the file.
  void openRecord(const QString& path);
  //! Opens a record, a project or a site without dialogs (scripted runs, tests). False with \p error.
  bool openFile(const QString& path, QString* error);

  //! The document: the project, the blow shown and the undo history.
  [[nodiscard]] ProjectDocument* document() const { return m_document; }
  //! The record shown, its path and its conditioning (markers); hasRecord() false before the first one.
  [[nodiscard]] bool hasRecord() const;
  [[nodiscard]] const Record& record() const;
  [[nodiscard]] QString recordPath() const;
  [[nodiscard]] ConditioningParams conditioning() const;
  //! The conditioned signals of the shown blow.
  [[nodiscard]] const BlowSignals& blow() const;
  //! Projects: open, save, autosave and recovery (File menu).
  [[nodiscard]] ProjectController* projects() const { return m_projects; }
  //! Sites: File \u2192 Open site and the Site dock.
  [[nodiscard]] SiteController* sites() const { return m_sites; }

  //! The force / Z v view.
  [[nodiscard]] TraceView* traceView() const { return m_trace; }
  //! The Measured Delta view.
  [[nodiscard]] DeltaView* deltaView() const { return m_delta; }
  //! Matching, the static view and the field calculators (Analysis and Tools menus).
  [[nodiscard]] AnalysisController* analysis() const { return m_analysis; }
  //! The Solutions and Results docks.
  [[nodiscard]] SolutionsController* solutions() const { return m_solutions; }
  //! The blow navigator, capacity-by-blow chart and Match all.
  [[nodiscard]] BlowController* blows() const { return m_blows; }
  //! The match view, the resistance editor and the overlay of compared solutions.
  [[nodiscard]] InspectionController* inspection() const { return m_inspection; }
  //! Brings a view to the front: "traces", "match", "editor", "monitor" or "quality" (the Data quality dock,
  //! with the worst check selected and shaded in the traces); false for another name.
  bool raiseView(const QString& name);
  //! File \u2192 Open recent.
  [[nodiscard]] RecentFiles* recentFiles() const { return m_recent; }

  //! The channels of the trace view and the Markers dock.
  [[nodiscard]] TraceController* traces() const { return m_traces; }
  //! The Data quality dock and the blow's quality status.
  [[nodiscard]] QualityController* quality() const { return m_quality; }
  //! The display units (View \u2192 Units; the project's).
  [[nodiscard]] units::System unitSystem() const;
  //! Switches every view to \p system at once (an undo step of the project); emits unitsChanged() when it
  //! changes.
  void setUnitSystem(units::System system);

 Q_SIGNALS:
  //! The blow's markers or channels changed (an edit, its undo or redo).
  void blowEdited();
  //! A blow (or a moved t_m) is shown in the views.
  void blowShown();
  //! The display units changed (connect further views here).
  void unitsChanged(dm::units::System system);

 protected:
  //! Asks to save unsaved edits first (ProjectController::maybeSave); Cancel keeps the window open.
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void createActions();
  void createControllers(QMenu* file, QMenu* edit, QMenu* view, QAction* before);
  void openWithDialog();
  void exportWithDialog();
  //! The document's blow into both views (a new blow or new markers); a message box when they fail.
  void showSignals();
  //! Only t_m moved: the trace keeps its zoom, the Delta curve is computed again.
  void showTMax();
  void blowChanged();
  void unitSystemChanged(units::System system);
  void updateSummary();
  void showError(const QString& title, const QString& text);

  ProjectDocument* m_document = nullptr;
  TraceView* m_trace = nullptr;
  DeltaView* m_delta = nullptr;
  AnalysisController* m_analysis = nullptr;
  ProjectController* m_projects = nullptr;
  SiteController* m_sites = nullptr;
  SolutionsController* m_solutions = nullptr;
  BlowController* m_blows = nullptr;
  InspectionController* m_inspection = nullptr;
  TraceController* m_traces = nullptr;
  QualityController* m_quality = nullptr;
  QTabWidget* m_tabs = nullptr;
  RecentFiles* m_recent = nullptr;
  QActionGroup* m_unitActions = nullptr;
  QLabel* m_summary = nullptr;
  QLabel* m_readout = nullptr;
  QAction* m_rawForceAction = nullptr;
  QAction* m_guidesAction = nullptr;
  QAction* m_exportAction = nullptr;
};

}  // namespace dm
