#include "widgets/RunMonitorView.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <qwt_plot_curve.h>
#include <qwt_plot_zoomer.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <QBrush>
#include <QFont>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "widgets/EigenSeriesData.h"
#include "widgets/MatchRunner.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"
#include "widgets/ViewUnits.h"

namespace dm {

namespace {

using palette::kBlue;
using palette::kGrey;
using palette::kRed;

QString distributionName(int d) {
  switch (d) {
    case 1:
      return QStringLiteral("toe damping");
    case 2:
      return QStringLiteral("uniform skin damping");
    case 3:
      return QStringLiteral("one skin damper + toe");
    default:
      return QStringLiteral("combination");
  }
}

Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

RunMonitorView::RunMonitorView(QWidget* parent) : QWidget(parent) {
  m_forcePlot = new PlotView(this);
  m_errorPlot = new PlotView(this);
  m_criteriaPlot = new PlotView(this);
  // Compact titles, the run's detail on a second line: at 1366x768 the three plots share 790 px and the
  // one-line titles were cut at both ends (issue #20).
  setBoldTitle(*m_forcePlot, QStringLiteral("Top force"), TitleSize::Compact);
  setBoldTitle(*m_errorPlot, QStringLiteral("Error Delta"), TitleSize::Compact);
  setBoldTitle(*m_criteriaPlot, QStringLiteral("|E1|, |E2|, |E3|\nby analysis (A3.74)"), TitleSize::Compact);
  m_errorPlot->setHorizontalMarker(QStringLiteral("zero"), 0.0, QString(), kGrey);
  m_status = new QLabel(this);
  m_status->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  m_status->setTextFormat(Qt::PlainText);
  m_status->setMinimumWidth(280);
  m_progress = new QProgressBar(this);
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_progress->setTextVisible(true);
  m_cancel = new QPushButton(tr("Cancel"), this);
  m_cancel->setEnabled(false);
  connect(m_cancel, &QPushButton::clicked, this, &RunMonitorView::cancelRequested);

  m_timer = new QTimer(this);
  m_timer->setSingleShot(true);
  m_timer->setInterval(kReplotInterval_ms);
  connect(m_timer, &QTimer::timeout, this, [this] {
    if (!m_pending) return;  // quiet: the next snapshot is drawn at once
    draw();
    m_timer->start();
  });

  auto* grid = new QGridLayout;
  grid->addWidget(m_forcePlot, 0, 0);
  grid->addWidget(m_errorPlot, 0, 1);
  grid->addWidget(m_criteriaPlot, 1, 0);
  grid->addWidget(m_status, 1, 1);
  grid->setColumnStretch(0, 1);
  grid->setColumnStretch(1, 1);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(m_progress, 1);
  bottom->addWidget(m_cancel);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(grid, 1);
  layout->addLayout(bottom);
  applyUnits();
}

RunMonitorView::~RunMonitorView() = default;

void RunMonitorView::setBlow(const BlowSignals& blow, const ForwardModelParams& params) {
  m_model = std::make_unique<ForwardModel>(blow, params);
  for (PlotView* p : {m_forcePlot, m_errorPlot}) p->setTravelTimeAxis(blow.travelTime_s / units::ms);
}

void RunMonitorView::attach(MatchRunner* runner) {
  connect(runner, &MatchRunner::started, this, [this] { setRunning(true); });
  connect(runner, &MatchRunner::snapshotPosted, this, &RunMonitorView::addSnapshot);
  connect(runner, &MatchRunner::progressChanged, this, &RunMonitorView::setProgress);
  connect(runner, &MatchRunner::finished, this, [this] { setRunning(false); });
  connect(runner, &MatchRunner::failed, this, [this](const QString& message) {
    setRunning(false);
    m_status->setText(tr("Failed: %1").arg(message));
  });
  connect(this, &RunMonitorView::cancelRequested, runner, &MatchRunner::cancel);
}

void RunMonitorView::reset() {
  m_timer->stop();
  m_pending.reset();
  m_current.reset();
  m_shownData.reset();
  m_hSeq.clear();
  m_hE1.clear();
  m_hE2.clear();
  m_hE3.clear();
  m_received = m_shown = 0;
  for (PlotView* p : {m_forcePlot, m_errorPlot, m_criteriaPlot}) {
    for (const QString& id : p->curveIds()) p->removeCurve(id);
    p->replot();
  }
  m_progress->setValue(0);
  m_status->clear();
}

void RunMonitorView::addSnapshot(const dm::MatchSnapshotPtr& snapshot) {
  if (!snapshot) return;
  ++m_received;
  m_pending = snapshot;
  // The criteria history is cheap for thesis snapshots (the engine computed E1-E3); keep every one.
  if (const ThesisSnapshot* t = snapshot->thesis()) {
    m_hSeq.push_back(snapshot->sequence);
    m_hE1.push_back(std::fabs(t->quality.e1));
    m_hE2.push_back(std::fabs(t->quality.e2));
    m_hE3.push_back(std::fabs(t->quality.e3));
    m_lastQuality = t->quality;
  }
  // Leading edge: after a quiet interval the snapshot is drawn at once; then at most one replot per
  // interval, always of the latest snapshot (the timer draws whatever is pending when it fires).
  if (m_timer->isActive()) return;
  draw();
  m_timer->start();
}

void RunMonitorView::setProgress(double fraction, const QString& message) {
  m_progress->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000.0)));
  m_progress->setFormat(message.isEmpty() ? QStringLiteral("%p%") : message + QStringLiteral(" \u2014 %p%"));
}

void RunMonitorView::setRunning(bool running) {
  m_cancel->setEnabled(running);
  if (running) {
    reset();
  } else {
    flush();
  }
}

void RunMonitorView::flush() {
  if (!m_pending) return;
  m_timer->stop();
  draw();
}

QString RunMonitorView::statusText() const { return m_status->text(); }

void RunMonitorView::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  applyUnits();
}

std::optional<RunMonitorView::Shown> RunMonitorView::analyse(const MatchSnapshot& s) const {
  Shown out;
  const ViewUnits u(m_system);
  if (const ThesisSnapshot* t = s.thesis()) {
    out.t = t->t;
    out.error = t->errorDelta;
    // The routine's Error Delta is measured - computed (time-averaged, A3.7), so computed = measured - error.
    if (m_model && m_model->measuredForce().size() == t->errorDelta.size())
      out.computed = m_model->measuredForce() - t->errorDelta;
    out.quality = t->quality;
    out.title = QStringLiteral("Error Delta \u2014 distribution %1, cycle %2").arg(t->distribution).arg(t->cycle);
    out.status = QStringLiteral("Thesis routine, analysis %1\ndistribution %2 (%3), cycle %4\nS_o = %5")
                     .arg(s.sequence)
                     .arg(t->distribution)
                     .arg(distributionName(t->distribution))
                     .arg(t->cycle)
                     .arg(u.forceText(t->soil.totalUltimate(), 1));
  } else if (const OptimizerSnapshot* o = s.optimizer()) {
    // The optimizer posts only its soil: analyse it once here, for the snapshots that are drawn.
    if (!m_model || o->soil.size() != m_model->elements()) return std::nullopt;
    out.t = m_model->time();
    out.computed = m_model->simulateForce(m_model->soilModel(o->soil));
    if (out.computed.size() != out.t.size()) return std::nullopt;
    out.error = m_model->measuredForce() - out.computed;
    out.quality = evaluateMatch(out.t, m_model->measuredForce(), out.computed, m_model->windows());
    out.title = QStringLiteral("Error Delta \u2014 optimizer start %1, iteration %2").arg(o->start).arg(o->iteration);
    out.status = QStringLiteral("Optimizer, analysis %1\nstart %2, iteration %3, RMS misfit %4 %\nS_o = %5")
                     .arg(s.sequence)
                     .arg(o->start)
                     .arg(o->iteration)
                     .arg(100.0 * o->rmsMisfit, 0, 'f', 2)
                     .arg(u.forceText(o->soil.totalUltimate(), 1));
  } else {
    return std::nullopt;
  }
  return out;
}

void RunMonitorView::draw() {
  if (!m_pending) return;
  MatchSnapshotPtr snap = std::move(m_pending);
  m_pending.reset();
  std::optional<Shown> shown = analyse(*snap);
  if (!shown) return;
  if (snap->optimizer()) {
    m_hSeq.push_back(snap->sequence);
    m_hE1.push_back(std::fabs(shown->quality.e1));
    m_hE2.push_back(std::fabs(shown->quality.e2));
    m_hE3.push_back(std::fabs(shown->quality.e3));
    m_lastQuality = shown->quality;
  }
  m_current = std::move(snap);
  m_shownData = std::move(shown);
  ++m_shown;
  applyUnits();
}

void RunMonitorView::applyUnits() {
  const ViewUnits u(m_system);
  m_forcePlot->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("F"), u.forceName);
  m_errorPlot->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("\u0394_e"), u.forceName);
  m_criteriaPlot->setAxisQuantities(QStringLiteral("analysis"), QString(), QStringLiteral("|E|"), u.forceName);
  drawHistory();
  if (!m_shownData) return;
  const Shown& s = *m_shownData;
  const SeriesMap ms = ViewUnits::msMap();
  if (m_model && m_model->measuredForce().size() == m_model->time().size())
    m_forcePlot->setCurve(QStringLiteral("measured"), QStringLiteral("F measured"),
                          new EigenSeriesData(m_model->time(), m_model->measuredForce(), ms, u.forceMap()),
                          QPen(kBlue, 1.5));
  if (s.computed.size() == s.t.size() && s.t.size() > 0)
    m_forcePlot->setCurve(QStringLiteral("computed"),
                          QStringLiteral("F computed (analysis %1)").arg(m_current->sequence),
                          new EigenSeriesData(s.t, s.computed, ms, u.forceMap()), QPen(kRed, 1.5, Qt::DashLine));
  m_errorPlot->setCurve(QStringLiteral("error"), QStringLiteral("measured \u2212 computed"),
                        new EigenSeriesData(s.t, s.error, ms, u.forceMap()), QPen(kRed, 1.5));
  setBoldTitle(*m_errorPlot, QString(s.title).replace(QStringLiteral(" \u2014 "), QStringLiteral("\n")),
               TitleSize::Compact);
  const MatchQuality& q = s.quality;
  QString text = s.status;
  const double e[3] = {q.e1, q.e2, q.e3};
  const double cr[3] = {q.cr1, q.cr2, q.cr3};
  for (int k = 0; k < 3; ++k)
    text += QStringLiteral("\nE%1 = %2   CR%1 = %3   %4")
                .arg(k + 1)
                .arg(u.forceText(e[k]), u.forceText(cr[k]),
                     std::fabs(e[k]) <= cr[k] ? QStringLiteral("met") : QStringLiteral("not met"));
  text += QStringLiteral("\nmatch quality MQ = %1").arg(q.quality, 0, 'f', 4);
  m_status->setText(text);
  m_forcePlot->rescale();
  m_errorPlot->rescale();
}

void RunMonitorView::drawHistory() {
  const ViewUnits u(m_system);
  if (!m_hSeq.empty()) {
    const Eigen::VectorXd x = toVector(m_hSeq);
    const std::vector<double>* ys[3] = {&m_hE1, &m_hE2, &m_hE3};
    for (int k = 0; k < 3; ++k) {
      QwtPlotCurve* c = m_criteriaPlot->setCurve(QStringLiteral("E%1").arg(k + 1), QStringLiteral("|E%1|").arg(k + 1),
                                                 new EigenSeriesData(x, toVector(*ys[k]), {}, u.forceMap()),
                                                 QPen(palette::kCriteria[k], 1.5));
      if (c->symbol() == nullptr)
        c->setSymbol(
            new QwtSymbol(QwtSymbol::Ellipse, QBrush(palette::kCriteria[k]), QPen(palette::kCriteria[k]), QSize(5, 5)));
    }
    const double cr[3] = {m_lastQuality.cr1, m_lastQuality.cr2, m_lastQuality.cr3};
    for (int k = 0; k < 3; ++k)
      m_criteriaPlot->setHorizontalMarker(QStringLiteral("CR%1").arg(k + 1), cr[k] / u.force,
                                          QStringLiteral("CR%1").arg(k + 1), palette::kCriteria[k],
                                          Qt::AlignTop | Qt::AlignLeft);
  }
  m_criteriaPlot->rescale();
  if (m_hSeq.empty()) return;
  // Markers do not autoscale: keep the largest limit CR3 in view, so that |E| reads against all three.
  double top = m_lastQuality.cr3;
  for (const auto* v : {&m_hE1, &m_hE2, &m_hE3}) top = std::max(top, *std::max_element(v->begin(), v->end()));
  m_criteriaPlot->setAxisScale(QwtPlot::yLeft, 0.0, 1.1 * top / u.force);
  // Analyses are counted: whole-number ticks.
  const double first = m_hSeq.front(), last = std::max(m_hSeq.back(), first + 1.0);
  m_criteriaPlot->setAxisScale(QwtPlot::xBottom, first, last, std::max(1.0, std::ceil((last - first) / 10.0)));
  m_criteriaPlot->replot();
  m_criteriaPlot->zoomer()->setZoomBase(false);
}

}  // namespace dm
