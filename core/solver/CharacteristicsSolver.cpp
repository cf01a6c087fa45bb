#include "solver/CharacteristicsSolver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "soil/ElastoPlasticLaw.h"
#include "solver/InputSampler.h"
#include "solver/NodeEquation.h"

namespace dm {

namespace {

constexpr double kDivergence = 1.0e4;  // |v| beyond this (m/s) means the run blew up
constexpr int kCancelPollSteps = 64;

}  // namespace

CharacteristicsSolver::CharacteristicsSolver(CharacteristicsMesh mesh, SolverParams params)
    : m_mesh(std::move(mesh)), m_params(params) {
  m_params.validate();
  const int c = m_mesh.cells();
  if (c < 1) throw std::invalid_argument("characteristics solver: the mesh has no cells");
  if (!(m_mesh.dt > 0.0) || !std::isfinite(m_mesh.dt))
    throw std::invalid_argument("characteristics solver: the cell travel time must be positive");
  if (m_mesh.cellImpedance.size() != c || m_mesh.nodeDepth_m.size() != c + 1 ||
      !(m_mesh.cellImpedance.array() > 0.0).all() || !m_mesh.cellImpedance.allFinite())
    throw std::invalid_argument("characteristics solver: impedances must be finite and positive, one per cell");
}

SolverResult CharacteristicsSolver::run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                        const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soil,
                                        const Progress* progress) const {
  SolverResult res;
  run(t, input, soil, res, progress);
  return res;
}

void CharacteristicsSolver::run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soilIn,
                                SolverResult& res, const Progress* progress) const {
  validateSolverInput(t, input);
  const int cells = m_mesh.cells();
  const int n = cells + 1;  // nodes
  if (soilIn.size() != 0 && soilIn.size() != n)
    throw std::invalid_argument("soil model has " + std::to_string(soilIn.size()) + " elements, the pile has " +
                                std::to_string(n) + " nodes");

  SoilModel soil = soilIn;
  soil.reset();
  std::vector<ElastoPlasticLaw*> plain(static_cast<std::size_t>(n), nullptr);
  std::vector<ResistanceLaw*> laws(static_cast<std::size_t>(n), nullptr);
  for (int i = 0; i < soil.size(); ++i) {
    laws[static_cast<std::size_t>(i)] = soil.law(i);
    plain[static_cast<std::size_t>(i)] = dynamic_cast<ElastoPlasticLaw*>(soil.law(i));
  }
  // The standard laws as one contiguous array (the hot loop walks the nodes in order; the laws are this
  // run's copies anyway, so their state lives here).
  std::vector<ElastoPlasticLaw> standard;
  standard.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    if (ElastoPlasticLaw* law = plain[static_cast<std::size_t>(i)]) standard.push_back(*law);
  for (int i = 0, k = 0; i < n; ++i)
    if (plain[static_cast<std::size_t>(i)])
      plain[static_cast<std::size_t>(i)] = &standard[static_cast<std::size_t>(k++)];

  const double dt = m_mesh.dt;
  const double h = 0.5 * dt;
  const double tEnd = m_params.duration_s > 0.0 ? m_params.duration_s : t(t.size() - 1);
  if (tEnd <= 0.0) throw std::invalid_argument("solver input ends before impact (t = 0)");
  const int steps = static_cast<int>(std::floor(tEnd / dt + 1e-9)) + 1;
  const bool velocityTop = m_params.boundary == TopBoundary::Velocity;
  const bool store = m_params.storeHistories;

  res.start(n, steps, dt, store);

  const Eigen::VectorXd& Z = m_mesh.cellImpedance;
  // Waves leaving each cell's ends at the last step: down(j) from node j into cell j, up(j) from node j+1
  // into cell j. They arrive at the far end of the cell one step later.
  Eigen::VectorXd down = Eigen::VectorXd::Zero(cells), up = down, downNew = down, upNew = down;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, vOld = u, rs = u, rd = u;
  Eigen::VectorXd fAbove = u, fBelow = u;  // force just above and just below each node

  InputSampler sampler(t, input);
  // Velocity boundary: the straight-line acceleration integrated exactly on its own samples (zero before
  // t = 0), so that cells longer than the sampling interval do not alias the input.
  // The straight line between samples k and k+1 integrated from max(t_k, 0) to tt (trapezoid: exact).
  const auto lineIntegral = [&](Eigen::Index k, double tt) {
    const double lo = std::max(t(k), 0.0);
    if (tt <= lo) return 0.0;
    const double slope = (input(k + 1) - input(k)) / (t(k + 1) - t(k));
    return 0.5 * (tt - lo) * (input(k) + slope * (lo - t(k)) + input(k) + slope * (tt - t(k)));
  };
  Eigen::VectorXd vIn;  // velocity at the input samples
  if (velocityTop) {
    vIn = Eigen::VectorXd::Zero(t.size());
    for (Eigen::Index k = 1; k < t.size(); ++k) vIn(k) = vIn(k - 1) + lineIntegral(k - 1, t(k));
  }
  Eigen::Index kIn = 0;
  const auto topVelocityAt = [&](double tt) {
    if (tt <= 0.0 || tt <= t(0)) return 0.0;
    const Eigen::Index last = t.size() - 1;
    if (tt >= t(last)) return vIn(last) + input(last) * (tt - std::max(t(last), 0.0));
    while (kIn + 1 < t.size() && t(kIn + 1) <= tt) ++kIn;
    return vIn(kIn) + lineIntegral(kIn, tt);
  };

  // The resistance at node i for the accepted (u, v): committed to the law's history.
  const auto acceptSoil = [&](int i, double tj) {
    const auto idx = static_cast<std::size_t>(i);
    if (ElastoPlasticLaw* law = plain[idx]) {
      const SoilForce sf = law->accept(u(i), v(i), tj);
      rs(i) = sf.staticForce;
      rd(i) = sf.dampingForce;
    } else if (ResistanceLaw* gen = laws[idx]) {
      const SoilForce sf = gen->trial(u(i), v(i), tj);
      rs(i) = sf.staticForce;
      rd(i) = sf.dampingForce;
      gen->commit(u(i), v(i), tj);
    } else {
      rs(i) = 0.0;
      rd(i) = 0.0;
    }
  };
  // The node impedances (Z above + Z below; the top and toe have one cell) and, for the standard law, the
  // reciprocals of its branch slopes: constant over the run.
  Eigen::VectorXd zNode(n);
  for (int i = 0; i < n; ++i) zNode(i) = (i > 0 ? Z(i - 1) : 0.0) + (i < cells ? Z(i) : 0.0);
  std::vector<ElastoPlasticLaw::ImplicitCoefficients> coeff(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    if (const ElastoPlasticLaw* law = plain[static_cast<std::size_t>(i)])
      coeff[static_cast<std::size_t>(i)] = law->implicitCoefficients(zNode(i), h);
  // v at node i from  impedance v + R(u(v), v) = drive.
  const auto nodeVelocity = [&](int i, double impedance, double drive, double tj) {
    const auto idx = static_cast<std::size_t>(i);
    const double uBase = u(i) + h * vOld(i);
    if (const ElastoPlasticLaw* law = plain[idx]) return law->implicitVelocity(coeff[idx], drive, uBase, h);
    if (const ResistanceLaw* gen = laws[idx]) {
      const auto g = [&](double vv) { return impedance * vv + gen->trial(uBase + h * vv, vv, tj).total() - drive; };
      return solveNodeEquation(g, impedance, vOld(i));
    }
    return drive / impedance;
  };

  const auto storeStep = [&](int j, double force) {
    res.topForce(j) = force;
    res.topVelocity(j) = v(0);
    res.topDisplacement(j) = u(0);
    if (!store) return;
    res.u.col(j) = u;
    res.v.col(j) = v;
    res.a.col(j) = (v - vOld) / dt;
    for (int c = 0; c < cells; ++c) res.springForce(c, j) = 0.5 * (fBelow(c) + fAbove(c + 1));
    res.staticSoil.col(j) = rs;
    res.dampingSoil.col(j) = rd;
  };

  // Step 0: at rest; a non-zero top force at t = 0 already enters the top cell.
  double f0 = 0.0;
  if (velocityTop) {
    (void)sampler.at(0.0);
  } else {
    f0 = sampler.at(0.0);
    v(0) = nodeVelocity(0, Z(0), f0, 0.0);
    acceptSoil(0, 0.0);
    fBelow(0) = f0 - rs(0) - rd(0);
    down(0) = fBelow(0) - 0.0;  // no upward wave has arrived yet: W_d = F_below - W_u
  }
  storeStep(0, f0);
  vOld = v;

  int lastGood = 0;
  for (int j = 1; j < steps; ++j) {
    const double tj = j * dt;
    const double prescribed = sampler.at(tj);
    double fTop = 0.0;
    // Top node: the upward wave up(0) arrives from cell 0.
    {
      const double wu = up(0);
      if (velocityTop) {
        v(0) = topVelocityAt(tj);
        u(0) += h * (vOld(0) + v(0));
        acceptSoil(0, tj);
        fBelow(0) = 2.0 * wu + Z(0) * v(0);
        fTop = fBelow(0) + rs(0) + rd(0);
      } else {
        fTop = prescribed;
        v(0) = nodeVelocity(0, Z(0), prescribed - 2.0 * wu, tj);
        u(0) += h * (vOld(0) + v(0));
        acceptSoil(0, tj);
        fBelow(0) = fTop - rs(0) - rd(0);
      }
      fAbove(0) = fTop;
      downNew(0) = fBelow(0) - wu;
    }
    // Interior nodes and the toe.
    bool bad = !std::isfinite(fTop);
    for (int i = 1; i < n; ++i) {
      const auto idx = static_cast<std::size_t>(i);
      const double wd = down(i - 1);  // arriving from the cell above
      const bool toe = i == cells;
      const double wu = toe ? 0.0 : up(i);  // arriving from the cell below
      const double za = Z(i - 1);
      const double zb = toe ? 0.0 : Z(i);
      const double drive = 2.0 * (wd - wu);
      if (ElastoPlasticLaw* law = plain[idx]) {  // the hot path: exact branch solve, then commit
        const double uBase = u(i) + h * vOld(i);
        v(i) = law->implicitVelocity(coeff[idx], drive, uBase, h);
        u(i) = uBase + h * v(i);
        const SoilForce sf = law->accept(u(i), v(i), tj);
        rs(i) = sf.staticForce;
        rd(i) = sf.dampingForce;
      } else {
        v(i) = nodeVelocity(i, za + zb, drive, tj);
        u(i) += h * (vOld(i) + v(i));
        acceptSoil(i, tj);
      }
      bad |= !(std::fabs(v(i)) <= kDivergence);  // also NaN
      fAbove(i) = 2.0 * wd - za * v(i);
      upNew(i - 1) = fAbove(i) - wd;
      fBelow(i) = toe ? 0.0 : 2.0 * wu + zb * v(i);
      if (!toe) downNew(i) = fBelow(i) - wu;
    }
    down.swap(downNew);
    up.swap(upNew);
    if (bad || !std::isfinite(v(0))) {
      res.status = SolverStatus::NonFinite;
      res.message = "solution became non-finite or diverged at t = " + std::to_string(tj) + " s";
      break;
    }
    storeStep(j, fTop);
    lastGood = j;
    vOld = v;
    if (progress && j % kCancelPollSteps == 0) {
      if (progress->cancelled()) {
        res.status = SolverStatus::Cancelled;
        res.message = "cancelled at t = " + std::to_string(tj) + " s";
        break;
      }
      progress->notify(static_cast<double>(j) / (steps - 1), "characteristics analysis");
    }
  }

  if (lastGood + 1 < steps) {  // truncate to the last complete step
    res.truncate(lastGood + 1);
  }
}

}  // namespace dm
