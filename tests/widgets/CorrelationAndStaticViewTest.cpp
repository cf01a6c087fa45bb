// CorrelationView (Figs. 3.50-3.52) and StaticView (load-penetration with R_d, Ch. III.1).

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_engine.h>
#include <QImage>
#include <QTemporaryDir>

#include "ImageCounts.h"
#include "pile/PileModel.h"
#include "statics/Correlation.h"
#include "statics/StaticAnalysis.h"
#include "units/Units.h"
#include "widgets/CorrelationView.h"
#include "widgets/FigureExporter.h"
#include "widgets/StaticView.h"

namespace {

using dm::test::countColour;

TEST(CorrelationView, DrawsTheFitAndBandLinesOfThreeSix) {
  // y = 0.9 x - 10 kip exactly plus a known alternating residual.
  Eigen::VectorXd x(6), y(6);
  x << 50, 80, 120, 160, 200, 240;
  const double res[6] = {3, -3, 3, -3, 3, -3};
  for (int i = 0; i < 6; ++i) y(i) = 0.9 * x(i) - 10.0 + res[i];
  x *= dm::units::kip;
  y *= dm::units::kip;
  dm::CorrelationView view;
  view.setData(x, y, QStringLiteral("R_o"), QStringLiteral("R_d"), dm::units::System::US);
  ASSERT_TRUE(view.fit().has_value());
  const dm::LinearRegression& f = *view.fit();
  // The fit line's end points are y = m x + b in kip, and the band lines differ by sigma_m, sigma_b (3.6).
  const QwtPlotCurve* fit = view.curve(dm::CorrelationView::kFit);
  const QwtPlotCurve* upper = view.curve(dm::CorrelationView::kUpper);
  const QwtPlotCurve* lower = view.curve(dm::CorrelationView::kLower);
  ASSERT_TRUE(fit && upper && lower && view.curve(dm::CorrelationView::kEqual) &&
              view.curve(dm::CorrelationView::kPoints));
  const double bKip = f.intercept() / dm::units::kip;
  EXPECT_NEAR(fit->sample(0).y(), bKip, 1e-9);
  const QPointF end = fit->sample(1);
  EXPECT_NEAR(end.y(), f.slope() * end.x() + bKip, 1e-9);
  EXPECT_NEAR(upper->sample(0).y() - bKip, f.sigmaIntercept() / dm::units::kip, 1e-9);
  EXPECT_NEAR(lower->sample(1).y(), (f.slope() - f.sigmaSlope()) * end.x() + bKip - f.sigmaIntercept() / dm::units::kip,
              1e-9);
  EXPECT_NEAR(f.slope(), 0.9, 0.05);
  EXPECT_TRUE(view.statisticsText().contains(QStringLiteral("r = %1").arg(f.r(), 0, 'f', 3)))
      << view.statisticsText().toStdString();
  EXPECT_TRUE(view.statisticsText().contains(QStringLiteral("n = 6")));
  EXPECT_EQ(view.curve(dm::CorrelationView::kPoints)->dataSize(), 6U);
  // Too few points: the engine's error comes through.
  EXPECT_THROW(view.setData(x.head(2), y.head(2), QStringLiteral("x"), QStringLiteral("y")), std::invalid_argument);
}

TEST(CorrelationView, RendersWithEveryPenColour) {
  QTemporaryDir dir;
  Eigen::VectorXd x(5), y(5);
  x << 100, 200, 300, 400, 500;
  y << 110, 190, 320, 380, 520;
  dm::CorrelationView view;
  view.setData(x * 1e3, y * 1e3, QStringLiteral("R_o"), QStringLiteral("R_d"));
  const QString png = dir.filePath(QStringLiteral("corr.png"));
  ASSERT_EQ(dm::FigureExporter::renderTo(&view, png, QSize(900, 700), 96), dm::FigureExporter::Status::Ok);
  QImage image(png);
  ASSERT_EQ(image.size(), QSize(900, 700));
  for (const QString& id : {dm::CorrelationView::kPoints, dm::CorrelationView::kFit, dm::CorrelationView::kUpper})
    EXPECT_GT(countColour(image, view.curve(id)->pen().color()), 50) << id.toStdString();
}

dm::StaticCurve toeSpringCurve() {
  // A uniform pile with only a toe spring: yields at R_u with u = PL/EA + q (App. A2 hand solution).
  const dm::PileModel pile = dm::PileModel::uniform(18.0, 0.00634, 207e9, 7850.0);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(10), q = Eigen::VectorXd::Constant(10, 2.5e-3);
  s(9) = 800e3;
  return dm::StaticAnalysis().run(pile.discretize(10), s, q);
}

TEST(StaticView, ShowsPredictedCurveLoadTestAndRd) {
  dm::StaticView view;
  const dm::StaticCurve c = toeSpringCurve();
  view.setPredicted(c);
  dm::LoadTestCurve test;
  test.load_N.resize(5);
  test.displacement_m.resize(5);
  test.load_N << 0, 200e3, 400e3, 600e3, 800e3;
  test.displacement_m << 0, 2e-3, 4.5e-3, 8e-3, 15e-3;
  view.setLoadTest(test);
  dm::CorrelationResult r;
  r.maxDynamicDisplacement_m = 6e-3;
  r.rd_N = 514.2857e3;
  r.lowerDisplacement_m = 4e-3;
  r.upperDisplacement_m = 9e-3;
  view.setCorrelation(r);
  ASSERT_TRUE(view.curve(dm::StaticView::kPredicted) && view.curve(dm::StaticView::kLoadTest));
  // The predicted curve ends on the R_u plateau.
  const QwtPlotCurve* pred = view.curve(dm::StaticView::kPredicted);
  EXPECT_NEAR(pred->sample(static_cast<int>(pred->dataSize()) - 1).x(), 800.0, 1e-9);  // kN
  EXPECT_NEAR(*view.markerValue(dm::StaticView::kRd), 514.2857, 1e-3);
  EXPECT_NEAR(*view.markerValue(dm::StaticView::kMaxDisplacement), 6.0, 1e-9);  // mm
  EXPECT_NEAR(*view.markerValue(dm::StaticView::kRo), 800.0, 1e-9);
  EXPECT_TRUE(view.axisScaleEngine(QwtPlot::yLeft)->testAttribute(QwtScaleEngine::Inverted));
  view.setUnitSystem(dm::units::System::US);
  EXPECT_NEAR(*view.markerValue(dm::StaticView::kMaxDisplacement), 6.0 / 25.4, 1e-9);  // in
  EXPECT_NEAR(*view.markerValue(dm::StaticView::kRd), 514.2857e3 / dm::units::kip, 1e-3);
  dm::LoadTestCurve bad;
  EXPECT_THROW(view.setLoadTest(bad), std::invalid_argument);
  view.clear();
  EXPECT_FALSE(view.curve(dm::StaticView::kPredicted));
}

}  // namespace
