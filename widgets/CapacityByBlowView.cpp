#include "widgets/CapacityByBlowView.h"

#include <algorithm>
#include <utility>

#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <QBrush>

#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"

namespace dm {

const QString CapacityByBlowView::kCapacity = QStringLiteral("R_o");
const QString CapacityByBlowView::kLow = QStringLiteral("low");
const QString CapacityByBlowView::kHigh = QStringLiteral("high");
const QString CapacityByBlowView::kCurrent = QStringLiteral("current");

namespace {

using palette::kBlue;
using palette::kGrey;
using palette::kOrange;
}  // namespace

CapacityByBlowView::CapacityByBlowView(QWidget* parent) : PlotView(parent) {
  setUnitSystem(units::System::SI);
  setMinimumHeight(180);
  setAxisMaxMajor(QwtPlot::yLeft, 4);  // a short dock: eight force labels overlapped
  // The legend says only "R_o" and "range" (one row in a narrow dock); the tooltip says what they are.
  setToolTip(
      QStringLiteral("R_o = S_o + S_p of each matched blow; range: the capacities of the near-equivalent "
                     "matches"));
}

void CapacityByBlowView::setBlows(std::vector<BlowSummary> blows) {
  m_blows = std::move(blows);
  redraw();
}

void CapacityByBlowView::setCurrent(int index) {
  m_current = index;
  if (index >= 0 && index < static_cast<int>(m_blows.size()))
    setVerticalMarker(kCurrent, index + 1.0, m_blows[static_cast<std::size_t>(index)].id, kGrey);
  else
    removeMarker(kCurrent);
  replot();
}

void CapacityByBlowView::setUnitSystem(units::System system) {
  m_system = system;
  setAxisQuantities(QStringLiteral("blow"), QString(), QStringLiteral("R_o"),
                    system == units::System::US ? QStringLiteral("kip") : QStringLiteral("kN"));
  redraw();
}

void CapacityByBlowView::redraw() {
  for (const QString& id : {kCapacity, kLow, kHigh}) removeCurve(id);
  std::vector<Eigen::Index> shown;
  for (std::size_t k = 0; k < m_blows.size(); ++k)
    if (m_blows[k].capacity_N) shown.push_back(static_cast<Eigen::Index>(k));
  const auto n = static_cast<Eigen::Index>(shown.size());
  const SeriesMap force{1.0 / (m_system == units::System::US ? units::kip : units::kN), 0.0};
  if (n > 0) {
    Eigen::VectorXd x(n), ro(n), lo(n), hi(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const BlowSummary& b = m_blows[static_cast<std::size_t>(shown[static_cast<std::size_t>(k)])];
      x(k) = static_cast<double>(shown[static_cast<std::size_t>(k)] + 1);
      ro(k) = *b.capacity_N;
      lo(k) = b.rangeLow_N.value_or(ro(k));
      hi(k) = b.rangeHigh_N.value_or(ro(k));
    }
    QwtPlotCurve* c =
        setCurve(kCapacity, QStringLiteral("R_o"), new EigenSeriesData(x, ro, {}, force), QPen(kBlue, 1.5));
    c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(kBlue), QPen(kBlue), QSize(8, 8)));
    setCurve(kLow, QStringLiteral("range"), new EigenSeriesData(x, lo, {}, force), QPen(kOrange, 1.2, Qt::DashLine));
    setCurve(kHigh, QString(), new EigenSeriesData(x, hi, {}, force), QPen(kOrange, 1.2, Qt::DashLine))
        ->setItemAttribute(QwtPlotItem::Legend, false);
  }
  rescale();
  // From zero, so that blow-to-blow changes read in proportion to the capacity.
  double top = 0.0;
  for (const BlowSummary& b : m_blows)
    if (b.capacity_N) top = std::max(top, force.apply(b.rangeHigh_N.value_or(*b.capacity_N)));
  if (top > 0.0) setAxisScale(QwtPlot::yLeft, 0.0, 1.15 * top);
  const double blows = std::max<double>(1.0, static_cast<double>(m_blows.size()));
  setAxisScale(QwtPlot::xBottom, 0.5, blows + 0.5, blows > 20 ? 0.0 : 1.0);
  updateLegend();
  setCurrent(m_current);
}

}  // namespace dm
