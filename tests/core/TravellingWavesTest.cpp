// The force waves at the gauges (issue #15): WD + WU = F and WD - WU = Z v, for the blow and for a
// solution's measured and computed force.

#include <gtest/gtest.h>

#include <stdexcept>

#include "match/SolutionSignals.h"
#include "record/TravellingWaves.h"

namespace {

TEST(TravellingWaves, AddUpToTheForceAndDifferByZv) {
  Eigen::VectorXd f(4);
  f << 0.0, 1.0e6, 2.5e6, -0.4e6;
  Eigen::VectorXd zv(4);
  zv << 0.0, 0.9e6, 1.5e6, 0.3e6;
  const Eigen::VectorXd wd = dm::waveDown(f, zv);
  const Eigen::VectorXd wu = dm::waveUp(f, zv);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    EXPECT_DOUBLE_EQ(wd(i) + wu(i), f(i));
    EXPECT_DOUBLE_EQ(wd(i) - wu(i), zv(i));
  }
  EXPECT_THROW((void)dm::waveUp(f, zv.head(3)), std::invalid_argument);
}

TEST(TravellingWaves, ASolutionsComputedWaveUpUsesItsComputedForceAndTheMeasuredZv) {
  dm::SolutionSignals s;
  s.measuredForce_N = Eigen::VectorXd::LinSpaced(5, 0.0, 4.0e6);
  s.computedForce_N = Eigen::VectorXd::LinSpaced(5, 0.0, 3.0e6);
  s.measuredZv_N = Eigen::VectorXd::LinSpaced(5, 0.0, 2.0e6);
  const Eigen::VectorXd m = s.measuredWaveUp_N();
  const Eigen::VectorXd c = s.computedWaveUp_N();
  for (Eigen::Index i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(m(i), 0.5 * (s.measuredForce_N(i) - s.measuredZv_N(i)));
    EXPECT_DOUBLE_EQ(c(i), 0.5 * (s.computedForce_N(i) - s.measuredZv_N(i)));
  }
}

}  // namespace
