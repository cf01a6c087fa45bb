// The simulated uplift test (issue #18, item 2) against a hand calculation: a uniform pile with a uniform
// skin whose springs are linear up to the quake (A2.1), pulled at the top, the toe free.

#include <cmath>

#include <gtest/gtest.h>

#include "PhysicsFixtures.h"
#include "statics/StaticAnalysis.h"

namespace {

using dm::StaticAnalysis;
using dm::StaticAnalysisParams;
using dm::StaticCurve;

struct UniformSkin {
  dm::PileModel pile = dm::test::f60Pile();
  int n = 401;
  double skin_N = 800.0e3;  // compression skin resistance R_s, spread uniformly over the length
  double q = 2.5e-3;        // quake, m
  dm::LumpedPile mesh = pile.discretize(n);
  //! S_0 per mesh point by tributary length (the ends half), toe point included: its share is the toe's.
  [[nodiscard]] Eigen::VectorXd s0() const {
    Eigen::VectorXd s = Eigen::VectorXd::Constant(n, skin_N / (n - 1));
    s(0) *= 0.5;
    s(n - 1) *= 0.5;
    return s;
  }
};

// Hand calculation (continuous pile, Winkler skin of stiffness kappa = r R_s / (L q) per length):
// - elastic until the top reaches the quake: the top stiffness of a floating pile with a free toe is
//   K = EA beta tanh(beta L), beta = sqrt(kappa / EA), so the first yield is at P_1 = K q, u_0 = q;
// - all skin yielded at R_t = r R_s: the pile force falls linearly, N(x) = R_t (L - x)/L, so when the deepest
//   spring just reaches its quake the top has moved q + int_0^L N/EA dx = q + R_t L / (2 EA).
void expectHandCalculation(double ratio) {
  const UniformSkin s;
  StaticAnalysisParams params;
  params.topSoil = true;
  params.tensionRatio = ratio;
  const StaticCurve c = StaticAnalysis(params).uplift(s.mesh, s.s0(), Eigen::VectorXd::Constant(s.n, s.q));
  ASSERT_GE(c.points.size(), 3u);

  const dm::PileSegment& seg = s.pile.segments().front();
  const double EA = seg.modulus_Pa * seg.area_m2, L = s.pile.length();
  const double Rt = ratio * s.skin_N;
  const double beta = std::sqrt(Rt / (L * s.q) / EA);
  const double P1 = EA * beta * std::tanh(beta * L) * s.q;
  const double uUlt = s.q + Rt * L / (2.0 * EA);

  EXPECT_NEAR(c.points[1].load_N, P1, 0.01 * P1) << "first yield, ratio " << ratio;
  EXPECT_NEAR(c.points[1].topDisplacement_m, s.q, 0.01 * s.q);
  // Linear quake: half the quake at half the first-yield load.
  EXPECT_NEAR(c.loadAt(0.5 * s.q), 0.5 * P1, 0.01 * P1);
  EXPECT_NEAR(c.ultimate_N, Rt, 0.01 * Rt) << "ratio " << ratio;
  EXPECT_NEAR(c.ultimatePoint().topDisplacement_m, uUlt, 0.01 * uUlt) << "ratio " << ratio;
  EXPECT_EQ(c.resistance_N(s.n - 1), 0.0) << "the toe carries no tension";
  // Toe displacement at the last yield: the deepest spring at its quake, the toe half an element below it
  // with the pile force there ~0, so it is the quake too.
  EXPECT_NEAR(c.ultimatePoint().displacement_m(s.n - 1), s.q, 0.01 * s.q);
}

TEST(Uplift, UniformSkinAgreesWithTheHandCalculationWithinOnePercent) { expectHandCalculation(1.0); }

TEST(Uplift, TensionRatioScalesTheSkinAndStillMatchesTheHandCalculation) { expectHandCalculation(0.6); }

TEST(Uplift, ToeOnlyHasNoUpliftResistanceAndBadRatiosThrow) {
  const UniformSkin s;
  Eigen::VectorXd toeOnly = Eigen::VectorXd::Zero(s.n);
  toeOnly(s.n - 1) = 1.0e6;
  EXPECT_THROW((void)StaticAnalysis().uplift(s.mesh, toeOnly, Eigen::VectorXd::Constant(s.n, s.q)),
               std::invalid_argument);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    StaticAnalysisParams p;
    p.tensionRatio = bad;
    EXPECT_THROW(StaticAnalysis{p}, std::invalid_argument) << bad;
  }
}

}  // namespace
