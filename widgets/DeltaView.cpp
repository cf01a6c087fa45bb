#include "widgets/DeltaView.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <utility>

#include <qwt_interval.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_text.h>
#include <QBrush>
#include <QColor>

#include "match/ThesisRoutine.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"
#include "widgets/ViewUnits.h"

namespace dm {

const QString DeltaView::kTMax = QStringLiteral("t_m");
const QString DeltaView::kTMaxPlus2L = QStringLiteral("t_m+2L/c");
const QString DeltaView::kGuidePrefix = QStringLiteral("t_i:");
const QString DeltaView::kOverlayPrefix = QStringLiteral("R:");
const QString DeltaView::kOverlaysEntry = QStringLiteral("Resistance");

namespace {

constexpr double kMsPerS = 1.0 / units::ms;
// Time axis shown until a blow arrives: a typical record length.
constexpr double kEmptyStart_ms = 0.0;
constexpr double kEmptyEnd_ms = 40.0;

std::shared_ptr<const Eigen::VectorXd> share(Eigen::VectorXd& v) {
  return std::make_shared<const Eigen::VectorXd>(std::move(v));
}

//! One-way wave travel time from the gauges to depth x through the segments (sum of dx / c_k).
std::optional<double> travelTimeTo(const PileModel& pile, double depth_m) {
  if (pile.empty() || !(depth_m > 0.0) || depth_m > pile.length() * (1.0 + 1e-12)) return std::nullopt;
  double remaining = depth_m;
  double tt = 0.0;
  for (const PileSegment& s : pile.segments()) {
    const double dx = std::min(remaining, s.length_m);
    tt += dx / s.waveSpeed();
    remaining -= dx;
    if (remaining <= 0.0) break;
  }
  return tt;
}

void checkSizes(const Eigen::VectorXd& t, const Eigen::VectorXd& y, const char* what) {
  if (t.size() != y.size()) throw std::invalid_argument(std::string("DeltaView: t and ") + what + " differ in size");
}

}  // namespace

DeltaView::DeltaView(QWidget* parent) : PlotView(parent) {
  setBoldTitle(*this, QStringLiteral("Delta curves"), TitleSize::Compact);
  setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("\u0394, F"), QStringLiteral("kN"));
  setAxisScale(QwtPlot::xBottom, kEmptyStart_ms, kEmptyEnd_ms);
  // Few force labels: below the traces in a 768 px window the canvas is short and eight labels overlapped.
  setAxisMaxMajor(QwtPlot::yLeft, 4);
  for (int k = 0; k < 3; ++k) {
    auto* z = new QwtPlotZoneItem;  // owned by the plot
    z->setOrientation(Qt::Vertical);
    QColor fill = palette::kDeltaWindows[k];
    fill.setAlpha(40);
    z->setBrush(QBrush(fill));
    z->setPen(QPen(palette::kDeltaWindows[k], 0.0, Qt::NoPen));
    z->setItemAttribute(QwtPlotItem::AutoScale, false);
    z->setVisible(false);
    z->attach(this);
    m_zones[k] = z;
  }
  m_windowText = new QwtPlotTextLabel;
  m_windowText->setZ(40.0);  // above markers
  m_windowText->setMargin(6);
  m_windowText->setVisible(false);
  m_windowText->attach(this);
  setLegendToggles(true);
  connect(this, &PlotView::curveToggled, this, [this](const QString& id, bool on) {
    m_visible[id] = on;
    if (id == kOverlaysEntry) {
      applyVisibility();
      replot();
    }
  });
}

DeltaView::~DeltaView() = default;

void DeltaView::setDelta(MeasuredDelta delta, const BlowSignals& blow) {
  const Eigen::Index n = delta.t.size();
  if (delta.force.size() != n || delta.freeForce.size() != n || delta.delta.size() != n)
    throw std::invalid_argument("DeltaView::setDelta: t, force, freeForce and delta differ in size");
  if (!std::isfinite(blow.tMaxVelocity_s) || !std::isfinite(blow.travelTime_s))
    throw std::invalid_argument("DeltaView::setDelta: t_m and L/c must be finite");
  const auto t = share(delta.t);
  m_force = {t, share(delta.force)};
  m_free = {t, share(delta.freeForce)};
  m_delta = {t, share(delta.delta)};

  m_blowInfo = BlowSignals{};
  m_blowInfo.pile = blow.pile;
  m_blowInfo.tMaxVelocity_s = blow.tMaxVelocity_s;
  m_blowInfo.travelTime_s = blow.travelTime_s;
  m_blowInfo.impedance_Nspm = blow.impedance_Nspm;
  m_hasBlow = true;

  setVerticalMarker(kTMax, blow.tMaxVelocity_s * kMsPerS, QStringLiteral("t_m"), palette::kTMax, false,
                    Qt::AlignTop | Qt::AlignRight);
  setVerticalMarker(kTMaxPlus2L, (blow.tMaxVelocity_s + blow.twoLoverC()) * kMsPerS, QStringLiteral("t_m + 2L/c"),
                    palette::kTwoL, false, Qt::AlignTop | Qt::AlignRight);
  setTravelTimeAxis(blow.travelTime_s * kMsPerS);
  rebuildCurves();
  updateGuides();
  rescale();
}

void DeltaView::clear() {
  for (const QString& id : curveIds()) removeCurve(id);
  clearMarkers();
  m_force = m_free = m_delta = Series{};
  m_reduced.reset();
  m_error.reset();
  m_overlays.clear();
  m_windows.reset();
  for (QwtPlotZoneItem* z : m_zones) z->setVisible(false);
  m_windowText->setVisible(false);
  setAxisScale(QwtPlot::xBottom, kEmptyStart_ms, kEmptyEnd_ms);
  setTravelTimeAxis(0.0);
  m_hasBlow = false;
  replot();
}

void DeltaView::setGuideDepths(const std::vector<double>& depths_m) {
  m_guideDepths = depths_m;
  updateGuides();
  replot();
}

void DeltaView::setShowGuides(bool on) {
  m_showGuides = on;
  updateGuides();
  replot();
}

std::optional<double> DeltaView::guideTime(double depth_m) const {
  if (!m_hasBlow) return std::nullopt;
  const std::optional<double> tt = travelTimeTo(m_blowInfo.pile, depth_m);
  if (!tt) return std::nullopt;
  return m_blowInfo.tMaxVelocity_s + 2.0 * *tt;
}

std::optional<double> DeltaView::markerTime(const QString& id) const {
  const std::optional<double> x = markerValue(id);
  if (!x) return std::nullopt;
  return *x / kMsPerS;
}

void DeltaView::setReducedDelta(Eigen::VectorXd t_s, Eigen::VectorXd reduced_N) {
  checkSizes(t_s, reduced_N, "reduced");
  m_reduced = Series{share(t_s), share(reduced_N)};
  rebuildCurves();
  replot();
}

void DeltaView::setErrorDelta(Eigen::VectorXd t_s, Eigen::VectorXd error_N) {
  checkSizes(t_s, error_N, "error");
  m_error = Series{share(t_s), share(error_N)};
  rebuildCurves();
  replot();
}

void DeltaView::clearDerivedCurves() {
  m_reduced.reset();
  m_error.reset();
  removeCurve(QStringLiteral("Reduced"));
  removeCurve(QStringLiteral("Error"));
  replot();
}

void DeltaView::setMatchWindows(const MatchWindows& windows, const MatchQuality& quality) {
  m_windows = windows;
  m_quality = quality;
  const double bounds[3][2] = {
      {windows.e1Begin(), windows.e1End()}, {windows.e2Begin(), windows.e2End()}, {windows.e3Begin(), windows.e3End()}};
  for (int k = 0; k < 3; ++k) {
    m_zones[k]->setInterval(bounds[k][0] * kMsPerS, bounds[k][1] * kMsPerS);
    m_zones[k]->setVisible(true);
  }
  updateWindowText();
  replot();
}

void DeltaView::clearMatchWindows() {
  m_windows.reset();
  for (QwtPlotZoneItem* z : m_zones) z->setVisible(false);
  m_windowText->setVisible(false);
  replot();
}

void DeltaView::setSolutionSignals(const SolutionSignals& signals) {
  setErrorDelta(signals.t, signals.measuredForce_N - signals.computedForce_N);
  setMatchWindows(signals.windows, signals.quality);
  setGuideDepths(std::vector<double>(signals.elementDepth_m.data(),
                                     signals.elementDepth_m.data() + signals.elementDepth_m.size()));
}

std::optional<std::pair<double, double>> DeltaView::windowInterval(int k) const {
  if (!m_windows || k < 1 || k > 3) return std::nullopt;
  const QwtInterval i = m_zones[k - 1]->interval();
  return std::make_pair(i.minValue() / kMsPerS, i.maxValue() / kMsPerS);
}

QString DeltaView::windowsText() const {
  if (!m_windows) return {};
  const ViewUnits u(m_system);
  const double e[3] = {m_quality.e1, m_quality.e2, m_quality.e3};
  const double cr[3] = {m_quality.cr1, m_quality.cr2, m_quality.cr3};
  QStringList lines;
  for (int k = 0; k < 3; ++k)
    lines << QStringLiteral("E%1 = %2, CR%1 = %3 %4")
                 .arg(k + 1)
                 .arg(u.forceText(e[k]), u.forceText(cr[k]))
                 .arg(std::fabs(e[k]) <= cr[k] ? QStringLiteral("(met)") : QStringLiteral("(not met)"));
  return lines.join(QLatin1Char('\n'));
}

ResistanceDelta DeltaView::elementResistanceDelta(const ForwardModel& model, const SoilParameters& soil, int element) {
  if (soil.size() != model.elements()) throw std::invalid_argument("elementResistanceDelta: soil has the wrong size");
  if (element < 0 || element >= soil.size()) throw std::invalid_argument("elementResistanceDelta: no such element");
  SoilParameters one = SoilParameters::zeros(soil.size());
  one.ultimate_N(element) = soil.ultimate_N(element);
  one.quake_m(element) = soil.quake_m(element);
  one.damping_Nspm(element) = soil.damping_Nspm(element);
  // The pile mesh puts part of the lowest skin element on the toe mass, with the toe's quake: keep a valid one.
  const int toe = soil.size() - 1;
  if (element == toe - 1) one.quake_m(toe) = soil.quake_m(toe) > 0.0 ? soil.quake_m(toe) : soil.quake_m(element);
  const BlowSignals& b = model.blow();
  // The solver's clock starts at analysisStart() (<= 0) on the blow axis.
  const Eigen::VectorXd inputTime = b.t.array() - model.analysisStart();
  ResistanceDelta r = simulatedResistanceDelta(model.solver(), inputTime, b.acceleration, model.soilModel(one));
  r.t.array() += model.analysisStart();
  return r;
}

void DeltaView::setResistanceDeltaOverlay(int element, Eigen::VectorXd t_s, Eigen::VectorXd delta_N) {
  checkSizes(t_s, delta_N, "resistance delta");
  if (element < 0) throw std::invalid_argument("DeltaView: negative element");
  m_overlays[element] = Series{share(t_s), share(delta_N)};
  rebuildCurves();
  replot();
}

void DeltaView::showResistanceDeltas(const ForwardModel& model, const SoilParameters& soil,
                                     const std::vector<int>& elements) {
  std::map<int, Series> overlays;
  for (const int e : elements) {
    ResistanceDelta r = elementResistanceDelta(model, soil, e);
    overlays[e] = Series{share(r.t), share(r.delta)};
  }
  clearResistanceDeltaOverlays();
  m_overlays = std::move(overlays);
  rebuildCurves();
  replot();
}

void DeltaView::showModelCurves(const ForwardModel& model, const SoilParameters& soil) {
  ThesisResult curves = ThesisRoutine(model).initialCurves();
  std::vector<int> loaded;
  for (int e = 0; e < soil.size(); ++e)
    if (soil.ultimate_N(e) > 0.0) loaded.push_back(e);
  m_reduced = Series{share(curves.t), share(curves.reducedDelta)};
  showResistanceDeltas(model, soil, loaded);  // rebuilds and replots
}

void DeltaView::clearResistanceDeltaOverlays() {
  for (const auto& [e, s] : m_overlays) removeCurve(kOverlayPrefix + QString::number(e));
  removeCurve(kOverlaysEntry);
  m_overlays.clear();
  replot();
}

std::vector<int> DeltaView::overlayElements() const {
  std::vector<int> out;
  for (const auto& [e, s] : m_overlays) out.push_back(e);
  return out;
}

void DeltaView::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  rebuildCurves();
  updateWindowText();
  rescale();
}

void DeltaView::rebuildCurves() {
  const ViewUnits u(m_system);
  setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("\u0394, F"), u.forceName);
  const SeriesMap ms = ViewUnits::msMap();
  const SeriesMap f = u.forceMap();
  auto draw = [&](const QString& id, const QString& title, const Series& s, const QPen& pen) {
    if (s.t && s.y) setCurve(id, title, new EigenSeriesData(s.t, s.y, ms, f), pen);
  };
  draw(QStringLiteral("F"), QStringLiteral("F"), m_force, QPen(palette::kForce, 1.0));
  draw(QStringLiteral("Ffree"), QStringLiteral("F_free (A3.18)"), m_free, QPen(palette::kFreeForce, 1.0, Qt::DashLine));
  draw(QStringLiteral("Delta"), QStringLiteral("\u0394 = F \u2212 F_free"), m_delta, QPen(palette::kBlack, 2.0));
  if (m_reduced)
    draw(QStringLiteral("Reduced"), QStringLiteral("Reduced \u0394 (A3.65)"), *m_reduced,
         QPen(palette::kPurple, 1.5, Qt::DashDotLine));
  if (m_error)
    draw(QStringLiteral("Error"), QStringLiteral("Error \u0394 = F \u2212 F_computed"), *m_error,
         QPen(palette::kRed, 1.5));
  std::size_t k = 0;
  for (const auto& [e, s] : m_overlays) {
    const QString id = kOverlayPrefix + QString::number(e);
    draw(id, QStringLiteral("Resistance \u0394, element %1").arg(e + 1), s,
         QPen(palette::kOverlays[k++ % std::size(palette::kOverlays)], 1.2, Qt::DotLine));
    curve(id)->setItemAttribute(QwtPlotItem::Legend, false);
    updateLegend(curve(id));  // Qwt 6.1 updates a legend only for items that have the attribute
  }
  // One legend entry for all of them: one per element would take the plot's height at 1366 x 768.
  if (m_overlays.empty()) {
    removeCurve(kOverlaysEntry);
  } else {
    QwtPlotCurve* entry = setCurve(kOverlaysEntry, QStringLiteral("Resistance \u0394 \u00d7 %1").arg(m_overlays.size()),
                                   new EigenSeriesData(Eigen::VectorXd(), Eigen::VectorXd()),
                                   QPen(palette::kOverlays[0], 1.2, Qt::DotLine));
    entry->setItemAttribute(QwtPlotItem::AutoScale, false);
  }
  applyVisibility();
}

void DeltaView::applyVisibility() {
  const auto shown = [this](const QString& id, bool byDefault) {
    const auto it = m_visible.find(id);
    return it != m_visible.end() ? it->second : byDefault;
  };
  // Single-element overlays are many and thin: shown on request, all together.
  const bool overlays = shown(kOverlaysEntry, false);
  for (const QString& id : curveIds())
    setCurveVisible(id, id == kOverlaysEntry || id.startsWith(kOverlayPrefix) ? overlays : shown(id, true));
}

void DeltaView::updateGuides() {
  for (const QString& id : markerIds())
    if (id.startsWith(kGuidePrefix)) removeMarker(id);
  if (!m_showGuides || !m_hasBlow) return;
  int k = 0;
  for (std::size_t i = 0; i < m_guideDepths.size(); ++i) {
    const std::optional<double> ti = guideTime(m_guideDepths[i]);
    if (!ti) continue;
    // Guides can be a millimetre apart: the element numbers sit at the bottom, clear of the
    // t_m / 2L/c labels at the top.
    const QString id = kGuidePrefix + QString::number(k++);
    setVerticalMarker(id, *ti * kMsPerS, QString::number(i + 1), palette::kGuide, false,
                      Qt::AlignBottom | Qt::AlignRight);
  }
}

void DeltaView::updateWindowText() {
  if (!m_windows) return;
  const ViewUnits u(m_system);
  const double e[3] = {m_quality.e1, m_quality.e2, m_quality.e3};
  const double cr[3] = {m_quality.cr1, m_quality.cr2, m_quality.cr3};
  const char* spans[3] = {"t<sub>2</sub>\u2013t<sub>n\u22121</sub>", "t<sub>n\u22121</sub>\u2013t<sub>n</sub>",
                          "t<sub>n</sub>\u2013t<sub>f</sub>"};
  QString html = QStringLiteral("<table cellspacing='0' cellpadding='1'>");
  for (int k = 0; k < 3; ++k) {
    const bool met = std::fabs(e[k]) <= cr[k];
    html += QStringLiteral(
                "<tr><td><span style='color:%1'>\u25a0</span> E%2 (%3)</td><td align='right'>&nbsp;%4</td>"
                "<td>&nbsp;|&nbsp;CR%2 = %5</td><td style='color:%6'>&nbsp;%7</td></tr>")
                .arg(palette::kDeltaWindows[k].name())
                .arg(k + 1)
                .arg(QString::fromUtf8(spans[k]), u.forceText(e[k]), u.forceText(cr[k]),
                     (met ? palette::kCriterionMet : palette::kCriterionNotMet).name(),
                     met ? QStringLiteral("\u2713") : QStringLiteral("\u2717"));
  }
  html += QStringLiteral("</table>");
  QwtText text(html, QwtText::RichText);
  text.setRenderFlags(Qt::AlignRight | Qt::AlignBottom);
  text.setBackgroundBrush(QBrush(palette::kBoxUnderlay));
  text.setBorderPen(QPen(palette::kSilver));
  m_windowText->setText(text);
  m_windowText->setVisible(true);
}

}  // namespace dm
