// Extrema along the pile (issue #18, item 3) against the d'Alembert solution of a free pile (A3.18):
// a half-sine top force f(t) = F0 sin(pi t / T), 0 <= t <= T = L/c < 2L/c, on a pile with no soil.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "PhysicsFixtures.h"
#include "pile/CharacteristicsMesh.h"
#include "solver/CharacteristicsSolver.h"
#include "solver/LumpedMassSolver.h"
#include "statics/PileExtrema.h"

namespace {

using dm::PileExtrema;
using dm::PileModel;
constexpr double kPi = std::numbers::pi;
//! The run ends at 3.2 L/c: after the reflections at the toe and at the top, before the next toe reflection
//! comes back up as tension (at (4L - x)/c), so every maximum below is that of the first two passes.
constexpr double kRunLc = 3.2;

//! The free pile's closed forms (A3.18). At depth x the incident wave f(t - x/c) meets, after the reflection
//! at the free toe (force sign reversed, velocity sign kept), f(t - (2L - x)/c): they are tau_toe = 2(L - x)/c
//! apart; after the reflection at the free top (the pulse is over by then) the same again with
//! tau_top = 2x/c. With T = L/c at most one of the two overlaps matters at any depth.
struct FreePile {
  double F0 = 1.0e6;  // N
  double L, c, Z, T;

  //! max_s [f(s) - f(s + tau)] of the half-sine: F0 once the two no longer overlap at their peaks
  //! (tau >= T/2), else F0 sin(pi tau / T) (the maximum lies at s = T - tau).
  [[nodiscard]] double overlapDifference(double tau) const {
    return tau >= 0.5 * T ? F0 : F0 * std::sin(kPi * tau / T);
  }
  //! max_s [f(s) + f(s + tau)] = 2 F0 cos(pi tau / (2T)) for tau < T (at s = (T - tau)/2), and never below F0.
  [[nodiscard]] double overlapSum(double tau) const {
    return tau < T ? std::max(F0, 2.0 * F0 * std::cos(kPi * tau / (2.0 * T))) : F0;
  }
  [[nodiscard]] double tauToe(double x) const { return 2.0 * (L - x) / c; }
  [[nodiscard]] double tauTop(double x) const { return 2.0 * x / c; }

  //! Compression: the incident wave less the reflected tension that overlaps it near the toe.
  [[nodiscard]] double maxCompression(double x) const { return overlapDifference(tauToe(x)); }
  //! Tension: the reflected wave (-f) less the incident compression near the toe, or less the compression
  //! reflected at the top near the top.
  [[nodiscard]] double maxTension(double x) const {
    return std::min(overlapDifference(tauToe(x)), overlapDifference(tauTop(x)));
  }
  //! Velocity: every wave moves the pile down (f/Z each); 2 F0 / Z at the free toe.
  [[nodiscard]] double maxVelocity(double x) const {
    return std::max(overlapSum(tauToe(x)), overlapSum(tauTop(x))) / Z;
  }
  //! Energy past x: F v = (f_d^2 - f_u^2)/Z, so E(x, t) reaches the incident energy F0^2 T / (2Z) unless the
  //! reflected wave cuts it short; then max_t E = (1/Z) int over a window tau centred on the peak of f^2
  //! = F0^2 (tau/2 + T/(2 pi) sin(pi tau / T)) / Z.
  [[nodiscard]] double maxEnergy(double x) const {
    const double tau = std::min(tauToe(x), T);
    return F0 * F0 * (0.5 * tau + T / (2.0 * kPi) * std::sin(kPi * tau / T)) / Z;
  }
  //! G(s) = int_0^s f = F0 T / pi (1 - cos(pi s / T)), the displacement Z u a wave leaves behind.
  [[nodiscard]] double G(double s) const {
    if (s <= 0.0) return 0.0;
    if (s >= T) return 2.0 * F0 * T / kPi;
    return F0 * T / kPi * (1.0 - std::cos(kPi * s / T));
  }
  //! Displacement at t: the sum of the passing waves, down at (2kL + x)/c and up at (2(k+1)L - x)/c, all
  //! with v >= 0, so the maximum over the run is the value at its end.
  [[nodiscard]] double displacement(double x, double t) const {
    double u = 0.0;
    for (int k = 0; k < 10; ++k) u += G(t - (2.0 * k * L + x) / c) + G(t - (2.0 * (k + 1) * L - x) / c);
    return u / Z;
  }
};

struct Sampled {
  Eigen::VectorXd t, f;
};
Sampled halfSine(const FreePile& p, double tEnd) {
  const int n = 20001;
  Sampled s;
  s.t = Eigen::VectorXd::LinSpaced(n, 0.0, tEnd);
  s.f.resize(n);
  for (int i = 0; i < n; ++i) s.f(i) = s.t(i) <= p.T ? p.F0 * std::sin(kPi * s.t(i) / p.T) : 0.0;
  return s;
}

//! \p forceFloor: forces are compared where the closed form is at least that fraction of F0 (it falls to 0 at the
//! free toe, where a relative error says nothing).
void expectFreePile(const PileExtrema& x, const FreePile& p, double tEnd, const char* model, double forceFloor) {
  ASSERT_FALSE(x.empty());
  int checked = 0;
  for (int s = 0; s < x.size(); ++s) {
    const double z = x.depth()(s);
    const std::string at = std::string(model) + " at x = " + std::to_string(z) + " m";
    // Relative 2 % where the closed form is of the order of the pulse (it tends to 0 at a free end).
    const auto near = [&](double got, double want, const char* what) {
      EXPECT_NEAR(got, want, 0.02 * want) << what << " " << at;
    };
    if (p.maxCompression(z) >= forceFloor * p.F0) {
      near(x.maxCompression()(s), p.maxCompression(z), "compression force");
      near(x.maxCompressionStress()(s), p.maxCompression(z) / x.area()(s), "compression stress (force / A)");
    }
    if (p.maxTension(z) >= forceFloor * p.F0) {
      near(x.maxTension()(s), p.maxTension(z), "tension force");
      near(x.maxTensionStress()(s), p.maxTension(z) / x.area()(s), "tension stress (force / A)");
    }
    near(x.maxVelocity()(s), p.maxVelocity(z), "velocity");
    near(x.maxDisplacement()(s), p.displacement(z, tEnd), "displacement");
    if (p.maxEnergy(z) > 0.05 * p.F0 * p.F0 * p.T / p.Z) near(x.maxEnergy()(s), p.maxEnergy(z), "energy");
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // The global maxima: tension F0 from the reflected wave (wherever incident and reflected no longer
  // overlap at their peaks, x <= L - cT/4), compression F0, velocity 2 F0/Z, energy F0^2 T/(2Z).
  EXPECT_NEAR(x.peakTension().value, p.F0, 0.02 * p.F0) << model;
  EXPECT_NEAR(x.peakCompression().value, p.F0, 0.02 * p.F0) << model;
  EXPECT_NEAR(x.peakVelocity().value, 2.0 * p.F0 / p.Z, 0.02 * 2.0 * p.F0 / p.Z) << model;
  // 2v at the toe when the incident peak reflects there (A3.18); the free top reaches it too, 2L/c later.
  const int toe = x.size() - 1;
  EXPECT_NEAR(x.depth()(toe), p.L, 1e-9) << model;
  EXPECT_NEAR(x.maxVelocity()(toe), 2.0 * p.F0 / p.Z, 0.02 * 2.0 * p.F0 / p.Z) << model;
  EXPECT_NEAR(x.timeOfMaxVelocity()(toe), p.L / p.c + 0.5 * p.T, 0.02 * p.L / p.c) << model;
  EXPECT_NEAR(x.peakEnergy().value, p.F0 * p.F0 * p.T / (2.0 * p.Z), 0.02 * p.F0 * p.F0 * p.T / (2.0 * p.Z)) << model;
  const double A = x.area()(0);
  EXPECT_NEAR(x.peakTensionStress().value, p.F0 / A, 0.02 * p.F0 / A) << model;
  // Tension at the shallowest depth below 3L/4 where the toe overlap no longer cuts it: its time is when the
  // reflected peak passes, (2L - x)/c + T/2.
  for (int s = 0; s < x.size(); ++s) {
    const double z = x.depth()(s);
    if (z < 0.5 * p.L || z > 0.7 * p.L) continue;
    EXPECT_NEAR(x.timeOfMaxTension()(s), (2.0 * p.L - z) / p.c + 0.5 * p.T, 0.02 * p.L / p.c) << model << " " << z;
  }
}

TEST(PileExtrema, FreePileCharacteristicsAgreesWithDAlembertWithinTwoPercent) {
  const PileModel pile = dm::test::f60Pile();
  FreePile p{1.0e6, pile.length(), pile.waveSpeedAtTop(), pile.impedanceAtTop(), pile.travelTime()};
  const double tEnd = kRunLc * pile.travelTime();
  const dm::CharacteristicsMesh mesh = dm::CharacteristicsMesh::build(pile, pile.travelTime() / 200.0);
  dm::SolverParams params;
  params.boundary = dm::TopBoundary::Force;
  params.duration_s = tEnd;
  const Sampled in = halfSine(p, tEnd);
  const dm::SolverResult r = dm::CharacteristicsSolver(mesh, params).run(in.t, in.f, dm::SoilModel());
  ASSERT_TRUE(r.ok()) << r.message;
  expectFreePile(PileExtrema(r, mesh.asLumpedPile(), pile), p, r.t(r.steps() - 1), "characteristics", 0.2);
}

TEST(PileExtrema, FreePileLumpedMassAgreesWithDAlembertWithinTwoPercent) {
  const PileModel pile = dm::test::f60Pile();
  FreePile p{1.0e6, pile.length(), pile.waveSpeedAtTop(), pile.impedanceAtTop(), pile.travelTime()};
  const double tEnd = kRunLc * pile.travelTime();
  const dm::LumpedPile lumped = pile.discretize(800);  // dispersion below 2 % near the toe's steep part
  dm::SolverParams params;
  params.boundary = dm::TopBoundary::Force;
  params.duration_s = tEnd;
  params.epsilon = 1e-6;
  const Sampled in = halfSine(p, tEnd);
  const dm::SolverResult r = dm::LumpedMassSolver(lumped, params).run(in.t, in.f, dm::SoilModel());
  ASSERT_TRUE(r.ok()) << r.message;
  // The spring-mass chain rings behind the half-sine's corners (numerical dispersion, the reason the
  // characteristics model is the default): in the last ~3 % of L, where the closed-form compression falls from
  // 0.3 F0 to 0, it is 2-3.5 % above it with 800 masses (0.5-0.7 % of F0; 5 % and more with 200), converging
  // with the mesh. So forces are compared from 0.3 F0 up; everything else as for the characteristics model.
  expectFreePile(PileExtrema(r, lumped, pile), p, r.t(r.steps() - 1), "lumped", 0.3);
}

TEST(PileExtrema, TimesAreBlowTimesAndBadInputThrows) {
  const PileModel pile = dm::test::f60Pile();
  FreePile p{1.0e6, pile.length(), pile.waveSpeedAtTop(), pile.impedanceAtTop(), pile.travelTime()};
  const dm::CharacteristicsMesh mesh = dm::CharacteristicsMesh::build(pile, pile.travelTime() / 50.0);
  dm::SolverParams params;
  params.boundary = dm::TopBoundary::Force;
  params.duration_s = 3.0 * pile.travelTime();
  const Sampled in = halfSine(p, params.duration_s);
  const dm::SolverResult r = dm::CharacteristicsSolver(mesh, params).run(in.t, in.f, dm::SoilModel());
  const PileExtrema a(r, mesh.asLumpedPile(), pile, 0.0);
  const PileExtrema b(r, mesh.asLumpedPile(), pile, -1.0e-3);
  EXPECT_NEAR(b.peakVelocity().time_s, a.peakVelocity().time_s - 1.0e-3, 1e-12);
  params.storeHistories = false;
  const dm::SolverResult bare = dm::CharacteristicsSolver(mesh, params).run(in.t, in.f, dm::SoilModel());
  EXPECT_THROW(PileExtrema(bare, mesh.asLumpedPile(), pile), std::invalid_argument);
  EXPECT_THROW(PileExtrema(r, pile.discretize(10), pile), std::invalid_argument);
}

}  // namespace
