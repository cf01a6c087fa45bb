// The rest state of RSA (RestStateSolver) against hand-checkable cases: a two-node pile whose skin and toe
// springs have a known plastic set, elastic at rest (a 2x2 linear system, solved here by Cramer's rule) and
// with the skin slipping upwards (the toe force is then the skin's S0); and equilibrium on a long chain.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "rsa/RestStateSolver.h"
#include "soil/ElastoPlasticLaw.h"
#include "soil/ExtendedSoilLaw.h"

namespace dm {
namespace {

// A skin and a toe pushed down by uMax (beyond both quakes), so their plastic sets are uMax - q.
struct TwoNodePile {
  double k = 1.0e9;  // pile spring, N/m
  double uMax = 0.02;
  ElastoPlasticLaw skin, toe;
  TwoNodePile(double skinS0, double skinQ, double toeS0, double toeQ)
      : skin({skinS0, skinQ, 0.0, false}), toe({toeS0, toeQ, 0.0, true}) {
    skin.commit(uMax, 0.0, 0.0);
    toe.commit(uMax, 0.0, 0.0);
  }
  RestState solve() const {
    const Eigen::VectorXd start = Eigen::VectorXd::Constant(2, uMax);
    return RestStateSolver(Eigen::VectorXd::Constant(1, k)).solve({{0, &skin}, {1, &toe}}, start, 0.0);
  }
};

TEST(RestStateSolver, TwoNodePileElasticAtRestMatchesTheLinearSystem) {
  const TwoNodePile p(1.0e6, 2.5e-3, 1.0e6, 5.0e-3);
  ASSERT_NEAR(p.skin.plasticOffset(), p.uMax - 2.5e-3, 1e-15);
  ASSERT_NEAR(p.toe.plasticOffset(), p.uMax - 5.0e-3, 1e-15);
  const RestState rs = p.solve();
  ASSERT_TRUE(rs.converged()) << rs.message;
  // ks (u0 - os) + k (u0 - u1) = 0 and kt (u1 - ot) - k (u0 - u1) = 0 (A1.5, A3.30).
  const double ks = 1.0e6 / 2.5e-3, kt = 1.0e6 / 5.0e-3, k = p.k;
  const double os = p.skin.plasticOffset(), ot = p.toe.plasticOffset();
  const double det = (ks + k) * (kt + k) - k * k;
  const double u0 = (ks * os * (kt + k) + k * kt * ot) / det;
  const double u1 = ((ks + k) * kt * ot + k * ks * os) / det;
  EXPECT_NEAR(rs.displacement_m(0), u0, 1e-12);
  EXPECT_NEAR(rs.displacement_m(1), u1, 1e-12);
  const double toeForce = kt * (u1 - ot);
  EXPECT_GT(toeForce, 0.0);  // the toe pushes the pile up, the skin holds it down
  EXPECT_NEAR(rs.springForce_N(1), toeForce, 1e-3);
  EXPECT_NEAR(rs.springForce_N(0), -toeForce, 1e-3);
  EXPECT_NEAR(rs.pileForce_N(0), toeForce, 1e-3);  // the pile between them in compression
}

TEST(RestStateSolver, SkinSlippingUpwardsLimitsTheToeForceToTheSkinCapacity) {
  // A weak skin: the elastic answer would need about 333 kN of it; it slips at -S0 = -200 kN (C.4).
  const TwoNodePile p(2.0e5, 2.5e-3 * 0.2, 1.0e6, 5.0e-3);
  const RestState rs = p.solve();
  ASSERT_TRUE(rs.converged()) << rs.message;
  const double kt = 1.0e6 / 5.0e-3;
  EXPECT_NEAR(rs.springForce_N(0), -2.0e5, 1e-3);
  EXPECT_NEAR(rs.springForce_N(1), 2.0e5, 1e-3);
  EXPECT_NEAR(rs.displacement_m(1), p.toe.plasticOffset() + 2.0e5 / kt, 1e-12);
  EXPECT_NEAR(rs.displacement_m(0), rs.displacement_m(1) + 2.0e5 / p.k, 1e-12);
  EXPECT_NEAR(rs.pileForce_N(0), 2.0e5, 1e-3);
}

ExtendedSoilParams params(double s0, double q, bool toe, double unloadingFactor) {
  ExtendedSoilParams p;
  p.ultimate_N = s0;
  p.quake_m = q;
  p.toe = toe;
  p.unloadingFactor = unloadingFactor;
  return p;
}

TEST(RestStateSolver, UsesTheUnloadingBranchOfTheLaw) {
  // unloading_quake C on the skin: it unloads with stiffness S0/(C q), so its zero-force position after the
  // blow is uMax - C q instead of uMax - q, and the residual forces differ from the standard law's.
  const double k = 1.0e9, uMax = 0.02, skinQ = 2.5e-3, toeQ = 5.0e-3;
  const auto restToe = [&](double c) {
    ExtendedSoilLaw skin(params(2.0e6, skinQ, false, c)), toe(params(1.0e6, toeQ, true, 1.0));
    for (double u = 0.0; u <= uMax + 1e-12; u += 1e-4) {  // load past the quakes
      skin.commit(u, 0.1, u);
      toe.commit(u, 0.1, u);
    }
    const Eigen::VectorXd start = Eigen::VectorXd::Constant(2, uMax);
    const RestState rs = RestStateSolver(Eigen::VectorXd::Constant(1, k)).solve({{0, &skin}, {1, &toe}}, start, 1.0);
    EXPECT_TRUE(rs.converged()) << rs.message;
    return rs.springForce_N(1);
  };
  // Springs in series between the two zero-force positions (A3.30 with the unloading branch).
  const auto series = [&](double c) {
    const double ks = 2.0e6 / skinQ / c, kt = 1.0e6 / toeQ, keq = 1.0 / (1.0 / ks + 1.0 / kt + 1.0 / k);
    return keq * ((uMax - c * skinQ) - (uMax - toeQ));
  };
  const double standard = restToe(1.0), stiff = restToe(0.5);
  EXPECT_NEAR(standard, series(1.0), 1e-6 * series(1.0));
  EXPECT_NEAR(stiff, series(0.5), 1e-6 * series(0.5));
  EXPECT_GT(stiff, 1.5 * standard);
}

TEST(RestStateSolver, LongChainIsInEquilibrium) {
  // 40 nodes, skin on every node with a plastic set that grows towards the top (the pile shortened elastically
  // during the blow), a toe with a larger quake: sum of residual forces = 0 (free head), pile force continuity.
  const int n = 40;
  const double k = 2.0e9;
  std::vector<std::unique_ptr<ElastoPlasticLaw>> laws;
  std::vector<RestSpring> springs;
  Eigen::VectorXd start(n);
  for (int i = 0; i < n; ++i) {
    start(i) = 0.02 - 2e-4 * i;
    laws.push_back(std::make_unique<ElastoPlasticLaw>(ElastoPlasticParams{5.0e4, 2.5e-3, 0.0, false}));
    laws.back()->commit(start(i), 0.0, 0.0);
    springs.push_back({i, laws.back().get()});
  }
  laws.push_back(std::make_unique<ElastoPlasticLaw>(ElastoPlasticParams{5.0e5, 8.0e-3, 0.0, true}));
  laws.back()->commit(start(n - 1), 0.0, 0.0);
  springs.push_back({n - 1, laws.back().get()});
  const RestState rs = RestStateSolver(Eigen::VectorXd::Constant(n - 1, k)).solve(springs, start, 0.0);
  ASSERT_TRUE(rs.converged()) << rs.message;
  const double toe = rs.springForce_N(n);
  EXPECT_GT(toe, 1.0e4);  // a locked-in toe force
  EXPECT_NEAR(rs.springForce_N.sum(), 0.0, 1e-6 * toe);
  // Continuity: N_i = -sum_{j <= i} R_j (compression positive), the toe force at the bottom.
  double sum = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    sum += rs.springForce_N(i);
    EXPECT_NEAR(rs.pileForce_N(i), -sum, 1e-6 * toe);
  }
  EXPECT_NEAR(rs.pileForce_N(n - 2), toe + rs.springForce_N(n - 1), 1e-6 * toe);
}

TEST(RestStateSolver, RejectsBadArguments) {
  EXPECT_THROW(RestStateSolver{Eigen::VectorXd()}, std::invalid_argument);
  EXPECT_THROW(RestStateSolver(Eigen::VectorXd::Constant(2, -1.0)), std::invalid_argument);
  RestStateOptions o;
  o.maxIterations = 0;
  EXPECT_THROW(RestStateSolver(Eigen::VectorXd::Constant(2, 1.0), o), std::invalid_argument);
  const ElastoPlasticLaw law({1.0, 1.0, 0.0, false});
  EXPECT_THROW((void)RestStateSolver(Eigen::VectorXd::Constant(2, 1.0)).solve({{3, &law}}, Eigen::VectorXd(), 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace dm
