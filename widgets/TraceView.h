#pragma once
//! \file TraceView.h
//! Pile-top force F and Z v versus time, with the impact, t_m, t_m + 2L/c, t_m + 4L/c and S_p markers.

#include <memory>
#include <optional>

#include <Eigen/Core>
#include <QString>

#include "record/BlowSignals.h"
#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

//! Shows the conditioned signals of one blow: F (dynamic, S_p removed) and Z v in kN (or kip) against t in ms.
//! The impact and t_m markers can be dragged; the t_m + 2L/c and t_m + 4L/c markers follow t_m.
//! With showRawForce() the measured force F + S_p is drawn too, with a level marker at S_p.
class TraceView : public PlotView {
  Q_OBJECT

 public:
  //! Marker ids (also the names accepted by markerTime()).
  static const QString kImpact;          //!< t = 0
  static const QString kTMax;            //!< t_m, time of maximum velocity
  static const QString kTMaxPlus2L;      //!< t_m + 2L/c
  static const QString kTMaxPlus4L;      //!< t_m + 4L/c
  static const QString kPrecompression;  //!< horizontal level S_p on the raw force

  //! An empty view.
  explicit TraceView(QWidget* parent = nullptr);

  //! Shows \p blow (copies t, force and velocity once). Throws std::invalid_argument when the arrays
  //! differ in size or the impedance / travel time is not finite.
  void setBlow(const BlowSignals& blow);
  //! Removes curves and markers.
  void clear();

  //! Draws the measured force F + S_p and the S_p level marker as well.
  void setShowRawForce(bool on);
  //! Whether the raw force and S_p are drawn.
  [[nodiscard]] bool showRawForce() const { return m_showRawForce; }

  //! Time of a vertical marker in seconds (blow time axis, 0 at impact); empty for unknown names.
  [[nodiscard]] std::optional<double> markerTime(const QString& name) const;

  //! Shows forces in kN (SI) or kip (US); time stays in ms.
  void setUnitSystem(units::System system);
  //! The current unit system.
  [[nodiscard]] units::System unitSystem() const { return m_system; }

 Q_SIGNALS:
  //! The user dropped the impact marker at t (s, current blow axis).
  void impactMoved(double t_s);
  //! The user dropped the t_m marker at t (s).
  void tMaxVelocityMoved(double t_s);

 private:
  void updateDerivedMarkers(double tMax_ms);
  void updateRawForce();
  void drawCurves();

  std::shared_ptr<const Eigen::VectorXd> m_t;
  std::shared_ptr<const Eigen::VectorXd> m_force;
  std::shared_ptr<const Eigen::VectorXd> m_velocity;
  double m_impedance_Nspm = 0.0;
  double m_precompression_N = 0.0;
  double m_travelTime_s = 0.0;
  bool m_hasBlow = false;
  bool m_showRawForce = false;
  units::System m_system = units::System::SI;
};

}  // namespace dm
