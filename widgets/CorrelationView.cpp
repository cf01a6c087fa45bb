#include "widgets/CorrelationView.h"

#include <algorithm>
#include <cmath>

#include <qwt_plot_curve.h>
#include <qwt_plot_zoomer.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <QColor>
#include <QFont>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"

namespace dm {

const QString CorrelationView::kPoints = QStringLiteral("points");
const QString CorrelationView::kFit = QStringLiteral("fit");
const QString CorrelationView::kUpper = QStringLiteral("fit+sigma");
const QString CorrelationView::kLower = QStringLiteral("fit-sigma");
const QString CorrelationView::kEqual = QStringLiteral("equal");

namespace {

QString number(double v, int digits) { return QString::number(v, 'f', digits); }
}  // namespace

CorrelationView::CorrelationView(QWidget* parent) : PlotView(parent) {}

void CorrelationView::setData(const Eigen::Ref<const Eigen::VectorXd>& x_N,
                              const Eigen::Ref<const Eigen::VectorXd>& y_N, const QString& xName, const QString& yName,
                              units::System system, LinearRegression::Denominator denominator) {
  m_fit.emplace(x_N, y_N, denominator);  // throws std::invalid_argument for unusable data
  const LinearRegression& f = *m_fit;
  const bool us = system == units::System::US;
  const double unit = us ? units::kip : units::kN;
  const QString unitName = us ? QStringLiteral("kip") : QStringLiteral("kN");
  const SeriesMap toDisplay{1.0 / unit, 0.0};
  setAxisQuantities(xName, unitName, yName, unitName);

  m_unitName = unitName;
  m_unit = unit;
  QwtPlotCurve* points = setCurve(kPoints, QStringLiteral("data (n = %1)").arg(f.n()),
                                  new EigenSeriesData(Eigen::VectorXd(x_N), Eigen::VectorXd(y_N), toDisplay, toDisplay),
                                  QPen(palette::kBlue, 1.0));
  points->setStyle(QwtPlotCurve::NoCurve);
  points->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(palette::kBlue), QPen(palette::kBlue), QSize(7, 7)));
  points->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
  points->setLegendAttribute(QwtPlotCurve::LegendShowLine, false);

  // Lines over the range from 0 to a little beyond the largest value, as in the thesis figures.
  const double hi = 1.1 * std::max(x_N.maxCoeff(), y_N.maxCoeff());
  const Eigen::Vector2d xs(0.0, hi);
  auto line = [&](const QString& id, const QString& title, double m, double b, const QPen& pen) {
    const Eigen::Vector2d ys(b, m * hi + b);
    setCurve(id, title, new EigenSeriesData(Eigen::VectorXd(xs), Eigen::VectorXd(ys), toDisplay, toDisplay), pen);
  };
  // Short legend entries (the numbers are in statisticsText()), so the legend keeps to one or two rows.
  line(kFit, QStringLiteral("fit y = m x + b (3.5)"), f.slope(), f.intercept(), QPen(palette::kRed, 2.0));
  line(kUpper, QStringLiteral("\u00b1\u03c3 lines (3.6)"), f.slope() + f.sigmaSlope(),
       f.intercept() + f.sigmaIntercept(), QPen(palette::kOrange, 1.2, Qt::DashLine));
  line(kLower, QString(), f.slope() - f.sigmaSlope(), f.intercept() - f.sigmaIntercept(),
       QPen(palette::kOrange, 1.2, Qt::DashLine));
  if (QwtPlotCurve* lower = curve(kLower)) lower->setItemAttribute(QwtPlotItem::Legend, false);
  updateLegend();
  line(kEqual, QStringLiteral("y = x"), 1.0, 0.0, QPen(palette::kGrey, 1.0, Qt::DotLine));

  // Equal scales from zero, so the 45-degree line reads as one.
  setAxisScale(QwtPlot::xBottom, 0.0, hi / unit);
  setAxisScale(QwtPlot::yLeft, 0.0, hi / unit);
  replot();
  zoomer()->setZoomBase(false);
}

QString CorrelationView::statisticsText() const {
  if (!m_fit) return {};
  const LinearRegression& f = *m_fit;
  const double b = f.intercept() / m_unit;
  return QStringLiteral("m = %1 \u00b1 %2, b = %3 \u00b1 %4 %5, r = %6, n = %7")
      .arg(number(f.slope(), 3), number(f.sigmaSlope(), 3),
           (b < 0 ? QStringLiteral("\u2212") : QString()) + number(std::abs(b), 1),
           number(f.sigmaIntercept() / m_unit, 1), m_unitName, number(f.r(), 3))
      .arg(f.n());
}

}  // namespace dm
