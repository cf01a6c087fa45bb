// Issue #20, item 16: the Results dock shows the toe and shaft ranges the report prints, no zero-width
// range, and a clearly better automatic match does not stay behind an earlier thesis solution.

#include <gtest/gtest.h>
#include <QTableWidget>

#include "project/Project.h"
#include "widgets/ResultsView.h"
#include "widgets/SolutionListModel.h"

namespace {

dm::ProjectSolution engineSolution(const char* name, const char* method, double mq) {
  dm::ProjectSolution s;
  s.name = name;
  s.method = method;
  s.quality.quality = mq;
  s.soil = dm::SoilParameters::zeros(3);
  s.soil.ultimate_N << 0.0, 200e3, 100e3;  // shaft 200 kN, toe 100 kN
  s.soil.quake_m.setConstant(2.5e-3);
  s.hasResults = true;
  return s;
}

TEST(SolutionList, ABetterEngineMatchBecomesPreferredButAnEditByInspectionStays) {
  dm::SolutionListModel list;
  list.append(engineSolution("thesis routine", "thesis", 0.010));
  ASSERT_TRUE(list.solutions()[0].preferred);
  list.append(engineSolution("automatic", "auto", 0.002));  // matches five times better
  EXPECT_FALSE(list.solutions()[0].preferred);
  EXPECT_TRUE(list.solutions()[1].preferred);
  list.append(engineSolution("automatic", "auto", 0.003));  // worse than the preferred one
  EXPECT_TRUE(list.solutions()[1].preferred);
  EXPECT_FALSE(list.solutions()[2].preferred);

  dm::SolutionListModel edited;
  edited.append(engineSolution("by inspection 1", "inspection", 0.010));
  edited.append(engineSolution("automatic", "auto", 0.001));
  EXPECT_TRUE(edited.solutions()[0].preferred) << "the engineer's solution is never displaced";
  EXPECT_FALSE(edited.solutions()[1].preferred);
}

TEST(ResultsView, ShowsTheToeAndShaftRangesAndNoZeroWidthRange) {
  dm::ResultsView view;
  dm::Solution s = engineSolution("automatic", "auto", 0.002);
  s.precompression_N = 50e3;
  s.capacityRange_N = {340e3, 360e3};
  s.toeRange_N = {80e3, 120e3};
  s.shaftRange_N = {180e3, 220e3};
  view.setSolution(s);
  EXPECT_EQ(view.text(dm::ResultsView::CapacityRange), QStringLiteral("340 kN \u2013 360 kN"));
  EXPECT_EQ(view.text(dm::ResultsView::ToeRange), QStringLiteral("80 kN \u2013 120 kN (S_o 100 kN)"));
  EXPECT_EQ(view.text(dm::ResultsView::ShaftRange), QStringLiteral("180 kN \u2013 220 kN (S_o 200 kN)"));

  s.capacityRange_N = {350e3, 350e3};  // a "range" of one point: nothing was searched
  s.toeRange_N = {0.0, 0.0};
  view.setSolution(s);
  EXPECT_EQ(view.text(dm::ResultsView::CapacityRange), QStringLiteral("\u2014"));
  EXPECT_EQ(view.text(dm::ResultsView::ToeRange), QStringLiteral("\u2014"));
}

}  // namespace
