#pragma once
//! \file ResistanceLaw.h
//! The interface every soil resistance model implements. The solver only talks to this interface,
//! so new effects (unloading quake, hardening, toe gap, damping drop, radiation or Smith damping,
//! residual forces) plug in as new laws or decorators without touching the solver.

#include <memory>
#include <string>

#include "soil/SoilForce.h"

namespace dm {

//! A stateful resistance at one pile element. Protocol per time step: any number of trial()
//! calls (predictor-corrector iterations), then exactly one commit() with the converged state.
class ResistanceLaw {
 public:
  virtual ~ResistanceLaw() = default;
  [[nodiscard]] virtual std::unique_ptr<ResistanceLaw> clone() const = 0;
  //! Back to the state at the start of the blow.
  virtual void reset() = 0;
  //! Force for pile displacement \p u (m, down positive) and velocity \p v (m/s) at time \p t,
  //! given the committed history; must not change the state.
  [[nodiscard]] virtual SoilForce trial(double u, double v, double t) const = 0;
  //! d(damping force)/dv at (u, v) given the committed history. The solver takes this part of the force
  //! implicitly, as it does for the standard law's dashpot, so strong dampers do not slow its iteration.
  [[nodiscard]] virtual double dampingTangent(double u, double v) const {
    (void)u;
    (void)v;
    return 0.0;
  }
  //! Accept the step that ended at (u, v, t).
  virtual void commit(double u, double v, double t) = 0;
  //! The static force the law reports as zero: the force locked in at the start of the blow (residual_force,
  //! RSA), N. The pile starts unstrained and the law reports the change from it: with the locked-in forces in
  //! equilibrium with the pile (a rest state), the pile is linear, so this is the blow from that state.
  [[nodiscard]] virtual double lockedInForce() const { return 0.0; }
  //! The largest slope dS/du the static force can have (the unloading branch), N/m; 0: not known. The rest
  //! state's fallback tangent (RestStateSolver): a stiffness no smaller than the law's makes a safe step.
  [[nodiscard]] virtual double unloadingStiffness() const { return 0.0; }
  //! Ultimate static resistance, N (for reporting and static analysis).
  [[nodiscard]] virtual double ultimate() const = 0;
  //! Short human-readable description.
  [[nodiscard]] virtual std::string describe() const = 0;
};

}  // namespace dm
