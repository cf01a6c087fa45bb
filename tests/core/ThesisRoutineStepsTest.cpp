// The thesis routine's steps on their own (App. A3.6), on hand-made inputs whose answers follow from the
// thesis's equations: the initial prediction (A3.58-A3.67), the C and E matrices (A3.68, A3.70) and one
// correction cycle (A3.72-A3.76). Every expected value is derived in the test from the equation it names.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "match/ThesisRoutine.h"
#include "solver/FreePile.h"

namespace {

constexpr double kMs = 1e-3;

// Ramp from 0 at s = 0 to 1 at s = rise, then 1 (0 before).
double ramp(double s, double rise) { return std::clamp(s / rise, 0.0, 1.0); }

// Linear interpolation through (x_k, y_k), constant beyond the last point.
double piecewise(double t, const std::vector<std::pair<double, double>>& pts) {
  if (t <= pts.front().first) return pts.front().second;
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (t <= pts[k].first) {
      const auto& [x0, y0] = pts[k - 1];
      const auto& [x1, y1] = pts[k];
      return y0 + (y1 - y0) * (t - x0) / (x1 - x0);
    }
  return pts.back().second;
}

// A 4-element pile: t_m = 1 ms, L/c = 2 ms, so t_i = t_m + 2 x_i / c = (1 + i) ms (A3.61). The top velocity
// rises linearly to V at t_m and stays there; u_A is its integral. The Measured Delta curve passes through
// chosen values at t_1..t_4 and is linear in between.
struct InitialCase {
  static constexpr double V = 3.0;      // max v_A, m/s
  static constexpr double Z = 170e3;    // EA/c, N s/m
  static constexpr double maxD = 50e3;  // max D (Phase III), N
  std::array<double, 4> deltaAtTi{10e3, 60e3, 140e3, 510e3};
  dm::ThesisInitialInput in;

  explicit InitialCase(double shear_N, double quakeCap_m = 3.048e-3) {
    in.windows.tm = 1.0 * kMs;
    in.windows.travelTime = 2.0 * kMs;
    in.windows.elements = 4;
    in.impedance_Nspm = Z;
    in.shear_N = shear_N;
    in.maxDamping_N = maxD;
    in.quakeCap_m = quakeCap_m;
    const double tm = in.windows.tm;
    in.topVelocity_mps = [tm](double t) { return t < 0.0 ? 0.0 : V * ramp(t, tm); };
    in.topDisplacement_m = [tm](double t) {
      if (t <= 0.0) return 0.0;
      return t < tm ? V * t * t / (2.0 * tm) : V * tm / 2.0 + V * (t - tm);
    };
    std::vector<std::pair<double, double>> pts{{0.0, 0.0}};
    for (int i = 1; i <= 4; ++i) pts.emplace_back(in.windows.ti(i), deltaAtTi[static_cast<std::size_t>(i - 1)]);
    const int samples = 91;  // 0 .. 9 ms every 0.1 ms
    in.t.resize(samples);
    in.delta.resize(samples);
    for (int k = 0; k < samples; ++k) {
      in.t(k) = 0.1 * kMs * k;
      in.delta(k) = piecewise(in.t(k), pts);
    }
  }
};

TEST(ThesisRoutineSteps, InitialPredictionEqualsTheClosedForm) {
  // S_0 = 200 kN and Delta(t_m + 2L/c) = 2 (S_0 + max D) + Delta(t_1): the Reduced Delta differences add up
  // to S_0, so the safeguard's scaling is 1.
  const double S0 = 200e3;
  InitialCase c(S0, 2.0e-3);
  ASSERT_DOUBLE_EQ(c.deltaAtTi[3], 2.0 * (S0 + InitialCase::maxD) + c.deltaAtTi[0]);
  const dm::ThesisInitialPrediction p = dm::thesisInitialPrediction(c.in);
  const double V = InitialCase::V;

  // (A3.58) max v_n = 2 max v_A - Delta(t_m + 2L/c) / (2 EA/c).
  const double vToe = 2.0 * V - c.deltaAtTi[3] / (2.0 * InitialCase::Z);
  EXPECT_NEAR(p.toeVelocity_mps, vToe, 1e-12);
  // (A3.59) q_n = u_A(t_m) max v_n / max v_A, with u_A(t_m) = V t_m / 2.
  const double uTm = V * c.in.windows.tm / 2.0;
  EXPECT_NEAR(p.toeQuake_m, uTm * vToe / V, 1e-15);
  // (A3.60) q_i = u_A(t_m) - (u_A(t_m) - q_n) x_i / L, capped (here at 2 mm: the lower two elements).
  for (int e = 0; e < 4; ++e) {
    const double q = uTm - (uTm - p.toeQuake_m) * (e + 1) / 4.0;
    EXPECT_NEAR(p.soil.quake_m(e), std::min(q, 2.0e-3), 1e-15) << e;
  }
  EXPECT_DOUBLE_EQ(p.soil.quake_m(3), 2.0e-3);

  // (A3.65) at t_1..t_3, t - 2L/c <= 0 where v_A = u_A = 0: the Reduced Delta is the Measured Delta. At
  // t_4 = t_m + 2L/c the shifted velocity is max v_A and u* = q_1: Delta - 2 max D - S_0.
  const auto at = [&](double t) { return dm::interpolateSignal(c.in.t, p.reducedDelta, t, false); };
  const dm::MatchWindows& w = c.in.windows;
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(at(w.ti(i)), c.deltaAtTi[static_cast<std::size_t>(i - 1)], 1e-6);
  const double red4 = c.deltaAtTi[3] - 2.0 * InitialCase::maxD - S0;
  EXPECT_NEAR(at(w.ti(4)), red4, 1e-6);
  // Between: at t = 4.5 ms, s = 0.5 ms < t_m: v_A(s) = V/2, u_A(s) = V s^2 / (2 t_m) = q_1 / 4;
  // Delta(4.5 ms) is midway between Delta(t_3) and Delta(t_4).
  const double delta45 = 0.5 * (c.deltaAtTi[2] + c.deltaAtTi[3]);
  EXPECT_NEAR(at(4.5 * kMs), delta45 - 2.0 * InitialCase::maxD * 0.5 - S0 * 0.25, 1e-6);

  // (A3.66) S_0,i = Delta_red(t_i) - Delta_red(t_{i-1}); the top element has none (A3.6), the last two are
  // averaged (A3.7 example).
  EXPECT_EQ(p.soil.ultimate_N(0), 0.0);
  EXPECT_NEAR(p.soil.ultimate_N(1), c.deltaAtTi[1] - c.deltaAtTi[0], 1e-6);
  const double lastTwo = 0.5 * ((c.deltaAtTi[2] - c.deltaAtTi[1]) + (red4 - c.deltaAtTi[2]));
  EXPECT_NEAR(p.soil.ultimate_N(2), lastTwo, 1e-6);
  EXPECT_NEAR(p.soil.ultimate_N(3), lastTwo, 1e-6);
  EXPECT_NEAR(p.soil.totalUltimate(), S0, 1e-6);
  // (A3.67) d_n = max D / max v_n; no skin dampers.
  EXPECT_NEAR(p.soil.damping_Nspm(3), InitialCase::maxD / vToe, 1e-9);
  for (int e = 0; e < 3; ++e) EXPECT_EQ(p.soil.damping_Nspm(e), 0.0);
}

TEST(ThesisRoutineSteps, InitialPredictionDropsNegativeDifferencesThenScalesToTheTotalShear) {
  // S_0 = 300 kN: Delta_red(t_4) = 510 - 100 - 300 = 110 kN < Delta_red(t_3) = 140 kN, so S_0,4 from (A3.66)
  // is negative and set to 0 before the last two are averaged; the distribution is then scaled to S_0.
  const double S0 = 300e3;
  const InitialCase c(S0);
  const dm::ThesisInitialPrediction p = dm::thesisInitialPrediction(c.in);
  const double red4 = c.deltaAtTi[3] - 2.0 * InitialCase::maxD - S0;
  ASSERT_LT(red4, c.deltaAtTi[2]);
  const double s2 = c.deltaAtTi[1] - c.deltaAtTi[0];
  const double s3 = 0.5 * ((c.deltaAtTi[2] - c.deltaAtTi[1]) + 0.0);
  const double scale = S0 / (s2 + 2.0 * s3);
  EXPECT_NEAR(p.soil.ultimate_N(1), s2 * scale, 1e-6);
  EXPECT_NEAR(p.soil.ultimate_N(2), s3 * scale, 1e-6);
  EXPECT_NEAR(p.soil.ultimate_N(3), s3 * scale, 1e-6);
  EXPECT_NEAR(p.soil.totalUltimate(), S0, 1e-6);
}

TEST(ThesisRoutineSteps, InitialPredictionRefusesBadInput) {
  InitialCase c(200e3);
  dm::ThesisInitialInput bad = c.in;
  bad.delta.conservativeResize(bad.delta.size() - 1);
  EXPECT_THROW((void)dm::thesisInitialPrediction(bad), std::invalid_argument);
  bad = c.in;
  bad.windows.elements = 2;
  EXPECT_THROW((void)dm::thesisInitialPrediction(bad), std::invalid_argument);
  bad = c.in;
  bad.topVelocity_mps = nullptr;
  EXPECT_THROW((void)dm::thesisInitialPrediction(bad), std::invalid_argument);
}

// A 3-element pile, L/c = 3 ms, so x_i / c = i ms, t_j = t_m + 2 j ms. Element i moves from its wave arrival
// x_i / c: u_i(t) = U_i h(t - x_i/c), v_i(t) = V_i h(t - x_i/c), h rising linearly over t_m to 1. Then in
// (A3.68, A3.70) the upward-wave argument is t_j - x_i/c - x_i/c = t_m + 2 (j - i) ms and the reflected-wave
// argument t_j - (2L - x_i)/c - x_i/c = t_m + 2 j ms - 2L/c, the same for every element.
dm::ThesisInfluenceInput influenceCase(double tm, const Eigen::Vector3d& quake_m) {
  dm::ThesisInfluenceInput in;
  in.windows.tm = tm;
  in.windows.travelTime = 3.0 * kMs;
  in.windows.elements = 3;
  in.quake_m = quake_m;
  const Eigen::Vector3d U(1e-3, 2e-3, 4e-3);
  const Eigen::Vector3d V(1.0, 2.0, 0.5);
  in.maxVelocity_mps = V;
  in.displacement_m = [U, tm](int e, double t) { return U(e) * ramp(t - (e + 1) * kMs, tm); };
  in.velocity_mps = [V, tm](int e, double t) { return V(e) * ramp(t - (e + 1) * kMs, tm); };
  return in;
}

TEST(ThesisRoutineSteps, InfluenceMatricesAreLowerTriangularWithTheToeDoublingWhenTmIsEarly) {
  // t_m = 1 ms < 2L/(nc) = 2 ms: element i has not moved when its upward wave would reach the top before t_i
  // (j < i), nor has the reflected wave arrived before t_n. Every quake is reached within t_m (q_i = U_i / 2),
  // so c_{j,i} = 1 for j >= i (A3.61 without epsilon) and the toe row is 2 (twice S_0,i at t_m + 2L/c, A3.64);
  // the same holds for e_{j,i} with max v_i reached.
  const dm::ThesisInfluence m =
      dm::thesisInfluenceMatrices(influenceCase(1.0 * kMs, Eigen::Vector3d(0.5e-3, 1e-3, 2e-3)));
  Eigen::Matrix3d expected;
  expected << 1, 0, 0,  //
      1, 1, 0,          //
      2, 2, 2;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(m.C(j, i), expected(j, i), 1e-12) << "c_" << j + 1 << "," << i + 1;
      EXPECT_NEAR(m.E(j, i), expected(j, i), 1e-12) << "e_" << j + 1 << "," << i + 1;
    }
}

TEST(ThesisRoutineSteps, InfluenceMatricesHaveTheHandComputedEntries) {
  // t_m = 3 ms: h(t_m + 2 (j - i) ms) = 1 for j >= i, 1/3 for j = i - 1, 0 for j = i - 2; the reflected-wave
  // term h(2j - 3 ms) = 0, 1/3, 1 for j = 1, 2, 3.
  // (A3.70) e_{j,i} = h(...) + h(...) (each v_i normalized by its max V_i):
  const dm::ThesisInfluence m =
      dm::thesisInfluenceMatrices(influenceCase(3.0 * kMs, Eigen::Vector3d(0.5e-3, 4e-3, 2e-3)));
  Eigen::Matrix3d e;
  e << 1, 1.0 / 3, 0,                     //
      1 + 1.0 / 3, 1 + 1.0 / 3, 2.0 / 3,  //
      2, 2, 2;
  EXPECT_TRUE(m.E.isApprox(e, 1e-12)) << m.E;
  // (A3.68) c_{j,i} = min(u_i, q_i) / q_i at both arguments. Elements 1 and 3 have q_i = U_i / 2: min(2h, 1) =
  // 1, 2/3, 0 for h = 1, 1/3, 0. Element 2 has q_2 = 2 U_2 (never reached): h / 2.
  Eigen::Matrix3d c;
  c << 1, (1.0 / 3) / 2, 0,                                     //
      1 + 2.0 / 3, 1.0 / 2 + (1.0 / 3) / 2, 2.0 / 3 + 2.0 / 3,  //
      2, 1.0 / 2 + 1.0 / 2, 2;
  EXPECT_TRUE(m.C.isApprox(c, 1e-12)) << m.C;
  dm::ThesisInfluenceInput bad = influenceCase(3.0 * kMs, Eigen::Vector3d(0.5e-3, 4e-3, 2e-3));
  bad.quake_m.resize(2);
  EXPECT_THROW((void)dm::thesisInfluenceMatrices(bad), std::invalid_argument);
}

dm::MatchQuality quality(double e1, double e2, double e3) {
  dm::MatchQuality q;
  q.cr1 = 2e3;
  q.cr2 = 5e3;
  q.cr3 = 10e3;
  q.e1 = e1;
  q.e2 = e2;
  q.e3 = e3;
  return q;
}

TEST(ThesisRoutineSteps, CorrectionKindFollowsTheCriteriaOrder) {
  // Text after (A3.75): skin while |E1| > CR1, then the toe by E2, then the exchange by E3 (A3.76).
  using K = dm::ThesisCorrectionKind;
  const double cr1 = quality(0, 0, 0).cr1, cr2 = quality(0, 0, 0).cr2;
  EXPECT_EQ(dm::thesisCorrectionKind(quality(std::nextafter(cr1, 1e300), 0, 0), false), K::SkinShear);
  EXPECT_EQ(dm::thesisCorrectionKind(quality(-std::nextafter(cr1, 1e300), 0, 0), false), K::SkinShear);
  EXPECT_EQ(dm::thesisCorrectionKind(quality(cr1, 0, 0), false), K::DampingExchange);     // |E1| < CR1 is not needed
  EXPECT_EQ(dm::thesisCorrectionKind(quality(3 * cr1, 0, 0), true), K::DampingExchange);  // stalled: E1 left
  EXPECT_EQ(dm::thesisCorrectionKind(quality(3 * cr1, std::nextafter(cr2, 1e300), 0), true), K::ToeShear);
  EXPECT_EQ(dm::thesisCorrectionKind(quality(0, -2 * cr2, 0), false), K::ToeShear);
  EXPECT_EQ(dm::thesisCorrectionKind(quality(0, cr2, 50e3), false), K::DampingExchange);
}

// A linear pile for one correction cycle: the top-force effect at t_j is the sum of the upward waves of the
// elements above (A3.61 with epsilon = 0, the Reduced Delta curve's model) plus the toe damper's e_{j,n} max D.
struct LinearPile {
  static constexpr int n = 5;
  static constexpr double toeVelocity_mps = 4.0;             // max v_n, the same in every analysis
  Eigen::VectorXd toeInfluence{{0.0, 0.05, 0.1, 0.5, 2.0}};  // e_{j,n}
  Eigen::VectorXd deltaAt(const dm::SoilParameters& s) const {
    Eigen::VectorXd d(n);
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      sum += s.ultimate_N(j);
      d(j) = sum + toeInfluence(j) * s.damping_Nspm(n - 1) * toeVelocity_mps;
    }
    return d;
  }
};

dm::SoilParameters soil(const Eigen::VectorXd& ultimate_N, double toeDamping_Nspm) {
  dm::SoilParameters s = dm::SoilParameters::zeros(static_cast<int>(ultimate_N.size()));
  s.ultimate_N = ultimate_N;
  s.quake_m.setConstant(2e-3);
  s.damping_Nspm(s.size() - 1) = toeDamping_Nspm;
  return s;
}

TEST(ThesisRoutineSteps, OneSkinCorrectionIsExactOnALinearPile) {
  const LinearPile pile;
  const dm::SoilParameters truth = soil(Eigen::VectorXd{{0.0, 40e3, 70e3, 55e3, 55e3}}, 15e3);
  dm::SoilParameters s = soil(Eigen::VectorXd{{0.0, 20e3, 90e3, 30e3, 30e3}}, 10e3);
  // The wanted max D is the truth's; the analysis had d_n max v_n.
  double target = truth.damping_Nspm(4) * LinearPile::toeVelocity_mps;
  const double actual = s.damping_Nspm(4) * LinearPile::toeVelocity_mps;
  dm::ThesisCorrectionInput in;
  in.quality = quality(5e3, 0.0, 0.0);
  in.actualDamping_N = actual;
  in.errorDeltaAtT_N = pile.deltaAt(truth) - pile.deltaAt(s);
  in.toeInfluence = pile.toeInfluence;
  // (A3.72) removes e_{j,n} (max D - max D^a) from the Error Delta; (A3.73) differences give S* - S.
  EXPECT_EQ(dm::thesisCorrectionCycle(s, target, in), dm::ThesisCorrectionKind::SkinShear);
  for (int e = 0; e < 5; ++e) EXPECT_NEAR(s.ultimate_N(e), truth.ultimate_N(e), 1e-6) << e;
  // d_n scaled by max D / max D^a (A3.7 example: 10.3 x 65/70).
  EXPECT_NEAR(s.damping_Nspm(4), truth.damping_Nspm(4), 1e-9);
  EXPECT_DOUBLE_EQ(target, truth.damping_Nspm(4) * LinearPile::toeVelocity_mps);
  // The next analysis has no error left at any t_j.
  const Eigen::VectorXd after = pile.deltaAt(truth) - pile.deltaAt(s);
  EXPECT_LT(after.cwiseAbs().maxCoeff(), 1e-6) << after.transpose();
}

TEST(ThesisRoutineSteps, OneSkinCorrectionLeavesOnlyTheAveragingOfTheLastTwoElements) {
  // S* - S = (0, 20, -20, 20, 30) kN: the last two corrections are averaged to 25 kN each, so after the cycle
  // the error is 0 at every t_j but t_{n-1}, where it is (20 - 30) / 2 = -5 kN; the total at t_n is exact.
  const LinearPile pile;
  const dm::SoilParameters truth = soil(Eigen::VectorXd{{0.0, 40e3, 70e3, 50e3, 60e3}}, 10e3);
  dm::SoilParameters s = soil(Eigen::VectorXd{{0.0, 20e3, 90e3, 30e3, 30e3}}, 10e3);
  double target = 40e3;
  dm::ThesisCorrectionInput in;
  in.quality = quality(-5e3, 0.0, 0.0);
  in.actualDamping_N = 40e3;
  in.errorDeltaAtT_N = pile.deltaAt(truth) - pile.deltaAt(s);
  in.toeInfluence = pile.toeInfluence;
  dm::thesisCorrectionCycle(s, target, in);
  const Eigen::VectorXd after = pile.deltaAt(truth) - pile.deltaAt(s);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(after(j), j == 3 ? 0.5 * (20e3 - 30e3) : 0.0, 1e-6) << j;
  // The Delta S_0,i on their own (A3.73), with the damping deficit removed first (A3.72).
  const Eigen::VectorXd errorAtT = Eigen::VectorXd{{0.0, 1e3, 3e3, 6e3, 10e3}};
  const double dD = 2e3;
  const Eigen::VectorXd corr = dm::thesisShearCorrection(errorAtT, pile.toeInfluence, dD);
  const auto red = [&](int j) { return errorAtT(j) - pile.toeInfluence(j) * dD; };
  EXPECT_EQ(corr(0), 0.0);
  EXPECT_NEAR(corr(1), red(1) - red(0), 1e-9);
  EXPECT_NEAR(corr(2), red(2) - red(1), 1e-9);
  EXPECT_NEAR(corr(3), 0.5 * ((red(3) - red(2)) + (red(4) - red(3))), 1e-9);
  EXPECT_NEAR(corr(4), corr(3), 0.0);
  EXPECT_THROW((void)dm::thesisShearCorrection(errorAtT, errorAtT.head(4), dD), std::invalid_argument);
}

TEST(ThesisRoutineSteps, SkinCorrectionDoesNotMakeShearNegative) {
  dm::SoilParameters s = soil(Eigen::VectorXd{{0.0, 10e3, 10e3, 10e3, 10e3}}, 0.0);
  double target = 0.0;
  dm::ThesisCorrectionInput in;
  in.quality = quality(5e3, 0.0, 0.0);
  in.errorDeltaAtT_N = Eigen::VectorXd{{0.0, -30e3, -30e3, -30e3, -30e3}};  // Delta S_0,2 = -30 kN
  in.toeInfluence = Eigen::VectorXd::Zero(5);
  dm::thesisCorrectionCycle(s, target, in);
  EXPECT_EQ(s.ultimate_N(1), 0.0);
  EXPECT_NEAR(s.ultimate_N(2), 10e3, 1e-9);  // Delta S_0,3 = 0
}

TEST(ThesisRoutineSteps, ToeCorrectionAddsHalfOfE2) {
  // |E1| within CR1, |E2| > CR2: toe shear + E2 / 2, dampers scaled to the target (text after A3.75).
  dm::SoilParameters s = soil(Eigen::VectorXd{{0.0, 20e3, 20e3, 30e3, 30e3}}, 10e3);
  double target = 60e3;
  dm::ThesisCorrectionInput in;
  in.quality = quality(1e3, 8e3, 0.0);
  in.actualDamping_N = 48e3;
  EXPECT_EQ(dm::thesisCorrectionCycle(s, target, in), dm::ThesisCorrectionKind::ToeShear);
  EXPECT_NEAR(s.ultimate_N(4), 30e3 + 0.5 * 8e3, 1e-9);
  EXPECT_NEAR(s.ultimate_N(3), 30e3, 0.0);
  EXPECT_NEAR(s.damping_Nspm(4), 10e3 * 60e3 / 48e3, 1e-9);
  EXPECT_EQ(target, 60e3);
}

TEST(ThesisRoutineSteps, ExchangeMovesHalfOfE3FromDampingToToeShear) {
  // (A3.76) max D_imp = max D - E3 / 2; E3 > 0 (too little computed force late) moves it to the toe shear.
  dm::SoilParameters s = soil(Eigen::VectorXd{{0.0, 20e3, 20e3, 30e3, 30e3}}, 10e3);
  double target = 60e3;
  dm::ThesisCorrectionInput in;
  in.quality = quality(1e3, 2e3, 20e3);
  in.actualDamping_N = 40e3;
  EXPECT_EQ(dm::thesisCorrectionCycle(s, target, in), dm::ThesisCorrectionKind::DampingExchange);
  EXPECT_NEAR(target, 60e3 - 0.5 * 20e3, 1e-9);
  EXPECT_NEAR(s.ultimate_N(4), 30e3 + 0.5 * 20e3, 1e-9);
  EXPECT_NEAR(s.damping_Nspm(4), 10e3 * (60e3 - 0.5 * 20e3) / 40e3, 1e-9);
  // E3 < 0: damping added, toe shear reduced but not below 0; the target not below 0 either.
  dm::SoilParameters s2 = soil(Eigen::VectorXd{{0.0, 20e3, 20e3, 3e3, 3e3}}, 10e3);
  double target2 = 60e3;
  in.quality = quality(0.0, 0.0, -8e3);
  dm::thesisCorrectionCycle(s2, target2, in);
  EXPECT_NEAR(target2, 64e3, 1e-9);
  EXPECT_EQ(s2.ultimate_N(4), 0.0);
  double target3 = 5e3;
  in.quality = quality(0.0, 0.0, 30e3);
  dm::thesisCorrectionCycle(s2, target3, in);
  EXPECT_EQ(target3, 0.0);
}

}  // namespace
