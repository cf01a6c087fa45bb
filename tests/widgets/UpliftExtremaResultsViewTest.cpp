// Issue #18 in the widgets: the static view's toe and uplift curves, the extrema view along the pile and the
// results table in the user's units.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>

#include "PhysicsFixtures.h"
#include "pile/CharacteristicsMesh.h"
#include "solver/CharacteristicsSolver.h"
#include "statics/PileExtrema.h"
#include "statics/ResultsTable.h"
#include "statics/StaticAnalysis.h"
#include "units/Units.h"
#include "widgets/ExtremaView.h"
#include "widgets/ResultsTableView.h"
#include "widgets/StaticView.h"

namespace {

TEST(StaticView, DrawsTheToeAndUpliftCurvesBesideTheTopOne) {
  const dm::LumpedPile pile = dm::test::f60Pile().discretize(11);
  Eigen::VectorXd s0 = Eigen::VectorXd::Constant(11, 50e3), q = Eigen::VectorXd::Constant(11, 2.5e-3);
  s0(10) = 300e3;
  dm::StaticAnalysisParams p;
  p.tensionRatio = 0.5;
  const dm::StaticCurve down = dm::StaticAnalysis(p).run(pile, s0, q);
  const dm::StaticCurve up = dm::StaticAnalysis(p).uplift(pile, s0, q);
  dm::StaticView view;
  view.setPredicted(down);
  view.setUplift(up);
  const QwtPlotCurve* toe = view.curve(dm::StaticView::kPredictedToe);
  const QwtPlotCurve* uplift = view.curve(dm::StaticView::kUplift);
  ASSERT_TRUE(toe && uplift && view.curve(dm::StaticView::kUpliftToe));
  // The last yield point: the toe displacement of the analysis, in mm, at R_u in kN.
  const int last = static_cast<int>(toe->dataSize()) - 2;
  EXPECT_NEAR(toe->sample(last).x(), down.ultimate_N / 1e3, 1e-9);
  EXPECT_NEAR(toe->sample(last).y(), down.ultimatePoint().displacement_m(10) * 1e3, 1e-9);
  // Uplift: half the skin (the toe's 300 kN carries no tension), 0.5 x 10 x 50 kN minus element 0 (A2.3).
  EXPECT_NEAR(uplift->sample(static_cast<int>(uplift->dataSize()) - 1).x(), 0.5 * 9 * 50.0, 1e-9);
  view.clear();
  EXPECT_FALSE(view.curve(dm::StaticView::kUplift));
}

TEST(ExtremaView, PlotsStressesAlongDepthWithThePeakTension) {
  const dm::PileModel pile = dm::test::f60Pile();
  const dm::CharacteristicsMesh mesh = dm::CharacteristicsMesh::build(pile, pile.travelTime() / 40.0);
  dm::SolverParams params;
  params.boundary = dm::TopBoundary::Force;
  params.duration_s = 3.0 * pile.travelTime();
  const int n = 2001;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, params.duration_s);
  Eigen::VectorXd f(n);
  for (int i = 0; i < n; ++i)
    f(i) = t(i) <= pile.travelTime() ? 1e6 * std::sin(std::numbers::pi * t(i) / pile.travelTime()) : 0.0;
  const dm::SolverResult r = dm::CharacteristicsSolver(mesh, params).run(t, f, dm::SoilModel());
  const dm::PileExtrema x(r, mesh.asLumpedPile(), pile);
  dm::ExtremaView view;
  view.setExtrema(x);
  const QwtPlotCurve* tension = view.curve(dm::ExtremaView::kTension);
  ASSERT_TRUE(tension && view.curve(dm::ExtremaView::kCompression));
  EXPECT_EQ(static_cast<int>(tension->dataSize()), x.size());
  const double area = pile.segments().front().area_m2;
  EXPECT_NEAR(tension->sample(5).x(), x.maxTension()(5) / area / 1e6, 1e-9);  // MPa
  EXPECT_NEAR(*view.markerValue(dm::ExtremaView::kPeakTension), x.peakTensionStress().depth_m, 1e-9);
  view.setUnitSystem(dm::units::System::US);
  EXPECT_NEAR(view.curve(dm::ExtremaView::kTension)->sample(5).x(), x.maxTension()(5) / area / dm::units::ksi, 1e-9);
  EXPECT_NEAR(*view.markerValue(dm::ExtremaView::kPeakTension), x.peakTensionStress().depth_m / dm::units::ft, 1e-9);
  view.clear();
  EXPECT_FALSE(view.curve(dm::ExtremaView::kTension));
}

TEST(ResultsTableView, ShowsTheElementsAndTotalsInTheUsersUnits) {
  dm::SoilParameters soil;
  soil.ultimate_N.resize(3);
  soil.ultimate_N << 0.0, 100e3, 200e3;
  soil.quake_m = Eigen::VectorXd::Constant(3, 2.54e-3);
  soil.damping_Nspm.resize(3);
  soil.damping_Nspm << 0.0, 10e3, 30e3;
  Eigen::VectorXd top(3), bottom(3);
  top << 0.0, 5.0, 10.0;
  bottom << 5.0, 10.0, 10.0;
  const dm::ResultsTable table = dm::ResultsTable::build(soil, top, bottom, 500e3, 0.01, 0.005);
  dm::ResultsTableView view;
  view.setTable(table);
  ASSERT_EQ(view.rowCount(), 3 + 12);
  EXPECT_EQ(view.item(2, 0)->text(), QStringLiteral("toe"));
  EXPECT_EQ(view.item(1, 2)->text(), QStringLiteral("100.00"));  // R_u, kN
  EXPECT_EQ(view.item(0, 3)->text(), QStringLiteral("300.00"));  // force in pile below element 1
  EXPECT_EQ(view.item(1, 8)->text(), QStringLiteral("2.54"));    // quake, mm
  EXPECT_EQ(view.horizontalHeaderItem(2)->text(), QStringLiteral("R_u (kN)"));
  view.setUnitSystem(dm::units::System::US);
  EXPECT_EQ(view.horizontalHeaderItem(2)->text(), QStringLiteral("R_u (kip)"));
  EXPECT_EQ(view.item(1, 8)->text(), QStringLiteral("0.10"));  // in
  EXPECT_NEAR(view.item(1, 2)->text().toDouble(), 100e3 / dm::units::kip, 0.005);
  view.clearTable();
  EXPECT_EQ(view.rowCount(), 0);
}

}  // namespace
