// The L/c axis (issue #20 item 10): PlotView's top axis in units of L/c follows the bottom time axis through
// autoscale and zoom, and every time plot (traces, Delta, match, run monitor) shows it with its blow's L/c, so
// that t = 2L/c sits under 2 on the top scale.

#include <gtest/gtest.h>
#include <qwt_scale_div.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>
#include <QApplication>

#include "AnalysisViewData.h"
#include "SyntheticBlow.h"
#include "delta/DeltaCurves.h"
#include "units/Units.h"
#include "widgets/DeltaView.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/MatchView.h"
#include "widgets/PlotView.h"
#include "widgets/RunMonitorView.h"
#include "widgets/TraceView.h"

namespace {

using dm::PlotView;

//! Lays \p w out off-screen so that the scale maps have their pixel extents.
void layOut(QWidget& w) {
  w.resize(1000, 700);
  w.show();
  QApplication::processEvents();
}

//! The top axis is on and t = 2L/c (ms on the bottom axis) is where the top axis reads 2.
void expectTravelTimeAxis(PlotView& p, double travelTime_s) {
  p.replot();
  ASSERT_TRUE(p.axisEnabled(QwtPlot::xTop)) << p.title().text().toStdString();
  EXPECT_EQ(p.axisTitle(QwtPlot::xTop).text(), QStringLiteral("t/(L/c)"));
  const double twoL_ms = 2.0 * travelTime_s / dm::units::ms;
  EXPECT_NEAR(p.travelTimeAxis(), travelTime_s / dm::units::ms, 1e-12);
  const QwtScaleMap top = p.canvasMap(QwtPlot::xTop);
  const QwtScaleMap bottom = p.canvasMap(QwtPlot::xBottom);
  EXPECT_GT(bottom.pDist(), 100.0) << "the plot must be laid out";
  EXPECT_NEAR(top.transform(2.0), bottom.transform(twoL_ms), 1e-6);
  EXPECT_NEAR(top.s1() * travelTime_s / dm::units::ms, bottom.s1(), 1e-9);
  EXPECT_NEAR(top.s2() * travelTime_s / dm::units::ms, bottom.s2(), 1e-9);
}

TEST(TravelTimeAxis, PlotViewTopAxisFollowsAutoscaleAndZoomAndCanBeRemoved) {
  PlotView view;
  view.setAxisQuantities("t", "ms", "F", "kN");
  view.setCurve(
      "line", "line",
      new dm::EigenSeriesData(Eigen::VectorXd::LinSpaced(11, -2.0, 30.0), Eigen::VectorXd::LinSpaced(11, 0, 1)),
      QPen(Qt::blue));
  EXPECT_FALSE(view.axisEnabled(QwtPlot::xTop));
  layOut(view);
  view.setTravelTimeAxis(5.0);
  view.rescale();
  expectTravelTimeAxis(view, 5.0 * dm::units::ms);
  EXPECT_NEAR(view.axisScaleDiv(QwtPlot::xTop).lowerBound(), -2.0 / 5.0, 1e-12);
  EXPECT_NEAR(view.axisScaleDiv(QwtPlot::xTop).upperBound(), 30.0 / 5.0, 1e-12);
  // A zoom on the bottom axis moves the top one in the same replot.
  view.setAxisScale(QwtPlot::xBottom, 4.0, 12.0);
  view.replot();
  EXPECT_NEAR(view.axisScaleDiv(QwtPlot::xTop).lowerBound(), 0.8, 1e-12);
  EXPECT_NEAR(view.axisScaleDiv(QwtPlot::xTop).upperBound(), 2.4, 1e-12);
  expectTravelTimeAxis(view, 5.0 * dm::units::ms);
  view.setTravelTimeAxis(0.0);
  EXPECT_FALSE(view.axisEnabled(QwtPlot::xTop));
  EXPECT_EQ(view.travelTimeAxis(), 0.0);
}

TEST(TravelTimeAxis, TraceViewShowsItOnTheMsAxisOnly) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  dm::TraceView view;
  layOut(view);
  view.setBlow(blow);
  expectTravelTimeAxis(view, blow.travelTime_s);
  // The marker t_m + 2L/c lies 2 top-axis units right of t_m.
  const QwtScaleMap top = view.canvasMap(QwtPlot::xTop);
  const QwtScaleMap bottom = view.canvasMap(QwtPlot::xBottom);
  EXPECT_NEAR(top.invTransform(bottom.transform(*view.markerValue(dm::TraceView::kTMaxPlus2L))) -
                  top.invTransform(bottom.transform(*view.markerValue(dm::TraceView::kTMax))),
              2.0, 1e-9);
  // On the L/c axis the bottom scale is in L/c already: no second one.
  view.setTimeAxis(dm::TraceView::TimeAxis::TravelTimes);
  EXPECT_FALSE(view.axisEnabled(QwtPlot::xTop));
  view.setTimeAxis(dm::TraceView::TimeAxis::Milliseconds);
  expectTravelTimeAxis(view, blow.travelTime_s);
  view.clear();
  EXPECT_FALSE(view.axisEnabled(QwtPlot::xTop));
}

TEST(TravelTimeAxis, DeltaViewShowsIt) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  dm::DeltaView view;
  layOut(view);
  view.setDelta(dm::measuredDelta(blow), blow);
  expectTravelTimeAxis(view, blow.travelTime_s);
  view.clear();
  EXPECT_FALSE(view.axisEnabled(QwtPlot::xTop));
}

TEST(TravelTimeAxis, MatchViewTimePlotsShowIt) {
  const auto& blow = dm::test::toledoBlow();
  dm::MatchView view;
  layOut(view);
  view.setSolution(blow, dm::test::toledoAutoMatch().solution, dm::test::tenElements());
  QApplication::processEvents();
  expectTravelTimeAxis(*view.forcePlot(), blow.travelTime_s);
  expectTravelTimeAxis(*view.displacementPlot(), blow.travelTime_s);
  EXPECT_FALSE(view.profilePlot()->axisEnabled(QwtPlot::xTop)) << "its x is a force, not a time";
}

TEST(TravelTimeAxis, RunMonitorTimePlotsShowIt) {
  const auto& blow = dm::test::toledoBlow();
  dm::RunMonitorView view;
  layOut(view);
  view.setBlow(blow, dm::test::tenElements());
  QApplication::processEvents();
  expectTravelTimeAxis(*view.forcePlot(), blow.travelTime_s);
  expectTravelTimeAxis(*view.errorPlot(), blow.travelTime_s);
  EXPECT_FALSE(view.criteriaPlot()->axisEnabled(QwtPlot::xTop)) << "its x counts analyses";
}

}  // namespace
