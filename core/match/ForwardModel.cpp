#include "match/ForwardModel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "diagnose/ModelEffects.h"
#include "match/Solution.h"
#include "pile/CharacteristicsMesh.h"
#include "solver/CharacteristicsSolver.h"
#include "solver/FreePile.h"
#include "solver/LumpedMassSolver.h"

namespace dm {

void ForwardModelParams::validate() const {
  if (elements < 3 || elements > 400)
    throw std::invalid_argument("number of elements must be in [3, 400], got " + std::to_string(elements));
  if (subdivisions < 0 || subdivisions > 20) throw std::invalid_argument("subdivisions must be in [0, 20]");
  if (minPileMasses < 2 || minPileMasses > 2000) throw std::invalid_argument("minPileMasses must be in [2, 2000]");
  if (!(windowEnd_Lc >= 4.0) || windowEnd_Lc > 20.0) throw std::invalid_argument("windowEnd_Lc must be in [4, 20]");
  if (!std::isfinite(soilTop_m)) throw std::invalid_argument("soilTop_m must be finite (< 0: not given)");
  if (!(cellTime_s >= 0.0) || !std::isfinite(cellTime_s))
    throw std::invalid_argument("cellTime_s must be >= 0 (0: from the record)");
  SolverParams s;
  s.phi = phi;
  s.epsilon = epsilon;
  s.validate();
}

namespace {
SolverParams solverParams(const ForwardModelParams& p, double duration, bool histories) {
  p.validate();
  SolverParams s;
  s.phi = p.phi;
  s.epsilon = p.epsilon;
  s.duration_s = duration;
  s.storeHistories = histories;
  return s;
}

int pickSubdivisions(const ForwardModelParams& p) {
  p.validate();
  if (p.subdivisions > 0) return p.subdivisions;
  return std::max(1, (p.minPileMasses + p.elements - 1) / p.elements);
}

double analysisLead(const BlowSignals& blow, const ForwardModelParams& p) {
  return std::clamp(-blow.t(0), 0.0, std::max(p.preImpact_s, 0.0));
}

double analysisEnd(const BlowSignals& blow, double windowEndLc = 4.0) {
  const double end = blow.tMaxVelocity_s + std::max(4.0, windowEndLc) * blow.travelTime_s;
  return std::min(end, blow.t(blow.size() - 1));
}
}  // namespace

ForwardModelParams forwardParamsOf(const Solution& solution) {
  ForwardModelParams fp;
  fp.elements = solution.soil.size();
  fp.pileModel = solution.pileModel;
  fp.soilTop_m = solution.soilTop_m;
  return fp;
}

double characteristicsCellTime(const BlowSignals& blow, double minCells) {
  const double lc = blow.travelTime_s;
  double cell = 2.0 * blow.sampleInterval();
  if (blow.tMaxVelocity_s > 0.0) cell = std::min(cell, blow.tMaxVelocity_s / 8.0);
  if (lc > 0.0 && minCells > 0.0) cell = std::min(cell, lc / minCells);
  return cell;
}

namespace {
//! A pile cracked in tension (PileCrackZone) is always the lumped model's: the characteristics grid refuses it
//! (CharacteristicsMesh::build). The model then reports Lumped (pileModel(), the solution's pile_model).
ForwardModelParams pileModelFor(const PileModel& pile, ForwardModelParams params) {
  if (!pile.crackZones().empty()) params.pileModel = PileModelKind::Lumped;
  return params;
}
}  // namespace

ForwardModel::ForwardModel(const BlowSignals& blow, ForwardModelParams params)
    : m_blow(blow), m_params(pileModelFor(blow.pile, params)), m_sub(pickSubdivisions(params)) {
  const double duration = analysisEnd(blow, params.windowEnd_Lc) + analysisLead(blow, params) + 1e-9;
  if (m_params.pileModel == PileModelKind::Lumped) {
    m_pile = blow.pile.discretize(params.elements * m_sub);
    m_solver = std::make_shared<LumpedMassSolver>(m_pile, solverParams(params, duration, true));
    m_forceOnlySolver = std::make_shared<LumpedMassSolver>(m_pile, solverParams(params, duration, false));
    m_map = params.soilTop_m < 0.0 ? ElementMap::lumped(params.elements, m_sub, m_pile)
                                   : ElementMap::byDepth(params.elements, m_pile, params.soilTop_m);
  } else {
    m_sub = 0;
    const double cell = params.cellTime_s > 0.0 ? params.cellTime_s : characteristicsCellTime(blow);
    const auto build = params.blendSegmentBoundaries ? &CharacteristicsMesh::buildBlended : &CharacteristicsMesh::build;
    CharacteristicsMesh mesh = build(blow.pile, cell);
    if (mesh.nodes() < 2 * params.elements) mesh = build(blow.pile, mesh.travelTime() / (2 * params.elements));
    m_pile = mesh.asLumpedPile();
    m_solver = std::make_shared<CharacteristicsSolver>(mesh, solverParams(params, duration, true));
    m_forceOnlySolver = std::make_shared<CharacteristicsSolver>(mesh, solverParams(params, duration, false));
    m_map = ElementMap::byDepth(params.elements, m_pile, params.soilTop_m);
  }
  if (m_params.lockedIn_N.size() != 0 &&
      (m_params.lockedIn_N.size() != m_pile.size() || !m_params.lockedIn_N.allFinite()))
    throw std::invalid_argument("locked-in forces: " + std::to_string(m_params.lockedIn_N.size()) +
                                " finite values needed one per mesh point (" + std::to_string(m_pile.size()) + ")");
  m_start = -analysisLead(blow, params);
  m_inputTime = blow.t.array() - m_start;
  if (blow.size() < 3) throw std::invalid_argument("blow has fewer than 3 samples");
  if (!(blow.travelTime_s > 0.0) || !(blow.impedance_Nspm > 0.0))
    throw std::invalid_argument("blow has no valid pile (L/c and EA/c must be positive)");
  m_windows.tm = blow.tMaxVelocity_s;
  m_windows.travelTime = blow.travelTime_s;
  m_windows.elements = params.elements;
  m_windows.analysisEnd = analysisEnd(blow, params.windowEnd_Lc);
  m_windows.tf = analysisEnd(blow);  // (A3.75) upper bound t_m + 4L/c
  if (m_windows.analysisEnd < m_windows.ti(params.elements))
    throw std::invalid_argument("record too short for matching: it must extend to t_m + 2L/c = " +
                                std::to_string(m_windows.ti(params.elements)) + " s after impact");
  const int i0 = blow.impactIndex();
  int i1 = i0;
  while (i1 + 1 < blow.size() && blow.t(i1 + 1) <= m_windows.analysisEnd) ++i1;
  const int count = i1 - i0 + 1;
  m_time = blow.t.segment(i0, count);
  m_force = blow.force.segment(i0, count);
  m_velocity = blow.velocity.segment(i0, count);
  m_maxForce = m_force.maxCoeff();
  if (!(m_maxForce > 0.0)) throw std::invalid_argument("blow has no positive force after impact");
}

SoilParameters ForwardModel::pileMeshParameters(const SoilParameters& soil) const {
  if (soil.size() != m_params.elements)
    throw std::invalid_argument("soil parameters have " + std::to_string(soil.size()) + " elements, the model " +
                                std::to_string(m_params.elements));
  if (m_sub == 1 && m_params.soilTop_m < 0.0) return soil;  // the thesis's own model
  return m_map.spread(soil);
}

SoilModel ForwardModel::soilModel(const SoilParameters& soil) const {
  if (m_params.lockedIn_N.size() != 0)
    return ModelEffects{}.soilModel(pileMeshParameters(soil), m_pile, m_params.lockedIn_N);
  return SoilModel::fromParameters(pileMeshParameters(soil), true);
}

double ForwardModel::elementDepth(int e) const {
  if (e < 0 || e >= m_params.elements) throw std::invalid_argument("soil element index out of range");
  return m_map.bottomDepth(e);
}

namespace {
std::atomic<long> g_solverRuns{0};  // ForwardModel::solverRuns
void countRun() { g_solverRuns.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

long ForwardModel::solverRuns() { return g_solverRuns.load(std::memory_order_relaxed); }

SolverResult ForwardModel::simulate(const SoilModel& soil, const Progress* progress) const {
  SolverResult r;
  countRun();
  m_solver->run(m_inputTime, m_blow.acceleration, soil, r, progress);
  return r;
}

void ForwardModel::simulate(const SoilModel& soil, SolverResult& reuse) const {
  countRun();
  m_solver->run(m_inputTime, m_blow.acceleration, soil, reuse);
}

Eigen::VectorXd ForwardModel::simulateForce(const SoilModel& soil, double lag_s) const {
  thread_local SolverResult scratch;  // reused buffers; simulateForce may run on several threads
  countRun();
  m_forceOnlySolver->run(m_inputTime, m_blow.acceleration, soil, scratch);
  return computedForce(scratch, lag_s);
}

Eigen::VectorXd ForwardModel::simulateForce(const SoilModel& soil, double lag_s, double accelerationOffset_mps2) const {
  if (accelerationOffset_mps2 == 0.0) return simulateForce(soil, lag_s);
  thread_local SolverResult scratch;
  const Eigen::VectorXd a = m_blow.acceleration.array() + accelerationOffset_mps2;
  countRun();
  m_forceOnlySolver->run(m_inputTime, a, soil, scratch);
  return computedForce(scratch, lag_s);
}

SolverResult ForwardModel::simulate(const SoilModel& soil, double accelerationOffset_mps2) const {
  SolverResult r;
  const Eigen::VectorXd a = m_blow.acceleration.array() + accelerationOffset_mps2;
  countRun();
  m_solver->run(m_inputTime, a, soil, r);
  return r;
}

Eigen::VectorXd ForwardModel::computedForce(const SolverResult& r, double lag_s) const {
  Eigen::VectorXd f(m_time.size());
  const double dt = r.dt;
  const int last = r.steps() - 1;
  for (Eigen::Index k = 0; k < m_time.size(); ++k) {
    // The solver grid is uniform: index directly instead of searching.
    const double s = std::clamp((m_time(k) - lag_s - m_start) / dt, 0.0, static_cast<double>(last));
    const int j = std::min(static_cast<int>(s), std::max(last - 1, 0));
    const double w = s - j;
    f(k) = last > 0 ? (1.0 - w) * r.topForce(j) + w * r.topForce(j + 1) : r.topForce(0);
  }
  return f;
}

int ForwardModel::representativeMass(int e) const {
  if (e < 0 || e >= m_params.elements) throw std::invalid_argument("soil element index out of range");
  return m_map.representativePoint(e);
}

double ForwardModel::historyAt(const Eigen::MatrixXd& rows, int mass, double t, double dt) const {
  const Eigen::Index last = rows.cols() - 1;
  if (last < 0) return 0.0;
  const double s = (t - m_start) / dt;
  if (s <= 0.0) return 0.0;  // at rest before the analysis starts
  if (s >= static_cast<double>(last)) return rows(mass, last);
  const auto j = static_cast<Eigen::Index>(s);
  const double w = s - static_cast<double>(j);
  return (1.0 - w) * rows(mass, j) + w * rows(mass, j + 1);
}

MatchWindows ForwardModel::windowsFor(const SolverResult& r) const {
  MatchWindows w = m_windows;
  if (r.v.rows() == 0) return w;
  // t_{n,0}: the toe velocity's first zero after its maximum (A3.75); then t_f = t_{n,0} + L/c.
  const Eigen::Index toe = r.v.rows() - 1;
  Eigen::Index jmax = 0;
  r.v.row(toe).maxCoeff(&jmax);
  for (Eigen::Index j = jmax; j + 1 < r.v.cols(); ++j) {
    if (r.v(toe, j) > 0.0 && r.v(toe, j + 1) <= 0.0) {
      const double tn0 = m_start + r.t(j) + r.dt * r.v(toe, j) / (r.v(toe, j) - r.v(toe, j + 1));
      w.tf = std::clamp(tn0 + m_blow.travelTime_s, w.ti(w.elements) + r.dt, m_windows.tf);
      break;
    }
  }
  return w;
}

MatchQuality ForwardModel::quality(const SolverResult& r, double lag_s) const {
  return evaluateMatch(m_time, m_force, computedForce(r, lag_s), windowsFor(r));
}

}  // namespace dm
