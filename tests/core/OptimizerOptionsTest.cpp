// The optimizer's profile penalty (issue #17): the weight of the row that holds the profiled quantity at its
// target was a bare 30.0 in the residual; it is OptimizerParams::profilePenalty, checked by validate() and
// used by the range profiles only.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "TestHelpers.h"
#include "match/ForwardModel.h"
#include "match/Optimizer.h"
#include "match/ThesisRoutine.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

TEST(OptimizerOptions, ProfilePenaltyMustBePositiveAndFinite) {
  dm::OptimizerParams p;
  EXPECT_EQ(p.profilePenalty, 30.0);  // the weight the profiles always had
  EXPECT_NO_THROW(p.validate());
  for (const double bad :
       {0.0, -30.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    p.profilePenalty = bad;
    EXPECT_THROW(p.validate(), std::invalid_argument) << bad;
  }
  p.profilePenalty = 300.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(OptimizerOptions, ProfilePenaltyMovesTheRangesOnlyNotTheFit) {
  const dm::BlowSignals b = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/steel10_toe.csv")));
  const dm::ForwardModel model(b);
  const dm::SoilParameters start = dm::ThesisRoutine(model).run().solution.soil;
  dm::OptimizerParams p;
  p.restarts = 0;  // the ranges are the profiles' alone
  p.maxIterations = 20;
  p.threads = 1;
  const dm::OptimizerResult stiff = dm::Optimizer(model, p).run(start);
  p.profilePenalty = 0.3;
  const dm::OptimizerResult soft = dm::Optimizer(model, p).run(start);
  p.profilePenalty = -1.0;
  EXPECT_THROW(dm::Optimizer(model, p), std::invalid_argument);

  EXPECT_EQ(soft.solution.soil.ultimate_N, stiff.solution.soil.ultimate_N);  // the penalty is no part of the fit
  EXPECT_EQ(soft.rmsMisfit, stiff.rmsMisfit);
  ASSERT_GT(stiff.solution.capacityRange_N[1], stiff.solution.capacityRange_N[0]);
  // A soft penalty lets the constrained refits drift back towards the optimum: other ranges.
  EXPECT_NE(soft.solution.capacityRange_N, stiff.solution.capacityRange_N);
}

}  // namespace
