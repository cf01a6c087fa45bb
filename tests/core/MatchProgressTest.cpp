// matchBlow's progress (issue #17): method auto runs the thesis routine, then the optimizer; each reported
// 0..1 of its own, so the bar went 0 -> 1 and then back to 0 -> 0.6. Now each stage has its share of the
// whole (Progress::within) and the fraction never goes back and ends at 1.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "match/Optimizer.h"
#include "match/ThesisRoutine.h"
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

// The snapshots are typed (issue #17: no std::any): method auto posts the thesis routine's snapshots, then the
// optimizer's, each through its own callback; method thesis posts no optimizer snapshot.
TEST(MatchProgress, SnapshotsArriveTypedThesisThenOptimizer) {
  const dm::BlowSignals b = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/steel10_toe.csv")));
  dm::MatchRequest req;
  req.optimizer.maxIterations = 8;
  req.optimizer.restarts = 1;
  std::string order;  // 'T' per thesis snapshot, 'O' per optimizer snapshot, in arrival order
  int lastCycle = 0;
  dm::Progress p;
  p.thesisSnapshot = [&](const dm::ThesisSnapshot& s) {
    order += 'T';
    EXPECT_EQ(s.errorDelta.size(), s.t.size());
    EXPECT_EQ(s.soil.size(), req.elements);
    EXPECT_GE(s.distribution, 1);
    EXPECT_LE(s.distribution, 4);
    lastCycle = s.cycle;
  };
  p.optimizerSnapshot = [&](const dm::OptimizerSnapshot& s) {
    order += 'O';
    EXPECT_EQ(s.soil.size(), req.elements);
    EXPECT_GE(s.iteration, 1);
    EXPECT_GE(s.start, 0);
    EXPECT_GE(s.rmsMisfit, 0.0);
  };
  (void)dm::matchBlow(b, req, &p);
  const std::size_t firstO = order.find('O');
  ASSERT_NE(order.find('T'), std::string::npos) << "no thesis snapshot";
  ASSERT_NE(firstO, std::string::npos) << "no optimizer snapshot";
  EXPECT_EQ(order.rfind('T'), firstO - 1) << "a thesis snapshot after an optimizer one: " << order;
  EXPECT_GE(lastCycle, 1);

  req.method = dm::MatchMethod::Thesis;
  order.clear();
  (void)dm::matchBlow(b, req, &p);
  EXPECT_NE(order.find('T'), std::string::npos);
  EXPECT_EQ(order.find('O'), std::string::npos) << "method thesis posted an optimizer snapshot";
}

}  // namespace
