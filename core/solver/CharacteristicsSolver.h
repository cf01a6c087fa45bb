#pragma once
//! \file CharacteristicsSolver.h
//! The continuous pile by the method of characteristics: on cells of equal travel time dt a downward wave
//! W_d = (F + Z v)/2 and an upward wave W_u = (F - Z v)/2 cross one cell per step unchanged (the
//! d'Alembert solution of the wave equation, A3.18), so a uniform elastic segment has no numerical
//! dispersion. At a node between cells a and b with soil resistance R (C.1):
//!   (Z_a + Z_b) v + R(u, v) = 2 (W_d,in - W_u,in),   u = u_prev + dt/2 (v_prev + v),
//! which also gives reflection and transmission at impedance changes. The node equation is solved
//! implicitly (exactly for the standard law, A3.30 and A3.38), so no soil stiffness makes it unstable.

#include <Eigen/Core>

#include "common/Progress.h"
#include "pile/CharacteristicsMesh.h"
#include "soil/SoilModel.h"
#include "solver/PileSolver.h"
#include "solver/SolverParams.h"
#include "solver/SolverResult.h"

namespace dm {

class CharacteristicsSolver final : public PileSolver {
 public:
  //! \p params: boundary, duration_s and storeHistories are used; phi, epsilon and maxIterations are not
  //! (the scheme is explicit in the waves and exact per node). Throws std::invalid_argument for an
  //! invalid mesh or params.
  CharacteristicsSolver(CharacteristicsMesh mesh, SolverParams params);

  //! Same contract as LumpedMassSolver::run: \p input is the top acceleration (TopBoundary::Velocity,
  //! integrated by the trapezoidal rule) or force, resampled as straight lines, zero before t = 0. \p soil
  //! has one law per node (nodes() of them, node 0 at the gauges, the last at the toe) or none. Histories
  //! are per node; springForce holds the force at each cell's middle (mean of its two ends).
  [[nodiscard]] SolverResult run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                 const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soil,
                                 const Progress* progress = nullptr) const;
  void run(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& input,
           const SoilModel& soil, SolverResult& result, const Progress* progress = nullptr) const override;

  [[nodiscard]] double timeStep() const override { return m_mesh.dt; }
  [[nodiscard]] const CharacteristicsMesh& mesh() const { return m_mesh; }
  [[nodiscard]] const SolverParams& params() const override { return m_params; }
  [[nodiscard]] PileModelKind kind() const override { return PileModelKind::Characteristics; }

 private:
  CharacteristicsMesh m_mesh;
  SolverParams m_params;
};

}  // namespace dm
