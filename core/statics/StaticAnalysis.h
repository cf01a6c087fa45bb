#pragma once
//! \file StaticAnalysis.h
//! Static load-penetration analysis of the lumped pile with elastic-plastic soil springs (App. A2).

#include <Eigen/Core>

#include "pile/LumpedPile.h"
#include "soil/SoilModel.h"
#include "statics/StaticAnalysisParams.h"
#include "statics/StaticCurve.h"

namespace dm {

//! Computes the load-penetration curve of App. A2 by successive yielding of the springs
//! k_si = S_{0,i}/q_i (A2.1) on the lumped pile (springs k_i between element centres, element 0 top).
//!
//! Method. In a stage with a fixed set of yielded springs the equilibrium equations (A2.2a/b, A2.3,
//! A2.4a/b, here multiplied by k_i so that non-uniform piles work too) form a symmetric positive
//! definite tridiagonal system K u = P e_0 - f_Y, where f_Y holds the S_{0,j} of yielded springs. It is
//! solved with Eigen's SimplicialLDLT for the unit top load (a) and for f_Y (b), so u(P) = P a - b is
//! exact along the stage. The next spring to yield is the elastic one reaching u_i = q_i at the smallest
//! load, P_i = (q_i + b_i)/a_i; in the first stage (b = 0, P^1 = 1 N) this is the element with the largest
//! u_i^1/q_i and the point is (A2.5), (A2.6). Its equation is then switched to (A2.2b)/(A2.4b) and the
//! next stage is solved, until every spring has yielded and the load equals R_u = sum S_{0,i}.
//! Springs that yield at the same load (relative 1e-12) share one curve point.
//!
//! Elements with S_{0,i} = 0 carry no spring (their quake may be 0). Damping is not used.
class StaticAnalysis {
 public:
  //! Throws std::invalid_argument if \p params is invalid.
  explicit StaticAnalysis(StaticAnalysisParams params = {});

  //! Curve for per-element S_{0,i} (N) and q_i (m), both of size pile.size(). Throws
  //! std::invalid_argument on size mismatches, an invalid pile (stiffness size n-1, finite and > 0),
  //! negative or non-finite values, q_i <= 0 where S_{0,i} > 0, or no resistance at all on the
  //! loaded elements.
  [[nodiscard]] StaticCurve run(const LumpedPile& pile, const Eigen::Ref<const Eigen::VectorXd>& ultimate_N,
                                const Eigen::Ref<const Eigen::VectorXd>& quake_m) const;
  //! Same with the ultimate_N and quake_m of \p soil (damping is ignored).
  [[nodiscard]] StaticCurve run(const LumpedPile& pile, const SoilParameters& soil) const;

  //! Simulated uplift (tension) test: the pile pulled at the top against its skin only. The toe element
  //! (the last, n-1) carries no tension; every other element resists with S_t,i = tensionRatio S_{0,i} and
  //! the same quake q_i, so k_si = S_t,i / q_i (A2.1). The springs are linear up to the quake and the pile
  //! elastic, so the problem is that of run() with the signs reversed (A2.2-A2.6): the curve's loads are
  //! the upward pull, its displacements upward. Precompression is not applied (S_p loads in compression);
  //! topSoil is honoured. Same errors as run(), plus no skin resistance at all.
  [[nodiscard]] StaticCurve uplift(const LumpedPile& pile, const Eigen::Ref<const Eigen::VectorXd>& ultimate_N,
                                   const Eigen::Ref<const Eigen::VectorXd>& quake_m) const;

  [[nodiscard]] const StaticAnalysisParams& params() const { return m_params; }  //!< the validated options

 private:
  StaticAnalysisParams m_params;
};

}  // namespace dm
