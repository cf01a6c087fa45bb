#include "pile/CharacteristicsMesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dm {

namespace {

//! A mesh of \p cells cells of travel time \p dt, its arrays sized, the gauge node at depth 0.
CharacteristicsMesh sized(int cells, double dt) {
  CharacteristicsMesh m;
  m.dt = dt;
  m.cellLength_m.resize(cells);
  m.cellImpedance.resize(cells);
  m.cellWaveSpeed.resize(cells);
  m.cellArea_m2.resize(cells);
  m.cellModulus_Pa.resize(cells);
  m.nodeDepth_m.resize(cells + 1);
  m.nodeDepth_m(0) = 0.0;
  return m;
}

//! The pile's plug, and its splices at the interior node nearest each depth.
void attach(const PileModel& pile, CharacteristicsMesh& m) {
  m.plug = pile.plug();
  const int cells = m.cells();
  for (const PileSplice& s : pile.splices()) {
    if (cells < 2) throw std::invalid_argument("characteristics mesh: a splice needs at least 2 cells");
    const double* z = m.nodeDepth_m.data();
    int j = static_cast<int>(std::lower_bound(z, z + cells + 1, s.depth_m) - z);
    if (j > 0 && s.depth_m - z[j - 1] < z[std::min(j, cells)] - s.depth_m) --j;
    m.splices.push_back({std::clamp(j, 1, cells - 1), s.slack_m, s.tensionLimit_N});
  }
}

//! A zone cracked in tension is refused: a cell has one travel time dt, but the zone's would be dx / c in
//! compression and dx / (c sqrt(r)) in tension, so no fixed characteristic grid carries both.
void refuseCrackZones(const PileModel& pile) {
  if (pile.crackZones().empty()) return;
  const PileCrackZone& z = pile.crackZones().front();
  throw std::invalid_argument(
      "the characteristics pile model cannot carry a zone cracked in tension (" + std::to_string(z.top_m) + " to " +
      std::to_string(z.bottom_m) + " m, tension ratio " + std::to_string(z.tensionRatio) +
      "): its cells have one wave travel time for compression and tension; use the lumped pile model");
}

}  // namespace

CharacteristicsMesh CharacteristicsMesh::build(const PileModel& pile, double maxCellTime_s) {
  if (pile.empty()) throw std::invalid_argument("characteristics mesh: empty pile model");
  refuseCrackZones(pile);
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
  CharacteristicsMesh m = sized(total, pile.travelTime() / total);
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
  attach(pile, m);
  return m;
}

CharacteristicsMesh CharacteristicsMesh::buildBlended(const PileModel& pile, double maxCellTime_s) {
  if (pile.empty()) throw std::invalid_argument("characteristics mesh: empty pile model");
  refuseCrackZones(pile);
  if (!(maxCellTime_s > 0.0) || !std::isfinite(maxCellTime_s))
    throw std::invalid_argument("characteristics mesh: the cell travel time must be positive");
  const double travel = pile.travelTime();
  const long cells = std::max(1L, std::lround(travel / maxCellTime_s));
  if (cells > 20000)
    throw std::invalid_argument("characteristics mesh: more than 20000 cells (cell time " +
                                std::to_string(maxCellTime_s) + " s)");
  const int total = static_cast<int>(cells);
  const auto& segs = pile.segments();
  CharacteristicsMesh m = sized(total, travel / total);
  std::size_t k = 0;
  double segTop_s = 0.0;  // travel time to the top of segment k
  for (int j = 0; j < total; ++j) {
    const double a = j * m.dt;
    const double b = j + 1 == total ? travel : (j + 1) * m.dt;
    double length = 0.0, zTime = 0.0, eaTime = 0.0;
    // Segments overlapping [a, b] in travel time; k only moves down.
    while (k + 1 < segs.size() && segTop_s + segs[k].length_m / segs[k].waveSpeed() <= a) {
      segTop_s += segs[k].length_m / segs[k].waveSpeed();
      ++k;
    }
    std::size_t q = k;
    double top = segTop_s;
    while (q < segs.size()) {
      const double bottom = q + 1 == segs.size() ? travel : top + segs[q].length_m / segs[q].waveSpeed();
      const double part = std::min(b, bottom) - std::max(a, top);
      if (part > 0.0) {
        length += segs[q].waveSpeed() * part;
        zTime += segs[q].impedance() * part;
        eaTime += segs[q].modulus_Pa * segs[q].area_m2 * part;
      }
      if (bottom >= b) break;
      top = bottom;
      ++q;
    }
    const double span = b - a;
    m.cellLength_m(j) = length;
    m.cellImpedance(j) = zTime / span;
    m.cellWaveSpeed(j) = length / span;
    m.cellModulus_Pa(j) = segs[k].modulus_Pa;  // stresses use the area below; EA is what matters
    m.cellArea_m2(j) = eaTime / span / m.cellModulus_Pa(j);
    m.nodeDepth_m(j + 1) = m.nodeDepth_m(j) + length;
  }
  m.nodeDepth_m(total) = pile.length();
  attach(pile, m);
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
