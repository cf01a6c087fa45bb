#pragma once
//! \file CharacteristicsMesh.h
//! The pile below the gauges as cells of equal wave travel time dt (dx = c dt), for the method of
//! characteristics: a wave crosses one cell per step, so a uniform elastic segment carries it with no
//! numerical dispersion (d'Alembert, A3.18).

#include <vector>

#include <Eigen/Core>

#include "pile/LumpedPile.h"
#include "pile/PileModel.h"
#include "pile/PilePlug.h"
#include "pile/SpliceJoint.h"

namespace dm {

//! Cells top to bottom; node j is the top of cell j, node cells() the toe. The gauges are at node 0.
//! Rounding: segment k of travel time T_k gets n_k = max(1, round(T_k / dt0)) cells of length L_k / n_k,
//! and dt = (sum T_k) / (sum n_k). Lengths and impedances are exact; each segment's travel time is n_k dt,
//! so a boundary between segments moves by at most half a cell in travel time, and the whole pile's L/c is
//! exact. A uniform pile is represented exactly.
struct CharacteristicsMesh {
  double dt = 0.0;                   //!< travel time of every cell, s
  Eigen::VectorXd cellLength_m;      //!< dx_j
  Eigen::VectorXd cellImpedance;     //!< Z_j = EA/c of the segment the cell lies in, N s/m
  Eigen::VectorXd cellWaveSpeed;     //!< c_j, m/s (the segment's; dx_j / dt differs by the rounding above)
  Eigen::VectorXd cellArea_m2;       //!< A_j
  Eigen::VectorXd cellModulus_Pa;    //!< E_j
  Eigen::VectorXd nodeDepth_m;       //!< z_j below the gauges, z_0 = 0, z_cells = L
  PilePlug plug;                     //!< at the toe node
  std::vector<SpliceJoint> splices;  //!< index: the interior node nearest the splice's depth

  [[nodiscard]] int cells() const { return static_cast<int>(cellLength_m.size()); }
  [[nodiscard]] int nodes() const { return cells() + 1; }
  //! Pile length and travel time L/c as modelled.
  [[nodiscard]] double length() const { return nodeDepth_m(nodes() - 1); }
  [[nodiscard]] double travelTime() const { return dt * cells(); }

  //! Cells of at most \p maxCellTime_s travel time (the rounding above). Throws std::invalid_argument if
  //! the pile is empty, the time is not positive, the mesh would have more than 20000 cells, or the pile has a
  //! zone cracked in tension (PileCrackZone: its travel time depends on the sign of the strain; lumped only).
  static CharacteristicsMesh build(const PileModel& pile, double maxCellTime_s);
  //! Cells of equal travel time over the whole pile (round(L/c / maxCellTime_s), at least 1), each
  //! boundary between segments at its exact travel time: a cell across one takes the travel-time
  //! weighted impedance (its mass, Z dt, is exact; its length is the sum of the parts, c_k dtau_k). The
  //! properties then move continuously with a boundary's depth, which build() rounds to the grid; the
  //! doctor's impedance_change fits that depth (ForwardModelParams::blendSegmentBoundaries). A uniform
  //! pile gives the same mesh as build(). Refuses a crack zone as build() does.
  static CharacteristicsMesh buildBlended(const PileModel& pile, double maxCellTime_s);
  //! The same nodes as a spring-mass chain (mass rho A dx/2 from each adjacent cell, springs EA/dx):
  //! the exact static stiffness of the rod for loads at the nodes, for the static analysis (A2) and for
  //! depth and impedance lookups. depth_m is the lower end of each node's tributary length (the toe: L).
  [[nodiscard]] LumpedPile asLumpedPile() const;
};

}  // namespace dm
