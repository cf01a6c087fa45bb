#include "widgets/StaticView.h"

#include <algorithm>
#include <stdexcept>

#include <qwt_scale_engine.h>
#include <qwt_text.h>
#include <QColor>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"

namespace dm {

const QString StaticView::kPredicted = QStringLiteral("predicted");
const QString StaticView::kLoadTest = QStringLiteral("load test");
const QString StaticView::kPredictedToe = QStringLiteral("predicted toe");
const QString StaticView::kUplift = QStringLiteral("uplift");
const QString StaticView::kUpliftToe = QStringLiteral("uplift toe");

namespace {
//! (load, displacement of mesh point \p point) of every curve point, then the plateau at R_u where the
//! whole pile moves on by \p plastic.
void curveOf(const StaticCurve& c, Eigen::Index point, double plastic, Eigen::VectorXd& load, Eigen::VectorXd& disp) {
  const auto m = static_cast<Eigen::Index>(c.points.size());
  load.resize(m + 1);
  disp.resize(m + 1);
  for (Eigen::Index k = 0; k < m; ++k) {
    const StaticPoint& p = c.points[static_cast<std::size_t>(k)];
    load(k) = p.load_N;
    disp(k) = p.displacement_m.size() > point ? p.displacement_m(point) : p.topDisplacement_m;
  }
  load(m) = c.ultimate_N;
  disp(m) = disp(m - 1) + std::max(plastic, 0.0);
}
}  // namespace
const QString StaticView::kMaxDisplacement = QStringLiteral("max d_A");
const QString StaticView::kLowerBound = QStringLiteral("(3.4) lower");
const QString StaticView::kUpperBound = QStringLiteral("(3.4) upper");
const QString StaticView::kRd = QStringLiteral("R_d");
const QString StaticView::kRo = QStringLiteral("R_o");

StaticView::StaticView(QWidget* parent) : PlotView(parent) {
  setTitle(QStringLiteral("Load\u2013penetration"));
  // Settlement downwards, as in the thesis's load-penetration figures.
  axisScaleEngine(QwtPlot::yLeft)->setAttribute(QwtScaleEngine::Inverted, true);
  redraw();
}

void StaticView::setUnitSystem(units::System system) {
  m_system = system;
  redraw();
}

void StaticView::setPredicted(const StaticCurve& curve) {
  if (curve.points.empty()) throw std::invalid_argument("StaticView::setPredicted: empty static curve");
  m_predicted = curve;
  redraw();
}

void StaticView::setUplift(const StaticCurve& curve) {
  if (curve.points.empty()) throw std::invalid_argument("StaticView::setUplift: empty static curve");
  m_uplift = curve;
  redraw();
}

void StaticView::setLoadTest(const LoadTestCurve& test) {
  test.validate();
  m_loadTest = test;
  redraw();
}

void StaticView::setCorrelation(const CorrelationResult& result) {
  m_correlation = result;
  redraw();
}

void StaticView::clear() {
  m_predicted.reset();
  m_uplift.reset();
  m_loadTest.reset();
  m_correlation.reset();
  redraw();
}

void StaticView::redraw() {
  const bool us = m_system == units::System::US;
  const double force = us ? units::kip : units::kN;
  const double length = us ? units::inch : 1e-3;
  const QString forceName = us ? QStringLiteral("kip") : QStringLiteral("kN");
  const QString lengthName = us ? QStringLiteral("in") : QStringLiteral("mm");
  setAxisQuantities(QStringLiteral("load"), forceName, QStringLiteral("displacement"),
                    lengthName);  // top: the curves say so
  const SeriesMap toForce{1.0 / force, 0.0};
  const SeriesMap toLength{1.0 / length, 0.0};
  removeCurve(kPredicted);
  removeCurve(kLoadTest);
  removeCurve(kPredictedToe);
  removeCurve(kUplift);
  removeCurve(kUpliftToe);
  clearMarkers();

  double maxDisplacement = 0.0;
  if (m_loadTest) maxDisplacement = std::max(maxDisplacement, m_loadTest->displacement_m.maxCoeff());
  if (m_correlation)
    maxDisplacement =
        std::max({maxDisplacement, m_correlation->maxDynamicDisplacement_m, m_correlation->upperDisplacement_m});
  if (m_predicted) {
    const Eigen::MatrixX2d c = m_predicted->curve();
    const double last = c(c.rows() - 1, 1);
    // After the last yield event the load stays at R_u (StaticCurve): draw that plateau too.
    const double end = std::max(1.5 * last, maxDisplacement);
    Eigen::VectorXd load(c.rows() + 1), disp(c.rows() + 1);
    load.head(c.rows()) = c.col(0);
    disp.head(c.rows()) = c.col(1);
    load(c.rows()) = m_predicted->ultimate_N;
    disp(c.rows()) = end;
    setCurve(kPredicted, QStringLiteral("predicted static test (App. A2)"),
             new EigenSeriesData(std::move(load), std::move(disp), toForce, toLength), QPen(palette::kRed, 2.0));
    setVerticalMarker(
        kRo, m_predicted->ultimate_N / force,
        QStringLiteral("R_o = %1 %2").arg(QString::number(m_predicted->ultimate_N / force, 'f', 0), forceName),
        palette::kRed, false, Qt::AlignBottom | Qt::AlignLeft);
    Eigen::VectorXd toeLoad, toeDisp;
    const Eigen::Index toe = m_predicted->resistance_N.size() - 1;
    curveOf(*m_predicted, toe, end - last, toeLoad, toeDisp);
    setCurve(kPredictedToe, QStringLiteral("predicted, toe displacement"),
             new EigenSeriesData(std::move(toeLoad), std::move(toeDisp), toForce, toLength),
             QPen(palette::kRed, 1.2, Qt::DashLine));
  }
  if (m_uplift) {
    const double last = m_uplift->ultimatePoint().topDisplacement_m;
    Eigen::VectorXd load, disp, toeLoad, toeDisp;
    curveOf(*m_uplift, 0, 0.5 * last, load, disp);
    curveOf(*m_uplift, m_uplift->resistance_N.size() - 1, 0.5 * last, toeLoad, toeDisp);
    setCurve(kUplift, QStringLiteral("uplift test, top (upward)"),
             new EigenSeriesData(std::move(load), std::move(disp), toForce, toLength), QPen(palette::kPurple, 2.0));
    setCurve(kUpliftToe, QStringLiteral("uplift test, toe (upward)"),
             new EigenSeriesData(std::move(toeLoad), std::move(toeDisp), toForce, toLength),
             QPen(palette::kPurple, 1.2, Qt::DashLine));
  }
  if (m_loadTest)
    setCurve(kLoadTest, QStringLiteral("field load test"),
             new EigenSeriesData(m_loadTest->load_N, m_loadTest->displacement_m, toForce, toLength),
             QPen(palette::kForce, 1.5));
  if (m_correlation) {
    const CorrelationResult& r = *m_correlation;
    setHorizontalMarker(kMaxDisplacement, r.maxDynamicDisplacement_m / length,
                        QStringLiteral("max d_A = %1 %2")
                            .arg(QString::number(r.maxDynamicDisplacement_m / length, 'f', us ? 3 : 1), lengthName),
                        palette::kDarkGreen, Qt::AlignBottom | Qt::AlignRight);
    setHorizontalMarker(kLowerBound, r.lowerDisplacement_m / length, QStringLiteral("(3.4) lower"), palette::kBound,
                        Qt::AlignTop | Qt::AlignRight);
    setHorizontalMarker(kUpperBound, r.upperDisplacement_m / length, QStringLiteral("(3.4) upper"), palette::kBound,
                        Qt::AlignBottom | Qt::AlignRight);
    if (r.rd_N)
      setVerticalMarker(kRd, *r.rd_N / force,
                        QStringLiteral("R_d = %1 %2").arg(QString::number(*r.rd_N / force, 'f', 0), forceName),
                        palette::kBlue, false, Qt::AlignTop | Qt::AlignLeft);
  }
  rescale();
}

}  // namespace dm
