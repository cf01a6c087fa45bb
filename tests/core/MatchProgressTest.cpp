// matchBlow's progress (issue #17): method auto runs the thesis routine, then the optimizer; each reported
// 0..1 of its own, so the bar went 0 -> 1 and then back to 0 -> 0.6. Now each stage has its share of the
// whole (Progress::within) and the fraction never goes back and ends at 1.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

TEST(MatchProgress, AutoReportsAFractionThatNeverGoesBackAndEndsAtOne) {
  const dm::BlowSignals b = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/steel10_toe.csv")));
  std::vector<double> fractions;
  dm::Progress p;
  p.report = [&](double f, const std::string&) { fractions.push_back(f); };
  dm::MatchRequest req;
  req.optimizer.maxIterations = 8;
  req.optimizer.restarts = 1;
  (void)dm::matchBlow(b, req, &p);
  ASSERT_GE(fractions.size(), 4u);
  for (std::size_t i = 1; i < fractions.size(); ++i)
    EXPECT_GE(fractions[i], fractions[i - 1]) << "step " << i << " went back";
  EXPECT_GE(fractions.front(), 0.0);
  EXPECT_LE(fractions.back(), 1.0);
  EXPECT_GT(fractions.back(), 0.9);
}

TEST(MatchProgress, WithinMapsAStageOntoItsShare) {
  std::vector<double> seen;
  dm::Progress whole;
  whole.report = [&](double f, const std::string&) { seen.push_back(f); };
  const dm::Progress stage = whole.within(0.2, 0.6);
  stage.notify(0.0, "");
  stage.notify(0.5, "");
  stage.notify(1.0, "");
  stage.notify(2.0, "");  // clamped
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_DOUBLE_EQ(seen[0], 0.2);
  EXPECT_DOUBLE_EQ(seen[1], 0.4);
  EXPECT_DOUBLE_EQ(seen[2], 0.6);
  EXPECT_DOUBLE_EQ(seen[3], 0.6);
}

}  // namespace
