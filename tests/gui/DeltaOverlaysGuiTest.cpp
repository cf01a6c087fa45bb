// Issue #20 item 11: after a match the Delta view of the main window shows the Reduced Delta curve (A3.65) and
// the Resistance Delta overlays of the shown solution, from the same core calls as the report (the thesis
// routine's initial prediction, the single-element simulation), and the Match tab's time plots have the L/c axis.

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>

#include "GuiFixture.h"
#include "InspectionController.h"
#include "ProjectController.h"
#include "match/ForwardModel.h"
#include "match/ThesisRoutine.h"
#include "widgets/DeltaView.h"
#include "widgets/MatchView.h"

namespace {

using dm::test::curveY;

class DeltaOverlaysGui : public dm::test::GuiFixture {};

TEST_F(DeltaOverlaysGui, AMatchedBlowShowsReducedAndResistanceDeltaCurvesOfItsSolution) {
  ASSERT_TRUE(openToledo());
  EXPECT_EQ(m_window->deltaView()->curve(QStringLiteral("Reduced")), nullptr) << "no solution yet";
  ASSERT_EQ(match(QStringLiteral("auto")), 0);
  const dm::ProjectSolution& sol = m_window->projects()->project().blows[0].solutions[0];
  const dm::ForwardModel model(m_window->blow(), dm::forwardParamsOf(sol));
  const dm::ThesisResult curves = dm::ThesisRoutine(model).initialCurves();
  const std::vector<double> reduced = curveY(m_window->deltaView(), QStringLiteral("Reduced"));
  ASSERT_EQ(reduced.size(), static_cast<std::size_t>(curves.reducedDelta.size()));
  for (std::size_t k = 0; k < reduced.size(); k += 9)
    EXPECT_NEAR(reduced[k], curves.reducedDelta(static_cast<Eigen::Index>(k)) / 1e3, 1e-9) << k;
  std::vector<int> loaded;
  for (int e = 0; e < sol.soil.size(); ++e)
    if (sol.soil.ultimate_N(e) > 0.0) loaded.push_back(e);
  ASSERT_FALSE(loaded.empty());
  EXPECT_EQ(m_window->deltaView()->overlayElements(), loaded);
  const int toe = loaded.back();
  const dm::ResistanceDelta rd = dm::DeltaView::elementResistanceDelta(model, sol.soil, toe);
  const std::vector<double> overlay =
      curveY(m_window->deltaView(), dm::DeltaView::kOverlayPrefix + QString::number(toe));
  ASSERT_EQ(overlay.size(), static_cast<std::size_t>(rd.delta.size()));
  for (std::size_t k = 0; k < overlay.size(); k += 9)
    EXPECT_NEAR(overlay[k], rd.delta(static_cast<Eigen::Index>(k)) / 1e3, 1e-9) << k;
  // The Match tab's time plots carry the L/c axis of the blow.
  dm::MatchView* mv = m_window->inspection()->matchView();
  for (dm::PlotView* p : {mv->forcePlot(), mv->displacementPlot()}) {
    EXPECT_TRUE(p->axisEnabled(QwtPlot::xTop));
    EXPECT_NEAR(p->travelTimeAxis(), m_window->blow().travelTime_s * 1e3, 1e-9);
  }
}

}  // namespace
