// Static analysis (App. A2) against hand solutions; along-pile extremes and the stress estimates of
// Ch. IV (4.11)-(4.13) on hand-made inputs.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "TestHelpers.h"
#include "pile/PileModel.h"
#include "pile/PileSegment.h"
#include "soil/SoilModel.h"
#include "solver/SolverResult.h"
#include "statics/AlongPileResults.h"
#include "statics/DrivingStresses.h"
#include "statics/StaticAnalysis.h"

namespace {

using dm::StaticAnalysis;
using dm::StaticAnalysisParams;
using dm::StaticCurve;
using dm::test::relClose;

// A uniform steel pile: L = 20 m, A = 0.01 m^2, E = 2e11 Pa, so EA = 2e9 N.
constexpr double kL = 20.0;
constexpr double kEA = 2.0e9;
dm::LumpedPile uniformPile(int n) { return dm::PileModel::uniform(kL, 0.01, 2.0e11, 7850.0).discretize(n); }

// Three elements joined by two pile springs of k = 1e8 N/m, built by hand.
dm::LumpedPile threeElementPile() {
  dm::LumpedPile p;
  p.elementLength_m = 1.0;
  p.mass = Eigen::VectorXd::Constant(3, 100.0);
  p.stiffness = Eigen::VectorXd::Constant(2, 1.0e8);
  p.impedance = Eigen::VectorXd::Constant(3, 1.0e5);
  p.waveSpeed = Eigen::VectorXd::Constant(3, 5000.0);
  p.depth_m = Eigen::Vector3d(1.0, 2.0, 3.0);
  return p;
}

TEST(StaticAnalysis, ToeSpringOnlyGivesElasticShorteningPlusToeQuakeThenFlat) {
  const int n = 10;
  const dm::LumpedPile pile = uniformPile(n);
  Eigen::VectorXd s0 = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  s0(n - 1) = 1.0e6;
  q(n - 1) = 2.5e-3;
  const StaticCurve c = StaticAnalysis().run(pile, s0, q);

  // Springs (k = EA/dL) join the mass points from the gauges (middle of element 0) to the toe, so the
  // shortening under P is P L / EA, the rod's. Regression: with a full toe element the chain was
  // L - dL/2 long and the rod 4 % too stiff at n = 10.
  const double lEff = (n - 1) * pile.elementLength_m;
  EXPECT_TRUE(relClose(lEff, kL, 1e-12));
  EXPECT_TRUE(relClose((pile.stiffness.cwiseInverse()).sum(), lEff / kEA, 1e-12));
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[0].load_N, 0.0);
  EXPECT_EQ(c.points[0].topDisplacement_m, 0.0);
  const dm::StaticPoint& ult = c.ultimatePoint();
  EXPECT_TRUE(relClose(ult.load_N, 1.0e6, 1e-12));
  EXPECT_TRUE(relClose(ult.topDisplacement_m, 1.0e6 * lEff / kEA + 2.5e-3, 1e-12));  // 9 mm + 2.5 mm
  EXPECT_TRUE(relClose(ult.displacement_m(n - 1), 2.5e-3, 1e-12));
  EXPECT_EQ(ult.yielded, std::vector<int>{n - 1});
  EXPECT_DOUBLE_EQ(c.ultimate_N, 1.0e6);
  // With only a toe spring the whole pile carries P (the forces in the pile at R_u).
  for (int i = 0; i + 1 < n; ++i) EXPECT_TRUE(relClose(ult.pileForce_N(i), 1.0e6, 1e-10)) << i;

  // Linear up to R_u, then flat.
  const double uUlt = ult.topDisplacement_m;
  EXPECT_TRUE(relClose(c.loadAt(0.25 * uUlt), 0.25e6, 1e-12));
  EXPECT_TRUE(relClose(c.loadAt(0.5 * uUlt), 0.5e6, 1e-12));
  EXPECT_DOUBLE_EQ(c.loadAt(1.5 * uUlt), 1.0e6);
  EXPECT_DOUBLE_EQ(c.loadAt(10.0 * uUlt), 1.0e6);
  EXPECT_THROW((void)c.loadAt(-1e-3), std::invalid_argument);
  const Eigen::MatrixX2d m = c.curve();
  ASSERT_EQ(m.rows(), 2);
  EXPECT_EQ(m(1, 0), ult.load_N);
  EXPECT_EQ(m(1, 1), ult.topDisplacement_m);
}

TEST(StaticAnalysis, EqualSkinSpringsYieldFromTheTopDownwards) {
  // Every spring below element i carries the resistance below it, so u_i > u_{i+1}; with equal quakes
  // the largest u_i/q_i (A2.5) is always the uppermost elastic spring.
  const int n = 10;
  const dm::LumpedPile pile = uniformPile(n);
  const Eigen::VectorXd s0 = Eigen::VectorXd::Constant(n, 1.0e5);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 2.5e-3);
  for (bool topSoil : {false, true}) {
    StaticAnalysisParams p;
    p.topSoil = topSoil;
    const StaticCurve c = StaticAnalysis(p).run(pile, s0, q);
    const int first = topSoil ? 0 : 1;  // element 0 carries no soil by default (A2.3)
    const int springs = n - first;
    ASSERT_EQ(c.yieldOrder.size(), static_cast<std::size_t>(springs));
    ASSERT_EQ(c.points.size(), static_cast<std::size_t>(springs + 1));
    for (int k = 0; k < springs; ++k) {
      EXPECT_EQ(c.yieldOrder[k], first + k) << "topSoil " << topSoil;
      EXPECT_EQ(c.points[k + 1].yielded, std::vector<int>{first + k});
      EXPECT_GT(c.points[k + 1].load_N, c.points[k].load_N);
      EXPECT_GT(c.points[k + 1].topDisplacement_m, c.points[k].topDisplacement_m);
      // The yielding element sits exactly at its quake, the ones below are still elastic.
      EXPECT_TRUE(relClose(c.points[k + 1].displacement_m(first + k), 2.5e-3, 1e-10));
      for (int i = first + k + 1; i < n; ++i) EXPECT_LT(c.points[k + 1].displacement_m(i), 2.5e-3);
    }
    EXPECT_DOUBLE_EQ(c.ultimate_N, springs * 1.0e5);
    EXPECT_TRUE(relClose(c.ultimatePoint().load_N, springs * 1.0e5, 1e-10));
    // Equilibrium at R_u: the spring below element i carries the S0 of all elements below it.
    for (int i = 0; i + 1 < n; ++i)
      EXPECT_TRUE(relClose(c.ultimatePoint().pileForce_N(i), (n - 1 - i) * 1.0e5, 1e-9)) << i;
  }
}

// Elements 0 (no soil), 1 (skin: S1 = 100 kN, q1 = 2 mm, ks1 = 5e7) and 2 (toe: S2 = 200 kN, q2 = 4 mm,
// ks2 = 5e7), k = 1e8. By hand:
//  stage 1: toe  k(u1-u2) = ks2 u2           -> u1 = 1.5 u2
//           el.1 k(u0-u1) = ks1 u1 + ks2 u2  -> P = 5e7 (1.5 + 1) u2 = 1.25e8 u2, u0 = u1 + P/k
//           u1/q1 = 750 u2 > u2/q2 = 250 u2, so element 1 yields first, at u1 = 2 mm:
//           u2 = 4/3 mm, P = 500/3 kN, u0 = 2 mm + 5/3 mm = 11/3 mm.
//  stage 2: el.1 carries 100 kN; u1 = 1.5 u2 still, P = 100 kN + ks2 u2; the toe yields at u2 = 4 mm:
//           u1 = 6 mm, P = 300 kN, u0 = 6 mm + 3 mm = 9 mm; pile forces 300 kN and 200 kN.
TEST(StaticAnalysis, TwoSpringCaseMatchesTheHandSolution) {
  const dm::LumpedPile pile = threeElementPile();
  const Eigen::Vector3d s0(0.0, 1.0e5, 2.0e5);
  const Eigen::Vector3d q(0.0, 2.0e-3, 4.0e-3);
  const StaticCurve c = StaticAnalysis().run(pile, s0, q);
  ASSERT_EQ(c.points.size(), 3u);
  const double rel = 1e-9;

  const dm::StaticPoint& p1 = c.points[1];
  EXPECT_EQ(p1.yielded, std::vector<int>{1});
  EXPECT_TRUE(relClose(p1.load_N, 5.0e5 / 3.0, rel));
  EXPECT_TRUE(relClose(p1.topDisplacement_m, 11.0e-3 / 3.0, rel));
  EXPECT_TRUE(relClose(p1.displacement_m(1), 2.0e-3, rel));
  EXPECT_TRUE(relClose(p1.displacement_m(2), 4.0e-3 / 3.0, rel));
  EXPECT_TRUE(relClose(p1.soilForce_N(1), 1.0e5, rel));
  EXPECT_TRUE(relClose(p1.soilForce_N(2), 5.0e7 * 4.0e-3 / 3.0, rel));
  EXPECT_TRUE(relClose(p1.pileForce_N(0), 5.0e5 / 3.0, rel));

  const dm::StaticPoint& p2 = c.points[2];
  EXPECT_EQ(p2.yielded, std::vector<int>{2});
  EXPECT_TRUE(relClose(p2.load_N, 3.0e5, rel));
  EXPECT_TRUE(relClose(p2.topDisplacement_m, 9.0e-3, rel));
  EXPECT_TRUE(relClose(p2.displacement_m(1), 6.0e-3, rel));
  EXPECT_TRUE(relClose(p2.displacement_m(2), 4.0e-3, rel));
  EXPECT_TRUE(relClose(p2.pileForce_N(0), 3.0e5, rel));
  EXPECT_TRUE(relClose(p2.pileForce_N(1), 2.0e5, rel));
  EXPECT_EQ(c.yieldOrder, (std::vector<int>{1, 2}));
  // Between the yield points the curve is linear.
  EXPECT_TRUE(relClose(c.loadAt(0.5 * (11.0e-3 / 3.0 + 9.0e-3)), 0.5 * (5.0e5 / 3.0 + 3.0e5), rel));
  // Ch. III.1 "best correlation" displacement: shortening u0 - u2 = 5 mm plus the toe quake 4 mm.
  EXPECT_TRUE(relClose(c.elasticShorteningPlusToeQuake(), 9.0e-3, rel));

  // The SoilParameters overload gives the same curve (damping is ignored).
  dm::SoilParameters soil = dm::SoilParameters::zeros(3);
  soil.ultimate_N = s0;
  soil.quake_m = q;
  soil.damping_Nspm = Eigen::Vector3d(0.0, 1.0e4, 2.0e4);
  const StaticCurve c2 = StaticAnalysis().run(pile, soil);
  ASSERT_EQ(c2.points.size(), 3u);
  EXPECT_EQ(c2.points[2].topDisplacement_m, p2.topDisplacement_m);
}

TEST(StaticAnalysis, SpringsReachingTheirQuakeTogetherShareOnePoint) {
  // As in the hand case u1 = 1.5 u2 in stage 1; with q1 = 1.5 q2 (S1 = 300 kN, q1 = 6 mm, ks1 = 5e7)
  // both springs yield at u2 = 4 mm: P = 500 kN, u0 = 6 mm + 5 mm.
  const StaticCurve c = StaticAnalysis().run(threeElementPile(), Eigen::Vector3d(0.0, 3.0e5, 2.0e5),
                                             Eigen::Vector3d(0.0, 6.0e-3, 4.0e-3));
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[1].yielded, (std::vector<int>{1, 2}));
  EXPECT_TRUE(relClose(c.points[1].load_N, 5.0e5, 1e-9));
  EXPECT_TRUE(relClose(c.points[1].topDisplacement_m, 11.0e-3, 1e-9));
}

TEST(StaticAnalysis, PrecompressionIsAddedInProportionToS0) {
  // S_p = 150 kN on S0 = (100, 200) kN gives (150, 300) kN (App. A3.7); quakes stay, so ks = 7.5e7 and
  // u1 = 1.75 u2. Element 1 still yields first; the toe yields at u2 = 4 mm: u1 = 7 mm, P = 450 kN,
  // u0 = 7 mm + 4.5 mm.
  StaticAnalysisParams p;
  p.precompression_N = 1.5e5;
  const StaticCurve c = StaticAnalysis(p).run(threeElementPile(), Eigen::Vector3d(0.0, 1.0e5, 2.0e5),
                                              Eigen::Vector3d(0.0, 2.0e-3, 4.0e-3));
  EXPECT_TRUE(relClose(c.resistance_N(1), 1.5e5, 1e-12));
  EXPECT_TRUE(relClose(c.resistance_N(2), 3.0e5, 1e-12));
  EXPECT_TRUE(relClose(c.ultimate_N, 4.5e5, 1e-12));
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_TRUE(relClose(c.points[1].load_N, 2.0625e8 * 2.0e-3 / 1.75, 1e-9));
  EXPECT_TRUE(relClose(c.points[2].load_N, 4.5e5, 1e-9));
  EXPECT_TRUE(relClose(c.points[2].topDisplacement_m, 11.5e-3, 1e-9));
}

TEST(StaticAnalysis, TopSoilIsIgnoredByDefaultAndZeroElementsCarryNoSpring) {
  const int n = 5;
  const dm::LumpedPile pile = uniformPile(n);
  // Element 2 has no resistance (quake 0 is fine there).
  const Eigen::VectorXd s0 = (Eigen::VectorXd(n) << 5.0e4, 1.0e5, 0.0, 1.0e5, 3.0e5).finished();
  const Eigen::VectorXd q = (Eigen::VectorXd(n) << 2.0e-3, 2.0e-3, 0.0, 2.0e-3, 2.0e-3).finished();
  const StaticCurve def = StaticAnalysis().run(pile, s0, q);
  EXPECT_DOUBLE_EQ(def.ultimate_N, 5.0e5);
  EXPECT_EQ(def.resistance_N(0), 0.0);
  EXPECT_EQ(def.yieldOrder, (std::vector<int>{1, 3, 4}));
  EXPECT_TRUE(relClose(def.ultimatePoint().load_N, 5.0e5, 1e-10));
  EXPECT_EQ(def.ultimatePoint().soilForce_N(0), 0.0);
  EXPECT_EQ(def.ultimatePoint().soilForce_N(2), 0.0);

  StaticAnalysisParams p;
  p.topSoil = true;
  const StaticCurve top = StaticAnalysis(p).run(pile, s0, q);
  EXPECT_DOUBLE_EQ(top.ultimate_N, 5.5e5);
  EXPECT_EQ(top.yieldOrder, (std::vector<int>{0, 1, 3, 4}));
  EXPECT_TRUE(relClose(top.ultimatePoint().load_N, 5.5e5, 1e-10));
}

TEST(StaticAnalysis, UniformSkinResistanceShortensByHalfOfTheToeOnlyCase) {
  // Ch. III.1 under (3.4): the elastic deflection lies between L R/(2EA) (uniform resistance) and
  // L R/EA (tip only). In the lumped model (k = EA/dL) with S0 = R/(n-1) on elements 1..n-1, the spring
  // below element i carries (n-1-i) R/(n-1), so the shortening is sum (n-1-i) R dL/((n-1) EA)
  // = n dL R/(2EA), half of the chain length times R/EA; with the toe only it is (n-1) dL R/EA.
  const int n = 8;
  const double R = 7.0e5, q = 3.0e-3;
  const dm::LumpedPile pile = uniformPile(n);
  const double dL = pile.elementLength_m;
  Eigen::VectorXd s0 = Eigen::VectorXd::Constant(n, R / (n - 1));
  s0(0) = 0.0;
  const StaticCurve uniform = StaticAnalysis().run(pile, s0, Eigen::VectorXd::Constant(n, q));
  EXPECT_TRUE(relClose(uniform.elasticShorteningPlusToeQuake(), 0.5 * n * dL * R / kEA + q, 1e-10));
  s0.setZero();
  s0(n - 1) = R;
  const StaticCurve toe = StaticAnalysis().run(pile, s0, Eigen::VectorXd::Constant(n, q));
  EXPECT_TRUE(relClose(toe.elasticShorteningPlusToeQuake(), (n - 1) * dL * R / kEA + q, 1e-10));
  // Both lie within the (3.4) range [L R/(2EA), L R/EA] + q; the springs span L, so the toe-only case is
  // the rod's L R/EA exactly (before the span fix it was (L - dL/2) R/EA).
  EXPECT_LT(uniform.elasticShorteningPlusToeQuake(), toe.elasticShorteningPlusToeQuake());
  EXPECT_GE(uniform.elasticShorteningPlusToeQuake(), 0.5 * kL * R / kEA + q);
  EXPECT_TRUE(relClose(toe.elasticShorteningPlusToeQuake(), kL * R / kEA + q, 1e-12));
  EXPECT_TRUE(relClose(toe.ultimatePoint().topDisplacement_m, toe.elasticShorteningPlusToeQuake(), 1e-12));
}

TEST(StaticAnalysis, EveryPointIsInEquilibriumOnANonUniformPile) {
  // Two segments of different area; resistances and quakes vary along the pile.
  const dm::PileModel model({dm::PileSegment{8.0, 0.02, 2.1e11, 7850.0}, dm::PileSegment{10.0, 0.01, 2.1e11, 7850.0}});
  const int n = 12;
  const dm::LumpedPile pile = model.discretize(n);
  Eigen::VectorXd s0(n), q(n);
  s0 << 0.0, 2e4, 5e4, 0.0, 8e4, 3e4, 6e4, 1e5, 4e4, 9e4, 2e4, 4e5;
  q << 0.0, 1e-3, 2.5e-3, 0.0, 4e-3, 2e-3, 3e-3, 2.5e-3, 1.5e-3, 5e-3, 2e-3, 6e-3;
  const StaticCurve c = StaticAnalysis().run(pile, s0, q);
  EXPECT_EQ(c.yieldOrder.size(), 10u);
  std::vector<bool> yielded(n, false);
  for (std::size_t k = 1; k < c.points.size(); ++k) {
    const dm::StaticPoint& p = c.points[k];
    EXPECT_GT(p.load_N, c.points[k - 1].load_N);
    EXPECT_TRUE(relClose(p.soilForce_N.sum(), p.load_N, 1e-10));
    double below = 0.0;
    for (int i = n - 1; i >= 1; --i) {
      below += p.soilForce_N(i);
      EXPECT_TRUE(relClose(p.pileForce_N(i - 1), below, 1e-9, p.load_N)) << k << " " << i;
    }
    for (int j : p.yielded) {
      EXPECT_TRUE(relClose(p.displacement_m(j), q(j), 1e-9)) << j;
      yielded[static_cast<std::size_t>(j)] = true;
    }
    for (int i = 0; i < n; ++i) {
      if (s0(i) > 0.0 && !yielded[static_cast<std::size_t>(i)]) {
        EXPECT_LT(p.displacement_m(i), q(i)) << k << " " << i;
      }
    }
  }
  EXPECT_TRUE(relClose(c.ultimatePoint().load_N, s0.sum(), 1e-10));
}

TEST(StaticAnalysis, RejectsDegenerateInput) {
  const dm::LumpedPile pile = threeElementPile();
  const StaticAnalysis a;
  auto expectInvalid = [&](const Eigen::VectorXd& s0, const Eigen::VectorXd& q, const std::string& part) {
    try {
      (void)a.run(pile, s0, q);
      ADD_FAILURE() << "accepted: " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectInvalid(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1e-3), "no static resistance");
  // Only the top element has resistance, which is ignored by default.
  expectInvalid(Eigen::Vector3d(1e5, 0.0, 0.0), Eigen::Vector3d(1e-3, 0.0, 0.0), "no static resistance");
  expectInvalid(Eigen::Vector3d(0.0, 1e5, 1e5), Eigen::Vector3d(0.0, 0.0, 1e-3), "quake must be > 0 where S0 > 0");
  expectInvalid(Eigen::Vector3d(0.0, -1.0, 1e5), Eigen::Vector3d::Constant(1e-3), "S0 must be finite");
  expectInvalid(Eigen::Vector3d(0.0, NAN, 1e5), Eigen::Vector3d::Constant(1e-3), "S0 must be finite");
  expectInvalid(Eigen::Vector2d(1e5, 1e5), Eigen::Vector2d::Constant(1e-3), "one value per element");

  dm::LumpedPile bad = pile;
  bad.stiffness(1) = 0.0;
  EXPECT_THROW((void)a.run(bad, Eigen::Vector3d(0, 1e5, 1e5), Eigen::Vector3d::Constant(1e-3)), std::invalid_argument);
  bad.stiffness.resize(3);
  bad.stiffness.setConstant(1e8);
  EXPECT_THROW((void)a.run(bad, Eigen::Vector3d(0, 1e5, 1e5), Eigen::Vector3d::Constant(1e-3)), std::invalid_argument);

  StaticAnalysisParams p;
  p.precompression_N = -1.0;
  EXPECT_THROW(StaticAnalysis{p}, std::invalid_argument);
  p.precompression_N = INFINITY;
  EXPECT_THROW(StaticAnalysis{p}, std::invalid_argument);
}

// --- AlongPileResults -------------------------------------------------------------------------

dm::SolverResult handMadeResult() {
  dm::SolverResult r;
  r.dt = 1.0e-3;
  r.t = Eigen::Vector4d(0.0, 1.0e-3, 2.0e-3, 3.0e-3);
  r.springForce.resize(2, 4);
  r.springForce << 0.0, 5.0, -2.0, 1.0,  //
      0.0, -3.0, 4.0, -1.0;
  r.v.resize(3, 4);
  r.v << 0.0, 2.0, 1.0, 0.0,  //
      0.0, 1.0, 1.2, 0.1,     //
      0.0, 0.5, 1.5, -0.2;
  r.u = Eigen::MatrixXd::Zero(3, 4);
  r.a = Eigen::MatrixXd::Zero(3, 4);
  r.staticSoil = Eigen::MatrixXd::Zero(3, 4);
  r.dampingSoil = Eigen::MatrixXd::Zero(3, 4);
  return r;
}

TEST(AlongPileResults, MaxCompressionAndTensionPerElementFromSpringHistories) {
  const dm::AlongPileResults a(handMadeResult(), threeElementPile());
  ASSERT_EQ(a.size(), 3);
  EXPECT_EQ(a.maxCompression(), Eigen::Vector3d(5.0, 4.0, 0.0));
  EXPECT_EQ(a.maxTension(), Eigen::Vector3d(2.0, 3.0, 0.0));
  EXPECT_EQ(a.timeOfMaxCompression(), Eigen::Vector3d(1.0e-3, 2.0e-3, 0.0));
  EXPECT_EQ(a.timeOfMaxTension(), Eigen::Vector3d(2.0e-3, 1.0e-3, 0.0));
  EXPECT_EQ(a.depth(), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(a.toeVelocity(), Eigen::Vector4d(0.0, 0.5, 1.5, -0.2));
  EXPECT_EQ(a.maxToeVelocity(), 1.5);
  EXPECT_EQ(a.timeOfMaxToeVelocity(), 2.0e-3);
}

TEST(AlongPileResults, RejectsMismatchedSizes) {
  dm::SolverResult r = handMadeResult();
  r.springForce.resize(3, 4);
  EXPECT_THROW(dm::AlongPileResults(r, threeElementPile()), std::invalid_argument);
  r = handMadeResult();
  r.v.resize(3, 3);
  EXPECT_THROW(dm::AlongPileResults(r, threeElementPile()), std::invalid_argument);
  dm::SolverResult empty;
  EXPECT_THROW(dm::AlongPileResults(empty, threeElementPile()), std::invalid_argument);
}

// --- (4.11)-(4.13) ---------------------------------------------------------------------------

TEST(DrivingStresses, ToeBound411) {
  EXPECT_DOUBLE_EQ(dm::DrivingStresses::toeCompressionBound(2.0e6, 0.01), 1.0e8);
  EXPECT_THROW((void)dm::DrivingStresses::toeCompressionBound(2.0e6, 0.0), std::invalid_argument);
}

TEST(DrivingStresses, FreePileStress412And413WithARampVelocity) {
  // v_A = alpha t for t >= 0 (0 before impact), L = 20 m, c = 5000 m/s, x = 5.25 m:
  // x/c = 1.05 ms, (2L - x)/c = 6.95 ms, validity up to (2L + x)/c = 9.05 ms.
  const double L = 20.0, c = 5000.0, E = 2.0e11, x = 5.25, alpha = 1000.0, A = 0.01;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(201, 0.0, 0.02);  // 0.1 ms steps
  const Eigen::VectorXd v = alpha * t;
  const Eigen::VectorXd s = dm::DrivingStresses::freePileStress(t, v, x, L, c, E);
  ASSERT_EQ(s.size(), 91);  // t = 0 ... 9.0 ms
  auto expected = [&](double time) {
    const double down = std::max(0.0, time - 1.05e-3);
    const double up = std::max(0.0, time - 6.95e-3);
    return E / c * alpha * (down - up);
  };
  for (Eigen::Index k = 0; k < s.size(); ++k) EXPECT_TRUE(relClose(s(k), expected(t(k)), 1e-9, 1.0)) << k;
  EXPECT_EQ(s(5), 0.0);                                         // wave not yet at x (0.5 ms)
  EXPECT_TRUE(relClose(s(50), E / c * alpha * 3.95e-3, 1e-9));  // 5 ms: only the downward wave
  EXPECT_TRUE(relClose(s(80), E / c * alpha * 5.9e-3, 1e-9));   // 8 ms: minus the reflection

  // (4.13) as printed: subtract (Delta(t_m + 2L/c)/2 - Delta(t_m + 2x/c)) / A.
  const Eigen::VectorXd r = dm::DrivingStresses::stressWithResistance(t, v, x, L, c, E, A, 8.0e5, 1.0e5);
  ASSERT_EQ(r.size(), s.size());
  for (Eigen::Index k = 0; k < r.size(); ++k) EXPECT_TRUE(relClose(r(k), s(k) - 3.0e5 / A, 1e-12, 1.0)) << k;

  EXPECT_THROW((void)dm::DrivingStresses::stressWithResistance(t, v, L, L, c, E, A, 8.0e5, 1.0e5),
               std::invalid_argument);  // x = L excluded
  EXPECT_THROW((void)dm::DrivingStresses::freePileStress(t, v, 25.0, L, c, E), std::invalid_argument);
  EXPECT_THROW((void)dm::DrivingStresses::freePileStress(t.head(10), v, x, L, c, E), std::invalid_argument);
  Eigen::VectorXd tBad = t;
  tBad(3) = tBad(2);
  EXPECT_THROW((void)dm::DrivingStresses::freePileStress(tBad, v, x, L, c, E), std::invalid_argument);
}

}  // namespace
