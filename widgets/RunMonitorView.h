#pragma once
//! \file RunMonitorView.h
//! Live plots of a running thesis routine or optimizer: the computed force against the measured one, the
//! Error Delta curve of the latest analysis, |E1|-|E3| by analysis with the CR limits (A3.74), a progress
//! bar and Cancel.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QString>
#include <QWidget>

#include "match/ForwardModel.h"
#include "match/MatchQuality.h"
#include "record/BlowSignals.h"
#include "units/Units.h"
#include "widgets/MatchSnapshot.h"
#include "widgets/PlotView.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;

namespace dm {

class MatchRunner;

//! Shows the snapshots of one run. Snapshots may arrive much faster than they can be drawn: addSnapshot()
//! draws the first one of a burst at once and then keeps only the latest one (and the E1-E3 of thesis
//! snapshots for the history), which a timer draws at most every kReplotInterval_ms. Force plot curve ids: "measured",
//! "computed"; Error Delta plot: "error"; criteria plot: "E1", "E2", "E3" with level markers "CR1".."CR3".
class RunMonitorView : public QWidget {
  Q_OBJECT

 public:
  //! Coalescing interval of the replots.
  static constexpr int kReplotInterval_ms = 40;

  //! An idle monitor.
  explicit RunMonitorView(QWidget* parent = nullptr);
  ~RunMonitorView() override;

  //! The blow being matched, with the forward model parameters of the run (its elements): gives the
  //! measured force and lets optimizer snapshots (soil only) be analysed for display. Throws
  //! std::invalid_argument as ForwardModel does.
  void setBlow(const BlowSignals& blow, const ForwardModelParams& params = {});
  //! Connects \p runner: its start (resets the view), snapshots, progress, the end of the run and Cancel.
  void attach(MatchRunner* runner);
  //! Forgets the snapshots of the previous run (keeps the blow).
  void reset();
  //! Draws the pending snapshot now (no-op when none is pending).
  void flush();

  //! Snapshots given to addSnapshot() since reset().
  [[nodiscard]] int snapshotsReceived() const { return m_received; }
  //! Snapshots drawn since reset() (at most one per replot interval).
  [[nodiscard]] int snapshotsShown() const { return m_shown; }
  //! The last drawn snapshot (null before the first).
  [[nodiscard]] const MatchSnapshotPtr& shownSnapshot() const { return m_current; }
  //! The status text (method, distribution and cycle, E1-E3 and CR1-CR3, capacity).
  [[nodiscard]] QString statusText() const;

  //! Computed vs measured force.
  [[nodiscard]] PlotView* forcePlot() const { return m_forcePlot; }
  //! Error Delta of the latest analysis.
  [[nodiscard]] PlotView* errorPlot() const { return m_errorPlot; }
  //! |E1|-|E3| by analysis number.
  [[nodiscard]] PlotView* criteriaPlot() const { return m_criteriaPlot; }
  //! Progress of the run.
  [[nodiscard]] QProgressBar* progressBar() const { return m_progress; }
  //! Emits cancelRequested().
  [[nodiscard]] QPushButton* cancelButton() const { return m_cancel; }

  //! kN (SI) or kip (US); time in ms.
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

 public Q_SLOTS:
  //! Keeps \p snapshot as the one to draw next (null is ignored).
  void addSnapshot(const dm::MatchSnapshotPtr& snapshot);
  //! Progress fraction in [0, 1] and message.
  void setProgress(double fraction, const QString& message);
  //! Enables Cancel while running; at the end the pending snapshot is drawn.
  void setRunning(bool running);

 Q_SIGNALS:
  //! The user pressed Cancel.
  void cancelRequested();

 private:
  struct Shown {
    Eigen::VectorXd t, computed, error;  //!< SI; computed empty when unknown
    MatchQuality quality;
    QString title, status;
  };
  void draw();
  void drawHistory();
  [[nodiscard]] std::optional<Shown> analyse(const MatchSnapshot& s) const;
  void applyUnits();

  PlotView* m_forcePlot = nullptr;
  PlotView* m_errorPlot = nullptr;
  PlotView* m_criteriaPlot = nullptr;
  QLabel* m_status = nullptr;
  QProgressBar* m_progress = nullptr;
  QPushButton* m_cancel = nullptr;
  QTimer* m_timer = nullptr;
  std::unique_ptr<ForwardModel> m_model;
  MatchSnapshotPtr m_pending;
  MatchSnapshotPtr m_current;
  std::optional<Shown> m_shownData;
  std::vector<double> m_hSeq, m_hE1, m_hE2, m_hE3;  //!< |E| history (N) by analysis number
  MatchQuality m_lastQuality;
  int m_received = 0;
  int m_shown = 0;
  units::System m_system = units::System::SI;
};

}  // namespace dm
