// The capacity, toe and shaft ranges of the automatic match (Optimizer's profile), on the blow where they were
// absurd (issue #20 item 8): thesis twin set 17, whose toe moves only 0.78 quakes (not mobilized), reported
// R_o 681.6 .. 3980.8 kN for R_o = 889.7 kN. The linearized step of the profile landed far outside the band
// of near-equivalent matches (its misfit was 2000 times the band's), and a single quadratic correction capped
// at 1/4 kept a quarter of that step; the profile now steps back into the band before correcting.

#include <gtest/gtest.h>

#include "TestHelpers.h"
#include "match/BlowMatcher.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"

namespace {

TEST(CapacityRange, ANotMobilizedToeGivesABoundedRangeNotAnExtrapolation) {
  const dm::BlowSignals blow = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/twins/set17.csv")));
  dm::MatchRequest req;
  req.method = dm::MatchMethod::Auto;
  req.elements = 10;
  const dm::MatchReport rep = dm::matchBlow(blow, req);
  const dm::Solution& s = rep.solution;
  ASSERT_GT(s.capacityRange_N[1], 0.0) << rep.statusMessage;  // the range was computed
  const double ro = s.capacity();
  // The range holds the match itself ...
  EXPECT_LE(s.capacityRange_N[0], ro * (1 + 1e-9));
  EXPECT_GE(s.capacityRange_N[1], ro * (1 - 1e-9));
  EXPECT_LE(s.toeRange_N[0], s.toe() * (1 + 1e-9));
  EXPECT_GE(s.toeRange_N[1], s.toe() * (1 - 1e-9));
  // ... and is not the extrapolation: before the fix the upper ends were 4.5 R_o and 8 times the toe.
  EXPECT_LT(s.capacityRange_N[1], 1.5 * ro) << s.capacityRange_N[0] << " .. " << s.capacityRange_N[1];
  EXPECT_GT(s.capacityRange_N[0], ro / 1.5) << s.capacityRange_N[0] << " .. " << s.capacityRange_N[1];
  EXPECT_LT(s.toeRange_N[1], 2.0 * s.toe()) << s.toeRange_N[0] << " .. " << s.toeRange_N[1];
  // The shaft was always well determined here; it stays so.
  EXPECT_LT(s.shaftRange_N[1] - s.shaftRange_N[0], 0.5 * s.shaft());
}

}  // namespace
