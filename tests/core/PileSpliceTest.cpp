// A splice with slack (PileSplice) in both pile models against the wave-mechanics hand calculation.
//
// A free uniform pile (length L, wave speed c, impedance Z) is loaded at the top by the force of a
// half-sine velocity pulse, F(t) = Z v0 sin(pi t / Tp) for t < Tp. The splice at depth x_s has slack s.
// While the slack is open the upper face is a free end: it moves with twice the incident velocity,
// u_up(tau) = 2 v0 Tp/pi (1 - cos(pi tau / Tp)), tau = t - x_s/c, so the slack closes at
//   tau_c = Tp/pi acos(1 - pi s / (2 v0 Tp)).
// Then (equal impedances, rigid contact) the incident wave passes on: the wave front below the splice
// starts at x_s/c + tau_c and reaches the free toe at
//   t_toe = L/c + tau_c,   where the toe velocity jumps to 2 v0 sin(pi tau_c / Tp);
// the free-end reflection of the open splice (velocity 2 v_i(t - 2 x_s/c) at the top, above the incident
// v_i) stops at
//   t_top = 2 x_s/c + tau_c,   a drop of 2 v0 sin(pi tau_c / Tp).
// A tension pulse of peak 2T through a splice without slack and a tension limit T: the joint carries at
// most T, so the force just below it peaks at T (the incident 2T with an unlimited joint).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pile/CharacteristicsMesh.h"
#include "pile/PileModel.h"
#include "soil/SoilModel.h"
#include "solver/CharacteristicsSolver.h"
#include "solver/LumpedMassSolver.h"

namespace {

using dm::PileModel;
using dm::SolverResult;

constexpr double kL = 20.0, kArea = 0.01, kModulus = 2.1e11, kDensity = 7850.0;
constexpr double kSpliceDepth = 8.025;  // a lumped spring's middle and a characteristics node (dx 0.05, 0.025)
constexpr int kLumpedElements = 401;    // dL = 0.05 m
constexpr int kCells = 800;             // dx = 0.025 m

struct Pulse {
  double v0 = 2.0, Tp = 2e-3, Z = 0.0;
  double sign = 1.0;  // -1: a tension pulse
  [[nodiscard]] double v(double t) const {
    return t > 0.0 && t < Tp ? sign * v0 * std::sin(std::numbers::pi * t / Tp) : 0.0;
  }
};

PileModel splicedPile(double slack_m, double limit_N) {
  PileModel pile = PileModel::uniform(kL, kArea, kModulus, kDensity);
  if (slack_m >= 0.0) pile.setSplices({dm::PileSplice{kSpliceDepth, slack_m, limit_N}});
  return pile;
}

struct Runs {
  SolverResult lumped, characteristics;
  int lumpedSpringBelow = 0, cellBelow = 0;  // the spring / cell just below the splice
};

// Both models under the top force Z v(t), force boundary, for 6 ms.
Runs runBoth(const PileModel& pile, const Pulse& pulse) {
  const double dtIn = 1e-6, tEnd = 6e-3;
  const int m = static_cast<int>(tEnd / dtIn) + 1;
  Eigen::VectorXd t(m), f(m);
  for (int k = 0; k < m; ++k) {
    t(k) = k * dtIn;
    f(k) = pulse.Z * pulse.v(t(k));
  }
  dm::SolverParams p;
  p.boundary = dm::TopBoundary::Force;
  Runs out;
  const dm::LumpedMassSolver lumped(pile.discretize(kLumpedElements), p);
  out.lumped = lumped.run(t, f, dm::SoilModel(0));
  const dm::CharacteristicsSolver chars(dm::CharacteristicsMesh::build(pile, pile.travelTime() / kCells), p);
  out.characteristics = chars.run(t, f, dm::SoilModel(0));
  EXPECT_TRUE(out.lumped.ok()) << out.lumped.message;
  EXPECT_TRUE(out.characteristics.ok()) << out.characteristics.message;
  if (!pile.splices().empty()) {
    out.lumpedSpringBelow = lumped.pile().splices.front().index + 1;
    out.cellBelow = chars.mesh().splices.front().index;  // cell j lies below node j
  }
  return out;
}

// First time after \p after at which row \p row of \p m crosses \p level (upwards if rising).
double crossing(const SolverResult& r, const Eigen::VectorXd& y, double level, bool rising, double after = 0.0) {
  for (int j = 1; j < r.steps(); ++j) {
    if (r.t(j) <= after) continue;
    const double a = y(j - 1) - level, b = y(j) - level;
    if (rising ? (a < 0.0 && b >= 0.0) : (a > 0.0 && b <= 0.0)) return r.t(j - 1) + (r.t(j) - r.t(j - 1)) * a / (a - b);
  }
  return -1.0;
}

TEST(PileSplice, TwoMillimetreSlackDelaysTheToeAndTheTopReflectionAsTheHandCalculation) {
  const double s = 2e-3;
  const PileModel pile = splicedPile(s, 1e9);
  const double c = pile.waveSpeedAtTop();
  Pulse pulse;
  pulse.Z = pile.impedanceAtTop();
  const double tauC = pulse.Tp / std::numbers::pi * std::acos(1.0 - std::numbers::pi * s / (2.0 * pulse.v0 * pulse.Tp));
  const double jump = 2.0 * pulse.v(tauC);
  const double tToe = kL / c + tauC, tTop = 2.0 * kSpliceDepth / c + tauC;
  const Runs runs = runBoth(pile, pulse);

  for (const SolverResult* r : {&runs.characteristics, &runs.lumped}) {
    const bool chars = r == &runs.characteristics;
    const double dt = r->t(1) - r->t(0);
    const Eigen::VectorXd toe = r->v.row(r->v.rows() - 1).transpose();
    const double toeArrival = crossing(*r, toe, 0.5 * jump, true);
    Eigen::VectorXd reflected(r->steps());  // top velocity minus the incident one
    for (int j = 0; j < r->steps(); ++j) reflected(j) = r->topVelocity(j) - pulse.v(r->t(j));
    const double topDrop = crossing(*r, reflected, 0.5 * jump, false, 2.0 * kSpliceDepth / c + 0.5 * tauC);
    std::printf(
        "%s (dt %.2f us): slack closes %.3f ms after the wave arrives; toe %.4f ms (predicted %.4f), "
        "top reflection ends %.4f ms (predicted %.4f)\n",
        chars ? "characteristics" : "lumped", dt * 1e6, tauC * 1e3, toeArrival * 1e3, tToe * 1e3, topDrop * 1e3,
        tTop * 1e3);
    // Within a time step (the lumped chain's step front is smeared by its dispersion, (L - x_s)/dL = 240
    // springs: the half-height crossing may trail by a few steps; see below).
    const double tol = chars ? dt : 4.0 * dt;
    EXPECT_NEAR(toeArrival, tToe, tol);
    EXPECT_NEAR(topDrop, tTop, tol);
    // Before the predicted toe arrival the toe is at rest (the lower part has not moved while the slack was open).
    for (int j = 0; j < r->steps() && r->t(j) < tToe - 20.0 * dt; ++j)
      ASSERT_LT(std::fabs(toe(j)), 0.02 * jump) << r->t(j);
  }
  // And the delay is the slack's: without slack the toe starts at L/c.
  const Runs plain = runBoth(splicedPile(0.0, 1e9), pulse);
  const Eigen::VectorXd toe0 = plain.characteristics.v.row(plain.characteristics.v.rows() - 1).transpose();
  const double t0 = crossing(plain.characteristics, toe0, 0.5 * 2.0 * pulse.v(0.25 * pulse.Tp), true);
  EXPECT_LT(t0, kL / c + 0.25 * pulse.Tp);
  EXPECT_GT(tToe - t0, 0.5 * tauC);
}

TEST(PileSplice, TensionThroughTheJointIsCappedAtItsLimit) {
  Pulse pulse;
  pulse.sign = -1.0;
  const PileModel nominal = PileModel::uniform(kL, kArea, kModulus, kDensity);
  pulse.Z = nominal.impedanceAtTop();
  const double peak = pulse.Z * pulse.v0;  // the incident tension
  const double limit = 0.5 * peak;
  const Runs capped = runBoth(splicedPile(0.0, limit), pulse);
  const Runs open = runBoth(splicedPile(0.0, 1e12), pulse);
  const double c = nominal.waveSpeedAtTop();
  const double before = (2.0 * kL - kSpliceDepth) / c;  // until the toe reflection returns to the splice
  const auto leastForce = [&](const SolverResult& r, int row) {
    double least = 0.0;
    for (int j = 0; j < r.steps() && r.t(j) < before; ++j) least = std::min(least, r.springForce(row, j));
    return least;
  };
  const double cappedChars = leastForce(capped.characteristics, capped.cellBelow);
  const double cappedLumped = leastForce(capped.lumped, capped.lumpedSpringBelow);
  const double openChars = leastForce(open.characteristics, open.cellBelow);
  const double openLumped = leastForce(open.lumped, open.lumpedSpringBelow);
  std::printf(
      "tension below the splice: limit %.1f kN; characteristics %.1f kN, lumped %.1f kN; unlimited "
      "%.1f, %.1f kN (incident %.1f kN)\n",
      limit / 1e3, -cappedChars / 1e3, -cappedLumped / 1e3, -openChars / 1e3, -openLumped / 1e3, peak / 1e3);
  EXPECT_NEAR(-cappedChars, limit, 0.005 * peak);
  EXPECT_NEAR(-cappedLumped, limit, 0.03 * peak);
  EXPECT_NEAR(-openChars, peak, 0.005 * peak);
  EXPECT_NEAR(-openLumped, peak, 0.03 * peak);
}

}  // namespace
