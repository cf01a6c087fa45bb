#pragma once
//! \file BlowController.h
//! Blow by blow (issue §9): the navigator and capacity-by-blow docks, previous/next blow (PgUp/PgDown,
//! Alt+Left/Right), and "Match all": every blow in order on the worker, each warm-started from the
//! previous blow's solution when the pile is the same, with progress and cancel. With a site open the
//! navigator lists the blows of the site's event (ProjectDocument::site()) and moving to one loads it.

#include <functional>
#include <vector>

#include <QObject>

#include "match/BlowMatcher.h"
#include "units/Units.h"

class QAction;
class QDockWidget;
class QMainWindow;

namespace dm {

class BlowNavigator;
class CapacityByBlowView;
class MatchRunner;
class ProjectDocument;

//! Runs the batch one match at a time on the window's MatchRunner: blow k is shown, matched, its result
//! added to the document as a solution (ProjectDocument::matchAdded), then blow k + 1.
class BlowController : public QObject {
  Q_OBJECT

 public:
  //! Starts a match of the blow shown with a request; false when it cannot start.
  using StartMatch = std::function<bool(const MatchRequest&)>;
  //! Asked before another blow of a site replaces the one shown (its edits not in the site); false: stay.
  using MayLeaveBlow = std::function<bool()>;

  //! Adds the docks and the Blows menu to \p window; matches run on \p runner, started by \p startMatch.
  BlowController(ProjectDocument* document, QMainWindow* window, MatchRunner* runner, StartMatch startMatch);

  //! Starts matching every blow with the request template (method auto; its start is set per blow).
  //! False when there are no blows or a match is running.
  bool matchAll();
  //! Stops the batch after cancelling the running match (already matched blows keep their solutions).
  void cancelMatchAll();
  //! True while the batch runs.
  [[nodiscard]] bool batchRunning() const { return m_running; }
  //! Match all skips the blows whose data quality fails (Blows \u2192 Skip blows whose data quality fails);
  //! off by default: they are matched and keep their mark in the navigator.
  void setSkipFailingBlows(bool skip);
  [[nodiscard]] bool skipFailingBlows() const;
  //! Blows skipped by the last batch for failing data quality (0-based indices).
  [[nodiscard]] const std::vector<int>& skippedBlows() const { return m_skipped; }
  //! The request every blow of the batch starts from (tests may limit the optimizer).
  void setRequestTemplate(const MatchRequest& request);
  //! The requests of the last batch, one per blow started (to check the warm starts).
  [[nodiscard]] const std::vector<MatchRequest>& batchRequests() const { return m_requests; }
  //! Previous / next blow; false at the ends or while a match runs.
  bool nextBlow();
  bool previousBlow();
  //! The navigator and the chart.
  [[nodiscard]] BlowNavigator* navigator() const { return m_navigator; }
  [[nodiscard]] CapacityByBlowView* chart() const { return m_chart; }
  [[nodiscard]] QDockWidget* navigatorDock() const { return m_navigatorDock; }
  [[nodiscard]] QDockWidget* chartDock() const { return m_chartDock; }
  //! Unit system of the navigator and the chart.
  void setUnitSystem(units::System system);
  //! Enables navigation and Match all for the state of the batch and the runner.
  void updateNavigation();
  //! Set by the window (ProjectController::maybeSave).
  void setMayLeaveBlow(MayLeaveBlow check) { m_mayLeave = std::move(check); }

 Q_SIGNALS:
  //! Batch progress: \p done blows of \p total, overall fraction in [0, 1].
  void batchProgress(int done, int total, double fraction);
  //! The batch ended; \p matched blows got a solution, \p cancelled when the user stopped it.
  void batchFinished(int matched, bool cancelled);

 private:
  void refresh();
  //! The blow shown: its row in the navigator (the site's event, or the project).
  [[nodiscard]] int shownRow() const;
  [[nodiscard]] int rowCount() const;
  void startBlow(int index);
  void finishBatch(bool cancelled);
  bool goTo(int index);
  void showMessage(const QString& text);

  ProjectDocument* m_document;
  QMainWindow* m_window;
  MatchRunner* m_runner;
  StartMatch m_startMatch;
  MayLeaveBlow m_mayLeave;
  BlowNavigator* m_navigator = nullptr;
  CapacityByBlowView* m_chart = nullptr;
  QDockWidget* m_navigatorDock = nullptr;
  QDockWidget* m_chartDock = nullptr;
  QAction* m_next = nullptr;
  QAction* m_previous = nullptr;
  QAction* m_matchAll = nullptr;
  QAction* m_cancelAll = nullptr;
  QAction* m_skipFailing = nullptr;
  std::vector<int> m_skipped;
  MatchRequest m_template;
  std::vector<MatchRequest> m_requests;
  bool m_running = false;
  int m_index = -1;     //!< blow being matched
  int m_matched = 0;    //!< blows matched in this batch
  int m_warmFrom = -1;  //!< blow whose new solution warm-starts the next one (-1: none)
  int m_warmRow = -1;
  double m_fraction = 0.0;  //!< overall batch progress shown last
};

}  // namespace dm
