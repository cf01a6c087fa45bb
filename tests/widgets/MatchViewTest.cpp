// MatchView on the bundled slow-rise record with its automatic N = 10 solution: the curves are the engine's
// arrays (simulateSolution) in display units, the slider picks the pile force profile of that sample, the
// unit switch relabels and rescales by the exact factors, and a second solution overlays its computed force.

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <qwt_interval.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>
#include <QSlider>

#include "AnalysisViewData.h"
#include "match/ForwardModel.h"
#include "match/SolutionSignals.h"
#include "units/Units.h"
#include "widgets/MatchView.h"

namespace {

using dm::MatchView;

void expectCurveEquals(const QwtPlotCurve* c, const Eigen::VectorXd& x, const Eigen::VectorXd& y, double xs,
                       double ys) {
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->dataSize(), static_cast<size_t>(x.size()));
  for (Eigen::Index k = 0; k < x.size(); k += 7) {
    const QPointF p = c->data()->sample(static_cast<size_t>(k));
    EXPECT_NEAR(p.x(), x(k) * xs, 1e-9 * std::max(1.0, std::fabs(x(k) * xs)));
    EXPECT_NEAR(p.y(), y(k) * ys, 1e-9 * std::max(1.0, std::fabs(y(k) * ys)));
  }
}

TEST(MatchView, CurvesAreTheEngineArraysInDisplayUnits) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;
  MatchView view;
  view.setSolution(blow, sol, dm::test::tenElements());
  const dm::SolutionSignals s = dm::simulateSolution(blow, sol, dm::test::tenElements());
  ASSERT_NE(view.solutionSignals(), nullptr);
  EXPECT_EQ(view.solutionSignals()->t.size(), s.t.size());
  const double ms = 1e3, kn = 1e-3, mm = 1e3;
  expectCurveEquals(view.forcePlot()->curve("measured"), s.t, s.measuredForce_N, ms, kn);
  expectCurveEquals(view.forcePlot()->curve("computed"), s.t, s.computedForce_N, ms, kn);
  expectCurveEquals(view.forcePlot()->curve("Zv"), s.t, s.measuredZv_N, ms, kn);
  expectCurveEquals(view.displacementPlot()->curve("top"), s.t, s.topDisplacement_m, ms, mm);
  expectCurveEquals(view.displacementPlot()->curve("middle"), s.t, s.middleDisplacement_m, ms, mm);
  expectCurveEquals(view.displacementPlot()->curve("toe"), s.t, s.toeDisplacement_m, ms, mm);
  EXPECT_GT(s.topDisplacement_m.maxCoeff(), s.toeDisplacement_m.maxCoeff() * 0.5);  // a real match, not zeros
  EXPECT_TRUE(view.forcePlot()->axisTitle(QwtPlot::yLeft).text().contains("kN"));
  EXPECT_TRUE(view.displacementPlot()->axisTitle(QwtPlot::yLeft).text().contains("mm"));
}

TEST(MatchView, SliderShowsThePileForceProfileOfThatSample) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;
  MatchView view;
  view.setSolution(blow, sol, dm::test::tenElements());
  const dm::SolutionSignals s = dm::simulateSolution(blow, sol, dm::test::tenElements());
  ASSERT_TRUE(view.hasProfile());
  const int k = static_cast<int>(s.t.size() / 3);
  view.slider()->setValue(k);
  EXPECT_EQ(view.timeIndex(), k);
  EXPECT_DOUBLE_EQ(view.pickedTime_s(), s.t(k));
  EXPECT_NEAR(view.forcePlot()->markerValue(MatchView::kPicked).value(), s.t(k) * 1e3, 1e-9);

  // Node 0 is the top: the computed top force of that sample; the toe node is at L.
  const QwtPlotCurve* c = view.profilePlot()->curve("force");
  ASSERT_NE(c, nullptr);
  const Eigen::VectorXd p = view.profileForce_N(k);
  ASSERT_EQ(c->dataSize(), static_cast<size_t>(p.size()));
  EXPECT_NEAR(c->data()->sample(0).x(), s.computedForce_N(k) * 1e-3, 1e-9);
  EXPECT_NEAR(c->data()->sample(0).y(), 0.0, 1e-12);
  EXPECT_NEAR(c->data()->sample(c->dataSize() - 1).y(), blow.pile.length(), 1e-9);
  for (Eigen::Index j = 0; j < p.size(); ++j)
    EXPECT_NEAR(c->data()->sample(static_cast<size_t>(j)).x(), p(j) * 1e-3, 1e-9);

  // The springs are the solver's: independently re-run and sampled the way the engine samples histories.
  const dm::ForwardModel model(blow, dm::test::tenElements());
  const dm::SolverResult r = model.simulate(model.soilModel(sol.soil));
  const double dt = r.t(1) - r.t(0);
  ASSERT_EQ(p.size(), r.springForce.rows() + 2);
  for (int j = 0; j < r.springForce.rows(); j += 5)
    EXPECT_NEAR(p(j + 1), model.historyAt(r.springForce, j, s.t(k), dt), 1e-6) << "spring " << j;

  // Over all samples, the profile at each element's lower end stays within the engine's envelope (the
  // spring just above that end, as SolutionSignals takes it; profile point j + 1 is spring j).
  for (Eigen::Index e = 0; e + 1 < s.elementDepth_m.size(); ++e) {
    int spring = 0;
    while (spring + 1 < r.springForce.rows() && model.pile().depth_m(spring) < s.elementDepth_m(e) - 1e-9) ++spring;
    double peak = 0.0;
    for (int kk = 0; kk < static_cast<int>(s.t.size()); ++kk)
      peak = std::max(peak, view.profileForce_N(kk)(static_cast<Eigen::Index>(spring + 1)));
    EXPECT_LE(peak, s.maxCompression_N(e) * (1.0 + 1e-9) + 1e-6);
    EXPECT_GE(peak, 0.9 * s.maxCompression_N(e)) << "element " << e;
  }
  // Toe velocity readout of this sample.
  EXPECT_TRUE(view.readoutText().contains(QString::number(s.toeVelocity_mps(k), 'f', 3)))
      << view.readoutText().toStdString();
}

// Issue #17: setSolution ran the solver twice on the GUI thread, once in simulateSolution for the curves
// and again for the histories of the pile force profile. One update is one solver run, and the profile
// and the curves come from that run.
TEST(MatchView, SetSolutionRunsTheSolverOnce) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;  // matched before counting
  MatchView view;
  const long before = dm::ForwardModel::solverRuns();
  view.setSolution(blow, sol, dm::test::tenElements());
  EXPECT_EQ(dm::ForwardModel::solverRuns() - before, 1);
  ASSERT_TRUE(view.hasProfile());
  ASSERT_NE(view.solutionSignals(), nullptr);
  const dm::SolutionSignals& s = *view.solutionSignals();
  for (int k = 0; k < static_cast<int>(s.t.size()); k += 50)
    EXPECT_EQ(view.profileForce_N(k)(0), s.computedForce_N(k)) << "sample " << k;
  // An overlay is one more run; a mismatched solution still throws as simulateSolution does.
  view.setOverlay(QStringLiteral("again"), blow, sol, dm::test::tenElements());
  EXPECT_EQ(dm::ForwardModel::solverRuns() - before, 2);
  dm::ForwardModelParams twelve = dm::test::tenElements();
  twelve.elements = 12;
  EXPECT_THROW(view.setSolution(blow, sol, twelve), std::invalid_argument);
}

TEST(MatchView, UsUnitsRelabelAndRescaleByTheExactFactor) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;
  MatchView view;
  view.setSolution(blow, sol, dm::test::tenElements());
  const int k = 200;
  view.setTimeIndex(k);
  const double fSi = view.forcePlot()->curve("computed")->data()->sample(k).y();
  const double uSi = view.displacementPlot()->curve("top")->data()->sample(k).y();
  const double pSi = view.profilePlot()->curve("force")->data()->sample(3).x();
  const double dSi = view.profilePlot()->curve("force")->data()->sample(3).y();
  view.setUnitSystem(dm::units::System::US);
  EXPECT_TRUE(view.forcePlot()->axisTitle(QwtPlot::yLeft).text().contains("kip"));
  EXPECT_FALSE(view.forcePlot()->axisTitle(QwtPlot::yLeft).text().contains("kN"));
  EXPECT_TRUE(view.displacementPlot()->axisTitle(QwtPlot::yLeft).text().contains("(in)"));
  EXPECT_TRUE(view.profilePlot()->axisTitle(QwtPlot::xBottom).text().contains("kip"));
  EXPECT_TRUE(view.profilePlot()->axisTitle(QwtPlot::yLeft).text().contains("ft"));
  EXPECT_EQ(view.timeIndex(), k);
  const double kipPerKn = dm::units::kN / dm::units::kip;
  EXPECT_NEAR(view.forcePlot()->curve("computed")->data()->sample(k).y(), fSi * kipPerKn, 1e-12 * std::fabs(fSi));
  EXPECT_NEAR(view.displacementPlot()->curve("top")->data()->sample(k).y(), uSi * 1e-3 / dm::units::inch,
              1e-12 * std::fabs(uSi));
  EXPECT_NEAR(view.profilePlot()->curve("force")->data()->sample(3).x(), pSi * kipPerKn, 1e-12 * std::fabs(pSi));
  EXPECT_NEAR(view.profilePlot()->curve("force")->data()->sample(3).y(), dSi / dm::units::ft, 1e-12);
  EXPECT_TRUE(view.readoutText().contains("ft/s"));
  EXPECT_TRUE(view.readoutText().contains("kip"));
}

TEST(MatchView, OverlayDrawsTheSecondSolutionsComputedForce) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;
  dm::Solution inspected = sol;
  inspected.name = "by inspection";
  inspected.soil.ultimate_N(8) += 40e3;  // move resistance between two elements
  inspected.soil.ultimate_N(5) = std::max(0.0, inspected.soil.ultimate_N(5) - 40e3);
  MatchView view;
  view.setSolution(blow, sol, dm::test::tenElements());
  EXPECT_EQ(view.forcePlot()->curve("overlay"), nullptr);
  view.setOverlay("by inspection", blow, inspected, dm::test::tenElements());
  const dm::SolutionSignals o = dm::simulateSolution(blow, inspected, dm::test::tenElements());
  const QwtPlotCurve* c = view.forcePlot()->curve("overlay");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->title().text().contains("by inspection"));
  expectCurveEquals(c, o.t, o.computedForce_N, 1e3, 1e-3);
  // The two computed forces differ: the overlay is the other solution.
  const QwtPlotCurve* own = view.forcePlot()->curve("computed");
  double diff = 0.0;
  for (size_t k = 0; k < c->dataSize(); ++k)
    diff = std::max(diff, std::fabs(c->data()->sample(k).y() - own->data()->sample(k).y()));
  EXPECT_GT(diff, 1.0);  // kN
  view.clearOverlay();
  EXPECT_EQ(view.forcePlot()->curve("overlay"), nullptr);
  EXPECT_TRUE(view.overlayName().isEmpty());
}

// Issue #15: the waves toggle adds measured WU = (F - Z v)/2 and the solution's computed WU =
// (F computed - Z v)/2 to the force plot in the force units (the 'waves' figure's curves); they survive a
// unit switch and an overlay, and go with the toggle.
TEST(MatchView, WavesToggleShowsMeasuredAndComputedWaveUp) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;
  MatchView view;
  view.setShowWaves(true);  // before any solution: nothing to draw yet, the setting is kept
  EXPECT_EQ(view.forcePlot()->curve("WU_measured"), nullptr);
  view.setSolution(blow, sol, dm::test::tenElements());
  EXPECT_TRUE(view.showWaves());
  const dm::SolutionSignals s = dm::simulateSolution(blow, sol, dm::test::tenElements());
  const Eigen::VectorXd wuMeasured = 0.5 * (s.measuredForce_N - s.measuredZv_N);
  const Eigen::VectorXd wuComputed = 0.5 * (s.computedForce_N - s.measuredZv_N);
  const int before = static_cast<int>(view.forcePlot()->curveIds().size());
  expectCurveEquals(view.forcePlot()->curve("WU_measured"), s.t, wuMeasured, 1e3, 1e-3);
  expectCurveEquals(view.forcePlot()->curve("WU_computed"), s.t, wuComputed, 1e3, 1e-3);
  // Measured and computed F differ by twice the WU difference: the waves show the misfit where it returns.
  const QwtPlotCurve* m = view.forcePlot()->curve("WU_measured");
  const QwtPlotCurve* c = view.forcePlot()->curve("WU_computed");
  for (size_t k = 0; k < m->dataSize(); k += 11)
    EXPECT_NEAR(
        2.0 * (m->data()->sample(k).y() - c->data()->sample(k).y()),
        (s.measuredForce_N(static_cast<Eigen::Index>(k)) - s.computedForce_N(static_cast<Eigen::Index>(k))) * 1e-3,
        1e-9);
  EXPECT_NE(m->pen().color(), c->pen().color());
  EXPECT_TRUE(view.forcePlot()->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("WU")));

  view.setUnitSystem(dm::units::System::US);
  expectCurveEquals(view.forcePlot()->curve("WU_computed"), s.t, wuComputed, 1e3, 1.0 / dm::units::kip);
  view.setOverlay("again", s);
  EXPECT_NE(view.forcePlot()->curve("WU_measured"), nullptr);
  EXPECT_EQ(static_cast<int>(view.forcePlot()->curveIds().size()), before + 1);  // + overlay

  view.setShowWaves(false);
  EXPECT_EQ(view.forcePlot()->curve("WU_measured"), nullptr);
  EXPECT_EQ(view.forcePlot()->curve("WU_computed"), nullptr);
  EXPECT_EQ(static_cast<int>(view.forcePlot()->curveIds().size()), before + 1 - 2);
  EXPECT_FALSE(view.forcePlot()->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("WU")));
  EXPECT_NE(view.forcePlot()->curve("computed"), nullptr);
}

TEST(MatchView, PrecomputedSignalsShowTheEnvelopesWithoutAProfile) {
  const auto& blow = dm::test::toledoBlow();
  MatchView view;
  view.setSignals(dm::simulateSolution(blow, dm::test::toledoAutoMatch().solution, dm::test::tenElements()));
  EXPECT_FALSE(view.hasProfile());
  EXPECT_EQ(view.profilePlot()->curve("force"), nullptr);
  EXPECT_NE(view.profilePlot()->curve("maxCompression"), nullptr);
  EXPECT_NE(view.forcePlot()->curve("computed"), nullptr);
  EXPECT_TRUE(view.profileForce_N(3).size() == 0);
}

}  // namespace

namespace {

// Issue #20: beside the force match, the waves plot draws the measured and computed Z v and WU of the matched
// blow: the engine's arrays (SolutionSignals) in the user's force units, on the force plot's time axis.
TEST(MatchView, WavesPlotDrawsMeasuredAndComputedZvAndWaveUpOfTheMatch) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;
  MatchView view;
  view.resize(1200, 800);
  view.setSolution(blow, sol, dm::test::tenElements());
  const dm::SolutionSignals s = dm::simulateSolution(blow, sol, dm::test::tenElements());
  ASSERT_EQ(s.computedZv_N.size(), s.t.size());
  dm::PlotView* w = view.wavesPlot();
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->curveIds().size(), 4);
  const double ms = 1e3, kn = 1e-3;
  expectCurveEquals(w->curve("Zv_measured"), s.t, s.measuredZv_N, ms, kn);
  expectCurveEquals(w->curve("Zv_computed"), s.t, s.computedZv_N, ms, kn);
  expectCurveEquals(w->curve("WU_measured"), s.t, s.measuredWaveUp_N(), ms, kn);
  expectCurveEquals(w->curve("WU_computed"), s.t, s.computedWaveUp_N(), ms, kn);
  // The computed Z v is the model's own top motion: close to the measured input, not the same array.
  EXPECT_GT((s.computedZv_N - s.measuredZv_N).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((s.computedZv_N - s.measuredZv_N).cwiseAbs().maxCoeff(), 0.05 * s.measuredZv_N.cwiseAbs().maxCoeff());
  EXPECT_TRUE(w->axisTitle(QwtPlot::yLeft).text().contains("kN"));
  // One time axis: the waves plot shows the force plot's, also after a zoom of the force plot.
  auto interval = [](const dm::PlotView* p) { return p->axisScaleDiv(QwtPlot::xBottom).interval(); };
  EXPECT_DOUBLE_EQ(interval(w).minValue(), interval(view.forcePlot()).minValue());
  EXPECT_DOUBLE_EQ(interval(w).maxValue(), interval(view.forcePlot()).maxValue());
  view.forcePlot()->setAxisScale(QwtPlot::xBottom, 2.0, 9.0);
  view.forcePlot()->replot();
  EXPECT_DOUBLE_EQ(interval(w).minValue(), 2.0);
  EXPECT_DOUBLE_EQ(interval(w).maxValue(), 9.0);
  // The picked time is marked here too.
  view.setTimeIndex(150);
  ASSERT_TRUE(w->markerValue(MatchView::kPicked).has_value());
  EXPECT_NEAR(w->markerValue(MatchView::kPicked).value(), s.t(150) * ms, 1e-9);
  // US customary: kip, by the exact factor.
  view.setUnitSystem(dm::units::System::US);
  EXPECT_TRUE(w->axisTitle(QwtPlot::yLeft).text().contains("kip"));
  expectCurveEquals(w->curve("Zv_computed"), s.t, s.computedZv_N, ms, 1.0 / dm::units::kip);
  expectCurveEquals(w->curve("WU_computed"), s.t, s.computedWaveUp_N(), ms, 1.0 / dm::units::kip);
  view.clear();
  EXPECT_TRUE(w->curveIds().isEmpty());
}

}  // namespace
