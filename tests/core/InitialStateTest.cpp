// A blow from a rest state, in both pile solvers: a pile hit twice in one long run (the second pulse after it
// has come to rest through its soil dampers) against the second blow alone, started from the rest state that
// RestStateSolver finds after the first (the laws' committed state replayed from the first run's histories,
// the residual forces locked into ExtendedSoilLaw, the pile unstrained and the laws reporting the change).
// The long run is an independent check: it carries the residual stresses in its own state and knows nothing
// of rest states. The pile is linear, so by superposition the two must agree.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "pile/CharacteristicsMesh.h"
#include "pile/PileModel.h"
#include "rsa/ResidualAnalysis.h"
#include "soil/ExtendedSoilLaw.h"
#include "solver/CharacteristicsSolver.h"
#include "solver/LumpedMassSolver.h"

namespace dm {
namespace {

constexpr double kPulse_s = 4.0e-3, kPeak_N = 2.5e6;
constexpr double kAfter_s = 0.012;

double pulse(double t) { return t >= 0.0 && t <= kPulse_s ? kPeak_N * std::sin(std::numbers::pi * t / kPulse_s) : 0.0; }

// Skin on every point (400 kN in all) and a toe of 300 kN with a larger quake; \p locked: residual forces.
SoilModel soilOn(int points, const Eigen::VectorXd& locked) {
  SoilModel soil(points);
  for (int i = 0; i < points; ++i) {
    const bool toe = i == points - 1;
    ExtendedSoilParams p;
    p.ultimate_N = toe ? 3.0e5 : 4.0e5 / (points - 1);
    p.quake_m = toe ? 4.0e-3 : 2.0e-3;
    p.damping_Nspm = toe ? 2.0e5 : 6.0e5 / (points - 1);
    p.toe = toe;
    if (locked.size() != 0) p.lockIn(locked(i));
    soil.set(i, std::make_unique<ExtendedSoilLaw>(p));
  }
  return soil;
}

// Both blows in one run vs the second from the rest state after the first; returns the largest difference
// of the top velocity over the second blow relative to its peak, and checks the residual forces.
void checkSecondBlow(const PileSolver& solver, const LumpedPile& chain, int points) {
  // The second pulse on a step, after the first blow has died out (damping ratio about 0.3).
  const double kSecond_s = std::ceil(0.15 / solver.timeStep()) * solver.timeStep();
  const double ts = solver.timeStep() / 4.0;  // both pulses start on an input sample
  const int samples = static_cast<int>((kSecond_s + kAfter_s) / ts) + 1;
  Eigen::VectorXd t(samples), both(samples), first(samples);
  for (int j = 0; j < samples; ++j) {
    t(j) = j * ts;
    first(j) = pulse(t(j));
    both(j) = first(j) + pulse(t(j) - kSecond_s);
  }
  const SolverResult whole = solver.run(t, both, soilOn(points, {}));
  ASSERT_TRUE(whole.ok()) << whole.message;

  const SolverResult one = solver.run(t, first, soilOn(points, {}));
  ASSERT_TRUE(one.ok()) << one.message;
  SoilModel committed = soilOn(points, {});
  replayCommits(committed, one);
  const RestState rest = restStateOf(committed, chain, one.u.col(one.steps() - 1), one.t(one.steps() - 1));
  ASSERT_TRUE(rest.converged()) << rest.message;
  const Eigen::VectorXd residual = rest.springForce_N;  // locked-in forces were zero
  EXPECT_GT(residual(points - 1), 2.0e4) << "the toe must lock in a force for the test to mean something";
  EXPECT_NEAR(residual.sum(), 0.0, 1e-6 * residual(points - 1));
  // The long run at the second impact: the same soil forces, the pile at rest.
  const int jRest = static_cast<int>(std::lround(kSecond_s / whole.dt)) - 1;
  for (int i = 0; i < points; ++i)
    EXPECT_NEAR(whole.staticSoil(i, jRest), residual(i), 1e-3 * residual(points - 1)) << "point " << i;

  const Eigen::VectorXd t2 = t.head(static_cast<Eigen::Index>(kAfter_s / ts));
  const Eigen::VectorXd second = t2.unaryExpr([](double x) { return pulse(x); });
  const SolverResult next = solver.run(t2, second, soilOn(points, residual));
  ASSERT_TRUE(next.ok()) << next.message;
  double diff = 0.0, peak = 0.0;
  const int offset = static_cast<int>(std::lround(kSecond_s / whole.dt));
  ASSERT_NEAR(offset * whole.dt, kSecond_s, 1e-9) << "the second pulse must start on a step";
  for (int j = 0; j < next.steps() && offset + j < whole.steps(); ++j) {
    diff = std::max(diff, std::fabs(next.topVelocity(j) - whole.topVelocity(offset + j)));
    peak = std::max(peak, std::fabs(next.topVelocity(j)));
  }
  EXPECT_LT(diff, 1e-3 * peak) << "largest difference " << diff << " m/s, peak " << peak << " m/s";
  // Without the residual forces the second blow is a different one (the check can fail).
  const SolverResult fresh = solver.run(t2, second, soilOn(points, {}));
  double freshDiff = 0.0;
  for (int j = 0; j < fresh.steps() && offset + j < whole.steps(); ++j)
    freshDiff = std::max(freshDiff, std::fabs(fresh.topVelocity(j) - whole.topVelocity(offset + j)));
  EXPECT_GT(freshDiff, 10.0 * diff);
}

const PileModel kPile = PileModel::uniform(12.0, 0.1, 40.0e9, 2400.0);

TEST(InitialState, LumpedBlowFromTheRestStateIsTheSecondBlowOfOneRun) {
  SolverParams p;
  p.boundary = TopBoundary::Force;
  p.epsilon = 1e-6;
  const LumpedPile pile = kPile.discretize(24);
  const LumpedMassSolver solver(pile, p);
  checkSecondBlow(solver, pile, pile.size());
}

TEST(InitialState, CharacteristicsBlowFromTheRestStateIsTheSecondBlowOfOneRun) {
  SolverParams p;
  p.boundary = TopBoundary::Force;
  const CharacteristicsMesh mesh = CharacteristicsMesh::build(kPile, kPile.travelTime() / 24.0);
  const CharacteristicsSolver solver(mesh, p);
  checkSecondBlow(solver, mesh.asLumpedPile(), mesh.nodes());
}

}  // namespace
}  // namespace dm
