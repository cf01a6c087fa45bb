#include "delta/DeltaCurves.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/FreePile.h"

namespace dm {

MeasuredDelta measuredDelta(const BlowSignals& blow) {
  if (blow.size() < 3) throw std::invalid_argument("measured delta: blow has fewer than 3 samples");
  if (!(blow.travelTime_s > 0.0)) throw std::invalid_argument("measured delta: L/c must be positive");
  // Only the part after impact: the wave solution starts at t = 0.
  const int i0 = blow.impactIndex();
  const Eigen::Index m = blow.size() - i0;
  MeasuredDelta d;
  d.t = blow.t.tail(m);
  d.force = blow.force.tail(m);
  d.zv = blow.impedance_Nspm * blow.velocity.tail(m);
  const Eigen::VectorXd v = blow.velocity.tail(m);
  d.freeForce = freePileForce(d.t, v, blow.impedance_Nspm, blow.twoLoverC());  // (A3.18)
  d.delta = d.force - d.freeForce;
  return d;
}

namespace {
void checkGeometry(double depth, double length, double c) {
  if (!(length > 0.0) || !(c > 0.0)) throw std::invalid_argument("resistance delta: length and wave speed must be > 0");
  if (depth < 0.0 || depth > length * (1.0 + 1e-12))
    throw std::invalid_argument("resistance delta: depth must lie within the pile");
}
}  // namespace

Eigen::VectorXd resistanceDeltaClosedForm(const Eigen::Ref<const Eigen::VectorXd>& t,
                                          const Eigen::Ref<const Eigen::VectorXd>& resistance, double depth_m,
                                          double length_m, double waveSpeed_mps) {
  checkGeometry(depth_m, length_m, waveSpeed_mps);
  if (t.size() != resistance.size()) throw std::invalid_argument("resistance delta: size mismatch");
  const double x = depth_m / waveSpeed_mps;
  const double l = length_m / waveSpeed_mps;
  auto r = [&](double tt) { return tt < 0.0 ? 0.0 : interpolateSignal(t, resistance, tt, true); };
  Eigen::VectorXd out(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    double sum = 0.0;
    for (int j = 0; t(k) - x - j * 4.0 * l >= 0.0; ++j) {  // (A3.45)
      const double s = t(k) - j * 4.0 * l;
      sum += r(s - x) + r(s - (2.0 * l - x)) - r(s - (2.0 * l + x)) - r(s - (4.0 * l - x));
    }
    out(k) = sum;
  }
  return out;
}

double stepShearDelta(double t, double ultimate_N, double depth_m, double length_m, double waveSpeed_mps) {
  checkGeometry(depth_m, length_m, waveSpeed_mps);
  const double x = depth_m / waveSpeed_mps;
  const double l = length_m / waveSpeed_mps;
  auto H = [](double s) { return s >= 0.0 ? 1.0 : 0.0; };
  double sum = 0.0;
  for (int j = 0; t - j * 4.0 * l >= 0.0; ++j) {
    const double s = t - j * 4.0 * l;
    // (A3.47), third term read as H(t - (2L + 2x)/c): the printed (2L - 2x_i)/c would start before 2x_i/c.
    sum += H(s - 2.0 * x) + H(s - 2.0 * l) - H(s - (2.0 * l + 2.0 * x)) - H(s - 4.0 * l);
  }
  return ultimate_N * sum;
}

ResistanceDelta simulatedResistanceDelta(const PileSolver& solver, const Eigen::Ref<const Eigen::VectorXd>& t,
                                         const Eigen::Ref<const Eigen::VectorXd>& topAcceleration,
                                         const SoilModel& soil) {
  if (solver.params().boundary != TopBoundary::Velocity)
    throw std::invalid_argument("resistance delta needs a velocity-prescribed (fixed for waves) top");
  const SolverResult withSoil = solver.run(t, topAcceleration, soil);
  const SolverResult free = solver.run(t, topAcceleration, SoilModel(0));
  ResistanceDelta r;
  r.status = withSoil.status;
  const Eigen::Index m = std::min(withSoil.topForce.size(), free.topForce.size());
  r.t = withSoil.t.head(m);
  r.delta = withSoil.topForce.head(m) - free.topForce.head(m);
  return r;
}

}  // namespace dm
