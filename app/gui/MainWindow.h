#pragma once
//! \file MainWindow.h
//! The DeltaMatch main window: the traces and Measured Delta curve of the shown blow, with the
//! project, solutions, results, blow navigator and static docks around them.

#include <QMainWindow>
#include <QString>

#include "delta/DeltaCurves.h"
#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "record/Record.h"
#include "units/Units.h"

class QAction;
class QActionGroup;
class QLabel;
class QTabWidget;

namespace dm {

class AnalysisController;
class BlowController;
class InspectionController;
class ProjectController;
class QualityController;
class RecentFiles;
class SolutionsController;
class TraceController;
class DeltaView;
class TraceView;

//! Thin main window: File (Open, Open recent, Export figure, Quit) and View actions (units) around a
//! tab with the TraceView and the DeltaView; the match tab, the docks and their menus belong to the
//! controllers (projects, analysis, solutions, inspection, blows). Dragging the impact marker
//! re-conditions the record with that impact time; dragging t_m recomputes the Delta curve.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  //! An empty window titled "DeltaMatch".
  explicit MainWindow(QWidget* parent = nullptr);

  //! Reads and conditions \p path and shows it as a new one-blow project. Returns false and fills
  //! \p error (file, line, reason) without any dialog when the record cannot be read or conditioned;
  //! the window is left unchanged.
  bool loadRecord(const QString& path, QString* error);
  //! Shows \p record (read from \p path) conditioned with \p params. Returns false and fills \p error
  //! when it cannot be conditioned; the window is left unchanged.
  bool showRecord(Record record, const QString& path, const ConditioningParams& params, QString* error);
  //! Opens a record, or a project (.dmproj) through the ProjectController; a failure is reported in a
  //! message box.
  void openRecord(const QString& path);
  //! Opens a record or a project without dialogs (scripted runs, tests). Returns false and fills \p error.
  bool openFile(const QString& path, QString* error);

  //! The record shown, its path and its conditioning (markers); hasRecord() false before the first one.
  [[nodiscard]] bool hasRecord() const { return m_hasRecord; }
  [[nodiscard]] const Record& record() const { return m_record; }
  [[nodiscard]] const QString& recordPath() const { return m_path; }
  [[nodiscard]] const ConditioningParams& conditioning() const { return m_params; }
  //! The conditioned signals of the shown blow.
  [[nodiscard]] const BlowSignals& blow() const { return m_blow; }
  //! Projects: open, save, autosave and recovery (File menu).
  [[nodiscard]] ProjectController* projects() const { return m_projects; }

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
  //! Conditions the record again with \p params (marker drag, numeric entry, channel switches); on
  //! success the blow, S_p and the Delta curve update and blowEdited() is emitted, else a message box.
  void recondition(const ConditioningParams& params);
  //! Moves t_m of the shown blow (drag or numeric entry) and recomputes the Delta curve.
  void setTMaxVelocity(double t_s);

  //! The display units (View \u2192 Units).
  [[nodiscard]] units::System unitSystem() const { return m_units; }
  //! Switches every view to \p system at once; emits unitsChanged() when it changes.
  void setUnitSystem(units::System system);

 Q_SIGNALS:
  //! The user changed the blow (a marker moved): the project has unsaved changes.
  void blowEdited();
  //! A blow (or a moved t_m) is shown in the views.
  void blowShown();
  //! The display units changed (connect further views here).
  void unitsChanged(dm::units::System system);

 private:
  void createActions();
  void openWithDialog();
  void exportWithDialog();
  //! Puts \p blow into both views; on failure restores the current blow and fills \p error.
  bool showSignals(const BlowSignals& blow, MeasuredDelta delta, QString* error);
  void showBlow();
  void updateSummary();
  void updateDelta();
  void showError(const QString& title, const QString& text);

  Record m_record;
  BlowSignals m_blow;
  ConditioningParams m_params;
  bool m_hasRecord = false;
  QString m_path;

  TraceView* m_trace = nullptr;
  DeltaView* m_delta = nullptr;
  AnalysisController* m_analysis = nullptr;
  ProjectController* m_projects = nullptr;
  SolutionsController* m_solutions = nullptr;
  BlowController* m_blows = nullptr;
  InspectionController* m_inspection = nullptr;
  TraceController* m_traces = nullptr;
  QualityController* m_quality = nullptr;
  QTabWidget* m_tabs = nullptr;
  RecentFiles* m_recent = nullptr;
  QActionGroup* m_unitActions = nullptr;
  units::System m_units = units::System::SI;
  QLabel* m_summary = nullptr;
  QLabel* m_readout = nullptr;
  QAction* m_rawForceAction = nullptr;
  QAction* m_guidesAction = nullptr;
  QAction* m_exportAction = nullptr;
};

}  // namespace dm
