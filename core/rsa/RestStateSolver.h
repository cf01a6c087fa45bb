#pragma once
//! \file RestStateSolver.h
//! Static equilibrium of a pile chain with nonlinear soil springs and zero head force (the rest state of RSA).

#include <vector>

#include <Eigen/Core>

#include "rsa/RestState.h"
#include "soil/ResistanceLaw.h"

namespace dm {

//! One soil law acting on chain node \p node (several may act on one node, e.g. the lowest skin and the toe).
struct RestSpring {
  int node = 0;
  const ResistanceLaw* law = nullptr;
};

//! Options of RestStateSolver. validate() throws std::invalid_argument.
struct RestStateOptions {
  //! Converged when every node force is below relativeTolerance times the largest spring capacity (S0).
  double relativeTolerance = 1e-9;
  int maxIterations = 500;  //!< Newton (or fallback) steps
  void validate() const;
};

//! Solves  k_{i-1}(u_i - u_{i-1}) + k_i(u_i - u_{i+1}) + sum S_j(u_i) = 0  on every node i (the pile's spring
//! chain (A1.1, A1.5) at rest, no head force, S_j the static force of each law at velocity 0 from its committed
//! history: loading, unloading branch, plastic slip at +-S0 (A3.30, C.4), toe lift-off (C.5)). The laws' static
//! forces do not decrease with u, so the problem is the minimum of a convex energy: Newton on the tridiagonal
//! tangent stiffness, the soil tangents by central differences of trial(); where a Newton step does not reduce
//! the out-of-balance force, a step on the laws' unloading stiffness (ResistanceLaw::unloadingStiffness).
class RestStateSolver {
 public:
  //! \p chainStiffness_Npm: the n-1 springs of the pile (all > 0); throws std::invalid_argument.
  explicit RestStateSolver(Eigen::VectorXd chainStiffness_Npm, RestStateOptions options = {});
  //! The rest state of \p springs (their committed state; not changed) from displacement \p start
  //! (n values; empty: zero) at time \p t_s (passed to trial()). Throws std::invalid_argument on bad nodes.
  [[nodiscard]] RestState solve(const std::vector<RestSpring>& springs, const Eigen::Ref<const Eigen::VectorXd>& start,
                                double t_s) const;
  [[nodiscard]] int nodes() const { return static_cast<int>(m_k.size()) + 1; }

 private:
  Eigen::VectorXd m_k;
  RestStateOptions m_options;
};

}  // namespace dm
