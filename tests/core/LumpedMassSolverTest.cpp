// Lumped-mass solver (App. A1) against closed forms: the free pile (A3.18), convergence as N grows
// (Fig. A1.2), the stability limit (A1.13) and energy balance.

#include <gtest/gtest.h>

#include <cmath>

#include "PhysicsFixtures.h"
#include "TestHelpers.h"
#include "pile/PileModel.h"
#include "soil/ElastoPlasticLaw.h"
#include "soil/SoilModel.h"
#include "solver/FreePile.h"
#include "solver/LumpedMassSolver.h"
#include "units/Units.h"

namespace {

using dm::LumpedMassSolver;
using dm::PileModel;
using dm::SolverParams;

using dm::test::SampledPulse;
using dm::test::ThesisPulse;

PileModel testPile() { return dm::test::f60Pile(); }

SampledPulse sample(const ThesisPulse& h, double tEnd) { return dm::test::samplePulse(h, tEnd); }

// RMS difference between the lumped top force and (A3.18) over 0 <= t <= 4L/c, relative to max F.
// The gauges are at the middle of the top element (dL = L / (n - 1/2)), so the closed form uses L itself.
double freePileRmsError(int n, double phi) {
  const PileModel pile = testPile();
  const double c = pile.waveSpeedAtTop();
  const double L = pile.length();
  const ThesisPulse h;
  const SampledPulse in = sample(h, 4.0 * L / c);
  SolverParams p;
  p.phi = phi;
  LumpedMassSolver solver(pile.discretize(n), p);
  const dm::SolverResult r = solver.run(in.t, in.a, dm::SoilModel(0));
  EXPECT_TRUE(r.ok()) << r.message;
  Eigen::VectorXd vAtSolver(r.steps());
  for (int j = 0; j < r.steps(); ++j) vAtSolver(j) = h.v(r.t(j));
  const Eigen::VectorXd fExact = dm::freePileForce(r.t, vAtSolver, pile.impedanceAtTop(), 2.0 * L / c);
  const double rms = std::sqrt((r.topForce - fExact).squaredNorm() / r.steps());
  return rms / fExact.cwiseAbs().maxCoeff();
}

TEST(LumpedMassSolver, FreePileMatchesA318WithinThreePercentAtN20) {
  const double err = freePileRmsError(20, 2.0);
  std::printf("free pile RMS error N=20 phi=2: %.4f of max F\n", err);
  EXPECT_LE(err, 0.03);
}

TEST(LumpedMassSolver, FreePileErrorFallsMonotonicallyWithN) {
  const double e10 = freePileRmsError(10, 2.0);
  const double e20 = freePileRmsError(20, 2.0);
  const double e40 = freePileRmsError(40, 2.0);
  std::printf("free pile RMS error: N=10 %.4f, N=20 %.4f, N=40 %.4f\n", e10, e20, e40);
  EXPECT_LT(e20, e10);
  EXPECT_LT(e40, e20);
}

TEST(LumpedMassSolver, RefusesUnstablePhiNamingTheCondition) {
  SolverParams p;
  p.phi = 0.5;
  try {
    LumpedMassSolver solver(testPile().discretize(20), p);
    FAIL() << "phi = 1/2 was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("phi"), std::string::npos) << msg;
    EXPECT_NE(msg.find("A1.13"), std::string::npos) << msg;
    EXPECT_NE(msg.find(">= 1"), std::string::npos) << msg;
  }
}

TEST(LumpedMassSolver, WorkAtTopEqualsKineticPlusStrainEnergy) {
  const PileModel pile = testPile();
  const double c = pile.waveSpeedAtTop();
  const double L = pile.length();
  const ThesisPulse h;
  const SampledPulse in = sample(h, 8.0 * L / c);
  const dm::LumpedPile lp = pile.discretize(20);
  LumpedMassSolver solver(lp, SolverParams{});
  const dm::SolverResult r = solver.run(in.t, in.a, dm::SoilModel(0));
  ASSERT_TRUE(r.ok());
  double work = 0.0;
  Eigen::VectorXd w(r.steps()), e(r.steps());
  for (int j = 0; j < r.steps(); ++j) {
    if (j > 0) work += 0.5 * r.dt * (r.topForce(j) * r.topVelocity(j) + r.topForce(j - 1) * r.topVelocity(j - 1));
    double kinetic = 0.0;
    for (int i = 0; i < lp.size(); ++i) kinetic += 0.5 * lp.mass(i) * r.v(i, j) * r.v(i, j);
    double strain = 0.0;
    for (int i = 0; i + 1 < lp.size(); ++i) strain += 0.5 * r.springForce(i, j) * r.springForce(i, j) / lp.stiffness(i);
    w(j) = work;
    e(j) = kinetic + strain;
  }
  const double maxE = e.maxCoeff();
  ASSERT_GT(maxE, 0.0);
  const double worst = (w - e).cwiseAbs().maxCoeff();
  std::printf("energy balance: worst |W - (K + U)| = %.4f of max energy\n", worst / maxE);
  EXPECT_LE(worst, 0.03 * maxE);
}

TEST(LumpedMassSolver, ForcePrescribedTopGivesFreePileVelocityA327) {
  const PileModel pile = testPile();
  const double c = pile.waveSpeedAtTop();
  const double L = pile.length();
  const int n = 40;
  const ThesisPulse h;
  // Force input F = Z v_pulse; free pile with force at the top: v = c/EA (F + 2 sum F(t - j 2L/c)) (A3.27).
  SampledPulse in = sample(h, 2.5 * L / c);
  const Eigen::VectorXd force = pile.impedanceAtTop() * in.v;
  SolverParams p;
  p.boundary = dm::TopBoundary::Force;
  LumpedMassSolver solver(pile.discretize(n), p);
  const dm::SolverResult r = solver.run(in.t, force, dm::SoilModel(0));
  ASSERT_TRUE(r.ok());
  Eigen::VectorXd fs(r.steps());
  for (int j = 0; j < r.steps(); ++j) fs(j) = pile.impedanceAtTop() * h.v(r.t(j));
  const Eigen::VectorXd vExact = dm::freePileVelocity(r.t, fs, pile.impedanceAtTop(), 2.0 * L / c);
  const double rms = std::sqrt((r.topVelocity - vExact).squaredNorm() / r.steps());
  EXPECT_LE(rms, 0.03 * vExact.cwiseAbs().maxCoeff());
}

TEST(LumpedMassSolver, RejectsMismatchedSoilAndBadInput) {
  LumpedMassSolver solver(testPile().discretize(10), SolverParams{});
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(10, 0.0, 1e-3);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(10);
  EXPECT_THROW((void)solver.run(t, a, dm::SoilModel(5)), std::invalid_argument);
  a(3) = std::nan("");
  EXPECT_THROW((void)solver.run(t, a, dm::SoilModel(0)), std::invalid_argument);
}

TEST(LumpedMassSolver, CancelStopsAtLastCompleteStep) {
  LumpedMassSolver solver(testPile().discretize(10), SolverParams{});
  const SampledPulse in = sample(ThesisPulse{}, 0.05);
  dm::Progress progress;
  int polls = 0;
  progress.isCancelled = [&] { return ++polls > 2; };
  const dm::SolverResult r = solver.run(in.t, in.a, dm::SoilModel(0), &progress);
  EXPECT_EQ(r.status, dm::SolverStatus::Cancelled);
  EXPECT_GT(r.steps(), 0);
  EXPECT_LT(r.steps(), static_cast<int>(0.05 / solver.timeStep()));
  EXPECT_EQ(r.u.cols(), r.steps());
}

// Regression: a 5e10 N/m toe spring (S0 5 MN, quake 0.1 mm) at N = 10 or 20 made the explicit soil
// update diverge. The spring is implicit on its elastic branch now; the near-fixed toe gives at most the
// fixed end's F = Z [v(t) + 2 sum v(t - 2jL/c)] (with 15 % for the coarse mesh).
TEST(LumpedMassSolver, VeryStiffToeSpringStaysStable) {
  const PileModel pile = testPile();
  const ThesisPulse h;
  const SampledPulse in = sample(h, 4.0 * pile.travelTime());
  double fixedEnd = 0.0;
  for (Eigen::Index j = 0; j < in.t.size(); ++j) {
    double f = h.v(in.t(j));
    for (int k = 1; in.t(j) - 2.0 * k * pile.travelTime() > 0.0; ++k)
      f += 2.0 * h.v(in.t(j) - 2.0 * k * pile.travelTime());
    fixedEnd = std::max(fixedEnd, pile.impedanceAtTop() * f);
  }
  for (int n : {10, 20}) {
    LumpedMassSolver solver(pile.discretize(n), SolverParams{});
    dm::SoilModel soil(n);
    soil.set(n - 1, std::make_unique<dm::ElastoPlasticLaw>(dm::ElastoPlasticParams{5e6, 1e-4, 0.0, true}));
    const dm::SolverResult r = solver.run(in.t, in.a, soil);
    EXPECT_TRUE(r.ok()) << "N = " << n << ": " << r.message;
    EXPECT_TRUE(r.topForce.allFinite());
    EXPECT_LT(r.topForce.cwiseAbs().maxCoeff(), 1.15 * fixedEnd) << "N = " << n;
    EXPECT_GT(r.staticSoil.row(n - 1).maxCoeff(), 1e5) << "the toe spring was loaded";
  }
}

}  // namespace
