#pragma once
//! \file RestState.h
//! The pile at rest after a blow (residual stress analysis, RSA): the pile and its soil springs relaxed to
//! static equilibrium with zero head force, each spring on the branch its committed history puts it on.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace dm {

//! How RestStateSolver::solve stopped.
enum class RestStateTermination {
  Converged,       //!< every node force below the tolerance
  NoEquilibrium,   //!< no spring holds the pile (every one yields or has lifted off): the pile would keep moving
  IterationLimit,  //!< maxIterations Newton steps without meeting the tolerance
};
const char* toString(RestStateTermination t);

//! The static equilibrium after a blow. Forces are changes from the state the blow started in (the laws
//! report the change from their locked-in force); RSA adds the locked-in forces (ResidualAnalysis).
struct RestState {
  RestStateTermination termination = RestStateTermination::Converged;
  std::string message;  //!< with the numbers (largest node force left, iterations)
  int iterations = 0;
  Eigen::VectorXd displacement_m;  //!< per node, from the position at the start of the blow
  Eigen::VectorXd pileForce_N;     //!< per chain spring (nodes - 1), compression positive
  Eigen::VectorXd springForce_N;   //!< static force of each RestSpring (positive upwards)
  double maxNodeForce_N = 0.0;     //!< largest out-of-balance node force left
  [[nodiscard]] bool converged() const { return termination == RestStateTermination::Converged; }
};

}  // namespace dm
