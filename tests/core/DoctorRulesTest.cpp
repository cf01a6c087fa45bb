// The doctor's scoring and decision rules on their own (core/diagnose/Diagnoser.h, ModelEffect::material and
// the disagreement threshold), at and around each threshold, on hand-made inputs.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "diagnose/Diagnoser.h"
#include "diagnose/DisagreementWindow.h"
#include "diagnose/ModelEffects.h"
#include "record/BlowSignals.h"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(DoctorRules, BicGainIsTheLikelihoodGainLessThePenaltyPerUnknown) {
  // k ln(rss0 / rss1) - p ln k with k = 100 effective samples.
  EXPECT_NEAR(dm::effectBicGain(100.0, 2.0, 1.0, 2), 100.0 * std::log(2.0) - 2.0 * std::log(100.0), 1e-12);
  // An effect without unknowns (smith_damping) is still penalized as one.
  EXPECT_NEAR(dm::effectBicGain(100.0, 2.0, 1.0, 0), 100.0 * std::log(2.0) - std::log(100.0), 1e-12);
  EXPECT_DOUBLE_EQ(dm::effectBicGain(100.0, 2.0, 1.0, 1), dm::effectBicGain(100.0, 2.0, 1.0, 0));
  // No improvement: only the penalty.
  EXPECT_NEAR(dm::effectBicGain(50.0, 3.0, 3.0, 1), -std::log(50.0), 1e-12);
  // A perfect refit stays finite.
  EXPECT_TRUE(std::isfinite(dm::effectBicGain(50.0, 3.0, 0.0, 1)));
}

TEST(DoctorRules, CorrelationLengthSumsTheAutocorrelationUpToItsFirstNonPositiveLag) {
  // Alternating signs: rho(1) < 0, so only the 1.
  EXPECT_DOUBLE_EQ(dm::residualCorrelationLength(Eigen::VectorXd{{1, -1, 1, -1, 1, -1, 1, -1}}), 1.0);
  // A constant residual has no variance about its mean: 1.
  EXPECT_DOUBLE_EQ(dm::residualCorrelationLength(Eigen::VectorXd::Constant(10, 3.0)), 1.0);
  // 1, 1, -1, -1, 1, 1, -1, -1 (mean 0, c0 = 8): lag 1 sums 1 - 1 + 1 - 1 + 1 - 1 + 1 = 1, rho = 1/8; lag 2
  // sums -6 < 0 and ends the sum: 1 + 2/8.
  EXPECT_NEAR(dm::residualCorrelationLength(Eigen::VectorXd{{1, 1, -1, -1, 1, 1, -1, -1}}), 1.25, 1e-15);
  // 1, 1, 1, -1, -1, -1 (c0 = 6): lags below 6/2 only. Lag 1: 1 + 1 - 1 + 1 + 1 = 3, rho = 1/2; lag 2:
  // 1 - 1 - 1 + 1 = 0, not positive: 1 + 2 (1/2) = 2.
  EXPECT_NEAR(dm::residualCorrelationLength(Eigen::VectorXd{{1, 1, 1, -1, -1, -1}}), 2.0, 1e-15);
}

TEST(DoctorRules, GapImprovementIsTheFractionOfTheMatchQualityRemoved) {
  EXPECT_NEAR(dm::gapImprovement(0.010, 0.008), 0.2, 1e-12);
  EXPECT_NEAR(dm::gapImprovement(0.010, 0.012), -0.2, 1e-12);  // worse
  EXPECT_EQ(dm::gapImprovement(0.0, 0.001), 0.0);
  EXPECT_EQ(dm::gapImprovement(-1.0, 0.001), 0.0);
}

TEST(DoctorRules, ThresholdsAreAStrictBicGainAndAnInclusiveImprovement) {
  const dm::DiagnoseParams p;
  const double above = std::nextafter(p.minScore, kInf);
  const double below = std::nextafter(p.minImprovement, -kInf);
  EXPECT_TRUE(dm::clearsThresholds(above, p.minImprovement, p));
  EXPECT_FALSE(dm::clearsThresholds(p.minScore, p.minImprovement, p));  // score must exceed minScore
  EXPECT_FALSE(dm::clearsThresholds(above, below, p));                  // improvement at least minImprovement
  EXPECT_TRUE(dm::clearsThresholds(2.0 * p.minScore, 0.9, p));
  dm::DiagnoseParams strict = p;
  strict.minScore = 2.0 * p.minScore;
  strict.minImprovement = 0.5;
  EXPECT_FALSE(dm::clearsThresholds(above, 0.49, strict));
  EXPECT_TRUE(dm::clearsThresholds(std::nextafter(strict.minScore, kInf), 0.5, strict));
}

TEST(DoctorRules, ACandidateNeedsTheThresholdsAMaterialSizeAndADisagreement) {
  const dm::DiagnoseParams p;
  const double score = std::nextafter(p.minScore, kInf);
  EXPECT_TRUE(dm::candidateSignificant(score, p.minImprovement, true, true, p));
  EXPECT_FALSE(dm::candidateSignificant(score, p.minImprovement, false, true, p));  // immaterial size
  EXPECT_FALSE(dm::candidateSignificant(score, p.minImprovement, true, false, p));  // within the noise
  EXPECT_FALSE(dm::candidateSignificant(p.minScore, p.minImprovement, true, true, p));
  EXPECT_FALSE(dm::candidateSignificant(score, std::nextafter(p.minImprovement, -kInf), true, true, p));
}

TEST(DoctorRules, AnEffectIsMaterialOnlyBeyondItsNegligibleRange) {
  const double L = 20.0;
  int tested = 0;
  for (const dm::EffectInfo& info : dm::effectCatalogue()) {
    dm::ModelEffect neutral{info.kind, {}};
    for (const dm::EffectParameter& par : info.parameters)
      neutral.values.push_back(par.neutral * (par.depthFraction ? L : 1.0));
    bool decides = false;
    for (const dm::EffectParameter& par : info.parameters) decides = decides || par.negligible > 0.0;
    // No parameter with a negligible range: every fitted size counts.
    EXPECT_EQ(neutral.material(L), !decides) << info.name;
    for (std::size_t k = 0; k < info.parameters.size(); ++k) {
      const dm::EffectParameter& par = info.parameters[k];
      if (par.negligible <= 0.0) continue;
      ++tested;
      auto with = [&](double offset) {
        dm::ModelEffect e = neutral;
        e.values[k] += offset;
        return e.material(L);
      };
      EXPECT_FALSE(with(0.5 * par.negligible)) << info.name << " " << par.name;
      EXPECT_FALSE(with(-0.5 * par.negligible)) << info.name << " " << par.name;
      EXPECT_FALSE(with(par.negligible * (1.0 - 1e-9))) << info.name << " " << par.name;
      EXPECT_TRUE(with(par.negligible * (1.0 + 1e-9))) << info.name << " " << par.name;
      EXPECT_TRUE(with(-par.negligible * (1.0 + 1e-9))) << info.name << " " << par.name;
      // Exactly the negligible distance from a neutral of 0 is still negligible (|value - neutral| must exceed it).
      if (neutral.values[k] == 0.0) {
        EXPECT_FALSE(with(par.negligible)) << info.name << " " << par.name;
      }
    }
  }
  EXPECT_GT(tested, 0) << "no effect of the catalogue has a negligible range";
}

TEST(DoctorRules, PreImpactNoiseIsTheScaledMedianAbsoluteDeviationOfFMinusZv) {
  // 11 samples before -0.2 ms with F - Z v = 0, 1, ..., 10 kN (Z v = 1 kN subtracted from F): median 5 kN,
  // absolute deviations 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5 with median 3 kN. Later samples do not count.
  dm::BlowSignals b;
  const int before = 11, after = 5;
  b.t.resize(before + after);
  b.force.resize(before + after);
  b.velocity.resize(before + after);
  b.impedance_Nspm = 2e3;
  for (int i = 0; i < before + after; ++i) {
    b.t(i) = i < before ? (-2.0 + 0.1 * i) * 1e-3 : 0.1e-3 * (i - before);
    b.velocity(i) = 0.5;
    b.force(i) = i < before ? 1e3 * i + 1e3 : 1e9;
  }
  EXPECT_NEAR(dm::preImpactNoise(b), 1.4826 * 3e3, 1e-9);
  // Fewer than 10 samples before -0.2 ms: no estimate.
  b.t.head(before).array() += 1.05e-3;  // -0.95 .. 0.05 ms: 8 stay below -0.2 ms
  EXPECT_EQ(dm::preImpactNoise(b), 0.0);
}

TEST(DoctorRules, DisagreementStartsBeyondTheNoiseThreshold) {
  // dt = 0.1 ms, smoothing 0.4 ms: half width round(0.2 ms / dt) = 2 samples, width 5. Threshold =
  // max(noiseFactor noise / sqrt(5), floorFraction max |F|). A flat error plateau of 3 ms is smoothed to itself
  // inside, so it makes a window only when its height exceeds the threshold.
  const dm::DisagreementParams p;
  const int n = 201;
  Eigen::VectorXd t(n), measured(n);
  for (int i = 0; i < n; ++i) {
    t(i) = 0.1e-3 * i;
    measured(i) = 1e6 * std::sin(3.14159 * i / (n - 1.0));  // max |F| about 1 MN
  }
  dm::MatchWindows w;
  w.tm = 1e-3;
  w.travelTime = 5e-3;
  w.elements = 10;
  w.tf = 19e-3;
  const double maxF = measured.cwiseAbs().maxCoeff();
  auto windowsFor = [&](double height, double noise_N, double* threshold) {
    Eigen::VectorXd computed = measured;
    for (int i = 60; i <= 90; ++i) computed(i) -= height;
    return dm::locateDisagreement(t, measured, computed, w, 20.0, noise_N, p, threshold).size();
  };
  // The noise term rules: 4 x 10 kN / sqrt(5) = 17.9 kN > 1 % of 1 MN.
  const double noise = 10e3;
  const double expected = p.noiseFactor * noise / std::sqrt(5.0);
  ASSERT_GT(expected, p.floorFraction * maxF);
  double threshold = 0.0;
  EXPECT_EQ(windowsFor(0.99 * expected, noise, &threshold), 0u);
  EXPECT_NEAR(threshold, expected, 1e-9 * expected);
  EXPECT_EQ(windowsFor(1.01 * expected, noise, nullptr), 1u);
  // No noise estimate: the floor rules.
  EXPECT_EQ(windowsFor(0.99 * p.floorFraction * maxF, 0.0, &threshold), 0u);
  EXPECT_NEAR(threshold, p.floorFraction * maxF, 1e-9 * maxF);
  EXPECT_EQ(windowsFor(1.01 * p.floorFraction * maxF, 0.0, nullptr), 1u);
}

}  // namespace
