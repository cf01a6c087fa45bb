#pragma once
//! \file AnalysisController.h
//! The Analysis and Tools menus of the main window: automated matching on a worker, the static view
//! (simulated static load test, field load test and R_d) in a dock, and the field calculators.

#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "record/BlowSignals.h"
#include "statics/LoadTestCurve.h"

class QAction;
class QDockWidget;
class QMainWindow;

namespace dm {

class CalculatorsDialog;
class MatchRunner;
class StaticView;
struct MatchReport;

//! Owns the match runner and the static dock; MainWindow hands it the current blow.
class AnalysisController : public QObject {
  Q_OBJECT

 public:
  //! Adds the Analysis and Tools menus and the static dock to \p window.
  explicit AnalysisController(QMainWindow* window);
  ~AnalysisController() override;

  //! The blow the next match uses; clears the shown solution (it belonged to the previous blow).
  void setBlow(const BlowSignals& blow);
  //! Starts matching the current blow with "auto" or "thesis". Returns false when there is no blow or
  //! a match is running.
  bool startMatch(const QString& method);
  //! Reads a field load test (deltamatch-loadtest CSV). Returns false and fills \p error (file, line,
  //! reason) when it cannot be read; the current test is then kept.
  bool loadLoadTest(const QString& path, QString* error);
  //! The static view in the dock.
  [[nodiscard]] StaticView* staticView() const { return m_static; }
  //! The match runner (for scripted runs and tests).
  [[nodiscard]] MatchRunner* runner() const { return m_runner; }

 Q_SIGNALS:
  //! A match finished and its results are shown.
  void matchShown();

 private:
  void showReport(const MatchReport& report);
  void updateActions();
  void openLoadTestWithDialog();
  void showCalculators();

  QMainWindow* m_window;
  MatchRunner* m_runner = nullptr;
  StaticView* m_static = nullptr;
  QDockWidget* m_dock = nullptr;
  CalculatorsDialog* m_calculators = nullptr;
  QAction* m_matchAuto = nullptr;
  QAction* m_matchThesis = nullptr;
  QAction* m_cancel = nullptr;
  std::optional<BlowSignals> m_blow;
  std::optional<LoadTestCurve> m_loadTest;
  std::shared_ptr<const MatchReport> m_report;
};

}  // namespace dm
