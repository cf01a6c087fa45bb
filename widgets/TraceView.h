#pragma once
//! \file TraceView.h
//! Pile-top force F and Z v versus time, with the individual channels, the impact, t_m, t_m + 2L/c,
//! t_m + 4L/c and S_p markers.

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include "record/BlowSignals.h"
#include "units/Units.h"
#include "widgets/ChannelTraces.h"
#include "widgets/PlotView.h"

namespace dm {

class WindowZoneItem;

//! Shows the conditioned signals of one blow: F (dynamic, S_p removed) and Z v in kN (or kip) against t in
//! ms or in L/c units; optionally each force channel F1..F4 and each Z v1..Z v4 (setChannels()), which the
//! legend (click) or setChannelVisible() shows and hides. The impact and t_m markers can be dragged; the
//! t_m + 2L/c and t_m + 4L/c markers follow t_m. With showRawForce() the measured force F + S_p is drawn
//! too, with a level marker at S_p that can be dragged vertically.
class TraceView : public PlotView {
  Q_OBJECT

 public:
  //! Marker ids (also the names accepted by markerTime()).
  static const QString kImpact;          //!< t = 0
  static const QString kTMax;            //!< t_m, time of maximum velocity
  static const QString kTMaxPlus2L;      //!< t_m + 2L/c
  static const QString kTMaxPlus4L;      //!< t_m + 4L/c
  static const QString kPrecompression;  //!< horizontal level S_p on the raw force

  //! Units of the time axis.
  enum class TimeAxis {
    Milliseconds,  //!< t in ms
    TravelTimes    //!< t / (L/c), as in the thesis figures
  };

  //! An empty view.
  explicit TraceView(QWidget* parent = nullptr);

  //! Shows \p blow (copies t, force and velocity once). Throws std::invalid_argument when the arrays
  //! differ in size or the impedance / travel time is not finite. Removes the channel curves.
  void setBlow(const BlowSignals& blow);
  //! Draws the channels of the shown blow: ids "F1".. and "Zv1"..; a channel whose \p forceUsed /
  //! \p motionUsed entry is false (not averaged) is drawn dashed. Visibility chosen before is kept.
  //! Throws std::invalid_argument when a channel differs in length from the blow.
  void setChannels(const ChannelTraces& channels, const std::vector<bool>& forceUsed = {},
                   const std::vector<bool>& motionUsed = {});
  //! Ids of the channel curves, in record order (forces first).
  [[nodiscard]] QStringList channelIds() const { return m_channelIds; }
  //! Shows or hides a channel curve; false for an unknown id.
  bool setChannelVisible(const QString& id, bool visible);
  //! Whether a channel curve is shown (false for an unknown id).
  [[nodiscard]] bool channelVisible(const QString& id) const;
  //! Removes curves and markers.
  void clear();

  //! Shades the part of the record at fault, t = \p start_s .. \p end_s (blow axis, s), tagged with the
  //! data-quality check \p check; replaces an earlier one. setBlow() and clear() remove it.
  void setFaultSpan(double start_s, double end_s, const QString& check);
  void clearFaultSpan();
  //! The shaded span (s) and its check; empty when none is shown.
  [[nodiscard]] std::optional<std::pair<double, double>> faultSpan() const;
  [[nodiscard]] const QString& faultCheck() const { return m_faultCheck; }

  //! Draws the measured force F + S_p and the S_p level marker as well.
  void setShowRawForce(bool on);
  //! Whether the raw force and S_p are drawn.
  [[nodiscard]] bool showRawForce() const { return m_showRawForce; }
  //! Draws the waves at the gauges as well: WD = (F + Z v)/2 (down) and WU = (F - Z v)/2 (up), curve ids
  //! "WD" and "WU" (issue #15; View \u2192 Waves down and up).
  void setShowWaves(bool on);
  [[nodiscard]] bool showWaves() const { return m_showWaves; }

  //! Time of a vertical marker in seconds (blow time axis, 0 at impact); empty for unknown names.
  [[nodiscard]] std::optional<double> markerTime(const QString& name) const;
  //! Moves the t_m marker (and those that follow it) to \p t_s without emitting a signal.
  void setTMaxVelocity(double t_s);

  //! Shows forces in kN (SI) or kip (US).
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! Switches the time axis between ms and L/c units (markers and curves follow, the view rescales).
  void setTimeAxis(TimeAxis axis);
  //! The current time axis.
  [[nodiscard]] TimeAxis timeAxis() const { return m_axis; }
  //! Display x of a blow time \p t_s on the current axis.
  [[nodiscard]] double displayX(double t_s) const { return t_s * xScale(); }

  //! "t = 1.234 ms, F = 1234.5 kN, Z·v = 1200.0 kN": F and Z v interpolated at the display x \p x
  //! (with "t/(L/c) = …" first on the L/c axis); empty without a blow.
  [[nodiscard]] QString cursorReadout(double x) const;

 Q_SIGNALS:
  //! The user dropped the impact marker at t (s, current blow axis).
  void impactMoved(double t_s);
  //! The user dropped the t_m marker at t (s).
  void tMaxVelocityMoved(double t_s);
  //! The user dropped the S_p level at \p precompression_N (N).
  void precompressionMoved(double precompression_N);

 private:
  [[nodiscard]] double xScale() const;
  void updateDerivedMarkers(double tMax_x);
  void updateRawForce();
  void updateWaves();
  void drawCurves();
  void drawChannels();
  void syncLegend();
  void setAxisTitles();
  //! The top L/c axis on the ms axis; none on the L/c axis.
  void updateTravelTimeAxis();
  //! Axis titles, curves, channels and the raw force in the current units and time axis; false (after a
  //! replot) without a blow.
  bool redrawTraces();
  [[nodiscard]] double interpolate(const Eigen::VectorXd& y, double t_s) const;

  void placeFaultSpan();

  WindowZoneItem* m_fault = nullptr;  // owned by the plot
  double m_faultStart_s = 0.0;
  double m_faultEnd_s = 0.0;
  QString m_faultCheck;
  std::shared_ptr<const Eigen::VectorXd> m_t;
  std::shared_ptr<const Eigen::VectorXd> m_force;
  std::shared_ptr<const Eigen::VectorXd> m_velocity;
  std::vector<std::shared_ptr<const Eigen::VectorXd>> m_channelForce;
  std::vector<std::shared_ptr<const Eigen::VectorXd>> m_channelVelocity;
  std::vector<bool> m_forceUsed;
  std::vector<bool> m_motionUsed;
  QStringList m_channelIds;
  QStringList m_hiddenChannels;
  MotionKind m_motionKind = MotionKind::Acceleration;
  double m_impedance_Nspm = 0.0;
  double m_precompression_N = 0.0;
  double m_travelTime_s = 0.0;
  double m_tMax_s = 0.0;
  bool m_hasBlow = false;
  bool m_showRawForce = false;
  bool m_showWaves = false;
  units::System m_system = units::System::SI;
  TimeAxis m_axis = TimeAxis::Milliseconds;
};

}  // namespace dm
