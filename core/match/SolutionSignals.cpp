#include "match/SolutionSignals.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "record/TravellingWaves.h"

namespace dm {

namespace {
//! Row \p mass of \p rows (solver steps) sampled at the forward model's times.
Eigen::VectorXd sampleRow(const ForwardModel& m, const Eigen::MatrixXd& rows, int mass, double dt) {
  Eigen::VectorXd out(m.time().size());
  for (Eigen::Index k = 0; k < out.size(); ++k) out(k) = m.historyAt(rows, mass, m.time()(k), dt);
  return out;
}
}  // namespace

Eigen::VectorXd SolutionSignals::measuredWaveUp_N() const { return waveUp(measuredForce_N, measuredZv_N); }

Eigen::VectorXd SolutionSignals::computedWaveUp_N() const { return waveUp(computedForce_N, measuredZv_N); }

SolutionSignals simulateSolution(const BlowSignals& blow, const Solution& solution, const ForwardModelParams& params) {
  if (solution.soil.size() != params.elements)
    throw std::invalid_argument("simulateSolution: the solution has " + std::to_string(solution.soil.size()) +
                                " elements, the forward model " + std::to_string(params.elements));
  return simulateSolution(ForwardModel(blow, params), solution);
}

SolutionSignals simulateSolution(const ForwardModel& model, const Solution& solution, SolverResult* analysis) {
  if (solution.soil.size() != model.elements())
    throw std::invalid_argument("simulateSolution: the solution has " + std::to_string(solution.soil.size()) +
                                " elements, the forward model " + std::to_string(model.elements()));
  const BlowSignals& blow = model.blow();
  SolverResult own;
  SolverResult& r = analysis ? *analysis : own;
  r = model.simulate(model.soilModel(solution.soil));
  const double dt = r.t.size() > 1 ? r.t(1) - r.t(0) : 0.0;
  SolutionSignals s;
  s.t = model.time();
  s.measuredForce_N = model.measuredForce();
  s.computedForce_N = model.computedForce(r);
  s.measuredZv_N = blow.impedance_Nspm * model.measuredVelocity();
  const int masses = static_cast<int>(r.u.rows());
  s.computedZv_N = blow.impedance_Nspm * sampleRow(model, r.v, 0, dt);
  s.topDisplacement_m = sampleRow(model, r.u, 0, dt);
  // The mass nearest L/2: the pile mesh is uniform in soil elements and subdivisions.
  s.middleDisplacement_m = sampleRow(model, r.u, std::clamp(masses / 2, 0, masses - 1), dt);
  s.toeDisplacement_m = sampleRow(model, r.u, masses - 1, dt);
  s.toeVelocity_mps = sampleRow(model, r.v, masses - 1, dt);

  const int n = model.elements();
  const ElementMap& map = model.elementMap();
  s.elementDepth_m.resize(n);
  s.maxStatic_N = Eigen::VectorXd::Zero(n);
  s.maxDamping_N = Eigen::VectorXd::Zero(n);
  s.maxCompression_N = Eigen::VectorXd::Zero(n);
  s.maxTension_N = Eigen::VectorXd::Zero(n);
  // Each element's soil summed over its mesh points at each step, then the maximum over time.
  const Eigen::MatrixXd st = map.gatherRows(r.staticSoil);
  const Eigen::MatrixXd d = map.gatherRows(r.dampingSoil);
  for (int e = 0; e < n; ++e) {
    s.elementDepth_m(e) = model.elementDepth(e);
    s.maxStatic_N(e) = st.cols() ? st.row(e).maxCoeff() : 0.0;
    s.maxDamping_N(e) = d.cols() ? d.row(e).cwiseAbs().maxCoeff() : 0.0;
    // The spring (cell) just above the element's lower end (the toe element: the last one above the toe).
    int spring = 0;
    while (spring + 1 < masses - 1 && model.pile().depth_m(spring) < s.elementDepth_m(e) - 1e-9) ++spring;
    spring = std::min(spring, static_cast<int>(r.springForce.rows()) - 1);
    if (spring >= 0) {
      s.maxCompression_N(e) = std::max(0.0, r.springForce.row(spring).maxCoeff());
      s.maxTension_N(e) = std::min(0.0, r.springForce.row(spring).minCoeff());
    }
  }
  s.windows = model.windowsFor(r);
  s.quality = model.quality(r);
  return s;
}

}  // namespace dm
