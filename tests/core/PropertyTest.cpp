// Property tests (reliability): 500 seeded random valid parameter sets through the lumped-mass solver
// and 500 through the thesis routine either give finite results or a clear error status, never NaN
// or Inf in a result that claims success.

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "PhysicsFixtures.h"
#include "match/ForwardModel.h"
#include "match/ThesisRoutine.h"
#include "pile/PileModel.h"
#include "record/BlowSignals.h"
#include "soil/SoilModel.h"
#include "solver/LumpedMassSolver.h"

namespace {

struct RandomCase {
  dm::PileModel pile;
  int elements = 10;
  double phi = 2.0;
  dm::test::ThesisPulse pulse;
  dm::SoilParameters soil;
};

RandomCase randomCase(std::mt19937_64& rng, int maxElements) {
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  RandomCase c;
  const double E = u(25e9, 210e9);
  c.pile = dm::PileModel::uniform(u(5.0, 60.0), u(0.002, 0.2), E, u(2300.0, 7900.0));
  c.elements = std::uniform_int_distribution<int>(4, maxElements)(rng);
  c.phi = u(1.0, 4.0);
  c.pulse.V = u(0.5, 6.0);
  c.pulse.tau = u(0.2e-3, 2.0e-3);
  const double z = c.pile.impedanceAtTop();
  c.soil = dm::SoilParameters::zeros(c.elements);
  for (int e = 1; e < c.elements; ++e) {
    c.soil.ultimate_N(e) = u(0.0, 1.0) < 0.3 ? 0.0 : u(0.0, 0.4 * z * c.pulse.V);
    c.soil.quake_m(e) = u(0.3e-3, 6e-3);
    c.soil.damping_Nspm(e) = u(0.0, 1.0) < 0.5 ? 0.0 : u(0.0, 1.5 * z / c.elements);
  }
  return c;
}

bool finite(const dm::SolverResult& r) {
  return r.topForce.allFinite() && r.topVelocity.allFinite() && r.topDisplacement.allFinite() && r.u.allFinite() &&
         r.v.allFinite() && r.staticSoil.allFinite() && r.dampingSoil.allFinite();
}

TEST(Property, SolverGivesFiniteResultsOrAClearStatus) {
  std::mt19937_64 rng(20261212);
  int ok = 0, flagged = 0;
  for (int k = 0; k < 500; ++k) {
    const RandomCase c = randomCase(rng, 60);
    dm::SolverParams p;
    p.phi = c.phi;
    p.duration_s = 6.0 * c.pile.travelTime();
    const dm::LumpedMassSolver solver(c.pile.discretize(c.elements), p);
    const auto s = dm::test::samplePulse(c.pulse, p.duration_s, std::min(5e-6, 0.2 * c.pulse.tau));
    const dm::SolverResult r = solver.run(s.t, s.a, dm::SoilModel::fromParameters(c.soil));
    if (r.ok()) {
      ++ok;
      EXPECT_TRUE(finite(r)) << "case " << k << ": status " << dm::toString(r.status) << " with NaN/Inf";
    } else {
      ++flagged;
      EXPECT_STRNE(dm::toString(r.status), "") << "case " << k;
    }
  }
  std::printf("solver: %d finite, %d with a non-ok status\n", ok, flagged);
  EXPECT_GT(ok, 450);  // valid parameters should nearly always integrate
}

//! A blow whose top force comes from the lumped-mass model with random soil (t = 0 at impact, 1 ms before).
dm::BlowSignals blowFrom(const RandomCase& c) {
  dm::SolverParams p;
  p.phi = 2.0;
  p.duration_s = 6.0 * c.pile.travelTime();
  const dm::LumpedMassSolver solver(c.pile.discretize(std::max(c.elements, 20)), p);
  dm::SoilParameters fine = dm::SoilParameters::zeros(std::max(c.elements, 20));
  for (int e = 0; e < c.elements; ++e) {  // the coarse soil spread onto the finer model, same totals
    const int target = e * fine.size() / c.elements;
    fine.ultimate_N(target) += c.soil.ultimate_N(e);
    fine.quake_m(target) = std::max(c.soil.quake_m(e), 1e-4);
    fine.damping_Nspm(target) += c.soil.damping_Nspm(e);
  }
  const auto s = dm::test::samplePulse(c.pulse, p.duration_s, 2e-6);
  const dm::SolverResult r = solver.run(s.t, s.a, dm::SoilModel::fromParameters(fine));
  dm::BlowSignals b;
  const double dt = 5e-5, pre = 1e-3;
  const int n = static_cast<int>((pre + p.duration_s) / dt);
  b.t.resize(n);
  b.force.resize(n);
  b.velocity.resize(n);
  b.acceleration.resize(n);
  b.displacement.resize(n);
  for (int i = 0; i < n; ++i) {
    const double t = -pre + i * dt;
    b.t(i) = t;
    const double tc = std::clamp(t, 0.0, r.t(r.t.size() - 1));
    auto at = [&](const Eigen::VectorXd& y) {
      const double x = tc / (r.t(1) - r.t(0));
      const auto j = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), r.t.size() - 2);
      const double w = x - static_cast<double>(j);
      return t < 0 ? 0.0 : (1 - w) * y(j) + w * y(j + 1);
    };
    b.force(i) = at(r.topForce);
    b.velocity(i) = c.pulse.v(t);
    b.acceleration(i) = c.pulse.a(t);
    b.displacement(i) = at(r.topDisplacement);
  }
  b.pile = c.pile;
  b.impactTime_s = pre;
  b.tMaxVelocity_s = c.pulse.tau;
  b.impedance_Nspm = c.pile.impedanceAtTop();
  b.travelTime_s = c.pile.travelTime();
  return b;
}

TEST(Property, ThesisRoutineGivesFiniteSolutionsOrAClearError) {
  std::mt19937_64 rng(1970);
  int ok = 0, refused = 0;
  for (int k = 0; k < 500; ++k) {
    RandomCase c = randomCase(rng, 12);
    c.pile = dm::PileModel::uniform(std::min(c.pile.length(), 30.0), c.pile.segments()[0].area_m2,
                                    c.pile.segments()[0].modulus_Pa, c.pile.segments()[0].density_kgpm3);
    const dm::BlowSignals blow = blowFrom(c);
    try {
      dm::ForwardModelParams fp;
      fp.elements = c.elements;
      const dm::ForwardModel model(blow, fp);
      const dm::ThesisResult r = dm::ThesisRoutine(model).run();
      const dm::Solution& s = r.solution;
      const bool finiteSoil = s.soil.ultimate_N.allFinite() && s.soil.quake_m.allFinite() &&
                              s.soil.damping_Nspm.allFinite() && (s.soil.ultimate_N.array() >= 0).all() &&
                              (s.soil.damping_Nspm.array() >= 0).all();
      EXPECT_TRUE(finiteSoil) << "case " << k;
      EXPECT_TRUE(std::isfinite(s.quality.quality) && std::isfinite(s.maxDamping_N)) << "case " << k;
      ++ok;
    } catch (const std::invalid_argument& e) {
      ++refused;  // a clear refusal is allowed; it must say something
      EXPECT_GT(std::string(e.what()).size(), 10U) << "case " << k;
    }
  }
  std::printf("thesis routine: %d solutions, %d refused with a message\n", ok, refused);
  EXPECT_GT(ok, 400);
}

}  // namespace
