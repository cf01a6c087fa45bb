// The extended soil law (core/soil/ExtendedSoilLaw): hand-computed force-displacement paths of each effect,
// equality with the thesis's law at neutral parameters, and the toe damper closed form (D.17 with A3.42)
// through the solver's generic-law path, with and without a damping drop.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "PhysicsFixtures.h"
#include "TestHelpers.h"
#include "delta/DeltaCurves.h"
#include "soil/ElastoPlasticLaw.h"
#include "soil/ExtendedSoilLaw.h"
#include "solver/FreePile.h"
#include "solver/LumpedMassSolver.h"
#include "solver/NodeEquation.h"

namespace {

using dm::ExtendedSoilLaw;
using dm::ExtendedSoilParams;

constexpr double S0 = 100e3, q = 2.5e-3, d = 50e3;

ExtendedSoilParams base(bool toe = false) {
  ExtendedSoilParams p;
  p.ultimate_N = S0;
  p.quake_m = q;
  p.damping_Nspm = d;
  p.toe = toe;
  return p;
}

// Drives the law quasi-statically (v = 0) through the displacements, committing each; returns the last force.
double drive(ExtendedSoilLaw& law, std::initializer_list<double> path) {
  double f = 0.0;
  double t = 0.0;
  for (double u : path) {
    t += 1e-5;
    f = law.trial(u, 0.0, t).staticForce;
    law.commit(u, 0.0, t);
  }
  return f;
}

TEST(ExtendedSoilLaw, NeutralParametersAreTheThesisLaw) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> step(0.0, 0.4e-3);
  for (bool toe : {false, true}) {
    ExtendedSoilLaw ext(base(toe));
    dm::ElastoPlasticLaw plain({S0, q, d, toe});
    double u = 0.0, t = 0.0;
    for (int k = 0; k < 4000; ++k) {
      const double du = step(rng) + 0.2e-5;
      u += du;
      t += 1e-5;
      const double v = du / 1e-5;
      const dm::SoilForce a = ext.trial(u, v, t), b = plain.trial(u, v, t);
      ASSERT_DOUBLE_EQ(a.staticForce, b.staticForce) << "step " << k << " toe " << toe;
      ASSERT_DOUBLE_EQ(a.dampingForce, b.dampingForce) << "step " << k << " toe " << toe;
      ext.commit(u, v, t);
      plain.commit(u, v, t);
    }
  }
}

TEST(ExtendedSoilLaw, UnloadingQuakeUnloadsWithStiffnessS0OverCq) {
  ExtendedSoilParams p = base();
  p.unloadingFactor = 0.4;
  ExtendedSoilLaw law(p);
  // Load to 2q: yields at q, plastic set q. Unload by 0.5 C q: S = S0 - S0/(C q) 0.5 C q = S0 / 2.
  EXPECT_DOUBLE_EQ(drive(law, {0.5 * q, q, 1.5 * q, 2.0 * q}), S0);
  EXPECT_NEAR(drive(law, {2.0 * q - 0.5 * 0.4 * q}), 0.5 * S0, 1e-6 * S0);
  // The skin slips upwards at -S0, reached after 2 C q of unloading (not 2 q).
  EXPECT_NEAR(drive(law, {2.0 * q - 2.0 * 0.4 * q}), -S0, 1e-6 * S0);
  EXPECT_NEAR(drive(law, {2.0 * q - 3.0 * 0.4 * q}), -S0, 1e-6 * S0);
  // Reloading uses the same stiff branch.
  EXPECT_NEAR(drive(law, {2.0 * q - 2.0 * 0.4 * q}), 0.0, 1e-6 * S0);
}

TEST(ExtendedSoilLaw, HardeningRaisesTheResistanceBeyondTheQuake) {
  ExtendedSoilParams p = base();
  p.hardening = 0.25;
  ExtendedSoilLaw law(p);
  // S = S0 + h (S0/q) (u - q) beyond the quake.
  EXPECT_NEAR(drive(law, {0.5 * q, q, 2.0 * q}), S0 * (1.0 + 0.25), 1e-6 * S0);
  EXPECT_NEAR(drive(law, {3.0 * q}), S0 * (1.0 + 0.5), 1e-6 * S0);
  // Unloading from there with S0/q, so that 1.5 S0 is gone after 1.5 q.
  EXPECT_NEAR(drive(law, {2.0 * q}), 0.5 * S0, 1e-6 * S0);
}

TEST(ExtendedSoilLaw, ToeGapActsOnlyOnceTheGapIsClosed) {
  ExtendedSoilParams p = base(true);
  p.gap_m = 3e-3;
  ExtendedSoilLaw law(p);
  double t = 0.0;
  for (double u : {0.5e-3, 1.5e-3, 2.9e-3}) {
    t += 1e-5;
    const dm::SoilForce f = law.trial(u, 2.0, t);
    EXPECT_EQ(f.staticForce, 0.0) << u;
    EXPECT_EQ(f.dampingForce, 0.0) << u;
    law.commit(u, 2.0, t);
  }
  const double u = 3e-3 + 0.4 * q;
  const dm::SoilForce f = law.trial(u, 2.0, t + 1e-5);
  EXPECT_NEAR(f.staticForce, 0.4 * S0, 1e-6 * S0);
  EXPECT_DOUBLE_EQ(f.dampingForce, d * 2.0);
}

TEST(ExtendedSoilLaw, DampingDropsAfterTheVelocityPeak) {
  ExtendedSoilParams p = base();
  p.dampingRatioAfterPeak = 0.3;
  ExtendedSoilLaw law(p);
  double t = 0.0, u = 0.0;
  for (double v : {0.5, 1.0, 2.0, 3.0}) {  // rising: full damping
    t += 1e-5;
    u += v * 1e-5;
    EXPECT_DOUBLE_EQ(law.trial(u, v, t).dampingForce, d * v);
    law.commit(u, v, t);
  }
  EXPECT_FALSE(law.dampingDropped());
  t += 1e-5;
  law.commit(u, 2.8, t);  // less than 10 % below the peak: not yet past it
  EXPECT_FALSE(law.dampingDropped());
  t += 1e-5;
  law.commit(u, 2.5, t);  // past the peak (more than 10 % below it)
  EXPECT_TRUE(law.dampingDropped());
  EXPECT_DOUBLE_EQ(law.trial(u, 2.0, t).dampingForce, 0.3 * d * 2.0);
  law.reset();
  EXPECT_FALSE(law.dampingDropped());
}

TEST(ExtendedSoilLaw, SmithDampingScalesWithTheMobilisedShear) {
  ExtendedSoilParams p = base();
  p.smith = true;
  ExtendedSoilLaw law(p);
  const dm::SoilForce f = law.trial(0.4 * q, 1.5, 0.0);
  EXPECT_NEAR(f.staticForce, 0.4 * S0, 1e-6 * S0);
  EXPECT_NEAR(f.dampingForce, d * 0.4 * 1.5, 1e-9 * d);  // J S v with J = d/S0
}

TEST(ExtendedSoilLaw, ResidualForceIsLockedInAndTheToeYieldsEarly) {
  ExtendedSoilParams p = base(true);
  p.initialForce_N = 0.3 * S0;
  ExtendedSoilLaw law(p);
  EXPECT_DOUBLE_EQ(law.trial(0.0, 0.0, 0.0).staticForce, 0.0);  // gauges zeroed on the locked-in state
  // Only (1 - rho) S0 is left, reached after (1 - rho) q.
  EXPECT_NEAR(drive(law, {0.7 * q}), 0.7 * S0, 1e-6 * S0);
  EXPECT_NEAR(drive(law, {1.5 * q}), 0.7 * S0, 1e-6 * S0);
  ExtendedSoilParams s = base();
  s.initialForce_N = -0.2 * S0;  // skin held downwards
  ExtendedSoilLaw skin(s);
  EXPECT_NEAR(drive(skin, {q}), S0, 1e-6 * S0);  // S goes from -0.2 S0 to +0.8 S0 at u = q: change S0
  EXPECT_NEAR(drive(skin, {2.0 * q}), 1.2 * S0, 1e-6 * S0);
}

TEST(ExtendedSoilLaw, RadiationDampingWithARigidSupportIsTheThesisLaw) {
  // A support damper so strong that the soil mass cannot move: the standard law.
  ExtendedSoilParams p = base();
  p.soilMass_kg = 50.0;
  p.supportDamping_Nspm = 1e12;
  ExtendedSoilLaw law(p);
  dm::ElastoPlasticLaw plain({S0, q, d, false});
  double u = 0.0, t = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double v = std::sin(k * 0.02);
    u += v * 1e-5;
    t += 1e-5;
    EXPECT_NEAR(law.trial(u, v, t).total(), plain.trial(u, v, t).total(), 1e-3 * S0);
    law.commit(u, v, t);
    plain.commit(u, v, t);
  }
  // A soft support lets the soil move with the pile: less resistance for the same motion.
  p.supportDamping_Nspm = 2e3;
  ExtendedSoilLaw soft(p);
  u = t = 0.0;
  for (int k = 0; k < 200; ++k) {
    u += 1.0 * 1e-5;
    t += 1e-5;
    soft.commit(u, 1.0, t);
  }
  EXPECT_LT(soft.trial(u, 1.0, t).total(), 0.8 * (S0 + d * 1.0));
}

TEST(ExtendedSoilLaw, RefusesBadParametersNamingThem) {
  auto message = [](ExtendedSoilParams p) {
    try {
      ExtendedSoilLaw law(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ExtendedSoilParams p = base();
  p.unloadingFactor = 0.0;
  EXPECT_NE(message(p).find("unloading_quake"), std::string::npos);
  p = base();
  p.gap_m = 1e-3;
  EXPECT_NE(message(p).find("toe_gap: only the toe"), std::string::npos);
  p = base();
  p.dampingRatioAfterPeak = 1.2;
  EXPECT_NE(message(p).find("damping_drop"), std::string::npos);
  p = base();
  p.soilMass_kg = 10.0;
  EXPECT_NE(message(p).find("radiation_damping"), std::string::npos);
  p = base(true);
  p.initialForce_N = -1.0;
  EXPECT_NE(message(p).find("residual_force"), std::string::npos);
}

// The toe damper through the solver's generic path (ExtendedSoilLaw, dampingTangent): Delta_n(t) =
// 2 D_n(t - L/c), D_n = 2 v_A(t - L/c) d / (1 + d/Z) (D.17, A3.42), as the thesis law gives in
// ResistanceDelta.ToeDamperAloneEqualsTwiceD17. With damping_drop the coefficient is r d once the toe
// velocity 2 v_A(t - L/c)/(1 + d/Z) has passed its peak, so the same formula holds with r d after it.
double toeDamperDeviation(double r, int n) {
  const dm::PileModel pile = dm::test::f60Pile();
  const double c = pile.waveSpeedAtTop(), L = pile.length(), Z = pile.impedanceAtTop();
  const dm::test::ThesisPulse pulse;
  const dm::test::SampledPulse in = dm::test::samplePulse(pulse, 4.2 * L / c);
  const double dn = 0.6 * Z;
  ExtendedSoilParams p;
  p.damping_Nspm = dn;
  p.toe = true;
  p.dampingRatioAfterPeak = r;
  dm::SoilModel soil(n);
  soil.set(n - 1, std::make_unique<ExtendedSoilLaw>(p));
  dm::LumpedMassSolver solver(pile.discretize(n), dm::SolverParams{});
  const dm::ResistanceDelta rd = dm::simulatedResistanceDelta(solver, in.t, in.a, soil);
  EXPECT_EQ(rd.status, dm::SolverStatus::Converged);
  Eigen::Index jPeak = 0;
  const double vMax = in.v.maxCoeff(&jPeak);
  // The law drops the damping once v is 10 % below its peak (ExtendedSoilLaw); the toe velocity is
  // 2 v_A(t - L/c)/(1 + d/Z) until then, so the drop comes L/c after v_A falls 10 % below its maximum.
  Eigen::Index jDrop = jPeak;
  while (jDrop + 1 < in.v.size() && in.v(jDrop) >= 0.90 * vMax) ++jDrop;
  const double tPeak = in.t(jDrop);
  auto vA = [&](double tt) { return tt <= 0 ? 0.0 : dm::interpolateSignal(in.t, in.v, tt); };
  auto Dn = [&](double tt) {
    const double de = (tt - L / c > tPeak) ? r * dn : dn;
    return 2.0 * vA(tt - L / c) * de / (1.0 + de / Z);
  };
  double peak = 0.0, worst = 0.0, tWorst = 0.0;
  for (int j = 0; j < rd.t.size(); ++j) {
    const double tt = rd.t(j);
    if (tt < 2.0 * L / c || tt >= 4.0 * L / c) continue;
    // Skip the drop itself: the step in the toe force rings in the lumped model for a few element
    // transit times dL/c = 0.04 ms (the ringing after steps of Ch. II.4); 0.35 ms is 8 of them.
    if (r < 1.0 && std::fabs(tt - 2.0 * L / c - tPeak) < 0.35e-3) continue;
    const double expected = 2.0 * Dn(tt - L / c);
    peak = std::max(peak, std::fabs(expected));
    if (std::fabs(rd.delta(j) - expected) > worst) {
      worst = std::fabs(rd.delta(j) - expected);
      tWorst = tt;
    }
  }
  EXPECT_GT(peak, 0.0);
  std::printf("toe damper r = %.2f, N = %d: worst deviation %.4f of peak at t = %.3f ms (drop at %.3f ms)\n", r, n,
              worst / peak, tWorst * 1e3, (2.0 * L / c + tPeak) * 1e3);
  return worst / std::max(peak, 1e-300);
}

TEST(ExtendedSoilLaw, ToeDamperThroughTheGenericPathEqualsTwiceD17) { EXPECT_LE(toeDamperDeviation(1.0, 80), 0.05); }

// After the drop the lumped model approaches the closed form as N grows (about as 1/N): the step in the
// toe force is resolved better on a finer mesh.
TEST(ExtendedSoilLaw, ToeDamperWithDampingDropFollowsD17WithRdAsNGrows) {
  const double coarse = toeDamperDeviation(0.3, 80);
  const double fine = toeDamperDeviation(0.3, 240);
  EXPECT_LT(fine, 0.6 * coarse);
  EXPECT_LE(fine, 0.05);
}

// The characteristics solver's node solve for this law (issue #19): Newton steps on the law's slope find the
// root the bracketing solve finds, to its accuracy, and accept() with the solve's point gives trial()'s force
// and leaves commit()'s state. Each effect on a random walk of steps with the drive of a loaded node.
TEST(ExtendedSoilLaw, NewtonNodeSolveFindsTheBracketedRootAndAcceptIsTrialThenCommit) {
  std::vector<ExtendedSoilParams> cases;
  for (int k = 0; k < 8; ++k) {
    ExtendedSoilParams p = base(k == 2 || k == 7);
    if (k == 1) p.unloadingFactor = 0.4;
    if (k == 2) p.gap_m = 1e-3;
    if (k == 3) p.hardening = 0.2;
    if (k == 4) p.dampingRatioAfterPeak = 0.3;
    if (k == 5) p.smith = true;
    if (k == 6) {
      p.soilMass_kg = 50.0;
      p.supportDamping_Nspm = 2e5;
    }
    if (k == 7) p.initialForce_N = 0.3 * S0;
    cases.push_back(p);
  }
  const double impedance = 2.0e6, h = 5e-6;
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> push(-2.0e6, 8.0e6);  // 2 (W_d - W_u), N
  int solves = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    ExtendedSoilLaw law(cases[k]), twin(cases[k]);
    double u = 0.0, v = 0.0, t = 0.0;
    for (int step = 0; step < 400; ++step) {
      t += 2.0 * h;
      const double drive = push(rng);
      const double uBase = u + h * v;
      ExtendedSoilLaw::Point root;
      const double newton = law.implicitVelocity(impedance, drive, uBase, h, v, &root);
      const auto g = [&](double vv) { return impedance * vv + twin.trial(uBase + h * vv, vv, t).total() - drive; };
      const double bracket = dm::solveNodeEquation(g, impedance, v);
      if (std::isnan(newton)) continue;  // the solver brackets it then
      ++solves;
      ASSERT_NEAR(newton, bracket, 1e-10 * (std::fabs(bracket) + 1e-6)) << "case " << k << " step " << step;
      v = newton;
      u = uBase + h * v;
      const dm::SoilForce expected = twin.trial(u, v, t);
      twin.commit(u, v, t);
      const dm::SoilForce got = law.accept(u, v, t, &root);
      ASSERT_EQ(got.staticForce, expected.staticForce) << "case " << k << " step " << step;
      ASSERT_EQ(got.dampingForce, expected.dampingForce) << "case " << k << " step " << step;
    }
    // The same state: the same force at a probe.
    EXPECT_EQ(law.trial(u + 1e-4, 1.0, t).total(), twin.trial(u + 1e-4, 1.0, t).total()) << "case " << k;
  }
  EXPECT_GT(solves, 8 * 400 * 9 / 10);  // Newton converges on almost every step
}

}  // namespace
