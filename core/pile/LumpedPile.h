#pragma once
//! \file LumpedPile.h
//! The spring-mass model of App. A1: n lumped masses joined by n-1 springs.

#include <vector>

#include <Eigen/Core>

#include "pile/CrackedSpring.h"
#include "pile/PilePlug.h"
#include "pile/SpliceJoint.h"

namespace dm {

//! Discretized pile below the gauges (App. A1, Fig. A1.1). The gauges are at the middle of the top element
//! (element 0) and the toe mass at the toe, so dL = L / (n - 1); elements 0 and n-1 carry the mass of
//! half an element; element i's mass point is i dL below the gauges and the springs span exactly L.
struct LumpedPile {
  double elementLength_m = 0.0;      //!< dL = L / (n - 1)
  Eigen::VectorXd mass;              //!< M_i, kg (A1.2: M = A rho dL; half of it for the top element)
  Eigen::VectorXd stiffness;         //!< k_i between element i and i+1, N/m, size n-1 (A1.1: k = EA / dL)
  Eigen::VectorXd impedance;         //!< EA/c of the material at each element centre, N s/m
  Eigen::VectorXd waveSpeed;         //!< c at each element centre, m/s
  Eigen::VectorXd depth_m;           //!< depth of the element's lower end below the gauges, (i + 1/2) dL; toe at L
  PilePlug plug;                     //!< moves with the toe mass (not in mass: M_{n-1} is the pile's)
  std::vector<SpliceJoint> splices;  //!< index: the spring across the splice
  //! Springs softer in tension (PileCrackZone), in spring order; never a splice's spring.
  std::vector<CrackedSpring> cracked;

  [[nodiscard]] int size() const { return static_cast<int>(mass.size()); }
  //! Largest stable step for phi = 1 (A1.12, A1.13): min over elements of dL/c_i.
  [[nodiscard]] double criticalTimeStep() const;
};

}  // namespace dm
