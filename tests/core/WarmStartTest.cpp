// Issue #17: sequence matching's warm-start rule has one definition (core/match/WarmStart.h), used by
// `deltamatch-cli batch` and the GUI's Match all.

#include <gtest/gtest.h>

#include "match/WarmStart.h"

namespace {

TEST(WarmStart, OnlyTheSamePilesSolutionWithTheRequestedElementsIsAStart) {
  const dm::PileModel pile = dm::PileModel::uniform(18.0, 0.0113, 207e9, 7850.0);
  const dm::PileModel longer = dm::PileModel::uniform(20.0, 0.0113, 207e9, 7850.0);
  dm::SoilParameters soil = dm::SoilParameters::zeros(10);
  soil.ultimate_N.setConstant(50e3);
  const auto start = dm::warmStart(pile, soil, pile, 10);
  ASSERT_TRUE(start.has_value());
  EXPECT_EQ(start->ultimate_N, soil.ultimate_N);
  EXPECT_FALSE(dm::warmStart(pile, soil, longer, 10).has_value()) << "another pile's solution is no start";
  EXPECT_FALSE(dm::warmStart(pile, soil, pile, 12).has_value()) << "12 elements asked, 10 given";
  EXPECT_FALSE(dm::warmStart(pile, std::nullopt, pile, 10).has_value()) << "no previous solution";
}

}  // namespace
