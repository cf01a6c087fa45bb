#include "widgets/MatchView.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <QFont>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"
#include "widgets/ViewUnits.h"

namespace dm {

const QString MatchView::kPicked = QStringLiteral("picked");

namespace {

using palette::kBlack;
using palette::kBlue;
using palette::kGreen;
using palette::kGrey;
using palette::kOrange;
using palette::kPurple;
using palette::kRed;

using Shared = std::shared_ptr<const Eigen::VectorXd>;

//! A member array of the shared signals, sharing their ownership (no copy).
Shared member(const std::shared_ptr<const SolutionSignals>& s, const Eigen::VectorXd SolutionSignals::*field) {
  return Shared(s, &((*s).*field));
}

//! Pile force at the profile nodes for every sample of the model's matching window: the top force (the
//! engine's computed force), the springs between the pile masses (compression positive, at the element
//! boundaries) and the toe, where the pile force is the toe's soil resistance S + D.
Eigen::MatrixXd pileForceProfile(const ForwardModel& model, const SolverResult& r, const Eigen::VectorXd& top) {
  const auto& t = model.time();
  const double dt = r.t.size() > 1 ? r.t(1) - r.t(0) : 1.0;
  const int masses = static_cast<int>(r.u.rows());
  const int springs = static_cast<int>(r.springForce.rows());
  Eigen::MatrixXd p(springs + 2, t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    p(0, k) = top(k);
    for (int j = 0; j < springs; ++j) p(j + 1, k) = model.historyAt(r.springForce, j, t(k), dt);
    p(springs + 1, k) =
        model.historyAt(r.staticSoil, masses - 1, t(k), dt) + model.historyAt(r.dampingSoil, masses - 1, t(k), dt);
  }
  return p;
}

//! Steps over the soil elements: value v_e on [depth_{e-1}, depth_e] as (x = value, y = depth) points.
void depthSteps(const Eigen::VectorXd& depth, const Eigen::VectorXd& v, Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const Eigen::Index n = depth.size();
  x.resize(2 * n);
  y.resize(2 * n);
  for (Eigen::Index e = 0; e < n; ++e) {
    x(2 * e) = x(2 * e + 1) = v(e);
    y(2 * e) = e == 0 ? 0.0 : depth(e - 1);
    y(2 * e + 1) = depth(e);
  }
}

}  // namespace

MatchView::MatchView(QWidget* parent) : QWidget(parent) {
  m_force = new PlotView(this);
  m_waves = new PlotView(this);
  m_profilePlot = new PlotView(this);
  m_displacement = new PlotView(this);
  setBoldTitle(*m_force, QStringLiteral("Measured and computed top force"));
  setBoldTitle(*m_waves, QStringLiteral("Z\u00b7v and wave up"));  // short: the plot is narrow at 1366 px
  setBoldTitle(*m_profilePlot, QStringLiteral("Forces in the pile"));
  setBoldTitle(*m_displacement, QStringLiteral("Displacement (Fig. 3.4)"));  // the legend names top, middle, toe
  m_profilePlot->axisScaleEngine(QwtPlot::yLeft)->setAttribute(QwtScaleEngine::Inverted, true);
  // Force ticks of four digits: at 1366 x 768 PlotView's 12 ticks ran into each other in this narrow plot.
  m_profilePlot->setAxisMaxMajor(QwtPlot::xBottom, 5);
  m_slider = new QSlider(Qt::Horizontal, this);
  m_slider->setEnabled(false);
  m_readout = new QLabel(this);
  m_readout->setAlignment(Qt::AlignCenter);

  auto* pick = new QHBoxLayout;
  pick->addWidget(new QLabel(tr("Time:"), this));
  pick->addWidget(m_slider, 1);
  auto* upper = new QHBoxLayout;
  upper->addWidget(m_force, 3);
  upper->addWidget(m_waves, 2);
  auto* lower = new QHBoxLayout;
  lower->addWidget(m_profilePlot, 2);
  lower->addWidget(m_displacement, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(upper, 3);
  layout->addLayout(pick);
  layout->addWidget(m_readout);
  layout->addLayout(lower, 3);

  connect(m_slider, &QSlider::valueChanged, this, &MatchView::setTimeIndex);
  // One time axis for the force and the waves side by side: a zoom or pan of the force plot moves both.
  connect(m_force->axisWidget(QwtPlot::xBottom), &QwtScaleWidget::scaleDivChanged, this,
          &MatchView::followForceTimeAxis);
  connect(m_force, &PlotView::markerMoved, this, [this](const QString& id, double x_ms) {
    if (id != kPicked || !m_sig || m_sig->t.size() == 0) return;
    const Eigen::VectorXd& t = m_sig->t;
    const double ts = x_ms * units::ms;
    const auto it = std::lower_bound(t.data(), t.data() + t.size(), ts);
    int k = static_cast<int>(it - t.data());
    if (k > 0 && (k == t.size() || ts - t(k - 1) < t(k) - ts)) --k;
    setTimeIndex(k);
  });
  setAxisLabels();
}

MatchView::~MatchView() = default;

void MatchView::setSolution(const BlowSignals& blow, const Solution& solution, const ForwardModelParams& params) {
  // One solver run on the GUI thread: the signals keep only the extremes along the pile, and the profile
  // takes the histories of the same run.
  const ForwardModel model(blow, params);
  SolverResult r;
  auto sig = std::make_shared<const SolutionSignals>(simulateSolution(model, solution, &r));
  Eigen::MatrixXd profile = pileForceProfile(model, r, sig->computedForce_N);
  const LumpedPile& pile = model.pile();
  Eigen::VectorXd depth(profile.rows());
  depth(0) = 0.0;
  for (Eigen::Index j = 1; j + 1 < depth.size(); ++j) depth(j) = pile.depth_m(j - 1);
  depth(depth.size() - 1) = blow.pile.length();
  m_sig = std::move(sig);
  m_profile = std::move(profile);
  m_profileDepth = std::move(depth);
  m_length_m = blow.pile.length();
  rebuild();
}

void MatchView::setSignals(SolutionSignals signals) {
  m_sig = std::make_shared<const SolutionSignals>(std::move(signals));
  m_profile.resize(0, 0);
  m_profileDepth.resize(0);
  m_length_m = m_sig->elementDepth_m.size() ? m_sig->elementDepth_m(m_sig->elementDepth_m.size() - 1) : 0.0;
  rebuild();
}

void MatchView::clear() {
  m_sig.reset();
  m_overlay.reset();
  m_overlayName.clear();
  m_profile.resize(0, 0);
  m_profileDepth.resize(0);
  for (PlotView* p : {m_force, m_waves, m_profilePlot, m_displacement}) {
    for (const QString& id : p->curveIds()) p->removeCurve(id);
    p->clearMarkers();
    p->replot();
  }
  m_slider->setEnabled(false);
  m_readout->clear();
}

void MatchView::setOverlay(const QString& name, const SolutionSignals& other) {
  m_overlay = std::make_shared<const SolutionSignals>(other);
  m_overlayName = name;
  rebuild();
}

void MatchView::setOverlay(const QString& name, const BlowSignals& blow, const Solution& solution,
                           const ForwardModelParams& params) {
  setOverlay(name, simulateSolution(blow, solution, params));
}

void MatchView::clearOverlay() {
  m_overlay.reset();
  m_overlayName.clear();
  m_force->removeCurve(QStringLiteral("overlay"));
  m_force->replot();
}

double MatchView::pickedTime_s() const {
  if (!m_sig || m_sig->t.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  return m_sig->t(m_index);
}

Eigen::VectorXd MatchView::profileForce_N(int k) const {
  if (!hasProfile() || k < 0 || k >= m_profile.cols()) return {};
  return m_profile.col(k);
}

QString MatchView::readoutText() const { return m_readout->text(); }

void MatchView::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  setAxisLabels();
  if (m_sig) rebuild();
}

void MatchView::setAxisLabels() {
  const ViewUnits u(m_system);
  m_force->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"),
                             m_showWaves ? QStringLiteral("F, Z\u00b7v, WU") : QStringLiteral("F, Z\u00b7v"),
                             u.forceName);
  m_waves->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("Z\u00b7v, WU"), u.forceName);
  m_profilePlot->setAxisQuantities(QStringLiteral("force in the pile"), u.forceName,
                                   QStringLiteral("depth below gauges"), u.depthName);
  m_displacement->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("displacement"),
                                    u.smallName);
}

void MatchView::rebuild() {
  setAxisLabels();
  const ViewUnits u(m_system);
  const SeriesMap ms = ViewUnits::msMap();
  const auto& s = m_sig;
  const Shared t = member(s, &SolutionSignals::t);
  m_force->setCurve(QStringLiteral("measured"), QStringLiteral("F measured"),
                    new EigenSeriesData(t, member(s, &SolutionSignals::measuredForce_N), ms, u.forceMap()),
                    QPen(kBlue, 1.5));
  m_force->setCurve(QStringLiteral("computed"), QStringLiteral("F computed (MQ %1)").arg(s->quality.quality, 0, 'f', 4),
                    new EigenSeriesData(t, member(s, &SolutionSignals::computedForce_N), ms, u.forceMap()),
                    QPen(kRed, 1.5, Qt::DashLine));
  m_force->setCurve(QStringLiteral("Zv"), QStringLiteral("Z\u00b7v measured"),
                    new EigenSeriesData(t, member(s, &SolutionSignals::measuredZv_N), ms, u.forceMap()),
                    QPen(kGreen, 1.0));
  if (m_overlay) {
    m_force->setCurve(QStringLiteral("overlay"), QStringLiteral("F computed \u2014 %1").arg(m_overlayName),
                      new EigenSeriesData(member(m_overlay, &SolutionSignals::t),
                                          member(m_overlay, &SolutionSignals::computedForce_N), ms, u.forceMap()),
                      QPen(kPurple, 1.5, Qt::DashDotLine));
  }
  updateWaves();
  updateWavesPlot();
  const MatchWindows& w = s->windows;
  for (PlotView* p : {m_force, m_waves, m_displacement}) {
    p->setVerticalMarker(QStringLiteral("t_m"), w.tm / units::ms, QStringLiteral("t_m"), kGreen, false,
                         Qt::AlignTop | Qt::AlignRight);
    p->setVerticalMarker(QStringLiteral("t_m+2L/c"), w.ti(w.elements) / units::ms, QStringLiteral("t_m + 2L/c"),
                         kOrange, false, Qt::AlignTop | Qt::AlignRight);
    p->setTravelTimeAxis(w.travelTime / units::ms);
  }

  m_displacement->setCurve(QStringLiteral("top"), QStringLiteral("top"),
                           new EigenSeriesData(t, member(s, &SolutionSignals::topDisplacement_m), ms, u.smallMap()),
                           QPen(kBlue, 1.5));
  m_displacement->setCurve(QStringLiteral("middle"), QStringLiteral("middle"),
                           new EigenSeriesData(t, member(s, &SolutionSignals::middleDisplacement_m), ms, u.smallMap()),
                           QPen(kGreen, 1.5, Qt::DashLine));
  m_displacement->setCurve(QStringLiteral("toe"), QStringLiteral("toe"),
                           new EigenSeriesData(t, member(s, &SolutionSignals::toeDisplacement_m), ms, u.smallMap()),
                           QPen(kRed, 1.5));

  Eigen::VectorXd x, y;
  depthSteps(s->elementDepth_m, s->maxCompression_N, x, y);
  m_profilePlot->setCurve(QStringLiteral("maxCompression"), QStringLiteral("max compression"),
                          new EigenSeriesData(x, y, u.forceMap(), u.depthMap()), QPen(kGrey, 1.0, Qt::DashLine));
  depthSteps(s->elementDepth_m, s->maxTension_N, x, y);
  m_profilePlot->setCurve(QStringLiteral("maxTension"), QStringLiteral("max tension"),
                          new EigenSeriesData(x, y, u.forceMap(), u.depthMap()), QPen(kPurple, 1.0, Qt::DotLine));

  const int samples = static_cast<int>(s->t.size());
  {
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, std::max(0, samples - 1));
    m_slider->setEnabled(samples > 0);
  }
  m_index = std::clamp(m_index, 0, std::max(0, samples - 1));
  if (samples > 0 && m_index == 0) {
    // Start at t_m + 2L/c, where the resistance has just been mobilized along the whole pile.
    const double target = w.ti(w.elements);
    while (m_index + 1 < samples && s->t(m_index) < target) ++m_index;
  }
  {
    const QSignalBlocker block(m_slider);
    m_slider->setValue(m_index);
  }
  updatePicked();
  m_waves->rescale();
  m_force->rescale();
  followForceTimeAxis();
  m_displacement->rescale();
  m_profilePlot->rescale();
}

void MatchView::setShowWaves(bool on) {
  if (on == m_showWaves) return;
  m_showWaves = on;
  setAxisLabels();
  if (!m_sig) return;
  updateWaves();
  m_force->rescale();
}

void MatchView::updateWaves() {
  static const QString kMeasured = QStringLiteral("WU_measured");
  static const QString kComputed = QStringLiteral("WU_computed");
  if (!m_showWaves || !m_sig || m_sig->t.size() == 0) {
    m_force->removeCurve(kMeasured);
    m_force->removeCurve(kComputed);
    return;
  }
  const ViewUnits u(m_system);
  const Shared t = member(m_sig, &SolutionSignals::t);
  // Measured WU in the traces' WU colour (solid: the overlay is dash-dotted), computed WU dashed as in the
  // 'waves' figure.
  m_force->setCurve(kMeasured, QStringLiteral("WU = (F \u2212 Z\u00b7v)/2 measured"),
                    new EigenSeriesData(t, std::make_shared<const Eigen::VectorXd>(m_sig->measuredWaveUp_N()),
                                        ViewUnits::msMap(), u.forceMap()),
                    QPen(kPurple, 1.4));
  m_force->setCurve(kComputed, QStringLiteral("WU computed"),
                    new EigenSeriesData(t, std::make_shared<const Eigen::VectorXd>(m_sig->computedWaveUp_N()),
                                        ViewUnits::msMap(), u.forceMap()),
                    QPen(kOrange, 1.5, Qt::DashLine));
}

void MatchView::updateWavesPlot() {
  const ViewUnits u(m_system);
  const SeriesMap ms = ViewUnits::msMap();
  const Shared t = member(m_sig, &SolutionSignals::t);
  m_waves->setCurve(QStringLiteral("Zv_measured"), QStringLiteral("Z\u00b7v measured"),
                    new EigenSeriesData(t, member(m_sig, &SolutionSignals::measuredZv_N), ms, u.forceMap()),
                    QPen(kGreen, 1.5));
  // Signals without the computed top motion (setSignals from an older caller) draw the measured Z v only.
  if (m_sig->computedZv_N.size() == m_sig->t.size())
    m_waves->setCurve(QStringLiteral("Zv_computed"), QStringLiteral("Z\u00b7v computed"),
                      new EigenSeriesData(t, member(m_sig, &SolutionSignals::computedZv_N), ms, u.forceMap()),
                      QPen(kRed, 1.2, Qt::DashLine));
  else
    m_waves->removeCurve(QStringLiteral("Zv_computed"));
  m_waves->setCurve(
      QStringLiteral("WU_measured"), QStringLiteral("WU measured"),
      new EigenSeriesData(t, std::make_shared<const Eigen::VectorXd>(m_sig->measuredWaveUp_N()), ms, u.forceMap()),
      QPen(kPurple, 1.4));
  m_waves->setCurve(
      QStringLiteral("WU_computed"), QStringLiteral("WU computed"),
      new EigenSeriesData(t, std::make_shared<const Eigen::VectorXd>(m_sig->computedWaveUp_N()), ms, u.forceMap()),
      QPen(kOrange, 1.5, Qt::DashLine));
}

void MatchView::followForceTimeAxis() {
  m_waves->setAxisScaleDiv(QwtPlot::xBottom, m_force->axisScaleDiv(QwtPlot::xBottom));
  m_waves->replot();
}

void MatchView::setTimeIndex(int k) {
  if (!m_sig || m_sig->t.size() == 0) return;
  m_index = std::clamp(k, 0, static_cast<int>(m_sig->t.size()) - 1);
  if (m_slider->value() != m_index) {
    const QSignalBlocker block(m_slider);
    m_slider->setValue(m_index);
  }
  updatePicked();
  m_force->replot();
  m_waves->replot();
  m_displacement->replot();
  m_profilePlot->replot();
  Q_EMIT timePicked(m_sig->t(m_index));
}

void MatchView::updatePicked() {
  if (!m_sig || m_sig->t.size() == 0) return;
  const ViewUnits u(m_system);
  const SolutionSignals& s = *m_sig;
  const int k = m_index;
  const double t_ms = s.t(k) / units::ms;
  m_force->setVerticalMarker(kPicked, t_ms, QStringLiteral("t"), kBlack, true, Qt::AlignBottom | Qt::AlignRight);
  m_waves->setVerticalMarker(kPicked, t_ms, QStringLiteral("t"), kBlack, false, Qt::AlignBottom | Qt::AlignRight);
  m_displacement->setVerticalMarker(kPicked, t_ms, QStringLiteral("t"), kBlack, false,
                                    Qt::AlignBottom | Qt::AlignRight);
  if (hasProfile())
    m_profilePlot->setCurve(QStringLiteral("force"), QStringLiteral("pile force at t = %1 ms").arg(t_ms, 0, 'f', 2),
                            new EigenSeriesData(m_profile.col(k), m_profileDepth, u.forceMap(), u.depthMap()),
                            QPen(kBlue, 2.0));
  QString text = QStringLiteral("t = %1 ms   |   toe velocity = %2 %3   |   F top = %4")
                     .arg(t_ms, 0, 'f', 2)
                     .arg(s.toeVelocity_mps(k) / u.velocity, 0, 'f', 3)
                     .arg(u.velocityName, u.forceText(s.computedForce_N(k)));
  if (hasProfile()) text += QStringLiteral("   |   F toe = %1").arg(u.forceText(m_profile(m_profile.rows() - 1, k)));
  m_readout->setText(text);
}

}  // namespace dm
