#pragma once
//! \file AnalysisController.h
//! The Analysis and Tools menus of the main window: automated matching on a worker, the static view
//! (simulated static load test, field load test and R_d) in a dock, and the field calculators.

#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "match/BlowMatcher.h"
#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "record/Record.h"
#include "statics/LoadTestCurve.h"
#include "units/Units.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QMainWindow;
class QMenu;
class QTabWidget;

namespace dm {

class CalculatorsDialog;
class ProjectDocument;
class DoctorView;
class MatchRunner;
class RunMonitorView;
class StaticView;
class ExtremaView;
class ResultsTableView;
struct BlowReportData;

//! Owns the match runner and the static dock; follows the document's blow shown, load test and pile
//! model, and adds each finished match to the document as a solution of the blow it ran on.
class AnalysisController : public QObject {
  Q_OBJECT

 public:
  //! Adds the Analysis and Tools menus and the static dock to \p window, the run monitor as a tab of
  //! \p tabs, and Export standard figure and Export report to \p fileMenu before \p before.
  AnalysisController(ProjectDocument* document, QMainWindow* window, QTabWidget* tabs, QMenu* fileMenu,
                     QAction* before);
  ~AnalysisController() override;
  //! Starts matching the current blow with "auto" or "thesis". Returns false when there is no blow or
  //! a match is running.
  bool startMatch(const QString& method);
  //! Starts matching the current blow with \p request (e.g. with a warm start). Returns false when there
  //! is no blow, a match is running or the request is invalid.
  bool startMatch(const MatchRequest& request);
  //! Reads a field load test (deltamatch-loadtest CSV) into the document (an undo step). Returns false and
  //! fills \p error (file, line, reason) when it cannot be read; the current test is then kept.
  bool loadLoadTest(const QString& path, QString* error);
  //! Writes the PDF report of the shown match. Returns false and fills \p error without a dialog.
  bool exportReport(const QString& path, QString* error);
  //! Writes standard figure \p key (StandardFigureInfo::key) of the shown match (160 x 100 mm, 300 dpi;
  //! format by suffix). Returns false and fills \p error without a dialog.
  bool exportFigure(const QString& key, const QString& path, QString* error);
  //! Writes the match data of the shown solution as CSV (MatchDataCsv: t, F measured and computed, Z v and WU
  //! measured and computed) in the window's units (View \u2192 Units), atomically. Returns false and fills
  //! \p error without a dialog.
  bool exportMatchDataCsv(const QString& path, QString* error);
  //! Writes the shown solution's resistance table (ResistanceTableCsv: one row per soil element) as CSV in
  //! the window's units, atomically. Returns false and fills \p error without a dialog.
  bool exportResistanceTableCsv(const QString& path, QString* error);
  //! Shows solution \p row of blow \p blow (SolutionsController::solutionShown): the report, the static
  //! view, R_d and the status line are that solution's; -1: none.
  void showSolution(int blow, int row);
  //! The report of the solution shown (nullptr: none; the run's own report right after a match, else the
  //! solution analysed again on the blow) and the request of the run that finished last.
  [[nodiscard]] const std::shared_ptr<const MatchReport>& shownReport() const { return m_report; }
  [[nodiscard]] const MatchRequest& lastRequest() const { return m_request; }
  //! Path of the project's field load test (empty when none).
  [[nodiscard]] QString loadTestPath() const;
  //! The pile model of new automatic matches and diagnoses (Analysis \u2192 Pile model; the project's).
  [[nodiscard]] PileModelKind pileModel() const;
  void setPileModel(PileModelKind kind);
  //! The embedment of the current blow (ProjectBlow::embedment_m; not given: the thesis's soil, A3.6),
  //! used by automatic matches (MatchRequest::embedment_m). Analysis \u2192 Embedment edits it in the
  //! document (an undo step) and emits embedmentEdited.
  [[nodiscard]] std::optional<double> embedment() const;
  void setEmbedment(std::optional<double> embedment_m);
  //! The static view in the dock.
  [[nodiscard]] StaticView* staticView() const { return m_static; }
  //! The dock holding the static view.
  [[nodiscard]] QDockWidget* staticDock() const { return m_dock; }
  //! Extrema along the pile of the shown solution (issue #18) and its dock.
  [[nodiscard]] ExtremaView* extremaView() const { return m_extrema; }
  [[nodiscard]] QDockWidget* extremaDock() const { return m_extremaDock; }
  //! The standard results table of the shown solution (issue #18) and its dock.
  [[nodiscard]] ResultsTableView* resultsTableView() const { return m_resultsTable; }
  [[nodiscard]] QDockWidget* resultsTableDock() const { return m_resultsTableDock; }
  //! The match runner (for scripted runs and tests).
  [[nodiscard]] MatchRunner* runner() const { return m_runner; }
  //! The live plots of the running match (snapshots, progress, Cancel), brought to the front at each start.
  [[nodiscard]] RunMonitorView* runMonitor() const { return m_monitor; }
  //! The model doctor (Analysis \u2192 Diagnose) of the current blow and its dock.
  [[nodiscard]] DoctorView* doctor() const { return m_doctor; }
  [[nodiscard]] QDockWidget* doctorDock() const { return m_doctorDock; }
  //! Unit system of the static view, the run monitor, the doctor and the exported report.
  void setUnitSystem(units::System system);

 Q_SIGNALS:
  //! A match started on the worker.
  void matchStarted();
  //! A match finished, was added to the document as a solution and is shown.
  void matchShown();
  //! The user set the current blow's embedment (Analysis \u2192 Embedment).
  void embedmentEdited(std::optional<double> embedment_m);

 private:
  void blowChanged();
  void loadTestChanged();
  //! The static view with the project's load test and no predicted curve.
  void clearStaticView();
  //! The shown solution's report into the static view and the status line.
  void present();
  void updateActions();
  void openLoadTestWithDialog();
  void editEmbedmentWithDialog();
  void showCalculators();
  void exportFigureWithDialog();
  void exportReportWithDialog();
  //! Asks for a CSV file named after the record and the solution with \p suffix, then runs \p write.
  void exportCsvWithDialog(const QString& title, const QString& suffix,
                           bool (AnalysisController::*write)(const QString&, QString*));
  //! The file a dialog proposes: the record's name and the shown solution's, with \p suffix.
  [[nodiscard]] QString defaultExportPath(const QString& suffix) const;
  //! The report data of the shown match (computed on first use), or nullptr with \p error set.
  const BlowReportData* reportData(QString* error);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  MatchRunner* m_runner = nullptr;
  StaticView* m_static = nullptr;
  QDockWidget* m_dock = nullptr;
  ExtremaView* m_extrema = nullptr;
  QDockWidget* m_extremaDock = nullptr;
  ResultsTableView* m_resultsTable = nullptr;
  QDockWidget* m_resultsTableDock = nullptr;
  RunMonitorView* m_monitor = nullptr;
  QTabWidget* m_tabs = nullptr;
  DoctorView* m_doctor = nullptr;
  QDockWidget* m_doctorDock = nullptr;
  CalculatorsDialog* m_calculators = nullptr;
  QAction* m_matchAuto = nullptr;
  QAction* m_matchThesis = nullptr;
  QAction* m_cancel = nullptr;
  QAction* m_diagnose = nullptr;
  QAction* m_exportFigure = nullptr;
  QAction* m_exportReport = nullptr;
  QAction* m_exportMatchCsv = nullptr;
  QAction* m_exportResistanceCsv = nullptr;
  MatchRequest m_request;
  int m_matchBlow = -1;  //!< the blow the running match belongs to
  std::shared_ptr<const BlowReportData> m_reportData;
  units::System m_units = units::System::SI;  //!< View \u2192 Units, for the report and the embedment dialog
  QActionGroup* m_pileModelActions = nullptr;
  std::shared_ptr<const MatchReport> m_report;     //!< of the solution shown (exported, correlated)
  std::shared_ptr<const MatchReport> m_runReport;  //!< of the run that finished last on this blow
  MatchRequest m_reportRequest;                    //!< the request m_report stands for
  QString m_resultLine;  //!< the status line present() last showed (rewritten on a units change while shown)
};

}  // namespace dm
