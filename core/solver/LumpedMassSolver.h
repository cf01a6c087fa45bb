#pragma once
//! \file LumpedMassSolver.h
//! Lumped-mass pile under a prescribed top motion or force: Newmark beta = 1/6 (linear acceleration)
//! with the predictor-corrector iteration of App. A1 (A1.3-A1.11). A plug (PilePlug) adds its mass to the
//! toe mass and its dashpot to the toe equation; a splice (PileSplice) turns the spring across it into the
//! joint's law with that spring's stiffness (series of spring and joint: compression k (w - s) once w > s);
//! a cracked spring (CrackedSpring, from a PileCrackZone) is bilinear, k w in compression, r k w in tension.

#include <Eigen/Core>

#include "common/Progress.h"
#include "pile/LumpedPile.h"
#include "soil/SoilModel.h"
#include "solver/PileSolver.h"
#include "solver/SolverParams.h"
#include "solver/SolverResult.h"

namespace dm {

class LumpedMassSolver final : public PileSolver {
 public:
  //! Throws std::invalid_argument for invalid params or an empty pile.
  LumpedMassSolver(LumpedPile pile, SolverParams params);

  //! Runs one blow. \p t and \p input are the prescribed top history (acceleration in m/s^2 for
  //! TopBoundary::Velocity, force in N for TopBoundary::Force), t = 0 at impact; inputs are resampled
  //! to dt as straight lines and are zero before t = 0. \p soil is copied and reset; it must have as
  //! many elements as the pile (or 0 for no soil).
  [[nodiscard]] SolverResult run(const Eigen::Ref<const Eigen::VectorXd>& t,
                                 const Eigen::Ref<const Eigen::VectorXd>& input, const SoilModel& soil,
                                 const Progress* progress = nullptr) const;
  //! As above, reusing the storage of \p result (matching loops run thousands of analyses; fresh
  //! history matrices of tens of MB per run cost more in page faults than the integration itself).
  void run(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& input,
           const SoilModel& soil, SolverResult& result, const Progress* progress = nullptr) const override;

  [[nodiscard]] double timeStep() const override { return m_dt; }  //!< dt = dL / (phi c_max)
  [[nodiscard]] const LumpedPile& pile() const { return m_pile; }
  [[nodiscard]] const SolverParams& params() const override { return m_params; }
  [[nodiscard]] PileModelKind kind() const override { return PileModelKind::Lumped; }

 private:
  //! The run; Attached: with the pile's plug damping, splices and cracked springs (the plain chain costs nothing
  //! for them).
  template <bool Attached>
  void runImpl(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& input,
               const SoilModel& soil, SolverResult& result, const Progress* progress) const;

  LumpedPile m_pile;
  SolverParams m_params;
  Eigen::VectorXd m_mass;  // the pile's masses, the plug added to the toe
  double m_dt = 0.0;
};

}  // namespace dm
