// SiteDepthView (capacity against depth, depth downward) and SiteSetupView (capacity against days since the
// end of drive with the setup factor): the curves hold the core's numbers in display units, and the charts
// render off-screen with every series visible.

#include <cstdlib>

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>
#include <QImage>
#include <QTemporaryDir>

#include "ImageCounts.h"
#include "units/Units.h"
#include "widgets/FigureExporter.h"
#include "widgets/SiteDepthView.h"
#include "widgets/SiteSetupView.h"

namespace {

using dm::test::countColour;

dm::SiteBlowResult blow(int number, double depth_m, double shaft_kN, double toe_kN) {
  dm::SiteBlowResult b;
  b.number = number;
  b.depth_m = depth_m;
  b.result.shaft_N = shaft_kN * 1e3;
  b.result.toe_N = toe_kN * 1e3;
  b.result.capacity_N = b.result.shaft_N + b.result.toe_N;
  return b;
}

dm::SiteCapacityProfile profile() {
  dm::SiteCapacityProfile p;
  p.pileName = "P7";
  p.eventDate = "2026-05-01";
  p.requiredCapacity_N = 1500e3;
  p.blows = {blow(100, 6.0, 200, 300), blow(250, 12.0, 600, 400), blow(400, 18.0, 1000, 500)};
  return p;
}

TEST(SiteDepthView, ResistanceAgainstDepthDownward) {
  dm::SiteDepthView view;
  view.setUnitSystem(dm::units::System::US);
  view.setProfile(profile());
  const QwtPlotCurve* ro = view.curve(dm::SiteDepthView::kCapacity);
  ASSERT_TRUE(ro && view.curve(dm::SiteDepthView::kShaft) && view.curve(dm::SiteDepthView::kToe));
  ASSERT_EQ(ro->dataSize(), 3U);
  EXPECT_NEAR(ro->sample(2).x(), 1500e3 / dm::units::kip, 1e-9);  // x: resistance in kip
  EXPECT_NEAR(ro->sample(2).y(), 18.0 / dm::units::ft, 1e-9);     // y: depth in ft
  EXPECT_NEAR(view.curve(dm::SiteDepthView::kToe)->sample(0).x(), 300e3 / dm::units::kip, 1e-9);
  // Depth grows downward: the axis runs from the deepest blow (bottom) up to grade.
  const QwtScaleDiv& y = view.axisScaleDiv(QwtPlot::yLeft);
  EXPECT_GT(y.lowerBound(), y.upperBound());
  EXPECT_DOUBLE_EQ(y.upperBound(), 0.0);
  EXPECT_GT(y.lowerBound(), 18.0 / dm::units::ft);
}

TEST(SiteSetupView, WritesTheSetupFactor) {
  std::vector<dm::SiteEventResult> events(2);
  events[0].event.kind = dm::SiteEventKind::EndOfDrive;
  events[0].event.dateTime = "2026-05-01";
  events[0].blow = blow(400, 18.0, 1000, 500);
  events[1].event.kind = dm::SiteEventKind::Restrike;
  events[1].event.dateTime = "2026-05-08";
  events[1].blow = blow(1, 18.0, 1600, 500);
  dm::SiteSetupView view;
  view.setAnalysis("P7", dm::SetupAnalysis(events));
  const QwtPlotCurve* ro = view.curve(dm::SiteSetupView::kCapacity);
  ASSERT_TRUE(ro);
  ASSERT_EQ(ro->dataSize(), 2U);
  EXPECT_DOUBLE_EQ(ro->sample(1).x(), 7.0);  // days
  EXPECT_NEAR(ro->sample(1).y(), 2100.0, 1e-9);
  // 2100 / 1500 = 1.40, shaft 1600 / 1000 = 1.60.
  EXPECT_EQ(view.setupText().toStdString(), "setup factor R_restrike / R_EOD = 1.40 (shaft 1.60)");
  EXPECT_TRUE(view.title().text().contains(view.setupText()));
  dm::SiteSetupView empty;
  empty.setAnalysis("P8", dm::SetupAnalysis({events[1]}));
  EXPECT_EQ(empty.setupText().toStdString(), "setup factor: no matched end-of-drive blow");
}

TEST(SiteCharts, RenderOffScreenWithEverySeries) {
  QTemporaryDir dir;
  const QString out = qEnvironmentVariable("DM_SITE_CHART_DIR", dir.path());  // set it to keep the images
  dm::SiteDepthView depth;
  depth.setProfile(profile());
  const QString depthPng = out + QStringLiteral("/site_depth.png");
  ASSERT_EQ(dm::FigureExporter::renderTo(&depth, depthPng, QSize(1000, 800), 96), dm::FigureExporter::Status::Ok);
  const QImage a(depthPng);
  ASSERT_EQ(a.size(), QSize(1000, 800));
  for (const QString& id : {dm::SiteDepthView::kCapacity, dm::SiteDepthView::kShaft, dm::SiteDepthView::kToe})
    EXPECT_GT(countColour(a, depth.curve(id)->pen().color()), 50) << id.toStdString();

  std::vector<dm::SiteEventResult> events(2);
  events[0].event.dateTime = "2026-05-01";
  events[0].blow = blow(400, 18.0, 1000, 500);
  events[1].event.kind = dm::SiteEventKind::Restrike;
  events[1].event.dateTime = "2026-05-08";
  events[1].blow = blow(1, 18.0, 1600, 500);
  dm::SiteSetupView setup;
  setup.setAnalysis("P7", dm::SetupAnalysis(events));
  const QString setupPng = out + QStringLiteral("/site_setup.png");
  ASSERT_EQ(dm::FigureExporter::renderTo(&setup, setupPng, QSize(1000, 800), 96), dm::FigureExporter::Status::Ok);
  const QImage b(setupPng);
  for (const QString& id : {dm::SiteSetupView::kCapacity, dm::SiteSetupView::kShaft, dm::SiteSetupView::kToe})
    EXPECT_GT(countColour(b, setup.curve(id)->pen().color()), 50) << id.toStdString();
}

}  // namespace
