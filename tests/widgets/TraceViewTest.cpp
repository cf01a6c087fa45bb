#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <qwt_interval.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>
#include <QApplication>
#include <QMouseEvent>

#include "SyntheticBlow.h"
#include "TestHelpers.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "widgets/ChannelTraces.h"
#include "widgets/TraceView.h"

namespace {

using dm::TraceView;

TEST(TraceView, MarkersSitAtImpactTmAndTmPlusMultiplesOf2LoverC) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  // Hand check of the pile: c = sqrt(2.07e11 / 7850) = 5135.1 m/s, L/c = 18 / c = 3.5053 ms.
  ASSERT_NEAR(blow.travelTime_s, 3.5053e-3, 1e-7);
  TraceView view;
  view.setBlow(blow);
  const double tm = 0.8e-3;
  const double twoL = 2.0 * 18.0 / std::sqrt(2.07e11 / 7850.0);
  EXPECT_NEAR(view.markerTime(TraceView::kImpact).value(), 0.0, 1e-15);
  EXPECT_NEAR(view.markerTime(TraceView::kTMax).value(), tm, 1e-15);
  EXPECT_NEAR(view.markerTime(TraceView::kTMaxPlus2L).value(), tm + twoL, 1e-12);
  EXPECT_NEAR(view.markerTime(TraceView::kTMaxPlus4L).value(), tm + 2.0 * twoL, 1e-12);
  EXPECT_FALSE(view.markerTime("t_m+6L/c").has_value());
  EXPECT_FALSE(view.markerTime(TraceView::kPrecompression).has_value());
}

TEST(TraceView, CurvesShowForceAndZvInKilonewtonsAgainstMilliseconds) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  TraceView view;
  view.setBlow(blow);
  const QwtPlotCurve* f = view.curve("F");
  const QwtPlotCurve* zv = view.curve("Zv");
  ASSERT_NE(f, nullptr);
  ASSERT_NE(zv, nullptr);
  ASSERT_EQ(f->dataSize(), static_cast<size_t>(blow.size()));
  const int k = 116;  // t = -5 ms + 116 * 0.05 ms = 0.8 ms, the force peak: 1200 kN
  EXPECT_NEAR(f->sample(static_cast<size_t>(k)).x(), 0.8, 1e-9);
  EXPECT_NEAR(f->sample(static_cast<size_t>(k)).y(), 1200.0, 1e-6);
  EXPECT_NEAR(zv->sample(static_cast<size_t>(k)).y(), blow.impedance_Nspm * blow.velocity[k] / 1000.0, 1e-9);
  // Before the toe reflection Z v equals F (one downward wave).
  EXPECT_NEAR(zv->sample(static_cast<size_t>(k)).y(), 1200.0, 1e-6);
}

TEST(TraceView, RawForceAndPrecompressionAreOptional) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  TraceView view;
  view.setBlow(blow);
  EXPECT_FALSE(view.hasMarker(TraceView::kPrecompression));
  EXPECT_EQ(view.curve("Fraw"), nullptr);
  view.setShowRawForce(true);
  ASSERT_TRUE(view.hasMarker(TraceView::kPrecompression));
  EXPECT_DOUBLE_EQ(view.markerValue(TraceView::kPrecompression).value(), 20.0);  // 2e4 N
  const QwtPlotCurve* raw = view.curve("Fraw");
  ASSERT_NE(raw, nullptr);
  EXPECT_NEAR(raw->sample(0).y(), (blow.force[0] + 2.0e4) / 1000.0, 1e-12);
  view.setShowRawForce(false);
  EXPECT_FALSE(view.hasMarker(TraceView::kPrecompression));
  EXPECT_EQ(view.curve("Fraw"), nullptr);
}

TEST(TraceView, RejectsMismatchedArraysAndKeepsThePreviousBlow) {
  const dm::BlowSignals good = dm::test::syntheticBlow();
  TraceView view;
  view.setBlow(good);
  dm::BlowSignals bad = good;
  bad.velocity.conservativeResize(bad.velocity.size() - 1);
  bad.tMaxVelocity_s = 2.0e-3;
  EXPECT_THROW(view.setBlow(bad), std::invalid_argument);
  EXPECT_NEAR(view.markerTime(TraceView::kTMax).value(), 0.8e-3, 1e-15);
  EXPECT_EQ(view.curve("Zv")->dataSize(), static_cast<size_t>(good.size()));
}

TEST(TraceView, DraggingTmMovesTheReflectionMarkersAlong) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  TraceView view;
  view.setBlow(blow);
  view.resize(900, 500);
  view.show();
  QApplication::processEvents();
  view.replot();
  double dropped = -1.0;
  QObject::connect(&view, &TraceView::tMaxVelocityMoved, [&](double t) { dropped = t; });

  const QwtScaleMap map = view.canvasMap(QwtPlot::xBottom);
  const QPointF from(map.transform(0.8), 40.0);
  const QPointF to(map.transform(2.0), 40.0);
  auto send = [&](QEvent::Type type, const QPointF& p, Qt::MouseButton b, Qt::MouseButtons bs) {
    QMouseEvent e(type, p, view.canvas()->mapToGlobal(p.toPoint()), b, bs, Qt::NoModifier);
    QApplication::sendEvent(view.canvas(), &e);
  };
  send(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  send(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  send(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);

  const double tm = view.markerTime(TraceView::kTMax).value();
  const double msPerPixel = map.sDist() / map.pDist();
  EXPECT_NEAR(tm, 2.0e-3, 1.0e-3 * msPerPixel);
  EXPECT_DOUBLE_EQ(dropped, tm);
  EXPECT_NEAR(view.markerTime(TraceView::kTMaxPlus2L).value(), tm + blow.twoLoverC(), 1e-12);
  EXPECT_NEAR(view.markerTime(TraceView::kTMaxPlus4L).value(), tm + 2.0 * blow.twoLoverC(), 1e-12);
  EXPECT_NEAR(view.markerTime(TraceView::kImpact).value(), 0.0, 1e-15);
}

TEST(TraceView, ClearRemovesCurvesAndMarkers) {
  TraceView view;
  view.setBlow(dm::test::syntheticBlow());
  view.setShowRawForce(true);
  ASSERT_EQ(view.curveIds().size(), 3);
  view.clear();
  EXPECT_TRUE(view.curveIds().isEmpty());
  EXPECT_TRUE(view.markerIds().isEmpty());
  EXPECT_FALSE(view.markerTime(TraceView::kTMax).has_value());
  // Without a blow, toggling the raw force only changes the setting.
  view.setShowRawForce(false);
  view.setShowRawForce(true);
  EXPECT_TRUE(view.curveIds().isEmpty());
  EXPECT_TRUE(view.showRawForce());
}

}  // namespace

namespace {

dm::Record mixedRecord() { return dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed.csv")); }

TEST(TraceViewChannels, ChannelCurvesEqualSingleChannelConditioning) {
  const dm::Record rec = mixedRecord();
  ASSERT_EQ(rec.force_N.size(), 2U);
  ASSERT_EQ(rec.motion.size(), 2U);
  const dm::BlowSignals blow = dm::condition(rec);
  TraceView view;
  view.setBlow(blow);
  view.setChannels(dm::ChannelTraces::compute(rec, {}, blow));
  EXPECT_EQ(view.channelIds(), (QStringList{"F1", "F2", "Zv1", "Zv2"}));
  for (std::size_t k = 0; k < 2; ++k) {
    dm::ConditioningParams p;
    p.impactTime_s = blow.impactTime_s;
    p.precompression_N = blow.precompression_N;
    p.useForceChannel = {k == 0, k == 1};
    const dm::BlowSignals f = dm::condition(rec, p);
    p.useForceChannel.clear();
    p.useMotionChannel = {k == 0, k == 1};
    const dm::BlowSignals v = dm::condition(rec, p);
    const QwtPlotCurve* fc = view.curve(QStringLiteral("F%1").arg(k + 1));
    const QwtPlotCurve* zc = view.curve(QStringLiteral("Zv%1").arg(k + 1));
    ASSERT_NE(fc, nullptr);
    ASSERT_NE(zc, nullptr);
    ASSERT_EQ(fc->dataSize(), static_cast<size_t>(blow.size()));
    for (int i = 0; i < blow.size(); i += 37) {
      EXPECT_NEAR(fc->sample(static_cast<size_t>(i)).y(), f.force[i] / 1000.0, 1e-9);
      EXPECT_NEAR(zc->sample(static_cast<size_t>(i)).y(), blow.impedance_Nspm * v.velocity[i] / 1000.0, 1e-9);
    }
  }
  // The average of the two single-channel forces is the averaged F (same S_p removed from both).
  const auto ch = dm::ChannelTraces::compute(rec, {}, blow);
  EXPECT_LT(((ch.force_N[0] + ch.force_N[1]) / 2.0 - blow.force).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT((ch.force_N[0] - ch.force_N[1]).cwiseAbs().maxCoeff(), 1.0) << "the gauges differ";
}

TEST(TraceViewChannels, TogglingAChannelHidesItsCurve) {
  const dm::Record rec = mixedRecord();
  const dm::BlowSignals blow = dm::condition(rec);
  TraceView view;
  view.setBlow(blow);
  view.setChannels(dm::ChannelTraces::compute(rec, {}, blow));
  EXPECT_TRUE(view.channelVisible("F2"));
  EXPECT_TRUE(view.setChannelVisible("F2", false));
  EXPECT_FALSE(view.channelVisible("F2"));
  EXPECT_FALSE(view.curve("F2")->isVisible());
  EXPECT_TRUE(view.curve("F1")->isVisible());
  EXPECT_FALSE(view.setChannelVisible("F9", false));
  // Kept when the channels are drawn again (e.g. after a re-conditioning).
  view.setChannels(dm::ChannelTraces::compute(rec, {}, blow));
  EXPECT_FALSE(view.channelVisible("F2"));
  EXPECT_TRUE(view.setChannelVisible("F2", true));
  EXPECT_TRUE(view.curve("F2")->isVisible());
}

TEST(TraceViewChannels, TravelTimeAxisMapsTToTOverLc) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  TraceView view;
  view.setBlow(blow);
  view.setTimeAxis(TraceView::TimeAxis::TravelTimes);
  const double lc = blow.travelTime_s;
  EXPECT_NEAR(view.markerValue(TraceView::kTMaxPlus2L).value(), blow.tMaxVelocity_s / lc + 2.0, 1e-12);
  EXPECT_NEAR(view.markerValue(TraceView::kTMaxPlus4L).value(), blow.tMaxVelocity_s / lc + 4.0, 1e-12);
  EXPECT_NEAR(view.markerValue(TraceView::kTMax).value(), blow.tMaxVelocity_s / lc, 1e-12);
  // markerTime() stays in seconds; the curves use t/(L/c).
  EXPECT_NEAR(view.markerTime(TraceView::kTMaxPlus2L).value(), blow.tMaxVelocity_s + 2.0 * lc, 1e-12);
  const int k = 116;
  EXPECT_NEAR(view.curve("F")->sample(static_cast<size_t>(k)).x(), blow.t[k] / lc, 1e-12);
  EXPECT_TRUE(view.axisTitle(QwtPlot::xBottom).text().contains("L/c"));
  view.setTimeAxis(TraceView::TimeAxis::Milliseconds);
  EXPECT_NEAR(view.markerValue(TraceView::kTMaxPlus2L).value(), (blow.tMaxVelocity_s + 2.0 * lc) * 1e3, 1e-9);
}

TEST(TraceViewChannels, ReadoutShowsInterpolatedForceAndZv) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  TraceView view;
  view.setBlow(blow);
  // Half-way between samples 116 and 117 (t = 0.8 and 0.85 ms).
  const double t = 0.5 * (blow.t[116] + blow.t[117]);
  const double f = 0.5 * (blow.force[116] + blow.force[117]);
  const double zv = blow.impedance_Nspm * 0.5 * (blow.velocity[116] + blow.velocity[117]);
  const QString text = view.cursorReadout(t * 1e3);
  EXPECT_TRUE(text.contains(QStringLiteral("t = %1 ms").arg(t * 1e3, 0, 'f', 3))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("F = %1 kN").arg(f / 1e3, 0, 'f', 1))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("Z\u00B7v = %1 kN").arg(zv / 1e3, 0, 'f', 1))) << text.toStdString();
  view.setUnitSystem(dm::units::System::US);
  EXPECT_TRUE(view.cursorReadout(t * 1e3).contains(QStringLiteral("kip")));
}

TEST(TraceViewChannels, DraggingTheSpLevelEmitsTheNewPrecompression) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  TraceView view;
  view.resize(800, 500);
  view.setBlow(blow);
  view.setShowRawForce(true);
  view.replot();
  double dropped = -1.0;
  QObject::connect(&view, &TraceView::precompressionMoved, [&](double n) { dropped = n; });
  const QwtScaleMap ymap = view.canvasMap(QwtPlot::yLeft);
  const QwtScaleMap xmap = view.canvasMap(QwtPlot::xBottom);
  const double px = xmap.transform(-3.0);
  const QPointF from(px, ymap.transform(20.0));
  const QPointF to(px, ymap.transform(150.0));
  QWidget* c = view.canvas();
  QMouseEvent press(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(c, &press);
  QMouseEvent move(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(c, &move);
  QMouseEvent release(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(c, &release);
  EXPECT_NEAR(dropped, 150e3, 0.01 * 150e3);
}

}  // namespace

// Issue #15: the part of a record at fault, shaded on the current time axis and removed with a new blow.
TEST(TraceViewFaultSpan, FollowsTheTimeAxisAndGoesWithTheBlow) {
  dm::TraceView view;
  view.setBlow(dm::test::syntheticBlow());
  EXPECT_FALSE(view.faultSpan());
  view.setFaultSpan(2.0e-3, 1.0e-3, QStringLiteral("clipping"));
  ASSERT_TRUE(view.faultSpan());
  EXPECT_DOUBLE_EQ(view.faultSpan()->first, 1.0e-3);
  EXPECT_DOUBLE_EQ(view.faultSpan()->second, 2.0e-3);
  EXPECT_EQ(view.faultCheck(), QStringLiteral("clipping"));
  const auto zones = view.itemList(QwtPlotItem::Rtti_PlotZone);
  ASSERT_EQ(zones.size(), 1);
  const auto* zone = static_cast<const QwtPlotZoneItem*>(zones.front());
  EXPECT_DOUBLE_EQ(zone->interval().minValue(), 1.0);  // ms
  view.setTimeAxis(dm::TraceView::TimeAxis::TravelTimes);
  EXPECT_NEAR(zone->interval().maxValue(), view.displayX(2.0e-3), 1e-12);
  view.setFaultSpan(3.0e-3, 3.0e-3, QStringLiteral("pretrigger"));  // one instant: widened to be seen
  EXPECT_EQ(view.itemList(QwtPlotItem::Rtti_PlotZone).size(), 1) << "replaces the earlier span";
  view.setBlow(dm::test::syntheticBlow());
  EXPECT_FALSE(view.faultSpan());
  EXPECT_TRUE(view.itemList(QwtPlotItem::Rtti_PlotZone).isEmpty());
}

// Issue #15: the waves toggle draws WD = (F + Z v)/2 and WU = (F - Z v)/2 in the force units.
TEST(TraceViewWaves, AddUpToTheForceAndFollowTheToggle) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  dm::TraceView view;
  view.setBlow(blow);
  EXPECT_EQ(view.curve(QStringLiteral("WD")), nullptr);
  view.setShowWaves(true);
  const QwtPlotCurve* wd = view.curve(QStringLiteral("WD"));
  const QwtPlotCurve* wu = view.curve(QStringLiteral("WU"));
  ASSERT_TRUE(wd && wu);
  ASSERT_EQ(wd->dataSize(), static_cast<size_t>(blow.size()));
  for (int i = 0; i < blow.size(); i += 7) {
    EXPECT_NEAR(wd->sample(i).y() + wu->sample(i).y(), blow.force(i) / 1e3, 1e-9);
    EXPECT_NEAR(wd->sample(i).y() - wu->sample(i).y(), blow.impedance_Nspm * blow.velocity(i) / 1e3, 1e-9);
  }
  view.setUnitSystem(dm::units::System::US);  // kip
  EXPECT_NEAR(view.curve(QStringLiteral("WD"))->sample(10).y(),
              0.5 * (blow.force(10) + blow.impedance_Nspm * blow.velocity(10)) / dm::units::kip, 1e-9);
  view.setShowWaves(false);
  EXPECT_EQ(view.curve(QStringLiteral("WD")), nullptr);
  EXPECT_EQ(view.curve(QStringLiteral("WU")), nullptr);
}
