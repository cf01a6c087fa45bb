#pragma once
//! \file MatchView.h
//! The match of one solution: measured vs computed top force with Z v, beside it the measured and computed
//! Z v and upward wave WU = (F - Z v)/2 on the same time axis, the computed pile forces along the pile at a
//! time picked with a slider (with the toe velocity), and the top, middle and toe displacement (thesis
//! Fig. 3.4). A second solution's computed force can be overlaid for comparison.

#include <memory>
#include <optional>

#include <Eigen/Core>
#include <QString>
#include <QWidget>

#include "match/ForwardModel.h"
#include "match/Solution.h"
#include "match/SolutionSignals.h"
#include "record/BlowSignals.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

class QLabel;
class QSlider;

namespace dm {

//! Three PlotViews and a time slider over one analysed solution (SolutionSignals, SI inside).
//! Force plot curve ids: "measured", "computed", "Zv", "overlay" and, with setShowWaves(), "WU_measured" and
//! "WU_computed"; waves plot (issue #20): "Zv_measured", "Zv_computed", "WU_measured", "WU_computed";
//! displacement plot: "top", "middle", "toe";
//! profile plot: "force" (pile force at the picked time), "maxCompression", "maxTension". The picked time is
//! the vertical marker kPicked in the force, waves and displacement plots (draggable in the force plot).
class MatchView : public QWidget {
  Q_OBJECT

 public:
  //! Id of the picked-time marker.
  static const QString kPicked;

  //! An empty view.
  explicit MatchView(QWidget* parent = nullptr);
  ~MatchView() override;

  //! Analyses \p solution on \p blow (simulateSolution) and keeps the pile force histories for the profile.
  //! Throws std::invalid_argument as simulateSolution does.
  void setSolution(const BlowSignals& blow, const Solution& solution, const ForwardModelParams& params = {});
  //! Shows precomputed signals; without the solver histories the profile plot shows the force envelopes only.
  void setSignals(SolutionSignals signals);
  //! Removes everything.
  void clear();

  //! Draws \p other's computed top force as a second curve titled with \p name.
  void setOverlay(const QString& name, const SolutionSignals& other);
  //! As above, analysing \p solution on \p blow first.
  void setOverlay(const QString& name, const BlowSignals& blow, const Solution& solution,
                  const ForwardModelParams& params = {});
  //! Removes the overlay curve.
  void clearOverlay();
  //! Name of the overlaid solution (empty when none).
  [[nodiscard]] const QString& overlayName() const { return m_overlayName; }

  //! Draws the upward waves in the force plot as well (issue #15; View \u2192 Waves down and up, as
  //! TraceView::setShowWaves): measured WU = (F - Z v)/2 and the solution's computed WU = (F computed - Z v)/2
  //! (SolutionSignals::measuredWaveUp_N, computedWaveUp_N), curve ids "WU_measured" and "WU_computed". Where
  //! they part, the soil model sends back a different reflection than the pile did.
  void setShowWaves(bool on);
  [[nodiscard]] bool showWaves() const { return m_showWaves; }

  //! Picks sample \p k of the signals (clamped); moves the slider, the markers and the profile.
  void setTimeIndex(int k);
  //! The picked sample.
  [[nodiscard]] int timeIndex() const { return m_index; }
  //! The picked time, s after impact (NaN when empty).
  [[nodiscard]] double pickedTime_s() const;
  //! True when the pile force profile over time is available (setSolution).
  [[nodiscard]] bool hasProfile() const { return m_profile.cols() > 0; }
  //! Depths of the profile nodes below the gauges, m: 0 (top force), the springs between the pile masses, L (toe).
  [[nodiscard]] const Eigen::VectorXd& profileDepth_m() const { return m_profileDepth; }
  //! Pile force (compression positive, N) at the profile nodes at sample \p k; empty without a profile.
  [[nodiscard]] Eigen::VectorXd profileForce_N(int k) const;
  //! The readout under the slider ("t = 3.20 ms | toe velocity ...").
  [[nodiscard]] QString readoutText() const;

  //! The analysed signals (empty before setSolution / setSignals).
  [[nodiscard]] const SolutionSignals* solutionSignals() const { return m_sig.get(); }
  //! Measured and computed force with Z v.
  [[nodiscard]] PlotView* forcePlot() const { return m_force; }
  //! Measured and computed Z v (SolutionSignals::measuredZv_N, computedZv_N) and WU (measuredWaveUp_N,
  //! computedWaveUp_N), in force units; its time axis follows the force plot's (zoom and pan included).
  [[nodiscard]] PlotView* wavesPlot() const { return m_waves; }
  //! Pile force along the pile at the picked time.
  [[nodiscard]] PlotView* profilePlot() const { return m_profilePlot; }
  //! Top, middle and toe displacement.
  [[nodiscard]] PlotView* displacementPlot() const { return m_displacement; }
  //! The time slider (one step per sample).
  [[nodiscard]] QSlider* slider() const { return m_slider; }

  //! kN, mm, m, m/s (SI) or kip, in, ft, ft/s (US); time in ms.
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

 Q_SIGNALS:
  //! The picked time changed (s after impact).
  void timePicked(double t_s);

 private:
  void rebuild();
  void updateWaves();
  void updateWavesPlot();
  //! The waves plot's time axis set to the force plot's.
  void followForceTimeAxis();
  void updatePicked();
  void setAxisLabels();

  PlotView* m_force = nullptr;
  PlotView* m_waves = nullptr;
  PlotView* m_profilePlot = nullptr;
  PlotView* m_displacement = nullptr;
  QSlider* m_slider = nullptr;
  QLabel* m_readout = nullptr;
  std::shared_ptr<const SolutionSignals> m_sig;
  std::shared_ptr<const SolutionSignals> m_overlay;
  QString m_overlayName;
  Eigen::MatrixXd m_profile;  //!< nodes x samples
  Eigen::VectorXd m_profileDepth;
  double m_length_m = 0.0;
  int m_index = 0;
  units::System m_system = units::System::SI;
  bool m_showWaves = false;
};

}  // namespace dm
