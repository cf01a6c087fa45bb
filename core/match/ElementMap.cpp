#include "match/ElementMap.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dm {

namespace {
void checkSizes(int elements, int points) {
  if (elements < 2) throw std::invalid_argument("element map: need at least 2 soil elements");
  if (points < elements)
    throw std::invalid_argument("element map: " + std::to_string(points) + " mesh points for " +
                                std::to_string(elements) + " soil elements");
}
double tributaryTop(const LumpedPile& mesh, int i) { return i == 0 ? 0.0 : mesh.depth_m(i - 1); }
}  // namespace

ElementMap ElementMap::identity(int elements, const LumpedPile& mesh) {
  checkSizes(elements, mesh.size());
  if (mesh.size() != elements) throw std::invalid_argument("element map: identity needs one mass per element");
  ElementMap m;
  m.m_members.resize(elements);
  m.m_parts.resize(elements);
  for (int e = 0; e < elements; ++e) {
    m.m_members[e] = {{e, 1.0}};
    m.m_parts[e] = {{e, 1.0}};
    m.m_top.push_back(tributaryTop(mesh, e));
    m.m_bottom.push_back(mesh.depth_m(e));
    m.m_representative.push_back(e);
  }
  m.m_top.back() = m.m_bottom.back() = mesh.depth_m(elements - 1);
  m.finish();
  return m;
}

ElementMap ElementMap::lumped(int elements, int subdivisions, const LumpedPile& mesh) {
  if (subdivisions == 1) return identity(elements, mesh);
  const int points = mesh.size();
  checkSizes(elements, points);
  if (points != elements * subdivisions)
    throw std::invalid_argument("element map: the mesh does not have elements x subdivisions masses");
  ElementMap m;
  m.m_members.resize(elements);
  m.m_parts.resize(elements);
  const int toe = points - 1;
  for (int e = 0; e + 1 < elements; ++e) {
    const int begin = e * subdivisions;
    const int end = (e == elements - 2) ? toe : begin + subdivisions;  // the lowest skin element: to the toe
    const int count = end - begin;
    for (int j = begin; j < end; ++j) {
      m.m_members[e].emplace_back(j, 1.0 / count);
      m.m_parts[e].emplace_back(j, 1.0);
    }
    m.m_top.push_back(tributaryTop(mesh, begin));
    m.m_bottom.push_back(mesh.depth_m(e == elements - 2 ? toe : end - 1));
    m.m_representative.push_back(begin + subdivisions / 2);
  }
  m.m_members[elements - 1] = {{toe, 1.0}};
  m.m_parts[elements - 1] = {{toe, 1.0}};
  m.m_top.push_back(mesh.depth_m(toe));
  m.m_bottom.push_back(mesh.depth_m(toe));
  m.m_representative.push_back(toe);
  m.finish();
  return m;
}

ElementMap ElementMap::byDepth(int elements, const LumpedPile& mesh, double soilTop_m) {
  const int points = mesh.size();
  checkSizes(elements, points);
  const int toe = points - 1;
  const double L = mesh.depth_m(toe);
  if (soilTop_m >= L) throw std::invalid_argument("element map: the soil starts below the toe");
  ElementMap m;
  m.m_members.resize(elements);
  m.m_parts.resize(elements);
  m.m_firstSoil = elements - 1;
  for (int e = 0; e + 1 < elements; ++e) {
    const double range = e * L / elements;  // the element's upper end
    const double b = (e == elements - 2) ? L : (e + 1) * L / elements;
    const double a = std::min(std::max(range, soilTop_m), b);  // the soil acts below soilTop_m only
    m.m_top.push_back(a);
    m.m_bottom.push_back(b);
    if (b - a > 0.0) m.m_firstSoil = std::min(m.m_firstSoil, e);
    double total = 0.0;
    std::vector<std::pair<int, double>> raw;
    for (int j = 0; j < points; ++j) {
      const double lo = tributaryTop(mesh, j);
      const double hi = mesh.depth_m(j);
      const double overlap = std::min(hi, b) - std::max(lo, a);
      if (overlap <= 0.0) continue;
      const int target = (j == toe) ? toe - 1 : j;  // the toe point carries the toe law only
      raw.emplace_back(target, overlap);
      m.m_parts[e].emplace_back(j, overlap / (hi - std::max(lo, std::min(soilTop_m, hi))));  // of its soil part
      total += overlap;
    }
    // Merge duplicates (the toe's share joined the point above).
    std::sort(raw.begin(), raw.end());
    for (const auto& [j, w] : raw) {
      if (!(total > 0.0)) break;
      if (!m.m_members[e].empty() && m.m_members[e].back().first == j)
        m.m_members[e].back().second += w / total;
      else
        m.m_members[e].emplace_back(j, w / total);
    }
    const double mid = 0.5 * (range + b);
    int rep = 0;
    while (rep + 1 < toe && mesh.depth_m(rep) < mid) ++rep;
    m.m_representative.push_back(rep);
  }
  m.m_members[elements - 1] = {{toe, 1.0}};
  m.m_parts[elements - 1].clear();
  // The toe point's tributary belongs to the lowest skin element for gathering, its point force to the toe:
  // histories at the toe point are the toe's.
  for (auto& part : m.m_parts[elements - 2])
    if (part.first == toe) part.second = 0.0;
  m.m_parts[elements - 1] = {{toe, 1.0}};
  m.m_top.push_back(L);
  m.m_bottom.push_back(L);
  m.m_representative.push_back(toe);
  m.finish();
  return m;
}

void ElementMap::finish() {
  int points = 0;
  for (const auto& parts : m_parts)
    for (const auto& p : parts) points = std::max(points, p.first + 1);
  for (const auto& members : m_members)
    for (const auto& p : members) points = std::max(points, p.first + 1);
  std::vector<double> best(static_cast<std::size_t>(points), -1.0);
  m_owner.assign(static_cast<std::size_t>(points), 0);
  for (int e = 0; e < elements(); ++e)
    for (const auto& [j, share] : m_parts[e])
      if (share > best[j]) {
        best[j] = share;
        m_owner[j] = e;
      }
}

SoilParameters ElementMap::spread(const SoilParameters& soil) const {
  if (soil.size() != elements())
    throw std::invalid_argument("soil parameters have " + std::to_string(soil.size()) + " elements, the map " +
                                std::to_string(elements()));
  SoilParameters fine = SoilParameters::zeros(points());
  for (int e = 0; e < elements(); ++e) {
    for (const auto& [j, w] : m_members[e]) {
      fine.ultimate_N(j) += w * soil.ultimate_N(e);
      fine.damping_Nspm(j) += w * soil.damping_Nspm(e);
      if (w * soil.ultimate_N(e) > 0.0 || fine.quake_m(j) <= 0.0) fine.quake_m(j) = soil.quake_m(e);
    }
  }
  return fine;
}

Eigen::VectorXd ElementMap::gather(const Eigen::Ref<const Eigen::VectorXd>& perPoint) const {
  if (perPoint.size() != points()) throw std::invalid_argument("element map: wrong number of mesh points");
  Eigen::VectorXd out = Eigen::VectorXd::Zero(elements());
  for (int e = 0; e < elements(); ++e)
    for (const auto& [j, share] : m_parts[e]) out(e) += share * perPoint(j);
  return out;
}

Eigen::MatrixXd ElementMap::gatherRows(const Eigen::MatrixXd& perPoint) const {
  if (perPoint.rows() != points()) throw std::invalid_argument("element map: wrong number of mesh points");
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(elements(), perPoint.cols());
  for (int e = 0; e < elements(); ++e)
    for (const auto& [j, share] : m_parts[e]) out.row(e) += share * perPoint.row(j);
  return out;
}

}  // namespace dm
