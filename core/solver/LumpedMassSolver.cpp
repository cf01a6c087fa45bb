#include "solver/LumpedMassSolver.h"

#include "soil/ElastoPlasticLaw.h"
#include "solver/InputSampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace dm {

namespace {

constexpr double kBeta = 1.0 / 6.0;    // linear acceleration (A1.4 vs A1.4a)
constexpr double kDivergence = 1.0e4;  // |v| beyond this (m/s) means the run blew up
constexpr int kCancelPollSteps = 64;

}  // namespace

LumpedMassSolver::LumpedMassSolver(LumpedPile pile, SolverParams params) : m_pile(std::move(pile)), m_params(params) {
  m_params.validate();
  if (m_pile.size() < 2) throw std::invalid_argument("lumped pile needs at least 2 elements");
  if (m_pile.stiffness.size() != m_pile.size() - 1) throw std::invalid_argument("lumped pile: need n-1 springs");
  if ((m_pile.mass.array() <= 0.0).any() || (m_pile.stiffness.array() <= 0.0).any() || !m_pile.mass.allFinite() ||
      !m_pile.stiffness.allFinite())
    throw std::invalid_argument("lumped pile: masses and stiffnesses must be finite and positive");
  m_pile.plug.validate();
  for (const SpliceJoint& j : m_pile.splices)
    if (j.index < 0 || j.index + 1 >= m_pile.size() || !(j.slack_m >= 0.0) || !(j.tensionLimit_N >= 0.0))
      throw std::invalid_argument("lumped pile: a splice must be on a spring, with slack and limit >= 0");
  for (const CrackedSpring& c : m_pile.cracked) {
    if (c.index < 0 || c.index + 1 >= m_pile.size() || !(c.tensionRatio > 0.0) || !(c.tensionRatio <= 1.0))
      throw std::invalid_argument("lumped pile: a cracked spring must be a spring, with a tension ratio in (0, 1]");
    for (const SpliceJoint& j : m_pile.splices)
      if (j.index == c.index)
        throw std::invalid_argument("lumped pile: spring " + std::to_string(c.index) +
                                    " is both a splice and cracked (the splice's law governs its tension)");
  }
  m_mass = m_pile.mass;
  m_mass(m_mass.size() - 1) += m_pile.plug.mass_kg;  // the plug moves with the toe
  m_dt = m_pile.criticalTimeStep() / m_params.phi;   // (A1.13)
}

SolverResult LumpedMassSolver::run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                   const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soil,
                                   const Progress* progress) const {
  SolverResult res;
  run(t, input, soil, res, progress);
  return res;
}

void LumpedMassSolver::run(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& input,
                           const SoilModel& soil, SolverResult& res, const Progress* progress) const {
  if (m_pile.splices.empty() && m_pile.cracked.empty() && m_pile.plug.damping_Nspm == 0.0)
    runImpl<false>(t, input, soil, res, progress);
  else
    runImpl<true>(t, input, soil, res, progress);
}

template <bool Attached>
void LumpedMassSolver::runImpl(const Eigen::Ref<const Eigen::VectorXd>& t,
                               const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soilIn,
                               SolverResult& res, const Progress* progress) const {
  validateSolverInput(t, input);
  const int n = m_pile.size();
  if (soilIn.size() != 0 && soilIn.size() != n)
    throw std::invalid_argument("soil model has " + std::to_string(soilIn.size()) + " elements, pile has " +
                                std::to_string(n));

  SoilModel soil = soilIn;
  soil.reset();
  // Plain elastic-plastic laws are called non-virtually on the hot path; any other law through the interface.
  std::vector<ElastoPlasticLaw*> plain(static_cast<std::size_t>(n), nullptr);
  std::vector<ResistanceLaw*> laws(static_cast<std::size_t>(n), nullptr);
  for (int i = 0; i < soil.size(); ++i) {
    laws[static_cast<std::size_t>(i)] = soil.law(i);
    plain[static_cast<std::size_t>(i)] = dynamic_cast<ElastoPlasticLaw*>(soil.law(i));
  }

  // Newmark beta = 1/6 is stable for omega dt < 2 sqrt(3) only (A1.12): the pile chain keeps omega dt <= 2/phi,
  // but a very stiff soil spring (S0/q against the element mass) can exceed it, and then the run grows
  // without bound however implicitly the spring is solved. Such a soil sub-steps the run: dt is divided
  // until every element meets omega dt <= 3.
  double dt = m_dt;
  {
    double omegaMax = 0.0;
    for (int i = (m_params.boundary == TopBoundary::Velocity ? 1 : 0); i < n; ++i) {
      const ElastoPlasticLaw* law = plain[static_cast<std::size_t>(i)];
      if (!law || law->params().ultimate_N <= 0.0) continue;
      const double kChain = (i > 0 ? m_pile.stiffness(i - 1) : 0.0) + (i + 1 < n ? m_pile.stiffness(i) : 0.0);
      const double kSoil = law->params().ultimate_N / law->params().quake_m;
      omegaMax = std::max(omegaMax, std::sqrt((kChain + kSoil) / m_mass(i)));
    }
    if (omegaMax * dt > 3.0) dt = m_dt / std::ceil(omegaMax * m_dt / 3.0);
  }
  const double tEnd = m_params.duration_s > 0.0 ? m_params.duration_s : t(t.size() - 1);
  if (tEnd <= 0.0) throw std::invalid_argument("solver input ends before impact (t = 0)");
  const int steps = static_cast<int>(std::floor(tEnd / dt + 1e-9)) + 1;
  const bool velocityTop = m_params.boundary == TopBoundary::Velocity;
  const bool store = m_params.storeHistories;

  res.start(n, steps, dt, store);

  // State at the previous step (j-1) and the current iterate (j).
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n), v0 = u0, a0 = u0;
  Eigen::VectorXd u = u0, v = u0, a = u0, p = u0, q = u0;
  Eigen::VectorXd rs = u0, rd = u0;   // static and damping soil forces at the iterate
  const Eigen::VectorXd& M = m_mass;  // M(0): the half of the top element below the gauges; plug at the toe
  const Eigen::VectorXd& k = m_pile.stiffness;
  // Diagonal of the implicit equation for each element: M_i + (k_up + k_down) beta dt^2 (A1.7-A1.9).
  Eigen::VectorXd diag(n), kUp(n), kDn(n);
  for (int i = 0; i < n; ++i) {
    kUp(i) = i > 0 ? k(i - 1) : 0.0;
    kDn(i) = i + 1 < n ? k(i) : 0.0;
    diag(i) = M(i) + (kUp(i) + kDn(i)) * kBeta * dt * dt;
  }
  // Implicit damper term d dt/2 per element, and the reciprocals used in the sweep.
  Eigen::VectorXd dampG = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    if (const ElastoPlasticLaw* law = plain[static_cast<std::size_t>(i)])
      dampG(i) = law->dampingCoefficient() * 0.5 * dt;
  const Eigen::VectorXd invDiag = diag.cwiseInverse();
  const Eigen::VectorXd invDiagDamped = (diag + dampG).cwiseInverse();

  // Splices: the spring across one carries the joint's force, k (w - s) in contact, 0 in the slack,
  // max(k (w - w_t), -T) in tension. The difference from the linear spring, corr = k w - F, acts on its two
  // masses as a pair of forces from the last iterate (its slope k is small against the diagonal, k beta dt^2 /
  // M ~ 1/(6 phi^2), so the fixed point converges). wT: the tension engagement w_t, moved by slips.
  const std::size_t nSplices = Attached ? m_pile.splices.size() : 0;
  std::vector<double> wT(nSplices, 0.0), corr(nSplices, 0.0);
  Eigen::VectorXd ext = Eigen::VectorXd::Zero(Attached ? n : 0);  // corr_below - corr_above per mass
  // Cracked springs (PileCrackZone): r k w in tension (w < 0), k w in compression; the same kind of pair
  // correction, (1 - r) k w in tension, whose slope is below k, so the fixed point converges as for a splice.
  const std::size_t nCracked = Attached ? m_pile.cracked.size() : 0;
  Eigen::VectorXd crackCorr = Eigen::VectorXd::Zero(nCracked > 0 ? n - 1 : 0);  // per spring
  const double plugC = Attached ? m_pile.plug.damping_Nspm : 0.0;
  const auto jointForce = [&](std::size_t s, double w) {
    const SpliceJoint& jt = m_pile.splices[s];
    const double kk = k(jt.index);
    if (w > jt.slack_m) return kk * (w - jt.slack_m);
    if (w < wT[s]) return std::max(kk * (w - wT[s]), -jt.tensionLimit_N);
    return 0.0;
  };
  const auto springCorrections = [&] {
    ext.setZero();
    for (std::size_t s = 0; s < nSplices; ++s) {
      const int i = m_pile.splices[s].index;
      const double w = u(i) - u(i + 1);
      corr[s] = k(i) * w - jointForce(s, w);
      ext(i) += corr[s];
      ext(i + 1) -= corr[s];
    }
    for (std::size_t c = 0; c < nCracked; ++c) {
      const CrackedSpring& cs = m_pile.cracked[c];
      const int i = cs.index;
      const double w = u(i) - u(i + 1);
      const double cc = w < 0.0 ? (1.0 - cs.tensionRatio) * k(i) * w : 0.0;
      crackCorr(i) = cc;
      ext(i) += cc;
      ext(i + 1) -= cc;
    }
  };
  // Force in spring i at the current state.
  const auto springForce = [&](int i) {
    double f = k(i) * (u(i) - u(i + 1));
    if constexpr (Attached) {
      for (std::size_t s = 0; s < nSplices; ++s)
        if (m_pile.splices[s].index == i) f -= corr[s];
      if (nCracked > 0) f -= crackCorr(i);
    }
    return f;
  };

  InputSampler sampler(t, input);
  auto storeStep = [&](int j, double force) {
    res.topForce(j) = force;
    res.topVelocity(j) = v(0);
    res.topDisplacement(j) = u(0);
    if (!store) return;
    res.u.col(j) = u;
    res.v.col(j) = v;
    res.a.col(j) = a;
    for (int i = 0; i + 1 < n; ++i) res.springForce(i, j) = springForce(i);
    res.staticSoil.col(j) = rs;
    res.dampingSoil.col(j) = rd;
  };

  // Step 0: pile at rest; the top acceleration (or force) may already be non-zero at t = 0.
  double f = 0.0;
  if (velocityTop) {
    a(0) = sampler.at(0.0);
    f = M(0) * a(0);
  } else {
    f = sampler.at(0.0);
    a(0) = f / M(0);
  }
  a0 = a;
  Eigen::VectorXd aPrev = a0;
  storeStep(0, f);

  const double h2 = kBeta * dt * dt;
  int lastGood = 0;
  for (int j = 1; j < steps; ++j) {
    const double tj = j * dt;
    const double prescribed = sampler.at(tj);
    // Known parts of (A1.3) and (A1.4): u = p + beta dt^2 a, v = q + dt/2 a.
    // Predictor: accelerations extrapolated from the last two steps (the thesis starts from zero;
    // a good predictor only saves iterations, the converged result is the same).
    const double c2 = 0.5 * dt * dt - h2;
    for (int i = 0; i < n; ++i) {
      p(i) = u0(i) + v0(i) * dt + c2 * a0(i);
      q(i) = v0(i) + 0.5 * dt * a0(i);
      a(i) = 2.0 * a0(i) - aPrev(i);
      u(i) = p(i) + h2 * a(i);
      v(i) = q(i) + 0.5 * dt * a(i);
    }
    double fOld = f;
    bool converged = false;
    int it = 0;
    for (; it < m_params.maxIterations; ++it) {
      fOld = f;
      double vMax = 0.0;
      double dvMax = 0.0;
      if constexpr (Attached) springCorrections();
      // Gauss-Seidel sweep top to bottom: u_{i-1} from this sweep, a_{i+1} from the last one (A1.7).
      for (int i = 0; i < n; ++i) {
        const double uPrev = u(i);
        const double vPrev = v(i);
        if (i == 0 && velocityTop) {
          a(0) = prescribed;  // prescribed top motion
        } else {
          // Resistance from the previous iterate of u_i, v_i (A1.7 text), linearized about it so that the
          // fixed point is the same but stiff springs and strong dampers neither slow nor break the
          // iteration: the damper (linear in a_i) and, on its elastic branch, the spring (S0/q beta dt^2)
          // are implicit. An explicit spring diverged once S0/q exceeded about M / (beta dt^2), e.g. a
          // 5e10 N/m toe at N = 10 or 20.
          double r = 0.0;
          double g = 0.0;
          double inv = invDiag(i);
          const auto idx = static_cast<std::size_t>(i);
          if (ElastoPlasticLaw* law = plain[idx]) {
            const SoilForce sf = law->ElastoPlasticLaw::trial(uPrev, vPrev, tj);
            rs(i) = sf.staticForce;
            rd(i) = sf.dampingForce;
            r = sf.total();
            if (sf.dampingForce != 0.0 || !law->params().toe) {
              g = dampG(i);
              inv = invDiagDamped(i);
            }
            if (const double kt = law->staticTangent(uPrev) * h2; kt > 0.0) {
              g += kt;
              inv = 1.0 / (diag(i) + g);
            }
          } else if (ResistanceLaw* gen = laws[idx]) {
            const SoilForce sf = gen->trial(uPrev, vPrev, tj);
            rs(i) = sf.staticForce;
            rd(i) = sf.dampingForce;
            r = sf.total();
            g = gen->dampingTangent(uPrev, vPrev) * 0.5 * dt;
            if (g != 0.0) inv = 1.0 / (diag(i) + g);
          }
          if constexpr (Attached) {
            if (i == n - 1 && plugC > 0.0) {  // the plug dashpot, implicit as the soil damper
              r += plugC * vPrev;
              g += plugC * 0.5 * dt;
              inv = 1.0 / (diag(i) + g);
            }
          }
          double rhs = -r + g * a(i);
          if constexpr (Attached) rhs += ext(i);
          double kSum = 0.0;
          if (i > 0) {
            rhs += kUp(i) * u(i - 1);
            kSum += kUp(i);
          }
          if (i + 1 < n) {
            rhs += kDn(i) * (p(i + 1) + h2 * a(i + 1));
            kSum += kDn(i);
          }
          if (i == 0) rhs += prescribed;  // (A1.9)
          a(i) = (rhs - kSum * p(i)) * inv;
        }
        u(i) = p(i) + h2 * a(i);
        v(i) = q(i) + 0.5 * dt * a(i);
        vMax = std::max(vMax, std::fabs(v(i)));
        dvMax = std::max(dvMax, std::fabs(v(i) - vPrev));
      }
      // Top force: (A1.10) with velocity prescribed, the input otherwise.
      f = velocityTop ? M(0) * a(0) + springForce(0) + rs(0) + rd(0) : prescribed;
      // (A1.11), relative to the largest element velocity so that elements at rest do not stall it.
      const double vScale = std::max(vMax, 1e-9);
      const double fScale = std::max(std::fabs(f), m_pile.impedance(0) * vScale);
      if (dvMax <= m_params.epsilon * vScale && std::fabs(f - fOld) <= m_params.epsilon * fScale) {
        converged = true;
        ++it;
        break;
      }
    }
    if constexpr (Attached) {
      springCorrections();  // the accepted state's joint forces; a joint pulled past its limit slips
      for (std::size_t s = 0; s < nSplices; ++s) {
        const SpliceJoint& jt = m_pile.splices[s];
        const double w = u(jt.index) - u(jt.index + 1);
        if (w < wT[s] && k(jt.index) * (w - wT[s]) < -jt.tensionLimit_N) wT[s] = w + jt.tensionLimit_N / k(jt.index);
      }
    }
    res.iterations += it;
    if (!converged) ++res.unconvergedSteps;
    // Final resistances at the accepted state, then commit the soil history.
    for (int i = 0; i < n; ++i) {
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
      }
    }
    if (!a.allFinite() || !std::isfinite(f) || v.cwiseAbs().maxCoeff() > kDivergence) {
      res.status = SolverStatus::NonFinite;
      res.message = "solution became non-finite or diverged at t = " + std::to_string(tj) + " s";
      break;
    }
    storeStep(j, f);
    lastGood = j;
    u0 = u;
    v0 = v;
    aPrev = a0;
    a0 = a;
    if (progress && j % kCancelPollSteps == 0) {
      if (progress->cancelled()) {
        res.status = SolverStatus::Cancelled;
        res.message = "cancelled at t = " + std::to_string(tj) + " s";
        break;
      }
      progress->notify(static_cast<double>(j) / (steps - 1), "lumped-mass analysis");
    }
  }

  if (lastGood + 1 < steps) {  // truncate to the last complete step
    res.truncate(lastGood + 1);
  } else if (res.unconvergedSteps > 0) {
    res.status = SolverStatus::IterationLimit;
    res.message = std::to_string(res.unconvergedSteps) + " steps did not meet epsilon within " +
                  std::to_string(m_params.maxIterations) + " iterations";
  }
}

template void LumpedMassSolver::runImpl<false>(const Eigen::Ref<const Eigen::VectorXd>&,
                                               const Eigen::Ref<const Eigen::VectorXd>&, const SoilModel&,
                                               SolverResult&, const Progress*) const;
template void LumpedMassSolver::runImpl<true>(const Eigen::Ref<const Eigen::VectorXd>&,
                                              const Eigen::Ref<const Eigen::VectorXd>&, const SoilModel&, SolverResult&,
                                              const Progress*) const;

}  // namespace dm
