#include "pile/CharacteristicsMesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dm {

CharacteristicsMesh CharacteristicsMesh::build(const PileModel& pile, double maxCellTime_s) {
  if (pile.empty()) throw std::invalid_argument("characteristics mesh: empty pile model");
  if (!(maxCellTime_s > 0.0) || !std::isfinite(maxCellTime_s))
    throw std::invalid_argument("characteristics mesh: the cell travel time must be positive");
  const auto& segs = pile.segments();
  std::vector<int> count(segs.size());
  int total = 0;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const double travel = segs[k].length_m / segs[k].waveSpeed();
    count[k] = std::max(1, static_cast<int>(std::lround(travel / maxCellTime_s)));
    total += count[k];
    if (total > 20000)
      throw std::invalid_argument("characteristics mesh: more than 20000 cells (cell time " +
                                  std::to_string(maxCellTime_s) + " s)");
  }
  CharacteristicsMesh m;
  m.dt = pile.travelTime() / total;
  m.cellLength_m.resize(total);
  m.cellImpedance.resize(total);
  m.cellWaveSpeed.resize(total);
  m.cellArea_m2.resize(total);
  m.cellModulus_Pa.resize(total);
  m.nodeDepth_m.resize(total + 1);
  m.nodeDepth_m(0) = 0.0;
  int j = 0;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const double dx = segs[k].length_m / count[k];
    for (int c = 0; c < count[k]; ++c, ++j) {
      m.cellLength_m(j) = dx;
      m.cellImpedance(j) = segs[k].impedance();
      m.cellWaveSpeed(j) = segs[k].waveSpeed();
      m.cellArea_m2(j) = segs[k].area_m2;
      m.cellModulus_Pa(j) = segs[k].modulus_Pa;
      m.nodeDepth_m(j + 1) = m.nodeDepth_m(j) + dx;
    }
  }
  m.nodeDepth_m(total) = pile.length();  // no round-off at the toe
  return m;
}

LumpedPile CharacteristicsMesh::asLumpedPile() const {
  const int n = nodes();
  LumpedPile p;
  p.elementLength_m = cellLength_m.size() ? cellLength_m(0) : 0.0;
  p.mass = Eigen::VectorXd::Zero(n);
  p.stiffness.resize(n - 1);
  p.impedance.resize(n);
  p.waveSpeed.resize(n);
  p.depth_m.resize(n);
  for (int j = 0; j < cells(); ++j) {
    const double cellMass = cellImpedance(j) / cellWaveSpeed(j) * cellLength_m(j);  // rho A dx = Z/c dx
    p.mass(j) += 0.5 * cellMass;
    p.mass(j + 1) += 0.5 * cellMass;
    p.stiffness(j) = cellModulus_Pa(j) * cellArea_m2(j) / cellLength_m(j);
  }
  for (int j = 0; j < n; ++j) {
    const int cell = std::min(j, cells() - 1);
    p.impedance(j) = cellImpedance(cell);
    p.waveSpeed(j) = cellWaveSpeed(cell);
    p.depth_m(j) = j + 1 < n ? nodeDepth_m(j) + 0.5 * cellLength_m(j) : length();
  }
  return p;
}

}  // namespace dm
