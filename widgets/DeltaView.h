#pragma once
//! \file DeltaView.h
//! Delta curves of one blow: the Measured Delta curve Delta(t) = F(t) - F_free(t) with F and F_free, and
//! optionally the Reduced Delta (A3.65), the Error Delta (measured - computed force), Resistance Delta
//! overlays of single elements, the t_i guides and the E1-E3 windows with the CR limits (A3.74).

#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <QString>

#include "delta/DeltaCurves.h"
#include "match/ForwardModel.h"
#include "match/MatchQuality.h"
#include "match/MatchWindows.h"
#include "match/SolutionSignals.h"
#include "record/BlowSignals.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

class QwtPlotTextLabel;
class QwtPlotZoneItem;

namespace dm {

//! Plots a MeasuredDelta (Ch. II.2-4) in kN (or kip) against t in ms, with markers at t_m and t_m + 2L/c,
//! between which the Delta curve is read, and optional guides t_i = t_m + 2 x_i / c for resistance
//! at depths x_i (the wave travel time to x_i is summed over the pile segments), labelled by element number.
//! Curve ids: "F", "Ffree", "Delta", "Reduced", "Error" and kOverlayPrefix + element (0-based). A click on a
//! legend entry shows or hides its curve; the choice is kept while the view shows other blows and solutions.
class DeltaView : public PlotView {
  Q_OBJECT

 public:
  //! Marker ids.
  static const QString kTMax;        //!< t_m
  static const QString kTMaxPlus2L;  //!< t_m + 2L/c
  //! Prefix of the guide marker ids ("t_i:0", "t_i:1", ...).
  static const QString kGuidePrefix;
  //! Prefix of the Resistance Delta overlay curve ids ("R:0" for the top element).
  static const QString kOverlayPrefix;
  //! Id of the one legend entry (a curve without data) that shows and hides all the overlays together.
  static const QString kOverlaysEntry;

  //! An empty view.
  explicit DeltaView(QWidget* parent = nullptr);
  ~DeltaView() override;

  //! Shows \p delta (moved in, so pass an rvalue to avoid copies); \p blow provides t_m, L/c and the pile.
  //! Throws std::invalid_argument when the arrays of \p delta differ in size.
  void setDelta(MeasuredDelta delta, const BlowSignals& blow);
  //! Removes curves, markers and windows.
  void clear();

  //! Depths x_i (m below the gauges) of the t_i guides; values outside (0, L] are ignored. Guide k is
  //! labelled k + 1: pass the lower ends of the soil elements, top first, to label them by element number.
  void setGuideDepths(const std::vector<double>& depths_m);
  //! Shows or hides the t_i guides.
  void setShowGuides(bool on);
  //! Whether the t_i guides are drawn.
  [[nodiscard]] bool showGuides() const { return m_showGuides; }
  //! Guide time t_i for depth x (s, blow axis), from the last blow; empty when x is outside (0, L] or no blow is set.
  [[nodiscard]] std::optional<double> guideTime(double depth_m) const;
  //! Time of a marker in seconds; empty for unknown ids.
  [[nodiscard]] std::optional<double> markerTime(const QString& id) const;

  //! The Reduced Delta curve (A3.65), e.g. ThesisResult::t and ::reducedDelta (s, N). Throws
  //! std::invalid_argument on a size mismatch.
  void setReducedDelta(Eigen::VectorXd t_s, Eigen::VectorXd reduced_N);
  //! The Error Delta curve: measured - computed top force (s, N). Throws std::invalid_argument on a size mismatch.
  void setErrorDelta(Eigen::VectorXd t_s, Eigen::VectorXd error_N);
  //! Removes the Reduced and Error Delta curves.
  void clearDerivedCurves();

  //! Shades the E1, E2, E3 windows of \p windows (A3.74) and shows E1-E3 of \p quality with CR1-CR3.
  void setMatchWindows(const MatchWindows& windows, const MatchQuality& quality);
  //! Removes the windows and their text.
  void clearMatchWindows();
  //! Error Delta, windows, E values and element guides of one analysed solution.
  void setSolutionSignals(const SolutionSignals& signals);
  //! Window k (1..3) as [begin, end] in s; empty when no windows are shown or k is out of range.
  [[nodiscard]] std::optional<std::pair<double, double>> windowInterval(int k) const;
  //! The E1-E3 / CR text as plain text (empty without windows).
  [[nodiscard]] QString windowsText() const;

  //! Resistance Delta curve of soil element \p element (0-based) of \p soil alone, by simulation on the
  //! forward model's pile (Ch. II.4), on the blow time axis (t = 0 at impact). Throws std::invalid_argument
  //! for an element out of range or a soil of the wrong size.
  [[nodiscard]] static ResistanceDelta elementResistanceDelta(const ForwardModel& model, const SoilParameters& soil,
                                                              int element);
  //! Overlays the Resistance Delta curve (s, N) of element \p element (0-based; labelled element + 1).
  void setResistanceDeltaOverlay(int element, Eigen::VectorXd t_s, Eigen::VectorXd delta_N);
  //! Replaces the overlays by those of \p elements of \p soil (elementResistanceDelta for each).
  void showResistanceDeltas(const ForwardModel& model, const SoilParameters& soil, const std::vector<int>& elements);
  //! Removes all Resistance Delta overlays.
  void clearResistanceDeltaOverlays();

  //! The model curves of a solution with soil \p soil on its forward model \p model: the Reduced Delta of the
  //! thesis routine's initial prediction (ThesisRoutine::initialCurves(), the same curve as the delta_curves
  //! figure of the report) and a Resistance Delta overlay for every element of \p soil with S0 > 0. The
  //! overlays start hidden and share one legend entry (kOverlaysEntry); the legend entries show and hide the curves.
  //! Throws as elementResistanceDelta.
  void showModelCurves(const ForwardModel& model, const SoilParameters& soil);
  //! Elements (0-based) with an overlay, ascending.
  [[nodiscard]] std::vector<int> overlayElements() const;

  //! Shows forces in kN (SI) or kip (US); time stays in ms.
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

 private:
  using Shared = std::shared_ptr<const Eigen::VectorXd>;
  struct Series {
    Shared t, y;
  };

  void rebuildCurves();
  //! Visibility chosen with the legend (or overlays hidden by default) back onto the curves.
  void applyVisibility();
  void updateGuides();
  void updateWindowText();

  Series m_force, m_free, m_delta;
  std::optional<Series> m_reduced, m_error;
  std::map<int, Series> m_overlays;
  std::map<QString, bool> m_visible;  //!< curve id -> shown, as last chosen in the legend
  std::vector<double> m_guideDepths;
  BlowSignals m_blowInfo;  //!< scalars and pile of the shown blow (signal arrays are not kept)
  bool m_hasBlow = false;
  bool m_showGuides = false;
  units::System m_system = units::System::SI;
  std::optional<MatchWindows> m_windows;
  MatchQuality m_quality;
  QwtPlotZoneItem* m_zones[3] = {nullptr, nullptr, nullptr};
  QwtPlotTextLabel* m_windowText = nullptr;
};

}  // namespace dm
