#pragma once
//! \file MainWindow.h
//! The DeltaMatch main window: opens one record and shows its traces and Measured Delta curve.

#include <QMainWindow>
#include <QString>

#include "delta/DeltaCurves.h"
#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "record/Record.h"

class QAction;
class QLabel;

namespace dm {

class AnalysisController;
class ProjectController;
class DeltaView;
class TraceView;

//! Thin main window: File (Open, Export figure, Quit) and View actions around a TraceView and a
//! DeltaView; the Analysis and Tools menus belong to the AnalysisController. Dragging the impact
//! marker re-conditions the record with that impact time; dragging t_m recomputes the Delta curve.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  //! An empty window titled "DeltaMatch".
  explicit MainWindow(QWidget* parent = nullptr);

  //! Reads and conditions \p path and shows it. Returns false and fills \p error (file, line, reason)
  //! without any dialog when the record cannot be read or conditioned; the window is left unchanged.
  bool loadRecord(const QString& path, QString* error);
  //! Shows \p record (read from \p path) conditioned with \p params. Returns false and fills \p error
  //! when it cannot be conditioned; the window is left unchanged.
  bool showRecord(Record record, const QString& path, const ConditioningParams& params, QString* error);
  //! Opens a record, or a project (.dmproj) through the ProjectController; a failure is reported in a
  //! message box.
  void openRecord(const QString& path);

  //! The record shown, its path and its conditioning (markers); hasRecord() false before the first one.
  [[nodiscard]] bool hasRecord() const { return m_hasRecord; }
  [[nodiscard]] const Record& record() const { return m_record; }
  [[nodiscard]] const QString& recordPath() const { return m_path; }
  [[nodiscard]] const ConditioningParams& conditioning() const { return m_params; }
  //! Projects: open, save, autosave and recovery (File menu).
  [[nodiscard]] ProjectController* projects() const { return m_projects; }

  //! The force / Z v view.
  [[nodiscard]] TraceView* traceView() const { return m_trace; }
  //! The Measured Delta view.
  [[nodiscard]] DeltaView* deltaView() const { return m_delta; }
  //! Matching, the static view and the field calculators (Analysis and Tools menus).
  [[nodiscard]] AnalysisController* analysis() const { return m_analysis; }

 Q_SIGNALS:
  //! The user changed the blow (a marker moved): the project has unsaved changes.
  void blowEdited();

 private:
  void createActions();
  void openWithDialog();
  void exportWithDialog();
  //! Puts \p blow into both views; on failure restores the current blow and fills \p error.
  bool showSignals(const BlowSignals& blow, MeasuredDelta delta, QString* error);
  void showBlow();
  void updateDelta();
  void recondition(const ConditioningParams& params);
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
  QLabel* m_summary = nullptr;
  QLabel* m_readout = nullptr;
  QAction* m_rawForceAction = nullptr;
  QAction* m_guidesAction = nullptr;
  QAction* m_exportAction = nullptr;
};

}  // namespace dm
