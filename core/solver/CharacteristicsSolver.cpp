#include "solver/CharacteristicsSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "soil/ElastoPlasticLaw.h"
#include "soil/ExtendedSoilLaw.h"
#include "solver/InputSampler.h"
#include "solver/NodeEquation.h"

namespace dm {

namespace {

constexpr double kDivergence = 1.0e4;  // |v| beyond this (m/s) means the run blew up
constexpr int kCancelPollSteps = 64;

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define DM_SKIN_AVX2 1
//! Whether the processor (and the OS) run AVX2; detected once.
bool hasAvx2() {
  static const bool yes = [] {
    __builtin_cpu_init();  // safe whenever this first runs, even from a static constructor
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return yes;
}
//! Whether the processor (and the OS) run AVX-512F; detected once.
bool hasAvx512() {
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return yes;
}
#else
#define DM_SKIN_AVX2 0
#endif

//! The interior nodes fall into runs of one kind each: the standard skin law (ElastoPlasticLaw without the
//! toe flag) in structure-of-arrays form, no soil, or the per-node path (any other law; a toe-flagged law).
enum class RunKind { Skin, NoSoil, PerNode, Splice };
struct NodeRun {
  RunKind kind;
  int begin, end;  // nodes begin..end-1
};

//! The standard skin laws of the run as arrays over the nodes: stiffness k, ultimate S0 (0 where k = 0, as
//! the law ignores it then), S0/k, the reciprocal slopes of the node equation 1/(Z + d + k h) and 1/(Z + d)
//! (ElastoPlasticLaw::implicitCoefficients), the damping d, the plastic offset and u + h v (the state; u and v
//! themselves only with histories).
struct SkinNodes {
  const double* k = nullptr;
  const double* ultimate = nullptr;
  const double* ultimateOverK = nullptr;
  const double* invElastic = nullptr;
  const double* invPlastic = nullptr;
  const double* damping = nullptr;
  double* offset = nullptr;
  double* next = nullptr;  // u + h v: the next step's base displacement (the state besides the offset)
};

//! One step of the standard skin law on nodes a..b-1 (interior: a cell above and below each): the exact branch
//! solve of ElastoPlasticLaw::implicitVelocity, the offset update of ElastoPlasticLaw::commit (and, with
//! Store, the force of ElastoPlasticLaw::trial) and the outgoing waves, as selects without branches so that
//! the compiler vectorizes the loop. Node by node the same arithmetic as the law's, so the same results.
//! Returns whether any |v| exceeds kDivergence or is NaN. The arrays never overlap (the caller's own buffers);
//! not inlined, so that the compiler keeps the __restrict promises and vectorizes without alias checks.
template <bool Store>
[[gnu::always_inline]] inline bool skinLoop(int a, int b, double h, const double* __restrict k,
                                            const double* __restrict ru, const double* __restrict ruk,
                                            const double* __restrict invE, const double* __restrict invP,
                                            const double* __restrict damping, double* __restrict off,
                                            const double* __restrict down, const double* __restrict up,
                                            double* __restrict downNew, double* __restrict upNew,
                                            const double* __restrict Z, double* __restrict u, double* __restrict v,
                                            double* __restrict next, double* __restrict rs, double* __restrict rd,
                                            double* __restrict fAbove, double* __restrict fBelow) {
  double bad = 0.0;
  for (int i = a; i < b; ++i) {
    const double wd = down[i - 1], wu = up[i];
    const double drive = 2.0 * (wd - wu);
    const double uBase = next[i];  // u + h v of the last step
    const double kk = k[i], of = off[i], s0 = ru[i];
    const double vElastic = (drive - kk * (uBase - of)) * invE[i];  // elastic branch
    const double elastic = kk * (uBase + h * vElastic - of);
    // Beyond +S0 the upper plastic branch (drive - S0) / (Z + d), below -S0 the lower one (drive - (-S0)):
    // S0 takes the sign of the elastic force; |elastic| > S0 is false for NaN, as both of the law's tests are.
    const double vPlastic = (drive - std::copysign(s0, elastic)) * invP[i];
    const double vv = std::fabs(elastic) > s0 ? vPlastic : vElastic;
    const double un = uBase + h * vv;
    const double accepted = kk * (un - of);  // the spring force before the offset moves
    if constexpr (Store) {
      const double sf = std::fabs(accepted) > s0 ? std::copysign(s0, accepted) : accepted;
      rs[i] = kk > 0.0 ? sf : 0.0;
      rd[i] = damping[i] * vv;
    }
    // Plastic set downwards (elastic > S0: u - S0/k) or the skin slipping upwards (elastic < -S0: u + S0/k,
    // C.4); else the offset is kept.
    const double q = ruk[i], lowered = un - q, raised = un + q;
    const double set = accepted > s0 ? lowered : of;
    off[i] = accepted < -s0 ? raised : set;
    next[i] = un + h * vv;
    bad = std::fabs(vv) <= kDivergence ? bad : 1.0;  // also NaN
    const double fa = 2.0 * wd - Z[i - 1] * vv;
    const double fb = 2.0 * wu + Z[i] * vv;
    upNew[i - 1] = fa - wd;
    downNew[i] = fb - wu;
    if constexpr (Store) {
      u[i] = un;
      v[i] = vv;
      fAbove[i] = fa;
      fBelow[i] = fb;
    }
  }
  return bad != 0.0;
}

template <bool Store>
[[gnu::noinline]] bool skinSpan(int a, int b, double h, const double* __restrict k, const double* __restrict ru,
                                const double* __restrict ruk, const double* __restrict invE,
                                const double* __restrict invP, const double* __restrict damping, double* __restrict off,
                                const double* __restrict down, const double* __restrict up, double* __restrict downNew,
                                double* __restrict upNew, const double* __restrict Z, double* __restrict u,
                                double* __restrict v, double* __restrict next, double* __restrict rs,
                                double* __restrict rd, double* __restrict fAbove, double* __restrict fBelow) {
  return skinLoop<Store>(a, b, h, k, ru, ruk, invE, invP, damping, off, down, up, downNew, upNew, Z, u, v, next, rs, rd,
                         fAbove, fBelow);
}

#if DM_SKIN_AVX2
//! The same loop built for AVX2 (4 nodes per instruction instead of 2; no FMA, so the same roundings), taken
//! when the processor has it.
template <bool Store>
[[gnu::noinline, gnu::target("avx2")]] bool skinSpanAvx2(
    int a, int b, double h, const double* __restrict k, const double* __restrict ru, const double* __restrict ruk,
    const double* __restrict invE, const double* __restrict invP, const double* __restrict damping,
    double* __restrict off, const double* __restrict down, const double* __restrict up, double* __restrict downNew,
    double* __restrict upNew, const double* __restrict Z, double* __restrict u, double* __restrict v,
    double* __restrict next, double* __restrict rs, double* __restrict rd, double* __restrict fAbove,
    double* __restrict fBelow) {
  return skinLoop<Store>(a, b, h, k, ru, ruk, invE, invP, damping, off, down, up, downNew, upNew, Z, u, v, next, rs, rd,
                         fAbove, fBelow);
}

//! And for AVX-512 (8 nodes per instruction). AVX-512F brings fused multiply-adds, which this file's
//! -ffp-contract=off keeps out (core/CMakeLists.txt), so the roundings stay those of the baseline build.
template <bool Store>
[[gnu::noinline, gnu::target("avx512f")]] bool skinSpanAvx512(
    int a, int b, double h, const double* __restrict k, const double* __restrict ru, const double* __restrict ruk,
    const double* __restrict invE, const double* __restrict invP, const double* __restrict damping,
    double* __restrict off, const double* __restrict down, const double* __restrict up, double* __restrict downNew,
    double* __restrict upNew, const double* __restrict Z, double* __restrict u, double* __restrict v,
    double* __restrict next, double* __restrict rs, double* __restrict rd, double* __restrict fAbove,
    double* __restrict fBelow) {
  return skinLoop<Store>(a, b, h, k, ru, ruk, invE, invP, damping, off, down, up, downNew, upNew, Z, u, v, next, rs, rd,
                         fAbove, fBelow);
}
#endif

//! One step on nodes a..b-1 without soil: v = drive / (Z_a + Z_b) and the outgoing waves, the per-node
//! path's arithmetic. Returns whether any |v| exceeds kDivergence or is NaN.
template <bool Store>
[[gnu::noinline]] bool noSoilSpan(int a, int b, double h, const double* __restrict zNode, const double* __restrict down,
                                  const double* __restrict up, double* __restrict downNew, double* __restrict upNew,
                                  const double* __restrict Z, double* __restrict u, double* __restrict v,
                                  const double* __restrict vOld, double* __restrict rs, double* __restrict rd,
                                  double* __restrict fAbove, double* __restrict fBelow) {
  double bad = 0.0;
  for (int i = a; i < b; ++i) {
    const double wd = down[i - 1], wu = up[i];
    const double vv = 2.0 * (wd - wu) / zNode[i];
    u[i] += h * (vOld[i] + vv);
    v[i] = vv;
    bad = std::fabs(vv) <= kDivergence ? bad : 1.0;  // also NaN
    const double fa = 2.0 * wd - Z[i - 1] * vv;
    const double fb = 2.0 * wu + Z[i] * vv;
    upNew[i - 1] = fa - wd;
    downNew[i] = fb - wu;
    if constexpr (Store) {
      rs[i] = 0.0;
      rd[i] = 0.0;
      fAbove[i] = fa;
      fBelow[i] = fb;
    }
  }
  return bad != 0.0;
}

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
  m_mesh.plug.validate();
  std::vector<bool> taken(static_cast<std::size_t>(c + 1), false);
  for (const SpliceJoint& j : m_mesh.splices) {
    if (j.index < 1 || j.index >= c || taken[static_cast<std::size_t>(j.index)] || !(j.slack_m >= 0.0) ||
        !(j.tensionLimit_N >= 0.0))
      throw std::invalid_argument(
          "characteristics solver: a splice must be at its own interior node, with slack and limit >= 0");
    taken[static_cast<std::size_t>(j.index)] = true;
  }
}

SolverResult CharacteristicsSolver::run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                        const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soil,
                                        const Progress* progress) const {
  SolverResult res;
  run(t, input, soil, res, progress);
  return res;
}

void CharacteristicsSolver::run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soil,
                                SolverResult& res, const Progress* progress) const {
  validateSolverInput(t, input);
  const int cells = m_mesh.cells();
  const int n = cells + 1;  // nodes
  if (soil.size() != 0 && soil.size() != n)
    throw std::invalid_argument("soil model has " + std::to_string(soil.size()) + " elements, the pile has " +
                                std::to_string(n) + " nodes");

  const double dt = m_mesh.dt;
  const double h = 0.5 * dt;
  const double tEnd = m_params.duration_s > 0.0 ? m_params.duration_s : t(t.size() - 1);
  if (tEnd <= 0.0) throw std::invalid_argument("solver input ends before impact (t = 0)");
  const int steps = static_cast<int>(std::floor(tEnd / dt + 1e-9)) + 1;
  const bool velocityTop = m_params.boundary == TopBoundary::Velocity;
  const bool store = m_params.storeHistories;

  const Eigen::VectorXd& Z = m_mesh.cellImpedance;
  // The node impedances (Z above + Z below; the top and toe have one cell): constant over the run.
  Eigen::VectorXd zNode(n);
  for (int i = 0; i < n; ++i) zNode(i) = (i > 0 ? Z(i - 1) : 0.0) + (i < cells ? Z(i) : 0.0);

  // Interior nodes with the standard skin law go into structure-of-arrays form for skinSpan; their law objects
  // are not copied: the state is the plastic offset, from the law's reset() value. Interior nodes without soil
  // take noSoilSpan. The other nodes (the top, the toe, any other law) keep a copy of their law, reset, and take
  // the per-node path. The copies live only for this run, so the caller's soil never changes.
  enum Field { Stiffness, Ultimate, UltimateOverK, InvElastic, InvPlastic, Damping, Offset, Next, FieldCount };
  std::vector<double> skinData(static_cast<std::size_t>(FieldCount) * static_cast<std::size_t>(n), 0.0);
  const auto field = [&](Field f) {
    return skinData.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(n);
  };
  const SkinNodes skin{field(Stiffness),  field(Ultimate), field(UltimateOverK), field(InvElastic),
                       field(InvPlastic), field(Damping),  field(Offset),        field(Next)};
  std::vector<ElastoPlasticLaw> standard;               // the per-node path's standard laws (this run's copies)
  std::vector<std::unique_ptr<ResistanceLaw>> generic;  // and its other laws
  std::vector<ElastoPlasticLaw*> plain(static_cast<std::size_t>(n), nullptr);
  std::vector<ResistanceLaw*> laws(static_cast<std::size_t>(n), nullptr);
  // The generic laws that are ExtendedSoilLaw (the doctor's effects): solved by their own Newton steps.
  std::vector<ExtendedSoilLaw*> extended(static_cast<std::size_t>(n), nullptr);
  // Where implicitVelocity found the step's root, the law's point there, for accept() (w NaN: none).
  std::vector<ExtendedSoilLaw::Point> roots(static_cast<std::size_t>(n));
  std::vector<NodeRun> runs;  // the interior nodes 1..cells-1 in order
  standard.reserve(static_cast<std::size_t>(n));
  // Splices: two faces at one node, the soil on the upper one; the lower face's state and the joint's here.
  struct SpliceState {
    double slack = 0.0, limit = 0.0;
    double wT = 0.0;              // tension engagement w_t (moves down as the joint slips)
    double uLo = 0.0, vLo = 0.0;  // the lower face
    double force = 0.0;           // the joint force, compression +
  };
  std::vector<SpliceState> splices;
  std::vector<int> spliceAt(static_cast<std::size_t>(n), -1);
  for (const SpliceJoint& jt : m_mesh.splices) {
    spliceAt[static_cast<std::size_t>(jt.index)] = static_cast<int>(splices.size());
    splices.push_back({jt.slack_m, jt.tensionLimit_N});
  }
  for (int i = 0; i < n; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    const ResistanceLaw* law = soil.size() != 0 ? soil.law(i) : nullptr;
    const auto* ep = dynamic_cast<const ElastoPlasticLaw*>(law);
    RunKind kind = RunKind::PerNode;
    if (i > 0 && i < cells) {
      if (law == nullptr) kind = RunKind::NoSoil;
      if (ep != nullptr && !ep->params().toe) kind = RunKind::Skin;
      if (spliceAt[idx] >= 0) kind = RunKind::Splice;
      if (!runs.empty() && runs.back().kind == kind && runs.back().end == i)
        ++runs.back().end;
      else
        runs.push_back({kind, i, i + 1});
    }
    if (kind == RunKind::Skin) {
      const double k = ep->stiffness();
      const ElastoPlasticLaw::ImplicitCoefficients c = ep->implicitCoefficients(zNode(i), h);
      const auto at = [&](Field f) -> double& { return field(f)[idx]; };
      at(Stiffness) = k;
      at(Ultimate) = k > 0.0 ? ep->params().ultimate_N : 0.0;  // the law ignores S0 where k = 0
      at(UltimateOverK) = k > 0.0 ? ep->params().ultimate_N / k : 0.0;
      at(InvElastic) = c.elastic;
      at(InvPlastic) = c.plastic;
      at(Damping) = ep->dampingCoefficient();
      at(Offset) = ep->initialOffset();  // reset()
    } else if (kind != RunKind::NoSoil && ep != nullptr) {
      standard.push_back(*ep);
      standard.back().reset();
      plain[idx] = &standard.back();  // no reallocation: reserved for n
      laws[idx] = plain[idx];
    } else if (kind != RunKind::NoSoil && law != nullptr) {
      generic.push_back(law->clone());
      generic.back()->reset();
      laws[idx] = generic.back().get();
      extended[idx] = dynamic_cast<ExtendedSoilLaw*>(laws[idx]);
    }
  }

  res.start(n, steps, dt, store);

  // The plug at the toe: m (v - v_old)/dt = (G + G_old)/2 with G = 2 W_d - (Z + c) v - R (trapezoidal, so
  // that a bar ending in a mass reflects as the closed form to O(dt^2)): the toe equation keeps its form with
  // the impedance Z + c + 2m/dt and the drive 2 W_d + 2m v_old/dt + G_old.
  const PilePlug& plug = m_mesh.plug;
  const bool hasPlug = !plug.empty();
  const double plugImpedance = Z(cells - 1) + plug.damping_Nspm + 2.0 * plug.mass_kg / dt;
  double plugInertia = 0.0;  // G_old = m a at the last step

  // Waves leaving each cell's ends at the last step: down(j) from node j into cell j, up(j) from node j+1
  // into cell j. They arrive at the far end of the cell one step later.
  Eigen::VectorXd down = Eigen::VectorXd::Zero(cells), up = down, downNew = down, upNew = down;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, vOld = u, rs = u, rd = u;
  Eigen::VectorXd fAbove = u, fBelow = u;  // force just above and just below each node

  InputSampler sampler(t, input);
  // Velocity boundary: the straight-line acceleration integrated exactly on its own samples (zero before
  // t = 0), so that cells longer than the sampling interval do not alias the input.
  // The straight line between samples k and k+1 integrated from max(t_k, 0) to tt (trapezoid: exact).
  // The slopes once per run, in one loop the compiler vectorizes, rather than a scalar division per step and
  // per sample passed (about a sixth of a step's time on a 48-cell mesh, CharacteristicsBench).
  Eigen::VectorXd slope;
  if (velocityTop && t.size() > 1) {
    const Eigen::Index m = t.size() - 1;
    slope = (input.tail(m) - input.head(m)).cwiseQuotient(t.tail(m) - t.head(m));
  }
  const auto lineIntegral = [&](Eigen::Index k, double tt) {
    const double lo = std::max(t(k), 0.0);
    if (tt <= lo) return 0.0;
    const double sl = slope(k);
    return 0.5 * (tt - lo) * (input(k) + sl * (lo - t(k)) + input(k) + sl * (tt - t(k)));
  };
  // The velocity at the input samples, summed as the top node walks through them (only as far as the run
  // goes): vAtK at sample kIn.
  Eigen::Index kIn = 0;
  double vAtK = 0.0;
  const auto advanceInput = [&] {
    vAtK += lineIntegral(kIn, t(kIn + 1));
    ++kIn;
  };
  const auto topVelocityAt = [&](double tt) {
    if (tt <= 0.0 || tt <= t(0)) return 0.0;
    const Eigen::Index last = t.size() - 1;
    if (tt >= t(last)) {
      while (kIn < last) advanceInput();
      return vAtK + input(last) * (tt - std::max(t(last), 0.0));
    }
    while (kIn + 1 < t.size() && t(kIn + 1) <= tt) advanceInput();
    return vAtK + lineIntegral(kIn, tt);
  };

  // The per-node path. The resistance at node i for the accepted (u, v): committed to the law's history.
  const auto acceptSoil = [&](int i, double tj) {
    const auto idx = static_cast<std::size_t>(i);
    if (ElastoPlasticLaw* law = plain[idx]) {
      const SoilForce sf = law->accept(u(i), v(i), tj);
      rs(i) = sf.staticForce;
      rd(i) = sf.dampingForce;
    } else if (ExtendedSoilLaw* ext = extended[idx]) {  // the same as the generic path, without virtual calls
      const SoilForce sf = ext->accept(u(i), v(i), tj, &roots[idx]);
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
  // For the standard law, the reciprocals of its branch slopes: constant over the run.
  std::vector<ElastoPlasticLaw::ImplicitCoefficients> coeff(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    if (const ElastoPlasticLaw* law = plain[static_cast<std::size_t>(i)]) {
      const double zi = spliceAt[static_cast<std::size_t>(i)] >= 0 ? Z(i - 1)  // the upper face of a splice
                        : (i == cells && hasPlug)                  ? plugImpedance
                                                                   : zNode(i);
      coeff[static_cast<std::size_t>(i)] = law->implicitCoefficients(zi, h);
    }
  // v at node i from  impedance v + R(u(v), v) = drive.
  const auto nodeVelocity = [&](int i, double impedance, double drive, double tj) {
    const auto idx = static_cast<std::size_t>(i);
    const double uBase = u(i) + h * vOld(i);
    if (const ElastoPlasticLaw* law = plain[idx]) return law->implicitVelocity(coeff[idx], drive, uBase, h);
    if (const ResistanceLaw* gen = laws[idx]) {
      if (const ExtendedSoilLaw* ext = extended[idx]) {
        const double vv = ext->implicitVelocity(impedance, drive, uBase, h, vOld(i), &roots[idx]);
        if (!std::isnan(vv)) return vv;
        roots[idx].w = std::numeric_limits<double>::quiet_NaN();
      }
      const auto g = [&](double vv) { return impedance * vv + gen->trial(uBase + h * vv, vv, tj).total() - drive; };
      return solveNodeEquation(g, impedance, vOld(i), NodeStop::Residual);
    }
    return drive / impedance;
  };
  // An interior node or the toe on the per-node path; false when its velocity diverged.
  const auto perNodeStep = [&](int i, double tj) {
    const auto idx = static_cast<std::size_t>(i);
    const double wd = down(i - 1);  // arriving from the cell above
    const bool toe = i == cells;
    const double wu = toe ? 0.0 : up(i);  // arriving from the cell below
    const double za = Z(i - 1);
    const double zb = toe ? 0.0 : Z(i);
    const double drive = 2.0 * (wd - wu);
    if (ElastoPlasticLaw* law = plain[idx]) {  // exact branch solve, then commit
      const double uBase = u(i) + h * vOld(i);
      v(i) = law->implicitVelocity(coeff[idx], drive, uBase, h);
      u(i) = uBase + h * v(i);
      const SoilForce sf = law->accept(u(i), v(i), tj);
      rs(i) = sf.staticForce;
      rd(i) = sf.dampingForce;
    } else if (extended[idx] != nullptr) {  // u as implicitVelocity took it, so that accept() reuses its point
      const double uBase = u(i) + h * vOld(i);
      v(i) = nodeVelocity(i, za + zb, drive, tj);
      u(i) = uBase + h * v(i);
      acceptSoil(i, tj);
    } else {
      v(i) = nodeVelocity(i, za + zb, drive, tj);
      u(i) += h * (vOld(i) + v(i));
      acceptSoil(i, tj);
    }
    fAbove(i) = 2.0 * wd - za * v(i);
    upNew(i - 1) = fAbove(i) - wd;
    fBelow(i) = toe ? 0.0 : 2.0 * wu + zb * v(i);
    if (!toe) downNew(i) = fBelow(i) - wu;
    return std::fabs(v(i)) <= kDivergence;  // false for NaN too
  };
  // The toe with the plug; false when its velocity diverged.
  const auto plugToeStep = [&](double tj) {
    const int i = cells;
    const double wd = down(i - 1), za = Z(i - 1);
    const double drive = 2.0 * wd + 2.0 * plug.mass_kg / dt * vOld(i) + plugInertia;
    v(i) = nodeVelocity(i, plugImpedance, drive, tj);
    u(i) += h * (vOld(i) + v(i));
    acceptSoil(i, tj);
    plugInertia = 2.0 * wd - (za + plug.damping_Nspm) * v(i) - rs(i) - rd(i);
    fAbove(i) = 2.0 * wd - za * v(i);
    upNew(i - 1) = fAbove(i) - wd;
    fBelow(i) = 0.0;
    return std::fabs(v(i)) <= kDivergence;
  };
  // A splice node: the joint force F from the shortening w(F) = u_up(F) - u_lo(F), which falls as F grows
  // (the upper face solves Z_a v + R = 2 W_d - F, the lower one Z_b v = F - 2 W_u): contact, F > 0 with
  // w = s (rigid); slack, F = 0; tension, F < 0 with w = w_t, at most T, beyond which the joint slips (w_t
  // follows w). false when a velocity diverged.
  const auto spliceStep = [&](int i, double tj) {
    const auto idx = static_cast<std::size_t>(i);
    SpliceState& s = splices[static_cast<std::size_t>(spliceAt[idx])];
    const double wd = down(i - 1), wu = up(i);
    const double za = Z(i - 1), zb = Z(i);
    const double uBase = u(i) + h * vOld(i);
    const double loBase = s.uLo + h * s.vLo;
    const bool soilHere = laws[idx] != nullptr;
    const auto upperVelocity = [&](double force) { return nodeVelocity(i, za, 2.0 * wd - force, tj); };
    const auto shortening = [&](double force) {
      return uBase + h * upperVelocity(force) - (loBase + h * (force - 2.0 * wu) / zb);
    };
    const double compliance = h * (1.0 / za + 1.0 / zb);  // -dw/dF without soil
    const auto forceAt = [&](double w0, double target, double guess) {
      if (!soilHere) return (w0 - target) / compliance;
      return solveNodeEquation([&](double force) { return target - shortening(force); }, h / zb, guess);
    };
    const double w0 = shortening(0.0);
    double force = 0.0;
    bool slip = false;
    if (w0 > s.slack) {
      force = forceAt(w0, s.slack, std::max(s.force, 0.0));
    } else if (w0 < s.wT) {
      force = forceAt(w0, s.wT, std::min(s.force, 0.0));
      if (force < -s.limit) {
        force = -s.limit;
        slip = true;
      }
    }
    v(i) = upperVelocity(force);
    u(i) = uBase + h * v(i);
    acceptSoil(i, tj);
    s.vLo = (force - 2.0 * wu) / zb;
    s.uLo = loBase + h * s.vLo;
    if (slip) s.wT = u(i) - s.uLo;
    s.force = force;
    fAbove(i) = 2.0 * wd - za * v(i);
    upNew(i - 1) = fAbove(i) - wd;
    fBelow(i) = force;
    downNew(i) = force - wu;
    return std::fabs(v(i)) <= kDivergence && std::fabs(s.vLo) <= kDivergence;
  };
#if DM_SKIN_AVX2
  const bool avx2 = hasAvx2();
  const bool avx512 = hasAvx512();
#endif
  // A run of interior nodes; true when a velocity diverged.
  const auto runStep = [&](const NodeRun& run, double tj) {
    const int a = run.begin, b = run.end;
    switch (run.kind) {
      case RunKind::Skin: {
        const SkinNodes& s = skin;
        const auto call = [&](auto span) {
          return span(a, b, h, s.k, s.ultimate, s.ultimateOverK, s.invElastic, s.invPlastic, s.damping, s.offset,
                      down.data(), up.data(), downNew.data(), upNew.data(), Z.data(), u.data(), v.data(), s.next,
                      rs.data(), rd.data(), fAbove.data(), fBelow.data());
        };
#if DM_SKIN_AVX2
        if (avx512) return store ? call(&skinSpanAvx512<true>) : call(&skinSpanAvx512<false>);
        if (avx2) return store ? call(&skinSpanAvx2<true>) : call(&skinSpanAvx2<false>);
#endif
        return store ? call(&skinSpan<true>) : call(&skinSpan<false>);
      }
      case RunKind::NoSoil:
        return store ? noSoilSpan<true>(a, b, h, zNode.data(), down.data(), up.data(), downNew.data(), upNew.data(),
                                        Z.data(), u.data(), v.data(), vOld.data(), rs.data(), rd.data(), fAbove.data(),
                                        fBelow.data())
                     : noSoilSpan<false>(a, b, h, zNode.data(), down.data(), up.data(), downNew.data(), upNew.data(),
                                         Z.data(), u.data(), v.data(), vOld.data(), rs.data(), rd.data(), fAbove.data(),
                                         fBelow.data());
      case RunKind::Splice: {
        bool bad = false;
        for (int i = a; i < b; ++i) bad |= !spliceStep(i, tj);
        return bad;
      }
      case RunKind::PerNode:
        break;
    }
    bool bad = false;
    for (int i = a; i < b; ++i) bad |= !perNodeStep(i, tj);
    return bad;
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
  if (!velocityTop) {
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
    const double prescribed = velocityTop ? 0.0 : sampler.at(tj);  // the top force (Force boundary)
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
    // The interior nodes run by run, then the toe.
    bool bad = !std::isfinite(fTop);
    for (const NodeRun& run : runs) bad |= runStep(run, tj);
    bad |= hasPlug ? !plugToeStep(tj) : !perNodeStep(cells, tj);
    down.swap(downNew);
    up.swap(upNew);
    if (bad || !std::isfinite(v(0))) {
      res.status = SolverStatus::NonFinite;
      res.message = "solution became non-finite or diverged at t = " + std::to_string(tj) + " s";
      break;
    }
    storeStep(j, fTop);
    lastGood = j;
    vOld.swap(v);  // every v read is written in the next step (skin nodes keep u + h v themselves)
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
