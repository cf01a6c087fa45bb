#pragma once
//! \file ElementMap.h
//! The one owner of the mapping between the n soil elements (the unknowns of matching, as in the thesis)
//! and the masses or nodes of the pile mesh that the solver integrates.

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "pile/LumpedPile.h"
#include "soil/SoilModel.h"

namespace dm {

//! Skin elements 0 .. n-2 and the toe element n-1. Each skin element acts over a depth range and is
//! spread over the mesh points (masses or nodes) of that range in proportion to their tributary length;
//! the toe element acts on the last mesh point (the toe) alone. The toe point carries no skin share: its
//! law is the compression-only toe law, so the skin there goes to the point above (at most half a mesh
//! spacing away), keeping its tension capacity and its damping.
class ElementMap {
 public:
  //! The thesis's own model: mesh point i is soil element i (one mass per element).
  static ElementMap identity(int elements, const LumpedPile& mesh);
  //! \p mesh has \p elements * \p subdivisions lumped masses; skin element e owns masses e*sub .. e*sub+sub-1
  //! and the lowest skin element also the toe element's masses above the toe.
  static ElementMap lumped(int elements, int subdivisions, const LumpedPile& mesh);
  //! Skin element e spans depths [e L/n, (e+1) L/n] below the gauges, the lowest skin element down to L;
  //! mesh points share by tributary length (mesh.depth_m is the lower end of each point's tributary).
  //! \p soilTop_m >= 0 (the embedment): the soil starts at that depth, so each skin element's soil acts over
  //! the part of its range below it, and an element wholly above it has none (no mesh points, top = bottom).
  //! < 0: not given, the ranges above (the top element then carries no soil through the parameterization).
  static ElementMap byDepth(int elements, const LumpedPile& mesh, double soilTop_m = -1.0);

  [[nodiscard]] int elements() const { return static_cast<int>(m_members.size()); }
  [[nodiscard]] int points() const { return static_cast<int>(m_owner.size()); }
  //! (mesh point, weight) pairs of element \p e; the weights sum to 1 (the share of S0 and damping).
  [[nodiscard]] const std::vector<std::pair<int, double>>& massesOf(int e) const { return m_members.at(e); }
  //! The element that holds the largest part of mesh point \p point's tributary length.
  [[nodiscard]] int elementOf(int point) const { return m_owner.at(point); }
  //! Depths below the gauges over which element \p e's soil acts (the toe element: L, L).
  [[nodiscard]] double topDepth(int e) const { return m_top.at(e); }
  [[nodiscard]] double bottomDepth(int e) const { return m_bottom.at(e); }
  //! The first element whose range reaches into the soil (0 without a soil top).
  [[nodiscard]] int firstSoilElement() const { return m_firstSoil; }
  //! The mesh point whose history stands for element \p e (the middle of its range; the toe's last).
  [[nodiscard]] int representativePoint(int e) const { return m_representative.at(e); }

  //! Element parameters spread onto the mesh (same quake; S0 and damping by weight).
  [[nodiscard]] SoilParameters spread(const SoilParameters& soil) const;
  //! Per-point values summed back into elements by the part of each point's tributary an element holds
  //! (the inverse of spread for forces).
  [[nodiscard]] Eigen::VectorXd gather(const Eigen::Ref<const Eigen::VectorXd>& perPoint) const;
  //! The same for histories (points x steps): each element's summed history (elements x steps).
  [[nodiscard]] Eigen::MatrixXd gatherRows(const Eigen::MatrixXd& perPoint) const;

 private:
  void finish();
  std::vector<std::vector<std::pair<int, double>>> m_members;  // per element: (point, weight)
  std::vector<std::vector<std::pair<int, double>>> m_parts;    // per element: (point, share of the point)
  std::vector<int> m_owner;
  std::vector<double> m_top, m_bottom;
  std::vector<int> m_representative;
  int m_firstSoil = 0;
};

}  // namespace dm
