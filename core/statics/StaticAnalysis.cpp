#include "statics/StaticAnalysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace dm {

namespace {

void validateInputs(const LumpedPile& pile, const Eigen::Ref<const Eigen::VectorXd>& s0,
                    const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Eigen::Index n = pile.size();
  if (n < 1) throw std::invalid_argument("static analysis: the pile has no elements");
  if (pile.stiffness.size() != n - 1)
    throw std::invalid_argument("static analysis: pile stiffness must have n-1 = " + std::to_string(n - 1) +
                                " entries, got " + std::to_string(pile.stiffness.size()));
  for (Eigen::Index i = 0; i < n - 1; ++i) {
    if (!std::isfinite(pile.stiffness(i)) || pile.stiffness(i) <= 0.0)
      throw std::invalid_argument("static analysis: pile spring " + std::to_string(i) + " must be finite and > 0");
  }
  if (s0.size() != n || q.size() != n)
    throw std::invalid_argument("static analysis: S0 and quake need one value per element (" + std::to_string(n) +
                                "), got " + std::to_string(s0.size()) + " and " + std::to_string(q.size()));
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string at = " at element " + std::to_string(i);
    if (!std::isfinite(s0(i)) || s0(i) < 0.0)
      throw std::invalid_argument("static analysis: S0 must be finite and >= 0" + at);
    if (!std::isfinite(q(i)) || q(i) < 0.0)
      throw std::invalid_argument("static analysis: quake must be finite and >= 0" + at);
    if (s0(i) > 0.0 && q(i) <= 0.0)
      throw std::invalid_argument("static analysis: quake must be > 0 where S0 > 0 (k_s = S0/q, A2.1)" + at);
  }
}

}  // namespace

StaticAnalysis::StaticAnalysis(StaticAnalysisParams params) : m_params(params) { m_params.validate(); }

StaticCurve StaticAnalysis::run(const LumpedPile& pile, const SoilParameters& soil) const {
  return run(pile, soil.ultimate_N, soil.quake_m);
}

StaticCurve StaticAnalysis::uplift(const LumpedPile& pile, const Eigen::Ref<const Eigen::VectorXd>& ultimate_N,
                                   const Eigen::Ref<const Eigen::VectorXd>& quake_m) const {
  validateInputs(pile, ultimate_N, quake_m);
  Eigen::VectorXd skin = m_params.tensionRatio * ultimate_N;
  skin(skin.size() - 1) = 0.0;  // the toe carries no tension (C.5)
  if (!m_params.topSoil) skin(0) = 0.0;
  if (!(skin.sum() > 0.0)) throw std::invalid_argument("uplift: no skin resistance on the loaded elements");
  StaticAnalysisParams p = m_params;
  p.precompression_N = 0.0;  // S_p is a compression preload
  return StaticAnalysis(p).run(pile, skin, quake_m);
}

StaticCurve StaticAnalysis::run(const LumpedPile& pile, const Eigen::Ref<const Eigen::VectorXd>& ultimate_N,
                                const Eigen::Ref<const Eigen::VectorXd>& quake_m) const {
  validateInputs(pile, ultimate_N, quake_m);
  const Eigen::Index n = pile.size();
  const Eigen::VectorXd& k = pile.stiffness;

  StaticCurve out;
  out.quake_m = quake_m;
  out.resistance_N = ultimate_N;
  if (!m_params.topSoil) out.resistance_N(0) = 0.0;  // (A2.3): no reaction on the top element
  const double sumS0 = out.resistance_N.sum();
  if (!(sumS0 > 0.0))
    throw std::invalid_argument(std::string("static analysis: no static resistance on the loaded elements") +
                                (m_params.topSoil ? "" : " (element 0 carries none unless topSoil is set)"));
  out.resistance_N *= (sumS0 + m_params.precompression_N) / sumS0;  // S_p in proportion to S0 (App. A3.7)
  out.ultimate_N = out.resistance_N.sum();

  Eigen::VectorXd ks = Eigen::VectorXd::Zero(n);
  std::vector<bool> elastic(static_cast<std::size_t>(n), false);
  int remaining = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (out.resistance_N(i) > 0.0) {
      ks(i) = out.resistance_N(i) / out.quake_m(i);  // (A2.1)
      elastic[static_cast<std::size_t>(i)] = true;
      ++remaining;
    }
  }

  auto state = [&](double P, const Eigen::VectorXd& u) {
    StaticPoint p;
    p.load_N = P;
    p.displacement_m = u;
    p.topDisplacement_m = u(0);
    p.pileForce_N.resize(n - 1);
    for (Eigen::Index i = 0; i + 1 < n; ++i) p.pileForce_N(i) = k(i) * (u(i) - u(i + 1));
    p.soilForce_N.resize(n);
    for (Eigen::Index i = 0; i < n; ++i)
      p.soilForce_N(i) = elastic[static_cast<std::size_t>(i)] ? ks(i) * u(i) : out.resistance_N(i);
    return p;
  };
  out.points.push_back(state(0.0, Eigen::VectorXd::Zero(n)));

  // Stage matrix (A2.2a, A2.3, A2.4a, times k): pile springs plus the still elastic soil springs.
  // A yielded spring leaves the matrix and becomes the constant load S_{0,j} = k_sj q_j on the
  // right-hand side (A2.2b, A2.4b), so only diagonal values change between stages.
  Eigen::VectorXd pileDiagonal = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    pileDiagonal(i) += k(i);
    pileDiagonal(i + 1) += k(i);
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(3 * n));
  for (Eigen::Index i = 0; i < n; ++i) triplets.emplace_back(i, i, pileDiagonal(i) + ks(i));
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    triplets.emplace_back(i, i + 1, -k(i));
    triplets.emplace_back(i + 1, i, -k(i));
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(triplets.begin(), triplets.end());
  // The pattern never changes, so it is analysed once; natural ordering keeps the factor tridiagonal.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
  ldlt.analyzePattern(K);
  Eigen::VectorXd unitLoad = Eigen::VectorXd::Zero(n);
  unitLoad(0) = 1.0;
  Eigen::VectorXd yieldedLoad = Eigen::VectorXd::Zero(n);
  double P = 0.0;

  while (remaining > 0) {
    ldlt.factorize(K);
    if (ldlt.info() != Eigen::Success) throw std::runtime_error("static analysis: stage system is singular");
    const Eigen::VectorXd a = ldlt.solve(unitLoad);
    const Eigen::VectorXd b = ldlt.solve(yieldedLoad);

    double next = std::numeric_limits<double>::infinity();
    Eigen::VectorXd yieldLoad = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!elastic[static_cast<std::size_t>(i)]) continue;
      // u_i(P) = P a_i - b_i reaches q_i at P_i (A2.5, A2.6 for b = 0); a_i > 0 for an SPD M-matrix.
      yieldLoad(i) = std::max(P, (out.quake_m(i) + b(i)) / a(i));
      next = std::min(next, yieldLoad(i));
    }
    P = next;
    const Eigen::VectorXd u = P * a - b;
    std::vector<int> now;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (elastic[static_cast<std::size_t>(i)] && yieldLoad(i) <= next * (1.0 + 1e-12))
        now.push_back(static_cast<int>(i));
    }
    StaticPoint point = state(P, u);
    for (int i : now) {
      elastic[static_cast<std::size_t>(i)] = false;
      K.coeffRef(i, i) = pileDiagonal(i);
      yieldedLoad(i) = out.resistance_N(i);
      point.soilForce_N(i) = out.resistance_N(i);
      out.yieldOrder.push_back(i);
      --remaining;
    }
    point.yielded = std::move(now);
    out.points.push_back(std::move(point));
  }
  return out;
}

}  // namespace dm
