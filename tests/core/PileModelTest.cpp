// Discretization of the pile below the gauges (A1.1, A1.2) with the gauges at the middle of the top
// element and the toe mass at the toe: uniform and two-segment piles against hand formulas. Regression:
// the springs spanned L - dL/2 (dL = L / (n - 1/2)), so the pile was too stiff and too short.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "TestHelpers.h"
#include "pile/PileModel.h"

namespace {

using dm::test::relClose;

TEST(PileModel, UniformPileUsesA11A12WithTheGaugesMidTopElement) {
  const double L = 18.0, A = 0.0063, E = 2.07e11, rho = 7850.0;
  const dm::PileModel pile = dm::PileModel::uniform(L, A, E, rho);
  const int n = 10;
  const dm::LumpedPile p = pile.discretize(n);
  const double dx = L / (n - 1);
  EXPECT_TRUE(relClose(p.elementLength_m, dx, 1e-14));
  EXPECT_TRUE(relClose(p.mass(0), 0.5 * A * rho * dx, 1e-12));      // only the half below the gauges
  EXPECT_TRUE(relClose(p.mass(n - 1), 0.5 * A * rho * dx, 1e-12));  // only the half above the toe
  for (int i = 1; i + 1 < n; ++i) EXPECT_TRUE(relClose(p.mass(i), A * rho * dx, 1e-12));  // (A1.2)
  EXPECT_TRUE(relClose(p.stiffness.cwiseInverse().sum(), L / (E * A), 1e-12)) << "the springs span L";
  for (int i = 0; i + 1 < n; ++i) EXPECT_TRUE(relClose(p.stiffness(i), E * A / dx, 1e-12));  // (A1.1)
  EXPECT_TRUE(relClose(p.mass.sum(), pile.mass(), 1e-12));
  EXPECT_TRUE(relClose(p.depth_m(n - 1), L, 1e-12));
  EXPECT_TRUE(relClose(p.criticalTimeStep(), dx / std::sqrt(E / rho), 1e-12));  // phi = 1 (A1.13)
  EXPECT_TRUE(relClose(pile.travelTime(), L / std::sqrt(E / rho), 1e-14));
  EXPECT_TRUE(relClose(pile.impedanceAtTop(), E * A / std::sqrt(E / rho), 1e-14));
}

TEST(PileModel, TwoSegmentPileIntegratesMassAndFlexibility) {
  // 6 m of a heavy section over 12 m of a light one.
  const dm::PileModel pile({{6.0, 0.02, 2.0e11, 7850.0}, {12.0, 0.01, 2.0e11, 7850.0}});
  const int n = 40;
  const dm::LumpedPile p = pile.discretize(n);
  EXPECT_TRUE(relClose(p.mass.sum(), 7850.0 * (6.0 * 0.02 + 12.0 * 0.01), 1e-12));
  // Springs join mass points 0 .. (n-1) dx = L: flexibilities add up to the integral of dx / EA over L.
  const double expected = 6.0 / (2.0e11 * 0.02) + 12.0 / (2.0e11 * 0.01);
  EXPECT_TRUE(relClose(p.stiffness.cwiseInverse().sum(), expected, 1e-12));
  EXPECT_TRUE(relClose(p.impedance(0), pile.segments()[0].impedance(), 1e-14));
  EXPECT_TRUE(relClose(p.impedance(n - 1), pile.segments()[1].impedance(), 1e-14));
  EXPECT_TRUE(relClose(pile.travelTime(), 18.0 / pile.segments()[0].waveSpeed(), 1e-14));
}

TEST(PileModel, RejectsBadSegmentsAndElementCounts) {
  EXPECT_THROW(dm::PileModel(std::vector<dm::PileSegment>{}), std::invalid_argument);
  EXPECT_THROW(dm::PileModel::uniform(-1.0, 0.01, 2e11, 7850), std::invalid_argument);
  EXPECT_THROW(dm::PileModel::uniform(10.0, 0.0, 2e11, 7850), std::invalid_argument);
  EXPECT_THROW(dm::PileModel::uniform(10.0, 0.01, std::nan(""), 7850), std::invalid_argument);
  const dm::PileModel pile = dm::PileModel::uniform(10.0, 0.01, 2e11, 7850);
  EXPECT_THROW((void)pile.discretize(1), std::invalid_argument);
  EXPECT_NO_THROW((void)pile.discretize(200));
  EXPECT_THROW((void)pile.discretize(5000), std::invalid_argument);
}

}  // namespace

// One same-pile rule for warm starts (issue #17). Batch used to compare only the length, the top impedance and
// the segment count, so it warm-started a pile whose lower segment has another section from the pile above;
// the GUI compared every segment. Now both ask PileModel::samePileAs, which compares every segment.
TEST(PileModel, SamePileAsComparesEverySegment) {
  const dm::PileModel a({dm::PileSegment{8.0, 0.02, 2.1e11, 7850.0}, dm::PileSegment{10.0, 0.01, 2.1e11, 7850.0}});
  const dm::PileModel same({dm::PileSegment{8.0, 0.02, 2.1e11, 7850.0}, dm::PileSegment{10.0, 0.01, 2.1e11, 7850.0}});
  // Same length, same top impedance, same segment count: the old batch rule called it the same pile.
  const dm::PileModel thinnerToe(
      {dm::PileSegment{8.0, 0.02, 2.1e11, 7850.0}, dm::PileSegment{10.0, 0.008, 2.1e11, 7850.0}});
  const dm::PileModel oneSegment({dm::PileSegment{18.0, 0.02, 2.1e11, 7850.0}});
  EXPECT_TRUE(a.samePileAs(same));
  EXPECT_TRUE(a.samePileAs(a));
  EXPECT_FALSE(a.samePileAs(thinnerToe));
  EXPECT_FALSE(thinnerToe.samePileAs(a));
  EXPECT_FALSE(a.samePileAs(oneSegment));
  EXPECT_DOUBLE_EQ(a.length(), thinnerToe.length());
  EXPECT_DOUBLE_EQ(a.impedanceAtTop(), thinnerToe.impedanceAtTop());
}
