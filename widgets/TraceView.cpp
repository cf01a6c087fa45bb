#include "widgets/TraceView.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <qwt_legend.h>
#include <qwt_legend_data.h>
#include <qwt_legend_label.h>
#include <qwt_plot_curve.h>
#include <QColor>

#include "record/TravellingWaves.h"
#include "units/Units.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"
#include "widgets/ViewUnits.h"
#include "widgets/WindowZoneItem.h"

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
const QString kWaveDownCurve = QStringLiteral("WD");
const QString kWaveUpCurve = QStringLiteral("WU");
const QString kRawForceCurve = QStringLiteral("Fraw");

}  // namespace

TraceView::TraceView(QWidget* parent) : PlotView(parent) {
  setBoldTitle(*this, QStringLiteral("Pile top: F and Z\u00B7v"), TitleSize::Compact);
  setAxisTitles();
  setAxisScale(QwtPlot::xBottom, kEmptyStart_ms, kEmptyEnd_ms);

  // A click on a legend entry shows or hides that curve.
  if (auto* lg = qobject_cast<QwtLegend*>(legend())) {
    lg->setDefaultItemMode(QwtLegendData::Checkable);
    connect(lg, &QwtLegend::checked, this, [this](const QVariant& info, bool on, int) {
      const QwtPlotItem* item = infoToItem(info);
      for (const QString& id : curveIds())
        if (curve(id) == item) {
          if (!setChannelVisible(id, on)) {
            curve(id)->setVisible(on);  // the averages and the raw force can be hidden too
            replot();
          }
        }
    });
  }

  connect(this, &PlotView::markerMoved, this, [this](const QString& id, double x) {
    if (id == kTMax) updateDerivedMarkers(x);
  });
  connect(this, &PlotView::markerReleased, this, [this](const QString& id, double x) {
    if (id == kImpact) Q_EMIT impactMoved(x / xScale());
    if (id == kTMax) {
      m_tMax_s = x / xScale();
      Q_EMIT tMaxVelocityMoved(m_tMax_s);
    }
  });
  // The S_p level is a horizontal marker: PlotView moves it, and its drop is reported here.
  connect(markerDragger(), &MarkerDragger::dragFinished, this, [this](const QString& id, double, double) {
    if (id == kPrecompression)
      Q_EMIT precompressionMoved(markerValue(kPrecompression).value_or(0.0) * ViewUnits(m_system).force);
  });
}

double TraceView::xScale() const {
  if (m_axis == TimeAxis::TravelTimes && m_travelTime_s > 0.0) return 1.0 / m_travelTime_s;
  return kMsPerS;
}

void TraceView::updateTravelTimeAxis() {
  // On the L/c axis the bottom scale is already in L/c units.
  setTravelTimeAxis(m_hasBlow && m_axis == TimeAxis::Milliseconds ? m_travelTime_s * kMsPerS : 0.0);
}

void TraceView::setAxisTitles() {
  const bool lc = m_axis == TimeAxis::TravelTimes;
  setAxisQuantities(lc ? QStringLiteral("t/(L/c)") : QStringLiteral("t"), lc ? QString() : QStringLiteral("ms"),
                    QStringLiteral("F, Z\u00B7v"), ViewUnits(m_system).forceName);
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
  m_tMax_s = blow.tMaxVelocity_s;
  clearFaultSpan();
  m_hasBlow = true;
  m_channelForce.clear();
  m_channelVelocity.clear();
  for (const QString& id : m_channelIds) removeCurve(id);
  m_channelIds.clear();
  setAxisTitles();
  updateTravelTimeAxis();
  drawCurves();

  // Labels of markers that sit close together go to different corners (impact and t_m are often
  // less than a millisecond apart).
  setVerticalMarker(kImpact, 0.0, QStringLiteral("impact, t = 0"), palette::kImpact, true,
                    Qt::AlignBottom | Qt::AlignRight);
  setVerticalMarker(kTMax, displayX(m_tMax_s), QStringLiteral("t_m"), palette::kTMax, true,
                    Qt::AlignTop | Qt::AlignRight);
  updateDerivedMarkers(displayX(m_tMax_s));
  updateRawForce();
  updateWaves();
  syncLegend();
  rescale();
}

void TraceView::setChannels(const ChannelTraces& channels, const std::vector<bool>& forceUsed,
                            const std::vector<bool>& motionUsed) {
  if (!m_hasBlow) return;
  const auto n = m_t->size();
  for (const auto& f : channels.force_N)
    if (f.size() != n) throw std::invalid_argument("TraceView::setChannels: a force channel differs in length");
  for (const auto& v : channels.velocity_mps)
    if (v.size() != n) throw std::invalid_argument("TraceView::setChannels: a velocity channel differs in length");
  for (const QString& id : m_channelIds) removeCurve(id);
  m_channelForce.clear();
  m_channelVelocity.clear();
  m_channelIds.clear();
  for (const auto& f : channels.force_N) m_channelForce.push_back(std::make_shared<const Eigen::VectorXd>(f));
  for (const auto& v : channels.velocity_mps) m_channelVelocity.push_back(std::make_shared<const Eigen::VectorXd>(v));
  for (std::size_t k = 0; k < m_channelForce.size(); ++k) m_channelIds << QStringLiteral("F%1").arg(k + 1);
  for (std::size_t k = 0; k < m_channelVelocity.size(); ++k) m_channelIds << QStringLiteral("Zv%1").arg(k + 1);
  m_forceUsed = forceUsed;
  m_motionUsed = motionUsed;
  m_motionKind = channels.motionKind;
  drawChannels();
  syncLegend();
  replot();
}

bool TraceView::setChannelVisible(const QString& id, bool visible) {
  QwtPlotCurve* c = m_channelIds.contains(id) ? curve(id) : nullptr;
  if (!c) return false;
  m_hiddenChannels.removeAll(id);
  if (!visible) m_hiddenChannels << id;
  c->setVisible(visible);
  syncLegend();
  replot();
  return true;
}

bool TraceView::channelVisible(const QString& id) const {
  const QwtPlotCurve* c = m_channelIds.contains(id) ? curve(id) : nullptr;
  return c && c->isVisible();
}

void TraceView::syncLegend() {
  auto* lg = qobject_cast<QwtLegend*>(legend());
  if (!lg) return;
  for (const QString& id : curveIds()) {
    QwtPlotCurve* c = curve(id);
    if (auto* label = qobject_cast<QwtLegendLabel*>(lg->legendWidget(itemToInfo(c)))) label->setChecked(c->isVisible());
  }
}

void TraceView::setFaultSpan(double start_s, double end_s, const QString& check) {
  clearFaultSpan();
  m_faultStart_s = std::min(start_s, end_s);
  m_faultEnd_s = std::max(start_s, end_s);
  m_faultCheck = check;
  m_fault = new WindowZoneItem(QStringLiteral("!"), check, palette::kRed);
  m_fault->attach(this);
  placeFaultSpan();
  replot();
}

void TraceView::clearFaultSpan() {
  if (!m_fault) return;
  delete m_fault;  // detaches itself
  m_fault = nullptr;
  m_faultCheck.clear();
  replot();
}

std::optional<std::pair<double, double>> TraceView::faultSpan() const {
  if (!m_fault) return std::nullopt;
  return std::make_pair(m_faultStart_s, m_faultEnd_s);
}

void TraceView::placeFaultSpan() {
  if (!m_fault) return;
  // A point in time (one sample) is widened to 0.1 ms so that it can be seen.
  constexpr double kMinWidth_s = 0.1e-3;
  const double mid = 0.5 * (m_faultStart_s + m_faultEnd_s);
  const double half = 0.5 * std::max(m_faultEnd_s - m_faultStart_s, kMinWidth_s);
  m_fault->setInterval(displayX(mid - half), displayX(mid + half));
}

void TraceView::clear() {
  clearFaultSpan();
  for (const QString& id : curveIds()) removeCurve(id);
  clearMarkers();
  setAxisScale(QwtPlot::xBottom, kEmptyStart_ms, kEmptyEnd_ms);
  m_t.reset();
  m_force.reset();
  m_velocity.reset();
  m_channelForce.clear();
  m_channelVelocity.clear();
  m_channelIds.clear();
  m_hasBlow = false;
  setTravelTimeAxis(0.0);
  replot();
}

void TraceView::setShowWaves(bool on) {
  if (on == m_showWaves) return;
  m_showWaves = on;
  if (!m_hasBlow) return;
  updateWaves();
  syncLegend();
  rescale();
}

void TraceView::updateWaves() {
  if (!m_showWaves || !m_hasBlow) {
    removeCurve(kWaveDownCurve);
    removeCurve(kWaveUpCurve);
    return;
  }
  const double toDisplay = 1.0 / ViewUnits(m_system).force;
  const Eigen::VectorXd zv = m_impedance_Nspm * *m_velocity;
  setCurve(kWaveDownCurve, QStringLiteral("WD = (F + Z\u00B7v)/2"),
           new EigenSeriesData(*m_t, waveDown(*m_force, zv), {xScale(), 0.0}, {toDisplay, 0.0}),
           QPen(palette::kTeal, 1.4, Qt::DashDotLine));
  setCurve(kWaveUpCurve, QStringLiteral("WU = (F \u2212 Z\u00B7v)/2"),
           new EigenSeriesData(*m_t, waveUp(*m_force, zv), {xScale(), 0.0}, {toDisplay, 0.0}),
           QPen(palette::kPurple, 1.4, Qt::DashDotLine));
}

void TraceView::setShowRawForce(bool on) {
  if (on == m_showRawForce) return;
  m_showRawForce = on;
  if (!m_hasBlow) return;
  updateRawForce();
  syncLegend();
  rescale();
}

std::optional<double> TraceView::markerTime(const QString& name) const {
  if (name == kPrecompression) return std::nullopt;  // a force level, not a time
  const std::optional<double> x = markerValue(name);
  if (!x) return std::nullopt;
  return *x / xScale();
}

void TraceView::setTMaxVelocity(double t_s) {
  if (!m_hasBlow || !std::isfinite(t_s)) return;
  m_tMax_s = t_s;
  setMarkerValue(kTMax, displayX(t_s));
  updateDerivedMarkers(displayX(t_s));
  replot();
}

void TraceView::updateDerivedMarkers(double tMax_x) {
  const double twoL = displayX(2.0 * m_travelTime_s);
  setVerticalMarker(kTMaxPlus2L, tMax_x + twoL, QStringLiteral("t_m + 2L/c"), palette::kTwoL, false,
                    Qt::AlignTop | Qt::AlignRight);
  setVerticalMarker(kTMaxPlus4L, tMax_x + 2.0 * twoL, QStringLiteral("t_m + 4L/c"), palette::kFourL, false,
                    Qt::AlignTop | Qt::AlignRight);
}

bool TraceView::redrawTraces() {
  setAxisTitles();
  placeFaultSpan();
  if (!m_hasBlow) {
    replot();
    return false;
  }
  drawCurves();
  drawChannels();
  updateRawForce();
  updateWaves();
  return true;
}

void TraceView::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  if (redrawTraces()) rescale();
}

void TraceView::setTimeAxis(TimeAxis axis) {
  if (axis == m_axis) return;
  m_axis = axis;
  updateTravelTimeAxis();
  if (!redrawTraces()) return;
  setMarkerValue(kTMax, displayX(m_tMax_s));
  updateDerivedMarkers(displayX(m_tMax_s));
  rescale();
}

void TraceView::drawCurves() {
  const double toDisplay = 1.0 / ViewUnits(m_system).force;
  const bool channels = !m_channelIds.isEmpty();
  setCurve(kForceCurve, channels ? QStringLiteral("F (average)") : QStringLiteral("F"),
           new EigenSeriesData(m_t, m_force, {xScale(), 0.0}, {toDisplay, 0.0}), QPen(palette::kForce, 1.6));
  setCurve(kZvCurve, channels ? QStringLiteral("Z\u00B7v (average)") : QStringLiteral("Z\u00B7v"),
           new EigenSeriesData(m_t, m_velocity, {xScale(), 0.0}, {m_impedance_Nspm * toDisplay, 0.0}),
           QPen(palette::kZv, 1.6));
}

void TraceView::drawChannels() {
  if (m_channelIds.isEmpty()) return;
  drawCurves();  // the averages are titled "(average)" once channels are shown
  const double toDisplay = 1.0 / ViewUnits(m_system).force;
  const QString motion = m_motionKind == MotionKind::Acceleration ? QStringLiteral("A") : QStringLiteral("V");
  const auto used = [](const std::vector<bool>& on, std::size_t k) { return on.empty() || k >= on.size() || on[k]; };
  const auto add = [&](const QString& id, const QString& title, const std::shared_ptr<const Eigen::VectorXd>& y,
                       double scale, const QColor& color, bool averaged) {
    QwtPlotCurve* c = setCurve(id, averaged ? title : title + QStringLiteral(" (not averaged)"),
                               new EigenSeriesData(m_t, y, {xScale(), 0.0}, {scale, 0.0}),
                               QPen(color, 1.0, averaged ? Qt::SolidLine : Qt::DashLine));
    c->setZ(c->z() + 1.0);  // thin lines over the averages, which would hide them where they agree
    c->setVisible(!m_hiddenChannels.contains(id));
  };
  for (std::size_t k = 0; k < m_channelForce.size(); ++k)
    add(QStringLiteral("F%1").arg(k + 1), QStringLiteral("F%1").arg(k + 1), m_channelForce[k], toDisplay,
        palette::kForceChannels[k % 4], used(m_forceUsed, k));
  for (std::size_t k = 0; k < m_channelVelocity.size(); ++k)
    add(QStringLiteral("Zv%1").arg(k + 1), QStringLiteral("Z\u00B7v (%1%2)").arg(motion).arg(k + 1),
        m_channelVelocity[k], m_impedance_Nspm * toDisplay, palette::kZvChannels[k % 4], used(m_motionUsed, k));
}

void TraceView::updateRawForce() {
  if (m_showRawForce) {
    const ViewUnits u(m_system);
    const double toDisplay = 1.0 / u.force;
    // Raw force = dynamic force + S_p (App. B), shifted at sample time instead of copied.
    setCurve(kRawForceCurve, QStringLiteral("F + S_p (measured)"),
             new EigenSeriesData(m_t, m_force, {xScale(), 0.0}, {toDisplay, m_precompression_N * toDisplay}),
             QPen(palette::kRawForce, 1.0, Qt::DashLine));
    setHorizontalMarker(kPrecompression, m_precompression_N * toDisplay,
                        QStringLiteral("S_p = %1").arg(u.forceText(m_precompression_N)), palette::kRawForce,
                        Qt::AlignBottom | Qt::AlignLeft);
    setMarkerDraggable(kPrecompression, true);
  } else {
    removeCurve(kRawForceCurve);
    removeMarker(kPrecompression);
  }
}

double TraceView::interpolate(const Eigen::VectorXd& y, double t_s) const {
  const Eigen::VectorXd& t = *m_t;
  const Eigen::Index n = t.size();
  if (n == 0) return 0.0;
  if (t_s <= t[0]) return y[0];
  if (t_s >= t[n - 1]) return y[n - 1];
  const auto* hi = std::upper_bound(t.data(), t.data() + n, t_s);
  const Eigen::Index k = hi - t.data();
  const double w = (t_s - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

QString TraceView::cursorReadout(double x) const {
  if (!m_hasBlow) return {};
  const ViewUnits u(m_system);
  const double t_s = x / xScale();
  QString text = m_axis == TimeAxis::TravelTimes ? QStringLiteral("t/(L/c) = %1, ").arg(x, 0, 'f', 3) : QString();
  text += QStringLiteral("t = %1 ms, F = %2, Z\u00B7v = %3")
              .arg(t_s * kMsPerS, 0, 'f', 3)
              .arg(u.forceText(interpolate(*m_force, t_s)))
              .arg(u.forceText(m_impedance_Nspm * interpolate(*m_velocity, t_s)));
  return text;
}

}  // namespace dm
