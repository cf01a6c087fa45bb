// Concrete cracked in tension (PileCrackZone) against the closed form of a bar with a softer section.
//
// A free uniform pile (wave speed c, impedance Z) has a zone of length Lz whose modulus is r E in tension:
// in it a tension wave runs at c_t = c sqrt(r) with impedance Z_t = Z sqrt(r) (c^2 = E / rho, Z = EA / c,
// A3.1). A tension pulse shorter than the zone's round trip 2 Lz / c_t crosses it as one pulse:
//   delay through the zone  Lz (1 / c_t - 1 / c),
//   transmitted amplitude   T = 2 Z_t / (Z + Z_t) * 2 Z / (Z_t + Z)   (force, into and out of the zone).
// Every wave inside the zone is tension (entering: 2 Z_t / (Z + Z_t) of the incident; reflected at the exit:
// (Z - Z_t) / (Z + Z_t) > 0 of that), so the zone stays on its tension branch while the pulse crosses it.
// A compression pulse passes unchanged (delay 0, amplitude 1). The pulse is sin^2 (Hann): a half-sine's
// slope jumps at its ends and leaves a dispersive wake on the lumped chain that moves the peak by steps.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pile/CharacteristicsMesh.h"
#include "pile/PileModel.h"
#include "soil/SoilModel.h"
#include "solver/LumpedMassSolver.h"

namespace {

using dm::PileCrackZone;
using dm::PileModel;
using dm::SolverResult;

// A 350 mm precast concrete pile, 30 m; 601 masses, dL = 0.05 m, so the zone's ends fall on the masses.
constexpr double kL = 30.0, kArea = 0.1225, kModulus = 40e9, kDensity = 2450.0;
constexpr int kMasses = 601;
constexpr double kZoneTop = 10.0, kZoneBottom = 20.0, kRatio = 0.25;
constexpr int kSpringBelow = 500;  // 25.0 to 25.05 m, 5 m below the zone
constexpr double kTp = 2e-3, kF0 = 1e6;

PileModel crackedPile(double ratio) {
  PileModel pile = PileModel::uniform(kL, kArea, kModulus, kDensity);
  if (ratio < 1.0) pile.setCrackZones({PileCrackZone{kZoneTop, kZoneBottom, ratio}});
  return pile;
}

// The top force: sign * F0 sin^2(pi t / Tp) for 0 < t < Tp (sign -1: tension). \p epsilon: the iteration's
// criterion (A1.11), > 0 to replace the default 1e-2.
SolverResult runPulse(const dm::LumpedPile& lumped, double sign, double tEnd, double epsilon = 0.0) {
  const double dtIn = 1e-6;
  const int m = static_cast<int>(tEnd / dtIn) + 1;
  Eigen::VectorXd t(m), f(m);
  for (int k = 0; k < m; ++k) {
    t(k) = k * dtIn;
    const double s = std::sin(std::numbers::pi * t(k) / kTp);
    f(k) = t(k) < kTp ? sign * kF0 * s * s : 0.0;
  }
  dm::SolverParams p;
  p.boundary = dm::TopBoundary::Force;
  if (epsilon > 0.0) p.epsilon = epsilon;
  const SolverResult r = dm::LumpedMassSolver(lumped, p).run(t, f, dm::SoilModel(0));
  EXPECT_TRUE(r.ok()) << r.message;
  return r;
}

struct Peak {
  int step = 0;
  double time_s = 0.0;  // refined by the parabola through the three samples around the peak
  double value = 0.0;
};

// Largest |force| in spring \p row before \p before_s.
Peak peakOf(const SolverResult& r, int row, double before_s) {
  Peak pk;
  for (int j = 1; j + 1 < r.steps() && r.t(j) < before_s; ++j)
    if (std::fabs(r.springForce(row, j)) > std::fabs(pk.value)) {
      pk.step = j;
      pk.value = r.springForce(row, j);
    }
  const double a = std::fabs(r.springForce(row, pk.step - 1)), b = std::fabs(pk.value),
               c = std::fabs(r.springForce(row, pk.step + 1));
  const double dt = r.t(1) - r.t(0);
  pk.time_s = r.t(pk.step) + 0.5 * dt * (a - c) / (a - 2.0 * b + c);
  return pk;
}

struct Transmission {
  double delay_s = 0.0, delaySteps = 0.0, amplitude = 0.0, dt = 0.0;
  double soundPeak_s = 0.0, soundPeakClosedForm_s = 0.0;  // the sound pile's peak and x/c + Tp/2
  int delayWholeSteps = 0;                                // between the peak samples
};

// The pulse below the zone, cracked against the same pile without the zone.
Transmission transmission(double sign, double ratio, double epsilon) {
  const double c = std::sqrt(kModulus / kDensity);
  const double x = (kSpringBelow + 0.5) * kL / (kMasses - 1);
  const double delay = (kZoneBottom - kZoneTop) * (1.0 / (c * std::sqrt(ratio)) - 1.0 / c);
  // Until the toe's reflection of the transmitted pulse returns to the spring.
  const double before = (2.0 * kL - x) / c + (sign < 0.0 ? delay : 0.0);
  const SolverResult sound = runPulse(crackedPile(1.0).discretize(kMasses), sign, before + 1e-4, epsilon);
  const SolverResult cracked = runPulse(crackedPile(ratio).discretize(kMasses), sign, before + 1e-4, epsilon);
  const Peak p0 = peakOf(sound, kSpringBelow, (2.0 * kL - x) / c);
  const Peak p1 = peakOf(cracked, kSpringBelow, before);
  Transmission out;
  out.dt = sound.t(1) - sound.t(0);
  out.delay_s = p1.time_s - p0.time_s;
  out.delaySteps = out.delay_s / out.dt;
  out.delayWholeSteps = p1.step - p0.step;
  out.amplitude = p1.value / p0.value;
  out.soundPeak_s = p0.time_s;
  out.soundPeakClosedForm_s = x / c + 0.5 * kTp;
  std::printf("epsilon %g: sound pile's peak at %.4f ms, the wave's x/c + Tp/2 = %.4f ms (dt %.3f us)\n", epsilon,
              p0.time_s * 1e3, (x / c + 0.5 * kTp) * 1e3, out.dt * 1e6);
  return out;
}

// The closed form is the continuum's; the chain (dL = 0.05 m, phi = 2) reproduces it within its discretization
// once the iteration has converged (epsilon 1e-7): the peak samples are the closed form's 400 steps apart and
// the refined delay within a step (0.55 steps long; 0.25 at dL = 0.1 m, -0.14 at 0.025 m). With the solver's
// default criterion 1e-2 the iteration stops early and the delay comes out about 1.5 steps long (the sound
// pile's own arrival is then 0.8 steps early).
TEST(PileCrackZone, TensionPulseCrossesTheZoneWithTheClosedFormDelayAndTransmission) {
  const double c = std::sqrt(kModulus / kDensity);
  const double ct = c * std::sqrt(kRatio);
  const double lz = kZoneBottom - kZoneTop;
  const double delay = lz * (1.0 / ct - 1.0 / c);
  const double z = 1.0, zt = std::sqrt(kRatio);  // Z_t / Z
  const double transmitted = 2.0 * zt / (z + zt) * 2.0 * z / (zt + z);
  ASSERT_LT(kTp, 2.0 * lz / ct);  // one pulse, not overlapped by its reflections inside the zone
  for (const double epsilon : {1e-7, 1e-2}) {
    const Transmission tr = transmission(-1.0, kRatio, epsilon);
    std::printf(
        "epsilon %g, tension through the zone (r = %.2f, %.0f m): delay %.4f ms = %.2f steps (closed form %.4f ms "
        "= %.2f steps; peak samples %d steps apart), amplitude %.4f (closed form %.4f)\n",
        epsilon, kRatio, lz, tr.delay_s * 1e3, tr.delaySteps, delay * 1e3, delay / tr.dt, tr.delayWholeSteps,
        tr.amplitude, transmitted);
    if (epsilon < 1e-3) {
      EXPECT_NEAR(tr.soundPeak_s, tr.soundPeakClosedForm_s, tr.dt);  // the reference itself is the closed form's
      EXPECT_EQ(tr.delayWholeSteps, static_cast<int>(std::lround(delay / tr.dt)));
      EXPECT_NEAR(tr.delay_s, delay, tr.dt);
      EXPECT_NEAR(tr.amplitude, transmitted, 0.001);
    } else {
      EXPECT_NEAR(tr.delay_s, delay, 2.0 * tr.dt);
      EXPECT_NEAR(tr.amplitude, transmitted, 0.002);
    }
  }
}

TEST(PileCrackZone, CompressionPulsePassesTheZoneUnchanged) {
  for (const double epsilon : {1e-7, 1e-2}) {
    const Transmission tr = transmission(1.0, kRatio, epsilon);
    std::printf("epsilon %g, compression through the zone: delay %.4f steps (peak samples %d apart), amplitude %.6f\n",
                epsilon, tr.delaySteps, tr.delayWholeSteps, tr.amplitude);
    EXPECT_EQ(tr.delayWholeSteps, 0);
    EXPECT_NEAR(tr.delaySteps, 0.0, 0.01);
    EXPECT_NEAR(tr.amplitude, 1.0, 1e-4);
  }
}

// A pile without zones keeps the plain chain (LumpedMassSolver::runImpl<false>), and the attached path with
// a spring of ratio 1 (its correction exactly 0) gives the same bits: the crack adds nothing when unused.
TEST(PileCrackZone, APileWithoutZonesGivesTheSameResultsBitForBit) {
  PileModel cleared = crackedPile(kRatio);
  cleared.setCrackZones({});
  const dm::LumpedPile plain = crackedPile(1.0).discretize(kMasses);
  EXPECT_TRUE(plain.cracked.empty());
  EXPECT_TRUE(cleared.discretize(kMasses).cracked.empty());
  dm::LumpedPile neutral = plain;
  for (int i = 200; i < 400; ++i) neutral.cracked.push_back({i, 1.0});
  const SolverResult a = runPulse(plain, -1.0, 6e-3);
  const SolverResult b = runPulse(cleared.discretize(kMasses), -1.0, 6e-3);
  const SolverResult n = runPulse(neutral, -1.0, 6e-3);
  ASSERT_EQ(a.steps(), b.steps());
  ASSERT_EQ(a.steps(), n.steps());
  EXPECT_TRUE(a.springForce == b.springForce);
  EXPECT_TRUE(a.topVelocity == b.topVelocity);
  EXPECT_TRUE(a.springForce == n.springForce);
  EXPECT_TRUE(a.topVelocity == n.topVelocity);
  EXPECT_TRUE(a.u == n.u);
}

TEST(PileCrackZone, DiscretizeSoftensTheSpringsInsideTheZoneInProportion) {
  PileModel pile = PileModel::uniform(kL, kArea, kModulus, kDensity);
  pile.setCrackZones({PileCrackZone{10.025, 10.5, 0.5}});  // starts in the middle of spring 200
  const dm::LumpedPile lp = pile.discretize(kMasses);
  ASSERT_EQ(lp.cracked.size(), 10U);
  EXPECT_EQ(lp.cracked.front().index, 200);
  EXPECT_EQ(lp.cracked.back().index, 209);
  // Half the spring at E, half at E/2 in series: flexibility 1/2 + 1 = 3/2 of the sound spring's.
  EXPECT_NEAR(lp.cracked.front().tensionRatio, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(lp.cracked[1].tensionRatio, 0.5, 1e-12);
  // A splice's spring keeps the joint's law.
  pile.setSplices({dm::PileSplice{10.275, 0.0, 1e6}});
  const dm::LumpedPile withSplice = pile.discretize(kMasses);
  EXPECT_EQ(withSplice.cracked.size(), 9U);
}

TEST(PileCrackZone, InvalidZonesAreRefused) {
  PileModel pile = PileModel::uniform(kL, kArea, kModulus, kDensity);
  for (const PileCrackZone& z : {PileCrackZone{10, 20, 0.0}, PileCrackZone{10, 20, 1.5},
                                 PileCrackZone{10, 20, std::numeric_limits<double>::quiet_NaN()},
                                 PileCrackZone{20, 10, 0.5}, PileCrackZone{-1, 10, 0.5}, PileCrackZone{10, 31, 0.5}})
    EXPECT_THROW(pile.setCrackZones({z}), std::invalid_argument)
        << z.top_m << " " << z.bottom_m << " " << z.tensionRatio;
  EXPECT_THROW(pile.setCrackZones({{10, 20, 0.5}, {15, 25, 0.5}}), std::invalid_argument);
  EXPECT_NO_THROW(pile.setCrackZones({{15, 25, 0.5}, {0, 15, 1.0}}));
  EXPECT_EQ(pile.crackZones().front().top_m, 0.0);  // sorted by depth
  // The characteristics grid refuses the zone, naming the lumped model.
  try {
    (void)dm::CharacteristicsMesh::build(pile, 1e-5);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lumped pile model"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)dm::CharacteristicsMesh::buildBlended(pile, 1e-5), std::invalid_argument);
  // copyAttachments carries the zones (impedance_change rebuilds the segments).
  PileModel rebuilt = PileModel::uniform(kL, kArea, kModulus, kDensity);
  rebuilt.copyAttachments(pile);
  EXPECT_EQ(rebuilt.crackZones().size(), 2U);
}

}  // namespace
