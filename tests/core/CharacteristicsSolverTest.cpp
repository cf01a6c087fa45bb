// The characteristics pile model against closed forms, each within 0.5 % RMS of the peak over 4L/c: the
// free toe (A3.18), a fixed toe, a linear toe spring and damper, a Smith toe, an impedance step
// (reflection (Z_b - Z_a)/(Z_a + Z_b)); energy conservation with a matched toe dashpot; stability of
// very stiff springs; the mesh rounding of segments; and the record-driven resolution (halving the
// cells changes the top force by less than 1 %).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "PhysicsFixtures.h"
#include "TestHelpers.h"
#include "match/ForwardModel.h"
#include "pile/CharacteristicsMesh.h"
#include "record/Conditioning.h"
#include "record/RecordReader.h"
#include "soil/ElastoPlasticLaw.h"
#include "soil/ExtendedSoilLaw.h"
#include "solver/CharacteristicsSolver.h"
#include "solver/FreePile.h"
#include "solver/InputSampler.h"

namespace {

using dm::CharacteristicsMesh;
using dm::CharacteristicsSolver;
using dm::SolverParams;
using dm::test::ThesisPulse;

constexpr double kCellTime = 10e-6;  // 0.01 ms: 354 cells on F-60

struct PileRun {
  dm::SolverResult r;
  double L, c, Z, T;
};

PileRun runF60(const std::function<void(dm::SoilModel&, int toe)>& soilSetup, double cellTime = kCellTime,
               double span_Lc = 4.0) {
  const dm::PileModel pile = dm::test::f60Pile();
  PileRun out{{}, pile.length(), pile.waveSpeedAtTop(), pile.impedanceAtTop(), pile.travelTime()};
  const ThesisPulse h;
  const dm::test::SampledPulse in = dm::test::samplePulse(h, span_Lc * out.T, 1e-6);
  const CharacteristicsSolver solver(CharacteristicsMesh::build(pile, cellTime), SolverParams{});
  dm::SoilModel soil(0);
  if (soilSetup) {
    soil = dm::SoilModel(solver.mesh().nodes());
    soilSetup(soil, solver.mesh().nodes() - 1);
  }
  out.r = solver.run(in.t, in.a, soil);
  EXPECT_TRUE(out.r.ok()) << out.r.message;
  return out;
}

// RMS of (computed - expected) over 0 <= t <= 4L/c, relative to the largest |expected|.
double rmsOfPeak(const PileRun& run, const std::function<double(double)>& expected) {
  double sum = 0.0, peak = 0.0;
  int count = 0;
  for (int j = 0; j < run.r.steps(); ++j) {
    const double t = run.r.t(j);
    if (t > 4.0 * run.T) break;
    const double e = expected(t);
    sum += std::pow(run.r.topForce(j) - e, 2);
    peak = std::max(peak, std::fabs(e));
    ++count;
  }
  return std::sqrt(sum / count) / peak;
}

TEST(CharacteristicsSolver, FreeToeMatchesDAlembertA318) {
  const PileRun run = runF60(nullptr);
  const ThesisPulse h;
  Eigen::VectorXd v(run.r.steps());
  for (int j = 0; j < run.r.steps(); ++j) v(j) = h.v(run.r.t(j));
  const Eigen::VectorXd exact = dm::freePileForce(run.r.t, v, run.Z, 2.0 * run.T);
  int j = 0;
  const double err = rmsOfPeak(run, [&](double) { return exact(j++); });
  std::printf("characteristics free toe: RMS %.5f of peak\n", err);
  EXPECT_LE(err, 0.005);
}

TEST(CharacteristicsSolver, FixedToeDoublesTheReflection) {
  // A toe spring of 1e14 N/m (S0 1e9 N, quake 1e-5 m) is a fixed end: F = Z [v(t) + 2 sum_j v(t - 2jL/c)].
  const PileRun run = runF60([](dm::SoilModel& s, int toe) {
    s.set(toe, std::make_unique<dm::ElastoPlasticLaw>(dm::ElastoPlasticParams{1e9, 1e-5, 0.0, false}));
  });
  const ThesisPulse h;
  const double err = rmsOfPeak(run, [&](double t) {
    double f = h.v(t);
    for (int k = 1; t - 2.0 * k * run.T > 0.0; ++k) f += 2.0 * h.v(t - 2.0 * k * run.T);
    return run.Z * f;
  });
  std::printf("characteristics fixed toe: RMS %.5f of peak\n", err);
  EXPECT_LE(err, 0.005);
}

// The toe as a point load R(u, v) driven by the incoming wave Z v_A(t - L/c) (the top reflection comes
// back to the toe only at 3L/c): Z v + R(u, v) = 2 Z v_A(t - L/c), integrated with RK4 at 0.1 us. The top
// force is then F = Z v_A(t) + 2 W_u(t - L/c) with W_u = R - Z v_A(t - 2L/c) leaving the toe.
std::function<double(double)> toeReference(const PileRun& run, const std::function<double(double u, double din)>& v) {
  const ThesisPulse h;
  const double T = run.T, Z = run.Z;
  const double dt = 1e-7;
  const int n = static_cast<int>(3.0 * T / dt) + 2;
  auto wu = std::make_shared<Eigen::VectorXd>(n);
  double u = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;  // toe time since the wave left the top
    auto din = [&](double tt) { return Z * h.v(tt); };
    const double vNow = v(u, din(t));
    (*wu)(k) = (2.0 * din(t) - Z * vNow) - din(t);  // R - W_d,in with R = 2 W_d,in - Z v
    const double k1 = v(u, din(t));
    const double k2 = v(u + 0.5 * dt * k1, din(t + 0.5 * dt));
    const double k3 = v(u + 0.5 * dt * k2, din(t + 0.5 * dt));
    const double k4 = v(u + dt * k3, din(t + dt));
    u += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return [wu, T, Z, dt, h](double t) {
    const double s = t - 2.0 * T;  // the wave left the toe at toe time s
    const double up = s <= 0.0 ? 0.0 : (*wu)(std::min<Eigen::Index>(static_cast<Eigen::Index>(s / dt), wu->size() - 1));
    return Z * h.v(t) + 2.0 * up;
  };
}

TEST(CharacteristicsSolver, LinearToeSpringAndDamperMatchTheToeEquation) {
  const double k = 4.0e8, d = 0.5 * dm::test::f60Pile().impedanceAtTop();
  // A linear law: a skin-type law (tension allowed) that never yields.
  const PileRun run = runF60([&](dm::SoilModel& s, int toe) {
    s.set(toe, std::make_unique<dm::ElastoPlasticLaw>(dm::ElastoPlasticParams{1e9, 1e9 / k, d, false}));
  });
  const double Z = run.Z;
  const auto expected = toeReference(run, [&](double u, double din) { return (2.0 * din - k * u) / (Z + d); });
  const double err = rmsOfPeak(run, expected);
  std::printf("characteristics linear toe spring + damper: RMS %.5f of peak\n", err);
  EXPECT_LE(err, 0.005);
}

TEST(CharacteristicsSolver, SmithToeMatchesTheToeEquation) {
  // Smith toe (D = J S v, J = d / S0), compression only, no yield within the blow: S = max(0, k u).
  const double S0 = 5e6, q = 2.5e-3, k = S0 / q, J = 0.5 / 0.3048;  // 0.5 s/ft
  dm::ExtendedSoilParams p;
  p.ultimate_N = S0;
  p.quake_m = q;
  p.damping_Nspm = J * S0;
  p.toe = true;
  p.smith = true;
  const PileRun run = runF60([&](dm::SoilModel& s, int toe) { s.set(toe, std::make_unique<dm::ExtendedSoilLaw>(p)); });
  const double Z = run.Z;
  const auto expected = toeReference(run, [&](double u, double din) {
    const double S = std::max(0.0, k * u);
    const double drive = 2.0 * din - S;
    return drive > 0.0 ? drive / (Z + J * S) : drive / Z;
  });
  const double err = rmsOfPeak(run, expected);
  std::printf("characteristics Smith toe: RMS %.5f of peak\n", err);
  EXPECT_LE(err, 0.005);
}

TEST(CharacteristicsSolver, ImpedanceStepReflectsAndTransmits) {
  // Steel over a section of 0.6 times the area at 0.3 L: until the step's second echo (4 T1) the top
  // force is Z_a [v(t) + 2 r v(t - 2 T1)], r = (Z_b - Z_a) / (Z_a + Z_b).
  const dm::PileModel f60 = dm::test::f60Pile();
  const dm::PileSegment s = f60.segments().front();
  const double L = s.length_m;
  dm::PileSegment upper = s, lower = s;
  upper.length_m = 0.3 * L;
  lower.length_m = 0.7 * L;
  lower.area_m2 = 0.6 * s.area_m2;
  const dm::PileModel pile({upper, lower});
  const double Za = upper.impedance(), Zb = lower.impedance(), r = (Zb - Za) / (Za + Zb);
  const double T1 = upper.length_m / upper.waveSpeed();
  const ThesisPulse h;
  const dm::test::SampledPulse in = dm::test::samplePulse(h, 4.0 * T1, 1e-6);
  const CharacteristicsSolver solver(CharacteristicsMesh::build(pile, kCellTime), SolverParams{});
  const dm::SolverResult res = solver.run(in.t, in.a, dm::SoilModel(0));
  double sum = 0.0, peak = 0.0;
  int count = 0;
  for (int j = 0; j < res.steps() && res.t(j) < 4.0 * T1; ++j, ++count) {
    const double e = Za * (h.v(res.t(j)) + 2.0 * r * h.v(res.t(j) - 2.0 * T1));
    sum += std::pow(res.topForce(j) - e, 2);
    peak = std::max(peak, std::fabs(e));
  }
  const double err = std::sqrt(sum / count) / peak;
  std::printf("characteristics impedance step (r = %.3f): RMS %.5f of peak\n", r, err);
  EXPECT_LE(err, 0.005);
}

TEST(CharacteristicsSolver, MatchedToeDashpotAbsorbsTheWorkDoneAtTheTop) {
  // A toe dashpot d = Z absorbs the wave whole: after the pulse has reached the toe, the work at the top
  // (integral of F v) equals the energy the dashpot dissipated (integral of D v) within 0.5 %.
  const double Z = dm::test::f60Pile().impedanceAtTop();
  const PileRun run = runF60(
      [&](dm::SoilModel& s, int toe) {
        s.set(toe, std::make_unique<dm::ElastoPlasticLaw>(dm::ElastoPlasticParams{0.0, 0.0, Z, false}));
      },
      kCellTime, 12.0);
  const dm::SolverResult& r = run.r;
  const int toe = static_cast<int>(r.v.rows()) - 1;
  double top = 0.0, toeWork = 0.0;
  for (int j = 1; j < r.steps(); ++j) {
    top += 0.5 * r.dt * (r.topForce(j) * r.topVelocity(j) + r.topForce(j - 1) * r.topVelocity(j - 1));
    toeWork += 0.5 * r.dt * (r.dampingSoil(toe, j) * r.v(toe, j) + r.dampingSoil(toe, j - 1) * r.v(toe, j - 1));
  }
  std::printf("matched toe dashpot: work at the top %.3f J, dissipated %.3f J\n", top, toeWork);
  ASSERT_GT(top, 0.0);
  EXPECT_NEAR(toeWork / top, 1.0, 0.005);
}

TEST(CharacteristicsSolver, StiffSpringsStayStable) {
  // 5e10 N/m at the toe and on every node of the shaft: the implicit node equation has no stability limit.
  const PileRun run = runF60([](dm::SoilModel& s, int toe) {
    for (int i = 1; i < toe; ++i)
      s.set(i, std::make_unique<dm::ElastoPlasticLaw>(dm::ElastoPlasticParams{5e5, 1e-5, 1e3, false}));
    s.set(toe, std::make_unique<dm::ElastoPlasticLaw>(dm::ElastoPlasticParams{5e6, 1e-4, 0.0, true}));
  });
  EXPECT_EQ(run.r.status, dm::SolverStatus::Converged);
  EXPECT_TRUE(run.r.topForce.allFinite());
  EXPECT_LT(run.r.topForce.cwiseAbs().maxCoeff(), 1e8);
}

TEST(CharacteristicsMesh, RoundsSegmentsToTheCellTimeKeepingLengthAndTravelTime) {
  dm::PileSegment steel{6.0, 0.01, 2.1e11, 7850.0};
  dm::PileSegment concrete{14.3, 0.16, 4.0e10, 2450.0};
  const dm::PileModel pile({steel, concrete});
  const double want = 37e-6;
  const CharacteristicsMesh m = CharacteristicsMesh::build(pile, want);
  EXPECT_NEAR(m.length(), pile.length(), 1e-12);
  EXPECT_NEAR(m.travelTime(), pile.travelTime(), 1e-15);
  EXPECT_NEAR(m.dt, want, 0.5 * want / 10.0) << "dt stays near the request";
  // The segment boundary moves by at most half a cell in travel time; impedances are the segments'.
  const double T1 = steel.length_m / steel.waveSpeed();
  int j = 0;
  while (m.cellImpedance(j) == steel.impedance()) ++j;
  EXPECT_LE(std::fabs(j * m.dt - T1), 0.5 * m.dt + 1e-15);
  EXPECT_NEAR(m.nodeDepth_m(j), steel.length_m, 1e-12) << "the boundary sits at its depth";
  EXPECT_EQ(m.cellImpedance(m.cells() - 1), concrete.impedance());
  // The static spring chain has the rod's exact stiffness: 1 / sum(dx / EA) = 1 / sum(L_k / (E_k A_k)).
  const dm::LumpedPile lp = m.asLumpedPile();
  const double flex = (1.0 / lp.stiffness.array()).sum();
  EXPECT_NEAR(flex,
              steel.length_m / (steel.modulus_Pa * steel.area_m2) +
                  concrete.length_m / (concrete.modulus_Pa * concrete.area_m2),
              1e-9 * flex);
  EXPECT_NEAR(lp.mass.sum(), pile.mass(), 1e-9 * pile.mass());
  EXPECT_THROW((void)CharacteristicsMesh::build(pile, 0.0), std::invalid_argument);
  EXPECT_THROW((void)CharacteristicsMesh::build(pile, 1e-9), std::invalid_argument);
}

// The blended mesh of the doctor's impedance_change (issue #16 regression: on build()'s grid the depth x of
// the change could not move within a cell, so imp_conc20 was fitted with a zero derivative in x and missed).
TEST(CharacteristicsMesh, BlendedBoundaryMovesContinuouslyAndKeepsMassLengthAndTravelTime) {
  const dm::PileSegment upper{8.0, 0.1225, 3.5e10, 2450.0};
  const dm::PileModel uniform({dm::PileSegment{20.0, 0.1225, 3.5e10, 2450.0}});
  const double cell = uniform.travelTime() / 48.0;
  // A uniform pile: the same mesh as build().
  const CharacteristicsMesh a = CharacteristicsMesh::build(uniform, cell);
  const CharacteristicsMesh b = CharacteristicsMesh::buildBlended(uniform, cell);
  ASSERT_EQ(a.cells(), b.cells());
  for (int j = 0; j < a.cells(); ++j) {
    EXPECT_NEAR(b.cellLength_m(j), a.cellLength_m(j), 1e-12);
    EXPECT_NEAR(b.cellImpedance(j), a.cellImpedance(j), 1e-9 * a.cellImpedance(j));
  }
  // A section change at x (area x 1.4 below): mass, length and L/c exact for every x, and the cells'
  // impedances follow x linearly, within a cell too; build() keeps the boundary on the grid, so its
  // impedances do not move until x crosses half a cell.
  auto changed = [&](double x) {
    dm::PileSegment top = upper, bottom = upper;
    top.length_m = x;
    bottom.length_m = 20.0 - x;
    bottom.area_m2 *= 1.4;
    return dm::PileModel({top, bottom});
  };
  auto meshMass = [](const CharacteristicsMesh& m) { return (m.cellImpedance.array() * m.dt).sum(); };
  const double dx = 20.0 / 48.0;
  std::vector<double> blended, rounded;
  for (double x : {8.0, 8.0 + 0.25 * dx, 8.0 + 0.5 * dx}) {
    const dm::PileModel pile = changed(x);
    const CharacteristicsMesh m = CharacteristicsMesh::buildBlended(pile, cell);
    EXPECT_EQ(m.cells(), 48);
    EXPECT_NEAR(m.length(), pile.length(), 1e-12);
    EXPECT_NEAR(m.travelTime(), pile.travelTime(), 1e-15);
    EXPECT_NEAR(meshMass(m), pile.mass(), 1e-9 * pile.mass());
    blended.push_back(meshMass(m));
    rounded.push_back(CharacteristicsMesh::build(pile, cell).cellImpedance.sum());
  }
  EXPECT_LT(blended[1], blended[0]) << "a deeper change leaves less of the heavier section";
  EXPECT_NEAR(blended[0] - blended[1], blended[1] - blended[2], 1e-9 * blended[0]);
  EXPECT_EQ(rounded[0], rounded[1]) << "build() rounds the boundary to the grid";
}

TEST(CharacteristicsSolver, HalvingTheCellsChangesTheRecordMatchByLessThanOnePercent) {
  const dm::BlowSignals blow = dm::condition(dm::RecordReader().readFile(dm::test::sourcePath("data/f60_mixed.csv")));
  dm::SoilParameters soil = dm::SoilParameters::zeros(10);
  for (int e = 1; e < 9; ++e) {
    soil.ultimate_N(e) = 40e3;
    soil.quake_m(e) = 2.5e-3;
    soil.damping_Nspm(e) = 20e3;
  }
  soil.ultimate_N(9) = 300e3;
  soil.quake_m(9) = 4e-3;
  soil.damping_Nspm(9) = 60e3;
  dm::ForwardModelParams p;
  p.pileModel = dm::PileModelKind::Characteristics;
  const dm::ForwardModel coarse(blow, p);
  p.cellTime_s = dm::characteristicsCellTime(blow) / 2.0;
  const dm::ForwardModel fine(blow, p);
  EXPECT_NEAR(fine.meshPoints() - 1, 2 * (coarse.meshPoints() - 1), 1);
  const Eigen::VectorXd a = coarse.simulateForce(coarse.soilModel(soil));
  const Eigen::VectorXd b = fine.simulateForce(fine.soilModel(soil));
  const double change = std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size())) / b.cwiseAbs().maxCoeff();
  std::printf("record-driven cells %d -> %d: top force changes by %.4f of peak\n", coarse.meshPoints() - 1,
              fine.meshPoints() - 1, change);
  EXPECT_LT(change, 0.01);
}

// The solver's structure-of-arrays skin loop against the per-node algorithm written out here with the law's
// own implicitVelocity and accept (force at the top, no soil at the top node): a three-segment pile, skin laws
// with and without S0, damping and initial forces, nodes without soil, a toe law; histories on and off.
// Same arithmetic, so the same numbers.
TEST(CharacteristicsSolver, SkinArraysGiveThePerNodeResults) {
  std::vector<dm::PileSegment> segments;
  for (const double scale : {1.0, 0.7, 1.3}) segments.push_back({6.0, 0.008 * scale, 2.0e11, 7850.0});
  const dm::PileModel pile(segments);
  const double lc = pile.travelTime();
  const CharacteristicsMesh mesh = CharacteristicsMesh::build(pile, lc / 37.0);
  const int n = mesh.nodes(), cells = mesh.cells();
  const double Z0 = pile.impedanceAtTop();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<std::unique_ptr<dm::ElastoPlasticLaw>> laws(static_cast<std::size_t>(n));
  for (int i = 1; i < n; ++i) {
    const bool toe = i == n - 1;
    if (!toe && i % 7 == 3) continue;  // no soil
    dm::ElastoPlasticParams p;
    p.ultimate_N = (!toe && i % 5 == 0) ? 0.0 : (toe ? 4.0e5 : 2.0e6 / n) * (0.5 + U(rng));
    p.quake_m = 1.0e-3 + 3.0e-3 * U(rng);
    p.damping_Nspm = (toe ? 0.5 * Z0 : 0.4 * Z0 / n) * U(rng);
    p.toe = toe;
    auto law = std::make_unique<dm::ElastoPlasticLaw>(p);
    if (i % 4 == 1) law->setInitialForce((U(rng) - 0.3) * p.ultimate_N);
    laws[static_cast<std::size_t>(i)] = std::move(law);
  }
  dm::SoilModel soil(n);
  for (int i = 0; i < n; ++i)
    if (laws[static_cast<std::size_t>(i)]) soil.set(i, laws[static_cast<std::size_t>(i)]->clone());

  const int m = 2000;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(m, -1.0e-4, 6.0 * lc);
  Eigen::VectorXd force(m);
  for (int k = 0; k < m; ++k) {
    const double s = t(k) / 1.5e-3;
    force(k) = t(k) < 0.0 ? 0.0 : 4.0e6 * std::exp(2.0 * (1.0 - s)) * (2.0 * s - 2.0 * s * s);
  }

  // The per-node algorithm.
  const Eigen::VectorXd& Z = mesh.cellImpedance;
  const double dt = mesh.dt, h = 0.5 * dt;
  const int steps = static_cast<int>(std::floor(6.0 * lc / dt + 1e-9)) + 1;
  Eigen::MatrixXd refU(n, steps), refV(n, steps), refRs(n, steps), refRd(n, steps), refSpring(cells, steps);
  {
    std::vector<std::unique_ptr<dm::ElastoPlasticLaw>> state(static_cast<std::size_t>(n));
    std::vector<dm::ElastoPlasticLaw::ImplicitCoefficients> coeff(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      if (const auto& law = laws[static_cast<std::size_t>(i)]) {
        state[static_cast<std::size_t>(i)] = std::make_unique<dm::ElastoPlasticLaw>(*law);
        state[static_cast<std::size_t>(i)]->reset();
        coeff[static_cast<std::size_t>(i)] = law->implicitCoefficients(Z(i - 1) + (i < cells ? Z(i) : 0.0), h);
      }
    Eigen::VectorXd down = Eigen::VectorXd::Zero(cells), up = down, downNew = down, upNew = down;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, vOld = u, rs = u, rd = u, fAbove = u, fBelow = u;
    const Eigen::Ref<const Eigen::VectorXd> tRef(t), forceRef(force);  // the sampler keeps references
    dm::InputSampler sampler(tRef, forceRef);
    const auto keep = [&](int j) {
      refU.col(j) = u;
      refV.col(j) = v;
      refRs.col(j) = rs;
      refRd.col(j) = rd;
      for (int c = 0; c < cells; ++c) refSpring(c, j) = 0.5 * (fBelow(c) + fAbove(c + 1));
    };
    const double f0 = sampler.at(0.0);
    v(0) = f0 / Z(0);
    fBelow(0) = f0 - rs(0) - rd(0);
    down(0) = fBelow(0) - 0.0;
    keep(0);
    vOld = v;
    for (int j = 1; j < steps; ++j) {
      const double tj = j * dt;
      const double fTop = sampler.at(tj);
      const double wu0 = up(0);
      v(0) = (fTop - 2.0 * wu0) / Z(0);
      u(0) += h * (vOld(0) + v(0));
      fBelow(0) = fTop - rs(0) - rd(0);
      fAbove(0) = fTop;
      downNew(0) = fBelow(0) - wu0;
      for (int i = 1; i < n; ++i) {
        const double wd = down(i - 1);
        const bool toe = i == cells;
        const double wu = toe ? 0.0 : up(i);
        const double za = Z(i - 1), zb = toe ? 0.0 : Z(i);
        const double drive = 2.0 * (wd - wu);
        if (dm::ElastoPlasticLaw* law = state[static_cast<std::size_t>(i)].get()) {
          const double uBase = u(i) + h * vOld(i);
          v(i) = law->implicitVelocity(coeff[static_cast<std::size_t>(i)], drive, uBase, h);
          u(i) = uBase + h * v(i);
          const dm::SoilForce sf = law->accept(u(i), v(i), tj);
          rs(i) = sf.staticForce;
          rd(i) = sf.dampingForce;
        } else {
          v(i) = drive / (za + zb);
          u(i) += h * (vOld(i) + v(i));
          rs(i) = 0.0;
          rd(i) = 0.0;
        }
        fAbove(i) = 2.0 * wd - za * v(i);
        upNew(i - 1) = fAbove(i) - wd;
        fBelow(i) = toe ? 0.0 : 2.0 * wu + zb * v(i);
        if (!toe) downNew(i) = fBelow(i) - wu;
      }
      down.swap(downNew);
      up.swap(upNew);
      keep(j);
      vOld = v;
    }
  }

  for (const bool histories : {true, false}) {
    SolverParams params;
    params.boundary = dm::TopBoundary::Force;
    params.duration_s = 6.0 * lc;
    params.storeHistories = histories;
    const dm::SolverResult r = CharacteristicsSolver(mesh, params).run(t, force, soil);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.steps(), steps);
    EXPECT_TRUE(r.topVelocity == refV.row(0).transpose()) << "histories " << histories;
    EXPECT_TRUE(r.topDisplacement == refU.row(0).transpose()) << "histories " << histories;
    if (!histories) continue;
    EXPECT_TRUE(r.u == refU);
    EXPECT_TRUE(r.v == refV);
    EXPECT_TRUE(r.staticSoil == refRs);
    EXPECT_TRUE(r.dampingSoil == refRd);
    EXPECT_TRUE(r.springForce == refSpring);
  }
  // The soil took load, and some nodes pulled (initial forces, unloading).
  EXPECT_GT(refRs.maxCoeff(), 0.0);
  EXPECT_LT(refRs.minCoeff(), 0.0);
}

// The same standard laws through the generic per-node path (behind a forwarding law, so not recognised as the
// standard law; its node equation is solved iteratively) on every third node, mixed with the skin arrays:
// the top force and velocity agree with the all-standard run to within the iteration's tolerance.
TEST(CharacteristicsSolver, GenericLawsMixedWithSkinArraysMatchTheStandardRun) {
  class Forwarding final : public dm::ResistanceLaw {
   public:
    explicit Forwarding(const dm::ElastoPlasticLaw& law) : m_law(law) {}
    [[nodiscard]] std::unique_ptr<dm::ResistanceLaw> clone() const override {
      return std::make_unique<Forwarding>(m_law);
    }
    void reset() override { m_law.reset(); }
    [[nodiscard]] dm::SoilForce trial(double u, double v, double t) const override { return m_law.trial(u, v, t); }
    void commit(double u, double v, double t) override { m_law.commit(u, v, t); }
    [[nodiscard]] double ultimate() const override { return m_law.ultimate(); }
    [[nodiscard]] std::string describe() const override { return "forwarding " + m_law.describe(); }

   private:
    dm::ElastoPlasticLaw m_law;
  };
  const dm::PileModel pile = dm::test::f60Pile();
  const CharacteristicsMesh mesh = CharacteristicsMesh::build(pile, pile.travelTime() / 60.0);
  const int n = mesh.nodes();
  const double Z = pile.impedanceAtTop();
  dm::SoilModel standard(n), mixed(n);
  for (int i = 1; i < n; ++i) {
    dm::ElastoPlasticParams p;
    p.toe = i == n - 1;
    p.ultimate_N = p.toe ? 4.0e5 : 1.2e6 / n;
    p.quake_m = 2.5e-3;
    p.damping_Nspm = p.toe ? 0.4 * Z : 0.2 * Z / n;
    const dm::ElastoPlasticLaw law(p);
    standard.set(i, law.clone());
    if (i % 3 == 0)
      mixed.set(i, std::make_unique<Forwarding>(law));
    else
      mixed.set(i, law.clone());
  }
  const ThesisPulse hammer;
  const dm::test::SampledPulse in = dm::test::samplePulse(hammer, 6.0 * pile.travelTime(), 1e-6);
  const CharacteristicsSolver solver(mesh, SolverParams{});
  const dm::SolverResult a = solver.run(in.t, in.a, standard), b = solver.run(in.t, in.a, mixed);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.steps(), b.steps());
  const double fPeak = a.topForce.cwiseAbs().maxCoeff(), vPeak = a.topVelocity.cwiseAbs().maxCoeff();
  EXPECT_LT((a.topForce - b.topForce).cwiseAbs().maxCoeff(), 1e-8 * fPeak);
  EXPECT_LT((a.topVelocity - b.topVelocity).cwiseAbs().maxCoeff(), 1e-8 * vPeak);
  EXPECT_LT((a.staticSoil - b.staticSoil).cwiseAbs().maxCoeff(), 1e-8 * a.staticSoil.cwiseAbs().maxCoeff());
}

}  // namespace
