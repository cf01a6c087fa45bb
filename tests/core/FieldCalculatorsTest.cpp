// Field calculators of core/calc (App. B (B.5)-(B.11), Ch. IV (4.1)-(4.4), (4.9)-(4.10)) against the
// thesis's worked numbers and hand computations (`deltamatch-cli calc` end to end: CliCalcTest.cpp).

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "TestHelpers.h"
#include "calc/CriticalDamping.h"
#include "calc/FreeFallSet.h"
#include "calc/ImpactVelocity.h"
#include "calc/PileFrequencies.h"
#include "calc/PileSelection.h"
#include "units/Units.h"

namespace {

using dm::test::relClose;
namespace u = dm::units;

// F-60, blow 26-A (App. B.2): steel pile, A = 9.82 in^2, L = 60.5 ft, c = 17,000 ft/s, R_u = 242 kip.
constexpr double kF60Length = 60.5 * u::ft;
constexpr double kF60WaveSpeed = 17000.0 * u::ft;
constexpr double kF60Capacity = 242.0 * u::kip;
constexpr double kSteelArea = 9.82 * u::in2;
constexpr double kSteelDensity = 490.0 * u::pcf;
constexpr double kQuake = 0.12 * u::inch;
constexpr double kKipPerG = u::kip / u::g;  // kg per (kip / g)

TEST(PileFrequencies, F60FreePileFrequencyB8) {
  // 17,000 / (4 x 60.5) = 70.2 cps, printed as 70.
  const double f1 = dm::pileNaturalFrequency(kF60Length, kF60WaveSpeed);
  EXPECT_NEAR(f1, 17000.0 / (4.0 * 60.5), 1e-9);
  EXPECT_NEAR(f1, 70.0, 0.5);
}

TEST(PileFrequencies, SoilStiffnessB9) {
  EXPECT_TRUE(relClose(dm::soilStiffness(kF60Capacity, kQuake), 242.0 / 0.12 * u::kip / u::inch, 1e-12));
  EXPECT_THROW((void)dm::soilStiffness(kF60Capacity, 0.0), std::invalid_argument);
}

TEST(PileFrequencies, SoilPileFrequencyReproducesThesisConstant) {
  // The thesis: f2 = 49.4 sqrt(R_u / L), R_u in kip, L in ft, for A = 9.82 in^2 (steel, q = 0.12 in).
  for (const double ruKip : {104.0, 224.0, 242.0}) {
    for (const double lFt : {33.0, 51.5, 60.5}) {
      const double f2 = dm::soilPileFrequency(ruKip * u::kip, kQuake, kSteelArea, lFt * u::ft, kSteelDensity);
      EXPECT_TRUE(relClose(f2 / std::sqrt(ruKip / lFt), 49.4, 0.002)) << ruKip << " kip, " << lFt << " ft";
    }
  }
  // F-60 blow 26-A: f2 = 99 cps (Table B.2, text).
  const double f2 = dm::soilPileFrequency(kF60Capacity, kQuake, kSteelArea, kF60Length, kSteelDensity);
  EXPECT_NEAR(f2, 99.0, 0.5);
  // Closed form sqrt(k_s / M) / 2pi.
  const double m = kSteelDensity * kSteelArea * kF60Length;
  EXPECT_TRUE(relClose(f2, std::sqrt(kF60Capacity / kQuake / m) / (2.0 * std::numbers::pi), 1e-12));
}

TEST(PileFrequencies, TwoDofMatchesTableB2ForF60Blow26A) {
  // Table B.1 at 150 kip: k = 9,300 kip/in (Link Belt 440 phenol), k_c = 7,250 kip/in (3 plywood / 4 neoprene),
  // m = 1.10 kip/g (capblock and adaptor), r m = 4.71 kip/g (ram and anvil). Table B.2: f3 = 89, f4 = 398 cps.
  const auto sys =
      dm::HammerCushionSystem::fromThesis(9300.0 * u::kip / u::inch, 7250.0 / 9300.0, 1.10 * kKipPerG, 4.71 / 1.10);
  const auto f = sys.frequencies();
  EXPECT_TRUE(relClose(f[0], 89.0, 0.05)) << f[0];
  EXPECT_TRUE(relClose(f[1], 398.0, 0.05)) << f[1];
  // The derivation gives 88.6 and 398.3 cps: within 0.5 % of the table, not just 5 %.
  EXPECT_NEAR(f[0], 88.6, 0.1);
  EXPECT_NEAR(f[1], 398.3, 0.1);
  // The thesis's rounded inputs s = 0.78, r = 4.28 give the same to 0.2 %.
  const auto g =
      dm::HammerCushionSystem::fromThesis(9300.0 * u::kip / u::inch, 0.78, 1.10 * kKipPerG, 4.28).frequencies();
  EXPECT_TRUE(relClose(g[0], f[0], 0.002));
  EXPECT_TRUE(relClose(g[1], f[1], 0.002));
}

TEST(PileFrequencies, TwoDofMatchesTableB2ForF30AtHundredKip) {
  // F-30 blows 13/14, average force 100 kip: k = 8,600, k_c = 4,600 kip/in; Table B.2: f3 = 75, f4 = 360 cps.
  dm::HammerCushionSystem sys{4.71 * kKipPerG, 1.10 * kKipPerG, 8600.0 * u::kip / u::inch, 4600.0 * u::kip / u::inch};
  const auto f = sys.frequencies();
  EXPECT_NEAR(f[0], 75.0, 0.5);
  EXPECT_NEAR(f[1], 360.0, 0.5);
}

TEST(PileFrequencies, TwoDofOtherConfigurationsDoNotMatchTable) {
  // Capblock above the hammer cushion and the ram below (masses swapped): 109 / 324 cps, far from 89 / 398.
  dm::HammerCushionSystem swapped{1.10 * kKipPerG, 4.71 * kKipPerG, 9300.0 * u::kip / u::inch,
                                  7250.0 * u::kip / u::inch};
  const auto f = swapped.frequencies();
  EXPECT_NEAR(f[0], 108.8, 0.2);
  EXPECT_NEAR(f[1], 324.4, 0.2);
  EXPECT_FALSE(relClose(f[1], 398.0, 0.05));
  // Transducer cushion above the capblock and the hammer cushion on the pile (springs swapped), F-30 at 100 kip:
  // 77.7 / 347.7 cps, 3.5 % off Table B.2's 75 / 360 where the derived configuration is within 0.1 %.
  dm::HammerCushionSystem springsSwapped{4.71 * kKipPerG, 1.10 * kKipPerG, 4600.0 * u::kip / u::inch,
                                         8600.0 * u::kip / u::inch};
  const auto g = springsSwapped.frequencies();
  EXPECT_NEAR(g[0], 77.7, 0.1);
  EXPECT_NEAR(g[1], 347.7, 0.1);
  EXPECT_FALSE(relClose(g[1], 360.0, 0.01));
}

TEST(PileFrequencies, TwoDofEigenvaluesSatisfyTheSystem) {
  const dm::HammerCushionSystem sys{2000.0, 500.0, 1.0e9, 4.0e8};
  const auto f = sys.frequencies();
  ASSERT_LT(f[0], f[1]);
  for (const double fi : f) {
    const double w2 = std::pow(2.0 * std::numbers::pi * fi, 2);
    const double det = (sys.cushionStiffness_Npm - sys.upperMass_kg * w2) *
                           (sys.cushionStiffness_Npm + sys.transducerStiffness_Npm - sys.lowerMass_kg * w2) -
                       sys.cushionStiffness_Npm * sys.cushionStiffness_Npm;
    EXPECT_NEAR(det / (sys.cushionStiffness_Npm * sys.cushionStiffness_Npm), 0.0, 1e-9);
  }
  EXPECT_THROW((void)(dm::HammerCushionSystem{0.0, 500.0, 1e9, 4e8}.frequencies()), std::invalid_argument);
}

TEST(ImpactVelocity, FreeFallB5) {
  // h = 2 ft: sqrt(2 x 32.174 x 2) = sqrt(128.696) = 11.3444 ft/s.
  EXPECT_TRUE(relClose(dm::freeFallImpactVelocity(2.0 * u::ft) / u::ft, 11.3444, 1e-4));
  EXPECT_EQ(dm::freeFallImpactVelocity(0.0), 0.0);
  EXPECT_THROW((void)dm::freeFallImpactVelocity(-1.0), std::invalid_argument);
}

TEST(ImpactVelocity, DieselPrecompressionB6ThesisExample) {
  // Fig. B.2: 2.7 ft/s lost to precompression with M_h = 3.51 kip/g, i.e. an impulse of 2.7 x 3.51 / 32.174
  // = 0.2946 kip s; max v_h = 9.6 ft/s means a free-fall velocity of 12.3 ft/s (h = 2.351 ft).
  const double mass = 3.51 * kKipPerG;
  const double impulse = 2.7 * u::ft * mass;
  const double h = std::pow(12.3 * u::ft, 2) / (2.0 * u::g);
  EXPECT_NEAR(dm::dieselImpactVelocity(h, mass, impulse) / u::ft, 9.6, 1e-9);
  EXPECT_NEAR(impulse / u::kip, 0.29455, 1e-4);
  EXPECT_THROW((void)dm::dieselImpactVelocity(h, 0.0, impulse), std::invalid_argument);
}

TEST(ImpactVelocity, ForceRecordIntegral) {
  // F(t) = 10 kN/ms ramp from 0 to 4 ms: int_0^3ms = 0.5 x 30 kN x 3 ms = 45 N s; t_a between samples.
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(9, 0.0, 4e-3);
  Eigen::VectorXd f = t * 1.0e7;
  EXPECT_NEAR(dm::forceImpulse(t, f, 3e-3), 45.0, 1e-9);
  EXPECT_NEAR(dm::forceImpulse(t, f, 2.75e-3), 0.5 * 27.5e3 * 2.75e-3, 1e-9);
  EXPECT_NEAR(dm::forceImpulse(t, f, 0.0), 0.0, 1e-12);
  // Both (B.6) forms agree.
  const double h = 1.5, mass = 2000.0;
  EXPECT_NEAR(dm::dieselImpactVelocity(h, mass, t, f, 3e-3), std::sqrt(2.0 * u::g * h) - 45.0 / mass, 1e-12);
  EXPECT_THROW((void)dm::forceImpulse(t, f, 5e-3), std::invalid_argument);
  Eigen::VectorXd bad = t;
  bad[3] = bad[2];
  EXPECT_THROW((void)dm::forceImpulse(bad, f, 1e-3), std::invalid_argument);
}

TEST(FreeFallSet, ThesisExampleB7) {
  // u_f = 386 x 0.054^2 / 2 = 0.562 in (the thesis uses g = 386 in/s^2; standard g gives 0.5629 in).
  const double uf = dm::freeFallSet(0.054);
  EXPECT_NEAR(uf / u::inch, 0.562, 0.001);
  EXPECT_TRUE(relClose(uf, 0.5 * u::g * 0.054 * 0.054, 1e-12));
  EXPECT_THROW((void)dm::freeFallSet(-0.01), std::invalid_argument);
}

// Hand case for Ch. IV: E = 210 GPa, c = 5,000 m/s, so EA/c = 42,000 kN s/m per m^2 of area.
constexpr double kE = 210e9, kC = 5000.0;

TEST(PileSelection, ToeVelocity41AndCondition42) {
  // A = 0.01 m^2: EA/c = 420,000 N s/m; v_A = 3 m/s, S_0 = 1 MN: v_n = 6 - 2.380952 = 3.619048 m/s.
  EXPECT_NEAR(dm::PileSelection::maxToeVelocity(3.0, 1e6, kE, 0.01, kC), 3.6190476, 1e-6);
  EXPECT_TRUE(dm::PileSelection::exceedsQuake(3.0, 1e6, kE, 0.01, kC));
  // S_0 = 3 MN needs 2 x 3 > 7.14: false; the toe velocity from (4.1) is then negative.
  EXPECT_FALSE(dm::PileSelection::exceedsQuake(3.0, 3e6, kE, 0.01, kC));
  EXPECT_LT(dm::PileSelection::maxToeVelocity(3.0, 3e6, kE, 0.01, kC), 0.0);
}

TEST(PileSelection, MinimumArea43) {
  // A > (5000 / (2 x 210e9)) x 1e6 / 3 = 3.968254e-3 m^2; at that area (4.2) is exactly at the limit.
  const double a = dm::PileSelection::minimumArea(1e6, 3.0, kE, kC);
  EXPECT_NEAR(a, 3.968254e-3, 1e-9);
  EXPECT_NEAR(dm::PileSelection::maxToeVelocity(3.0, 1e6, kE, a, kC), 0.0, 1e-12);
  EXPECT_TRUE(dm::PileSelection::exceedsQuake(3.0, 1e6, kE, 1.01 * a, kC));
  EXPECT_FALSE(dm::PileSelection::exceedsQuake(3.0, 1e6, kE, 0.99 * a, kC));
  EXPECT_THROW((void)dm::PileSelection::minimumArea(1e6, 0.0, kE, kC), std::invalid_argument);
}

TEST(PileSelection, RequiredArea44AndReverse) {
  // S_0* = 1 MN, d_n = 200 kN s/m, v_n = 1 m/s, v_A = 3 m/s:
  // A = (5000/210e9) x (1e6 + 2e5) / (6 - 1) = 5.714286e-3 m^2.
  const double a = dm::PileSelection::requiredArea(1e6, 2e5, 1.0, 3.0, kE, kC);
  EXPECT_NEAR(a, 5.7142857e-3, 1e-9);
  // The reverse approach recovers v_A = 3 m/s at that area.
  EXPECT_NEAR(dm::PileSelection::requiredTopVelocity(1e6, 2e5, 1.0, kE, a, kC), 3.0, 1e-12);
  // With d_n = 0 and v_n = 0, (4.4) reduces to the bound (4.3).
  EXPECT_NEAR(dm::PileSelection::requiredArea(1e6, 0.0, 0.0, 3.0, kE, kC),
              dm::PileSelection::minimumArea(1e6, 3.0, kE, kC), 1e-15);
  EXPECT_THROW((void)dm::PileSelection::requiredArea(1e6, 2e5, 6.0, 3.0, kE, kC), std::invalid_argument);
}

TEST(CriticalDamping, CoefficientRatioAnd49) {
  // Steel F-60 pile: EA/c = 30,000 ksi x 9.82 in^2 / 17,000 ft/s = 17.33 kip s/ft.
  const double e = 30000.0 * u::ksi, c = 17000.0 * u::ft;
  const double dc = dm::CriticalDamping::coefficient(e, kSteelArea, c);
  EXPECT_NEAR(dc / u::kipPerFtPerS, 30000.0 * 9.82 / 17000.0, 1e-9);
  EXPECT_NEAR(dm::CriticalDamping::ratio(0.5 * dc, e, kSteelArea, c), 0.5, 1e-12);
  // (4.9): max v_A = 10 ft/s gives max D_n = 173.3 kip.
  EXPECT_NEAR(dm::CriticalDamping::maxDampingForce(10.0 * u::ft, e, kSteelArea, c) / u::kip, 173.29412, 1e-4);
  // (4.10): the force-velocity proportionality F_A(t_m) = (EA/c) v_A(t_m) makes (4.9) and (4.10) equal.
  const double fa = dc * 10.0 * u::ft;
  EXPECT_DOUBLE_EQ(dm::CriticalDamping::maxDampingForceFromTopForce(fa),
                   dm::CriticalDamping::maxDampingForce(10.0 * u::ft, e, kSteelArea, c));
  EXPECT_THROW((void)dm::CriticalDamping::ratio(-1.0, e, kSteelArea, c), std::invalid_argument);
}

TEST(CriticalDamping, UncancelledForceFigures) {
  // Fig. 1.2: F_A(t_m) = 165, S_0 + max D = 107 kip: 58 kip not cancelled, the top force drops at t_m + 2L/c.
  EXPECT_NEAR(dm::CriticalDamping::uncancelledImpactForce(165.0 * u::kip, 107.0 * u::kip) / u::kip, 58.0, 1e-9);
  // Fig. 1.1 (To-60): 155 vs 200 kip, resistance exceeds the impact force.
  EXPECT_LT(dm::CriticalDamping::uncancelledImpactForce(155.0 * u::kip, 200.0 * u::kip), 0.0);
}

}  // namespace
