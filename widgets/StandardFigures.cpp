#include "widgets/StandardFigures.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <qwt_plot_curve.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <QColor>
#include <QFont>

#include "record/TravellingWaves.h"
#include "widgets/CorrelationView.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"
#include "widgets/StaticView.h"

namespace dm {

namespace {

using palette::kBlack;
using palette::kBlue;
using palette::kGreen;
using palette::kGrey;
using palette::kOrange;
using palette::kPurple;
using palette::kRed;

//! Display units of the figures.
struct Units {
  explicit Units(units::System s)
      : us(s == units::System::US),
        force(us ? units::kip : units::kN),
        small(us ? units::inch : 1e-3),
        depth(us ? units::ft : 1.0),
        forceName(us ? QStringLiteral("kip") : QStringLiteral("kN")),
        smallName(us ? QStringLiteral("in") : QStringLiteral("mm")),
        depthName(us ? QStringLiteral("ft") : QStringLiteral("m")) {}
  bool us;
  double force, small, depth;
  QString forceName, smallName, depthName;
  [[nodiscard]] SeriesMap f() const { return {1.0 / force, 0.0}; }
  [[nodiscard]] SeriesMap u() const { return {1.0 / small, 0.0}; }
  [[nodiscard]] SeriesMap x() const { return {1.0 / depth, 0.0}; }
  [[nodiscard]] static SeriesMap ms() { return {1.0 / units::ms, 0.0}; }
  [[nodiscard]] QString forceText(double n, int digits = 0) const {
    return QStringLiteral("%1 %2").arg(n / force, 0, 'f', digits).arg(forceName);
  }
};

QString caption(const BlowReportData& d, const Units& u) {
  const QString pile = QString::fromStdString(d.record.name.empty() ? d.recordPath : d.record.name);
  return QStringLiteral("%1 \u2014 blow %2 \u2014 L = %3 %4 \u2014 method %5 \u2014 %6")
      .arg(pile, QString::fromStdString(d.record.blow))
      .arg(d.blow.pile.length() / u.depth, 0, 'f', 2)
      .arg(u.depthName)
      .arg(QString::fromLatin1(toString(d.match.method)), QString::fromStdString(d.date));
}

void style(PlotView& p, const QString& title, const QString& footer) {
  setBoldTitle(p, title);
  QwtText f(footer);
  QFont small = f.font();
  small.setPointSizeF(small.pointSizeF() > 0 ? small.pointSizeF() * 0.85 : 8.0);
  f.setFont(small);
  f.setColor(kGrey);
  p.setFooter(f);
}

QwtPlotCurve* line(PlotView& p, const QString& id, const QString& title, const Eigen::VectorXd& x,
                   const Eigen::VectorXd& y, SeriesMap mx, SeriesMap my, const QPen& pen) {
  return p.setCurve(id, title, new EigenSeriesData(x, y, mx, my), pen);
}

void timeMarkers(PlotView& p, const BlowSignals& b) {
  p.setVerticalMarker(QStringLiteral("t_m"), b.tMaxVelocity_s / units::ms, QStringLiteral("t_m"), kGreen, false,
                      Qt::AlignTop | Qt::AlignRight);
  p.setVerticalMarker(QStringLiteral("t_m+2L/c"), (b.tMaxVelocity_s + b.twoLoverC()) / units::ms,
                      QStringLiteral("t_m + 2L/c"), kOrange, false, Qt::AlignTop | Qt::AlignRight);
}

std::unique_ptr<PlotView> recordFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  const BlowSignals& b = d.blow;
  p->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("F, Z\u00b7v"), u.forceName);
  // The measured force with S_p, as recorded (Fig. 2.1), and the dynamic Z v.
  line(*p, QStringLiteral("F"), QStringLiteral("F (measured, with S_p)"), b.t, b.force, Units::ms(),
       {1.0 / u.force, b.precompression_N / u.force}, QPen(kBlue, 1.5));
  line(*p, QStringLiteral("Zv"), QStringLiteral("Z\u00b7v"), b.t, b.velocity, Units::ms(),
       {b.impedance_Nspm / u.force, 0.0}, QPen(kRed, 1.5));
  p->setVerticalMarker(QStringLiteral("impact"), 0.0, QStringLiteral("impact"), kBlack, false,
                       Qt::AlignBottom | Qt::AlignLeft);
  timeMarkers(*p, b);
  p->setVerticalMarker(QStringLiteral("t_m+4L/c"), (b.tMaxVelocity_s + 2.0 * b.twoLoverC()) / units::ms,
                       QStringLiteral("t_m + 4L/c"), kPurple, false, Qt::AlignTop | Qt::AlignRight);
  p->setHorizontalMarker(QStringLiteral("S_p"), b.precompression_N / u.force,
                         QStringLiteral("S_p = %1").arg(u.forceText(b.precompression_N, 1)), kGrey,
                         Qt::AlignBottom | Qt::AlignLeft);
  return p;
}

//! The waves at the gauges (issue #15): WD = (F + Z v)/2 travels down, WU = (F - Z v)/2 comes back up with
//! the soil's and the toe's reflections; the solution's computed WU (from its computed force) beside the
//! measured one shows where the match misses.
std::unique_ptr<PlotView> wavesFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  const BlowSignals& b = d.blow;
  p->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("WD, WU"), u.forceName);
  const Eigen::VectorXd zv = b.impedance_Nspm * b.velocity;
  line(*p, QStringLiteral("WD"), QStringLiteral("WD = (F + Z\u00b7v)/2"), b.t, waveDown(b.force, zv), Units::ms(),
       u.f(), QPen(kBlue, 1.5));
  line(*p, QStringLiteral("WU"), QStringLiteral("WU = (F \u2212 Z\u00b7v)/2 measured"), b.t, waveUp(b.force, zv),
       Units::ms(), u.f(), QPen(kRed, 1.5));
  const SolutionSignals& s = d.signals;
  if (s.t.size() > 0 && s.computedForce_N.size() == s.t.size() && s.measuredZv_N.size() == s.t.size())
    line(*p, QStringLiteral("WU_computed"), QStringLiteral("WU computed"), s.t, s.computedWaveUp_N(), Units::ms(),
         u.f(), QPen(kOrange, 1.5, Qt::DashLine));
  p->setVerticalMarker(QStringLiteral("impact"), 0.0, QStringLiteral("impact"), kBlack, false,
                       Qt::AlignBottom | Qt::AlignLeft);
  timeMarkers(*p, b);
  return p;
}

std::unique_ptr<PlotView> forceMatchFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  const SolutionSignals& s = d.signals;
  p->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("F, Z\u00b7v"), u.forceName);
  line(*p, QStringLiteral("measured"), QStringLiteral("F measured"), s.t, s.measuredForce_N, Units::ms(), u.f(),
       QPen(kBlue, 1.5));
  line(*p, QStringLiteral("computed"), QStringLiteral("F computed (MQ %1)").arg(s.quality.quality, 0, 'f', 4), s.t,
       s.computedForce_N, Units::ms(), u.f(), QPen(kRed, 1.5, Qt::DashLine));
  line(*p, QStringLiteral("Zv"), QStringLiteral("Z\u00b7v measured"), s.t, s.measuredZv_N, Units::ms(), u.f(),
       QPen(kGreen, 1.0));
  timeMarkers(*p, d.blow);
  return p;
}

std::unique_ptr<PlotView> deltaFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  const ThesisResult& r = d.thesis;
  p->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("\u0394"), u.forceName);
  line(*p, QStringLiteral("measured"), QStringLiteral("Measured Delta (processed, App. A3.7)"), r.t, r.measuredDelta,
       Units::ms(), u.f(), QPen(kBlack, 1.5));
  line(*p, QStringLiteral("reduced"), QStringLiteral("Reduced Delta (A3.65)"), r.t, r.reducedDelta, Units::ms(), u.f(),
       QPen(kBlue, 1.5, Qt::DashLine));
  const MatchWindows& w = r.windows;
  for (int i = 1; i <= w.elements; ++i)
    p->setVerticalMarker(QStringLiteral("t_%1").arg(i), w.ti(i) / units::ms, QString::number(i), kGrey, false,
                         Qt::AlignTop | Qt::AlignLeft);
  p->setVerticalMarker(QStringLiteral("t_m"), w.tm / units::ms, QStringLiteral("t_m"), kGreen, false,
                       Qt::AlignBottom | Qt::AlignRight);
  return p;
}

std::unique_ptr<PlotView> errorDeltaFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  const ThesisResult& r = d.thesis;
  p->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("\u0394_e"), u.forceName);
  // Distribution 1 (all damping at the toe), cycle by cycle, as in Fig. A3.8.
  int shown = 0;
  MatchQuality q;
  for (const ThesisSnapshot& s : r.cycles) {
    if (s.distribution != 1) continue;
    const QColor c = palette::kFigureCycle[static_cast<std::size_t>(shown) % std::size(palette::kFigureCycle)];
    line(*p, QStringLiteral("cycle %1").arg(s.cycle),
         QStringLiteral("cycle %1: E1 %2, E2 %3, E3 %4 %5")
             .arg(s.cycle)
             .arg(s.quality.e1 / u.force, 0, 'f', 0)
             .arg(s.quality.e2 / u.force, 0, 'f', 0)
             .arg(s.quality.e3 / u.force, 0, 'f', 0)
             .arg(u.forceName),
         s.t, s.errorDelta, Units::ms(), u.f(), QPen(c, shown == 0 ? 1.0 : 1.5));
    q = s.quality;
    ++shown;
  }
  // The CR bands of (A3.74) over their windows: +-CR1 on [t_2, t_{n-1}], +-CR2 on [t_{n-1}, t_n],
  // +-CR3 on [t_n, t_f].
  const MatchWindows& w = r.windows;
  Eigen::VectorXd bt(6), up(6);
  bt << w.e1Begin(), w.e1End(), w.e2Begin(), w.e2End(), w.e3Begin(), w.e3End();
  up << q.cr1, q.cr1, q.cr2, q.cr2, q.cr3, q.cr3;
  line(*p, QStringLiteral("+CR"), QStringLiteral("\u00b1CR1, CR2, CR3 (A3.74)"), bt, up, Units::ms(), u.f(),
       QPen(kRed, 1.5));
  line(*p, QStringLiteral("-CR"), QString(), bt, -up, Units::ms(), u.f(), QPen(kRed, 1.5));
  p->curve(QStringLiteral("-CR"))->setItemAttribute(QwtPlotItem::Legend, false);
  p->setHorizontalMarker(QStringLiteral("zero"), 0.0, QString(), kGrey);
  return p;
}

std::unique_ptr<PlotView> staticFigure(const BlowReportData& d, units::System system) {
  auto v = std::make_unique<StaticView>();
  v->setUnitSystem(system);
  if (d.match.solution.shearTotal() > 0.0) v->setPredicted(d.match.staticCurve);
  if (!d.match.upliftCurve.points.empty()) v->setUplift(d.match.upliftCurve);
  if (d.loadTest) v->setLoadTest(*d.loadTest);
  if (d.correlation) v->setCorrelation(*d.correlation);
  return v;
}

//! Steps over the soil elements: value v_e on [depth_{e-1}, depth_e], as (x = value, y = depth) points.
void depthSteps(const Eigen::VectorXd& depth, const Eigen::VectorXd& v, Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const Eigen::Index n = depth.size();
  x.resize(2 * n);
  y.resize(2 * n);
  for (Eigen::Index e = 0; e < n; ++e) {
    x(2 * e) = v(e);
    x(2 * e + 1) = v(e);
    y(2 * e) = e == 0 ? 0.0 : depth(e - 1);
    y(2 * e + 1) = depth(e);
  }
}

void depthDown(PlotView& p, const Units& u, const QString& xName, const QString& xUnit) {
  p.setAxisQuantities(xName, xUnit, QStringLiteral("depth below gauges"), u.depthName);
  p.axisScaleEngine(QwtPlot::yLeft)->setAttribute(QwtScaleEngine::Inverted, true);
}

std::unique_ptr<PlotView> pileForcesFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  depthDown(*p, u, QStringLiteral("force in the pile"), u.forceName);
  const SolutionSignals& s = d.signals;
  const Eigen::Index n = s.elementDepth_m.size();
  // At R_u every spring carries its S0 (+ S_p share): the pile force at a depth is the resistance below it;
  // the damping forces at their maxima act the same way (Fig. 3.3).
  const Solution& sol = d.match.solution;
  Eigen::VectorXd shear = sol.soil.ultimate_N;
  if (sol.precompressionShare_N.size() == shear.size())
    shear += sol.precompressionShare_N;
  else if (sol.shearTotal() > 0.0)
    shear *= sol.capacity() / sol.shearTotal();
  Eigen::VectorXd depth(n + 1), fs(n + 1), fd(n + 1);
  depth(0) = 0.0;
  depth.tail(n) = s.elementDepth_m;
  for (Eigen::Index i = 0; i <= n; ++i) {
    fs(i) = shear.tail(n - i).sum();
    fd(i) = s.maxDamping_N.tail(n - i).sum();
  }
  line(*p, QStringLiteral("shear"), QStringLiteral("from shear at R_u (S0 + S_p)"), fs, depth, u.f(), u.x(),
       QPen(kBlue, 2.0));
  line(*p, QStringLiteral("damping"), QStringLiteral("from max damping forces"), fd, depth, u.f(), u.x(),
       QPen(kRed, 2.0, Qt::DashLine));
  Eigen::VectorXd xc, yc, xt, yt;
  depthSteps(s.elementDepth_m, s.maxCompression_N, xc, yc);
  depthSteps(s.elementDepth_m, s.maxTension_N, xt, yt);
  line(*p, QStringLiteral("compression"), QStringLiteral("max dynamic compression"), xc, yc, u.f(), u.x(),
       QPen(kGreen, 1.2));
  line(*p, QStringLiteral("tension"), QStringLiteral("max dynamic tension"), xt, yt, u.f(), u.x(), QPen(kPurple, 1.2));
  return p;
}

//! Max compression and tension stress per section over the whole blow, with where and when the largest
//! tension occurs (the driving-stress check for concrete piles, Ch. III.4).
std::unique_ptr<PlotView> extremaFigure(const BlowReportData& d, const Units& u) {
  const PileExtrema& x = d.match.extrema;
  if (x.empty()) return nullptr;
  auto p = std::make_unique<PlotView>();
  const double stress = u.us ? units::ksi : 1e6;
  const QString stressName = u.us ? QStringLiteral("ksi") : QStringLiteral("MPa");
  depthDown(*p, u, QStringLiteral("max stress over the blow"), stressName);
  const SeriesMap s{1.0 / stress, 0.0};
  line(*p, QStringLiteral("compression"), QStringLiteral("max compression stress"), x.maxCompressionStress(), x.depth(),
       s, u.x(), QPen(kGreen, 1.8));
  line(*p, QStringLiteral("tension"), QStringLiteral("max tension stress"), x.maxTensionStress(), x.depth(), s, u.x(),
       QPen(kPurple, 1.8));
  const PileExtrema::Peak c = x.peakCompressionStress();
  const PileExtrema::Peak t = x.peakTensionStress();
  p->setHorizontalMarker(QStringLiteral("max compression"), c.depth_m / u.depth,
                         QStringLiteral("max compression %1 %2 at %3 %4, t = %5 ms")
                             .arg(c.value / stress, 0, 'f', u.us ? 2 : 1)
                             .arg(stressName)
                             .arg(c.depth_m / u.depth, 0, 'f', 2)
                             .arg(u.depthName)
                             .arg(c.time_s / units::ms, 0, 'f', 2),
                         kGreen, Qt::AlignBottom | Qt::AlignRight);
  p->setHorizontalMarker(QStringLiteral("max tension"), t.depth_m / u.depth,
                         QStringLiteral("max tension %1 %2 at %3 %4, t = %5 ms")
                             .arg(t.value / stress, 0, 'f', u.us ? 2 : 1)
                             .arg(stressName)
                             .arg(t.depth_m / u.depth, 0, 'f', 2)
                             .arg(u.depthName)
                             .arg(t.time_s / units::ms, 0, 'f', 2),
                         kPurple, Qt::AlignTop | Qt::AlignRight);
  return p;
}

std::unique_ptr<PlotView> displacementFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  const SolutionSignals& s = d.signals;
  p->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("displacement"), u.smallName);
  line(*p, QStringLiteral("top"), QStringLiteral("top"), s.t, s.topDisplacement_m, Units::ms(), u.u(),
       QPen(kBlue, 1.5));
  line(*p, QStringLiteral("middle"), QStringLiteral("middle"), s.t, s.middleDisplacement_m, Units::ms(), u.u(),
       QPen(kGreen, 1.5, Qt::DashLine));
  line(*p, QStringLiteral("toe"), QStringLiteral("toe"), s.t, s.toeDisplacement_m, Units::ms(), u.u(), QPen(kRed, 1.5));
  timeMarkers(*p, d.blow);
  return p;
}

std::unique_ptr<PlotView> resistanceFigure(const BlowReportData& d, const Units& u) {
  auto p = std::make_unique<PlotView>();
  depthDown(*p, u, QStringLiteral("resistance"), u.forceName);
  const SolutionSignals& s = d.signals;
  const Solution& sol = d.match.solution;
  Eigen::VectorXd x, y;
  depthSteps(s.elementDepth_m, sol.soil.ultimate_N, x, y);
  line(*p, QStringLiteral("S0"), QStringLiteral("S0 per element"), x, y, u.f(), u.x(), QPen(kBlue, 2.0));
  depthSteps(s.elementDepth_m, s.maxDamping_N, x, y);
  line(*p, QStringLiteral("D"), QStringLiteral("max damping force per element"), x, y, u.f(), u.x(),
       QPen(kRed, 1.5, Qt::DashLine));
  // Quakes on the top axis (their own unit).
  depthSteps(s.elementDepth_m, sol.soil.quake_m, x, y);
  QwtPlotCurve* q = line(*p, QStringLiteral("quake"), QStringLiteral("quake (top axis, %1)").arg(u.smallName), x, y,
                         u.u(), u.x(), QPen(kGreen, 1.2, Qt::DotLine));
  q->setXAxis(QwtPlot::xTop);
  p->enableAxis(QwtPlot::xTop, true);
  p->setAxisTitle(QwtPlot::xTop, QStringLiteral("quake (%1)").arg(u.smallName));
  // From zero, like the force axis, so that the quakes read as magnitudes.
  p->setAxisScale(QwtPlot::xTop, 0.0, std::max(1.15 * sol.soil.quake_m.maxCoeff() / u.small, 1e-3 / u.small));
  return p;
}

std::unique_ptr<PlotView> capacityFigure(const std::vector<const BlowReportData*>& blows, const Units& u) {
  auto p = std::make_unique<PlotView>();
  p->setAxisQuantities(QStringLiteral("blow"), QString(), QStringLiteral("R_o"), u.forceName);
  const auto n = static_cast<Eigen::Index>(blows.size());
  Eigen::VectorXd i(n), ro(n), lo(n), hi(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Solution& s = blows[static_cast<std::size_t>(k)]->match.solution;
    i(k) = static_cast<double>(k + 1);
    ro(k) = s.capacity();
    lo(k) = s.capacityRange_N[0];
    hi(k) = s.capacityRange_N[1];
  }
  QwtPlotCurve* c =
      line(*p, QStringLiteral("R_o"), QStringLiteral("R_o = S_o + S_p"), i, ro, {}, u.f(), QPen(kBlue, 1.5));
  c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(kBlue), QPen(kBlue), QSize(8, 8)));
  line(*p, QStringLiteral("low"), QStringLiteral("range (near-equivalent matches)"), i, lo, {}, u.f(),
       QPen(kOrange, 1.2, Qt::DashLine));
  line(*p, QStringLiteral("high"), QString(), i, hi, {}, u.f(), QPen(kOrange, 1.2, Qt::DashLine));
  p->curve(QStringLiteral("high"))->setItemAttribute(QwtPlotItem::Legend, false);
  p->setAxisScale(QwtPlot::xBottom, 0.5, static_cast<double>(n) + 0.5, 1.0);
  return p;
}

}  // namespace

const std::vector<StandardFigureInfo>& standardFigures() {
  static const std::vector<StandardFigureInfo> all = {
      {StandardFigure::Record, "record", "Pile-top record: F and Z\u00b7v"},
      {StandardFigure::Waves, "waves", "Waves down and up at the gauges"},
      {StandardFigure::ForceMatch, "force_match", "Measured and computed top force"},
      {StandardFigure::DeltaCurves, "delta_curves", "Measured and Reduced Delta curves"},
      {StandardFigure::ErrorDelta, "error_delta", "Error Delta curves by iteration cycle"},
      {StandardFigure::StaticResults, "static", "Static load test: predicted and measured"},
      {StandardFigure::PileForces, "pile_forces", "Forces in the pile"},
      {StandardFigure::Extrema, "extrema", "Extreme stresses along the pile"},
      {StandardFigure::Displacements, "displacements", "Top, middle and toe displacement"},
      {StandardFigure::Resistance, "resistance", "Resistance distribution along the pile"},
      {StandardFigure::CapacityByBlow, "capacity_by_blow", "Capacity by blow"},
      {StandardFigure::Regression, "regression", "Predicted capacity against the load test"},
  };
  return all;
}

const StandardFigureInfo& standardFigureInfo(StandardFigure id) {
  for (const auto& f : standardFigures())
    if (f.id == id) return f;
  throw std::invalid_argument("unknown standard figure");
}

std::unique_ptr<PlotView> makeStandardFigure(StandardFigure id, const std::vector<const BlowReportData*>& blows,
                                             units::System system, QString* why) {
  if (blows.empty() || blows.front() == nullptr) throw std::invalid_argument("makeStandardFigure: no blow");
  const BlowReportData& d = *blows.front();
  const Units u(system);
  std::unique_ptr<PlotView> p;
  QString footer = caption(d, u);
  switch (id) {
    case StandardFigure::Record:
      p = recordFigure(d, u);
      break;
    case StandardFigure::Waves:
      p = wavesFigure(d, u);
      break;
    case StandardFigure::ForceMatch:
      p = forceMatchFigure(d, u);
      break;
    case StandardFigure::DeltaCurves:
      p = deltaFigure(d, u);
      break;
    case StandardFigure::ErrorDelta:
      p = errorDeltaFigure(d, u);
      break;
    case StandardFigure::StaticResults:
      p = staticFigure(d, system);
      break;
    case StandardFigure::PileForces:
      p = pileForcesFigure(d, u);
      break;
    case StandardFigure::Displacements:
      p = displacementFigure(d, u);
      break;
    case StandardFigure::Extrema:
      p = extremaFigure(d, u);
      if (!p) {
        if (why) *why = QStringLiteral("the final analysis kept no histories along the pile");
        return nullptr;
      }
      break;
    case StandardFigure::Resistance:
      p = resistanceFigure(d, u);
      break;
    case StandardFigure::CapacityByBlow:
      p = capacityFigure(blows, u);
      footer = QStringLiteral("%1 blow(s) \u2014 method %2 \u2014 %3")
                   .arg(blows.size())
                   .arg(QString::fromLatin1(toString(d.match.method)), QString::fromStdString(d.date));
      break;
    case StandardFigure::Regression: {
      std::vector<double> x, y;
      for (const BlowReportData* b : blows)
        if (b && b->correlation && b->correlation->rd_N) {
          x.push_back(b->match.solution.capacity());
          y.push_back(*b->correlation->rd_N);
        }
      if (x.size() < 3) {
        if (why) *why = QStringLiteral("needs at least three blows with R_d (a field load test), has %1").arg(x.size());
        return nullptr;
      }
      auto v = std::make_unique<CorrelationView>();
      v->setData(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())),
                 Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())),
                 QStringLiteral("R_o predicted"), QStringLiteral("R_d load test"), system);
      p = std::move(v);
      footer = QStringLiteral("%1 blows with a load test \u2014 %2").arg(x.size()).arg(QString::fromStdString(d.date));
      break;
    }
  }
  // The regression's numbers go into the caption line, whose smaller font keeps them on the figure.
  if (const auto* corr = dynamic_cast<const CorrelationView*>(p.get()))
    footer = corr->statisticsText() + QStringLiteral("\n") + footer;
  style(*p, QString::fromUtf8(standardFigureInfo(id).title), footer);
  p->updateLegend();  // drops the entries of curves hidden from the legend after they were attached
  if (id != StandardFigure::Regression && id != StandardFigure::CapacityByBlow) p->rescale();
  p->replot();  // updates the scales of figures with fixed axes before they are rendered
  return p;
}

}  // namespace dm
