#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_text.h>
#include <QApplication>
#include <QMouseEvent>

#include "AnalysisViewData.h"
#include "SyntheticBlow.h"
#include "match/SolutionSignals.h"
#include "match/ThesisRoutine.h"
#include "units/Units.h"
#include "widgets/DeltaView.h"

namespace {

using dm::DeltaView;

//! A MeasuredDelta built by hand from the synthetic blow: F_free = Z v - F before 2L/c is not the
//! point here; the view only has to plot what it is given, so simple distinct arrays suffice.
dm::MeasuredDelta handMadeDelta(const dm::BlowSignals& blow) {
  dm::MeasuredDelta d;
  d.t = blow.t;
  d.force = blow.force;
  d.zv = blow.velocity * blow.impedance_Nspm;
  d.freeForce = 0.5 * blow.force;
  d.delta = d.force - d.freeForce;
  return d;
}

TEST(DeltaView, PlotsDeltaForceAndFreeForceWithTmMarkers) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  DeltaView view;
  view.setDelta(handMadeDelta(blow), blow);
  ASSERT_NE(view.curve("Delta"), nullptr);
  ASSERT_NE(view.curve("F"), nullptr);
  ASSERT_NE(view.curve("Ffree"), nullptr);
  const auto k = static_cast<size_t>(116);  // t = 0.8 ms, F = 1200 kN
  EXPECT_NEAR(view.curve("Delta")->sample(k).x(), 0.8, 1e-9);
  EXPECT_NEAR(view.curve("Delta")->sample(k).y(), 600.0, 1e-6);
  EXPECT_NEAR(view.curve("Ffree")->sample(k).y(), 600.0, 1e-6);
  EXPECT_NEAR(view.curve("F")->sample(k).y(), 1200.0, 1e-6);
  EXPECT_NEAR(view.markerTime(DeltaView::kTMax).value(), 0.8e-3, 1e-15);
  EXPECT_NEAR(view.markerTime(DeltaView::kTMaxPlus2L).value(), 0.8e-3 + blow.twoLoverC(), 1e-12);
}

TEST(DeltaView, GuidesAtTmPlusTwiceTheTravelTimeToEachDepth) {
  dm::BlowSignals blow = dm::test::syntheticBlow();
  // Two segments: 10 m steel (c1 = 5135.1 m/s) over 8 m concrete (c2 = sqrt(4e10 / 2400) = 4082.5 m/s).
  blow.pile = dm::PileModel({{10.0, 0.006335, 2.07e11, 7850.0}, {8.0, 0.09, 4.0e10, 2400.0}});
  DeltaView view;
  view.setDelta(handMadeDelta(blow), blow);
  view.setGuideDepths({5.0, 15.0, 18.0, 30.0, -1.0});
  const double c1 = std::sqrt(2.07e11 / 7850.0);
  const double c2 = std::sqrt(4.0e10 / 2400.0);
  EXPECT_NEAR(view.guideTime(5.0).value(), 0.8e-3 + 2.0 * 5.0 / c1, 1e-12);
  EXPECT_NEAR(view.guideTime(15.0).value(), 0.8e-3 + 2.0 * (10.0 / c1 + 5.0 / c2), 1e-12);
  EXPECT_NEAR(view.guideTime(18.0).value(), 0.8e-3 + 2.0 * (10.0 / c1 + 8.0 / c2), 1e-12);
  EXPECT_FALSE(view.guideTime(30.0).has_value());
  EXPECT_FALSE(view.guideTime(0.0).has_value());

  EXPECT_FALSE(view.hasMarker(DeltaView::kGuidePrefix + "0"));  // guides are off by default
  view.setShowGuides(true);
  int guides = 0;
  for (const QString& id : view.markerIds())
    if (id.startsWith(DeltaView::kGuidePrefix)) ++guides;
  EXPECT_EQ(guides, 3);  // 30 m and -1 m are outside the pile
  EXPECT_NEAR(view.markerTime(DeltaView::kGuidePrefix + "1").value(), view.guideTime(15.0).value(), 1e-12);
  view.setShowGuides(false);
  EXPECT_FALSE(view.hasMarker(DeltaView::kGuidePrefix + "0"));
}

TEST(DeltaView, RejectsArraysOfDifferentSize) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  dm::MeasuredDelta d = handMadeDelta(blow);
  d.delta.conservativeResize(d.delta.size() - 3);
  DeltaView view;
  EXPECT_THROW(view.setDelta(d, blow), std::invalid_argument);
  EXPECT_TRUE(view.curveIds().isEmpty());
}

TEST(DeltaView, EWindowsAreShadedWithTheEnginesBoundsAndValues) {
  const auto& blow = dm::test::toledoBlow();
  const dm::SolutionSignals s =
      dm::simulateSolution(blow, dm::test::toledoAutoMatch().solution, dm::test::tenElements());
  DeltaView view;
  view.setDelta(dm::measuredDelta(blow), blow);
  EXPECT_FALSE(view.windowInterval(1).has_value());
  view.setSolutionSignals(s);
  const dm::MatchWindows& w = s.windows;
  const double bounds[3][2] = {{w.e1Begin(), w.e1End()}, {w.e2Begin(), w.e2End()}, {w.e3Begin(), w.e3End()}};
  for (int k = 1; k <= 3; ++k) {
    const auto iv = view.windowInterval(k);
    ASSERT_TRUE(iv.has_value()) << k;
    EXPECT_NEAR(iv->first, bounds[k - 1][0], 1e-12) << k;
    EXPECT_NEAR(iv->second, bounds[k - 1][1], 1e-12) << k;
  }
  EXPECT_FALSE(view.windowInterval(4).has_value());
  int zones = 0;
  for (const QwtPlotItem* item : view.itemList(QwtPlotItem::Rtti_PlotZone))
    if (item->isVisible()) ++zones;
  EXPECT_EQ(zones, 3);
  // E1-E3 and CR1-CR3 of the engine, in kN.
  const QString text = view.windowsText();
  EXPECT_TRUE(text.contains(QStringLiteral("E1 = %1 kN").arg(s.quality.e1 / 1e3, 0, 'f', 1))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("CR3 = %1 kN").arg(s.quality.cr3 / 1e3, 0, 'f', 1))) << text.toStdString();
  // Error Delta = measured - computed.
  const QwtPlotCurve* err = view.curve("Error");
  ASSERT_NE(err, nullptr);
  const auto k = static_cast<size_t>(s.t.size() / 2);
  EXPECT_NEAR(err->data()->sample(k).y(), (s.measuredForce_N(k) - s.computedForce_N(k)) / 1e3, 1e-9);
  // Element guides t_i = t_m + 2 x_i / c, labelled 1..10.
  view.setShowGuides(true);
  int guides = 0;
  for (const QString& id : view.markerIds())
    if (id.startsWith(DeltaView::kGuidePrefix)) ++guides;
  EXPECT_EQ(guides, 10);
  const double c = blow.pile.length() / blow.travelTime_s;
  EXPECT_NEAR(view.markerTime(DeltaView::kGuidePrefix + "9").value(),
              blow.tMaxVelocity_s + 2.0 * s.elementDepth_m(9) / c, 1e-9);
  view.clearMatchWindows();
  EXPECT_FALSE(view.windowInterval(2).has_value());
}

TEST(DeltaView, ReducedDeltaAndResistanceDeltaOverlays) {
  const auto& blow = dm::test::toledoBlow();
  const dm::ForwardModel model(blow, dm::test::tenElements());
  const dm::ThesisResult tr = dm::ThesisRoutine(model).run();
  DeltaView view;
  view.setDelta(dm::measuredDelta(blow), blow);
  view.setReducedDelta(tr.t, tr.reducedDelta);
  const QwtPlotCurve* red = view.curve("Reduced");
  ASSERT_NE(red, nullptr);
  const auto k = static_cast<size_t>(tr.t.size() * 2 / 3);
  EXPECT_NEAR(red->data()->sample(k).x(), tr.t(static_cast<Eigen::Index>(k)) * 1e3, 1e-9);
  EXPECT_NEAR(red->data()->sample(k).y(), tr.reducedDelta(static_cast<Eigen::Index>(k)) / 1e3, 1e-9);
  EXPECT_THROW(view.setReducedDelta(tr.t, tr.reducedDelta.head(3)), std::invalid_argument);

  // The Resistance Delta of element 8 alone starts 2 x_8 / c after the wave passes the gauges (Ch. II.4).
  dm::SoilParameters soil = dm::test::toledoAutoMatch().solution.soil;
  soil.ultimate_N(8) = std::max(soil.ultimate_N(8), 30e3);
  soil.quake_m(8) = 2.5e-3;
  view.showResistanceDeltas(model, soil, {8, 4});
  EXPECT_EQ(view.overlayElements(), (std::vector<int>{4, 8}));
  const QwtPlotCurve* r8 = view.curve(DeltaView::kOverlayPrefix + "8");
  ASSERT_NE(r8, nullptr);
  EXPECT_TRUE(r8->title().text().contains("element 9"));
  const dm::ResistanceDelta rd = DeltaView::elementResistanceDelta(model, soil, 8);
  const double arrival = 2.0 * model.elementDepth(7) / (blow.pile.length() / blow.travelTime_s);
  double early = 0.0, late = 0.0;
  for (Eigen::Index i = 0; i < rd.t.size(); ++i) {
    if (rd.t(i) < 0.8 * arrival) early = std::max(early, std::fabs(rd.delta(i)));
    if (rd.t(i) > arrival) late = std::max(late, std::fabs(rd.delta(i)));
  }
  EXPECT_LT(early, 0.02 * late);
  EXPECT_GT(late, 5e3);
  ASSERT_EQ(r8->dataSize(), static_cast<size_t>(rd.t.size()));
  EXPECT_NEAR(r8->data()->sample(static_cast<size_t>(rd.t.size() / 2)).y(), rd.delta(rd.t.size() / 2) / 1e3, 1e-9);
  EXPECT_THROW((void)DeltaView::elementResistanceDelta(model, soil, 10), std::invalid_argument);
  view.clearResistanceDeltaOverlays();
  EXPECT_TRUE(view.overlayElements().empty());
  EXPECT_EQ(view.curve(DeltaView::kOverlayPrefix + "8"), nullptr);
}

TEST(DeltaView, ModelCurvesOfAMatchedBlowAreTheCoreCurvesAndToggleInTheLegend) {
  const auto& blow = dm::test::toledoBlow();
  const dm::Solution& sol = dm::test::toledoAutoMatch().solution;
  const dm::ForwardModel model(blow, dm::test::tenElements());
  DeltaView view;
  view.setDelta(dm::measuredDelta(blow), blow);
  view.showModelCurves(model, sol.soil);
  // The Reduced Delta is the thesis routine's (A3.65), the one the report's delta_curves figure draws.
  const dm::ThesisResult full = dm::ThesisRoutine(model).run();
  const QwtPlotCurve* red = view.curve("Reduced");
  ASSERT_NE(red, nullptr);
  ASSERT_EQ(red->dataSize(), static_cast<size_t>(full.t.size()));
  for (Eigen::Index k = 0; k < full.t.size(); k += 11) {
    EXPECT_NEAR(red->data()->sample(static_cast<size_t>(k)).x(), full.t(k) * 1e3, 1e-9);
    EXPECT_NEAR(red->data()->sample(static_cast<size_t>(k)).y(), full.reducedDelta(k) / 1e3, 1e-9);
  }
  EXPECT_TRUE(red->isVisible());
  // One Resistance Delta overlay per element with S0 > 0, each the core's single-element curve.
  std::vector<int> loaded;
  for (int e = 0; e < sol.soil.size(); ++e)
    if (sol.soil.ultimate_N(e) > 0.0) loaded.push_back(e);
  ASSERT_GE(loaded.size(), 2u);
  EXPECT_EQ(view.overlayElements(), loaded);
  for (const int e : {loaded.front(), loaded.back()}) {
    const dm::ResistanceDelta rd = DeltaView::elementResistanceDelta(model, sol.soil, e);
    const QwtPlotCurve* c = view.curve(DeltaView::kOverlayPrefix + QString::number(e));
    ASSERT_NE(c, nullptr);
    ASSERT_EQ(c->dataSize(), static_cast<size_t>(rd.t.size()));
    for (Eigen::Index k = 0; k < rd.t.size(); k += 13) {
      EXPECT_NEAR(c->data()->sample(static_cast<size_t>(k)).x(), rd.t(k) * 1e3, 1e-9);
      EXPECT_NEAR(c->data()->sample(static_cast<size_t>(k)).y(), rd.delta(k) / 1e3, 1e-9);
    }
    EXPECT_FALSE(c->isVisible()) << "single-element overlays are shown on request";
  }
  // The overlays share one legend entry; a click on it shows them all, and the choice survives a new solution.
  int toggled = 0;
  QObject::connect(&view, &dm::PlotView::curveToggled, [&](const QString& id, bool on) {
    EXPECT_EQ(id, DeltaView::kOverlaysEntry);
    EXPECT_TRUE(on);
    ++toggled;
  });
  auto* legend = qobject_cast<QwtLegend*>(view.legend());
  ASSERT_NE(legend, nullptr);
  int entries = 0;  // the labels the legend shows (removed ones are hidden before they are deleted)
  for (const QwtLegendLabel* l : legend->findChildren<QwtLegendLabel*>())
    if (l->isVisibleTo(legend)) ++entries;
  EXPECT_EQ(entries, view.curveIds().size() - static_cast<int>(loaded.size()));
  auto* label =
      qobject_cast<QwtLegendLabel*>(legend->legendWidget(view.itemToInfo(view.curve(DeltaView::kOverlaysEntry))));
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->text().text().contains(QString::number(loaded.size())));
  EXPECT_FALSE(label->isChecked());
  for (const QEvent::Type type : {QEvent::MouseButtonPress, QEvent::MouseButtonRelease}) {
    QMouseEvent click(type, QPointF(4.0, 4.0), Qt::LeftButton,
                      type == QEvent::MouseButtonPress ? Qt::LeftButton : Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(label, &click);
  }
  ASSERT_EQ(toggled, 1);
  for (const int e : loaded) EXPECT_TRUE(view.curve(DeltaView::kOverlayPrefix + QString::number(e))->isVisible());
  view.showModelCurves(model, sol.soil);
  for (const int e : loaded) EXPECT_TRUE(view.curve(DeltaView::kOverlayPrefix + QString::number(e))->isVisible());
  EXPECT_TRUE(view.curve("Reduced")->isVisible());
}

TEST(DeltaView, UsUnitsShowKipByTheExactFactor) {
  const dm::BlowSignals blow = dm::test::syntheticBlow();
  DeltaView view;
  view.setDelta(handMadeDelta(blow), blow);
  const auto k = static_cast<size_t>(116);
  view.setUnitSystem(dm::units::System::US);
  EXPECT_TRUE(view.axisTitle(QwtPlot::yLeft).text().contains("kip"));
  EXPECT_NEAR(view.curve("Delta")->data()->sample(k).y(), 600.0 * dm::units::kN / dm::units::kip, 1e-9);
  EXPECT_NEAR(view.curve("Delta")->data()->sample(k).x(), 0.8, 1e-9);  // time stays in ms
  view.setUnitSystem(dm::units::System::SI);
  EXPECT_TRUE(view.axisTitle(QwtPlot::yLeft).text().contains("kN"));
  EXPECT_NEAR(view.curve("Delta")->data()->sample(k).y(), 600.0, 1e-9);
}

}  // namespace
