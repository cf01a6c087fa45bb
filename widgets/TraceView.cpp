#include "widgets/TraceView.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <qwt_text.h>
#include <QColor>
#include <QFont>

#include "units/Units.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/ViewUnits.h"

namespace dm {

const QString TraceView::kImpact = QStringLiteral("impact");
const QString TraceView::kTMax = QStringLiteral("t_m");
const QString TraceView::kTMaxPlus2L = QStringLiteral("t_m+2L/c");
const QString TraceView::kTMaxPlus4L = QStringLiteral("t_m+4L/c");
const QString TraceView::kPrecompression = QStringLiteral("S_p");

namespace {

constexpr double kMsPerS = 1.0 / units::ms;
// Time axis shown until a blow arrives: a typical record length.
constexpr double kEmptyStart_ms = -5.0;
constexpr double kEmptyEnd_ms = 40.0;
const QString kForceCurve = QStringLiteral("F");
const QString kZvCurve = QStringLiteral("Zv");
const QString kRawForceCurve = QStringLiteral("Fraw");

const QColor kForceColor(0, 80, 190);
const QColor kZvColor(200, 40, 40);
const QColor kRawForceColor(110, 150, 220);
const QColor kImpactColor(60, 60, 60);
const QColor kTMaxColor(0, 130, 60);
const QColor kTwoLColor(170, 90, 0);
const QColor kFourLColor(120, 40, 150);

}  // namespace

TraceView::TraceView(QWidget* parent) : PlotView(parent) {
  QwtText title(QStringLiteral("Pile top: F and Z\u00B7v"));
  QFont font = title.font();
  font.setPointSizeF(font.pointSizeF() > 0 ? font.pointSizeF() * 1.1 : 10.0);
  font.setBold(true);
  title.setFont(font);
  setTitle(title);
  setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("F, Z\u00B7v"),
                    ViewUnits(m_system).forceName);
  setAxisScale(QwtPlot::xBottom, kEmptyStart_ms, kEmptyEnd_ms);

  connect(this, &PlotView::markerMoved, this, [this](const QString& id, double x) {
    if (id == kTMax) updateDerivedMarkers(x);
  });
  connect(this, &PlotView::markerReleased, this, [this](const QString& id, double x) {
    if (id == kImpact) Q_EMIT impactMoved(x / kMsPerS);
    if (id == kTMax) Q_EMIT tMaxVelocityMoved(x / kMsPerS);
  });
}

void TraceView::setBlow(const BlowSignals& blow) {
  if (!std::isfinite(blow.impedance_Nspm) || !std::isfinite(blow.travelTime_s) || !std::isfinite(blow.tMaxVelocity_s) ||
      !std::isfinite(blow.precompression_N))
    throw std::invalid_argument("TraceView::setBlow: impedance, travel time, t_m and S_p must be finite");
  auto t = std::make_shared<const Eigen::VectorXd>(blow.t);
  auto force = std::make_shared<const Eigen::VectorXd>(blow.force);
  auto velocity = std::make_shared<const Eigen::VectorXd>(blow.velocity);
  if (force->size() != t->size() || velocity->size() != t->size())
    throw std::invalid_argument("TraceView::setBlow: t has " + std::to_string(t->size()) + " samples, F " +
                                std::to_string(force->size()) + " and v " + std::to_string(velocity->size()));
  m_t = t;
  m_force = force;
  m_velocity = velocity;
  m_impedance_Nspm = blow.impedance_Nspm;
  m_precompression_N = blow.precompression_N;
  m_travelTime_s = blow.travelTime_s;
  m_hasBlow = true;
  drawCurves();

  // Labels of markers that sit close together go to different corners (impact and t_m are often
  // less than a millisecond apart).
  setVerticalMarker(kImpact, 0.0, QStringLiteral("impact"), kImpactColor, true, Qt::AlignBottom | Qt::AlignLeft);
  setVerticalMarker(kTMax, blow.tMaxVelocity_s * kMsPerS, QStringLiteral("t_m"), kTMaxColor, true,
                    Qt::AlignTop | Qt::AlignRight);
  updateDerivedMarkers(blow.tMaxVelocity_s * kMsPerS);
  updateRawForce();
  rescale();
}

void TraceView::clear() {
  for (const QString& id : curveIds()) removeCurve(id);
  clearMarkers();
  setAxisScale(QwtPlot::xBottom, kEmptyStart_ms, kEmptyEnd_ms);
  m_t.reset();
  m_force.reset();
  m_velocity.reset();
  m_hasBlow = false;
  replot();
}

void TraceView::setShowRawForce(bool on) {
  if (on == m_showRawForce) return;
  m_showRawForce = on;
  if (!m_hasBlow) return;
  updateRawForce();
  rescale();
}

std::optional<double> TraceView::markerTime(const QString& name) const {
  if (name == kPrecompression) return std::nullopt;  // a force level, not a time
  const std::optional<double> x = markerValue(name);
  if (!x) return std::nullopt;
  return *x / kMsPerS;
}

void TraceView::updateDerivedMarkers(double tMax_ms) {
  const double twoL_ms = 2.0 * m_travelTime_s * kMsPerS;
  setVerticalMarker(kTMaxPlus2L, tMax_ms + twoL_ms, QStringLiteral("t_m + 2L/c"), kTwoLColor, false,
                    Qt::AlignTop | Qt::AlignRight);
  setVerticalMarker(kTMaxPlus4L, tMax_ms + 2.0 * twoL_ms, QStringLiteral("t_m + 4L/c"), kFourLColor, false,
                    Qt::AlignTop | Qt::AlignRight);
}

void TraceView::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("F, Z\u00B7v"),
                    ViewUnits(m_system).forceName);
  if (!m_hasBlow) {
    replot();
    return;
  }
  drawCurves();
  updateRawForce();
  rescale();
}

void TraceView::drawCurves() {
  const double toDisplay = 1.0 / ViewUnits(m_system).force;
  setCurve(kForceCurve, QStringLiteral("F"), new EigenSeriesData(m_t, m_force, {kMsPerS, 0.0}, {toDisplay, 0.0}),
           QPen(kForceColor, 1.6));
  setCurve(kZvCurve, QStringLiteral("Z\u00B7v"),
           new EigenSeriesData(m_t, m_velocity, {kMsPerS, 0.0}, {m_impedance_Nspm * toDisplay, 0.0}),
           QPen(kZvColor, 1.6));
}

void TraceView::updateRawForce() {
  if (m_showRawForce) {
    const ViewUnits u(m_system);
    const double toDisplay = 1.0 / u.force;
    // Raw force = dynamic force + S_p (App. B), shifted at sample time instead of copied.
    setCurve(kRawForceCurve, QStringLiteral("F + S_p (measured)"),
             new EigenSeriesData(m_t, m_force, {kMsPerS, 0.0}, {toDisplay, m_precompression_N * toDisplay}),
             QPen(kRawForceColor, 1.0, Qt::DashLine));
    setHorizontalMarker(kPrecompression, m_precompression_N * toDisplay,
                        QStringLiteral("S_p = %1").arg(u.forceText(m_precompression_N)), kRawForceColor,
                        Qt::AlignBottom | Qt::AlignLeft);
  } else {
    removeCurve(kRawForceCurve);
    removeMarker(kPrecompression);
  }
}

}  // namespace dm
