#pragma once
//! \file SolverResult.h
//! Full histories returned by the lumped-mass solver.

#include <string>

#include <Eigen/Core>

namespace dm {

enum class SolverStatus {
  Converged,       //!< every step met epsilon
  IterationLimit,  //!< finished, but some steps hit maxIterations (see unconvergedSteps)
  NonFinite,       //!< NaN/Inf or divergence detected; histories end at the last good step
  Cancelled        //!< stopped by the progress callback; histories end at the last complete step
};

const char* toString(SolverStatus status);

//! The solvers' common input checks: same sizes, at least 2 samples, finite, strictly increasing time.
//! Throws std::invalid_argument.
void validateSolverInput(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& input);

//! Histories on the solver's own time grid t_j = j dt (t = 0 at impact). Matrices are elements x steps
//! (column j is the whole pile at step j, so the solver writes contiguously; row i is element i's history).
struct SolverResult {
  SolverStatus status = SolverStatus::Converged;
  std::string message;
  double dt = 0.0;
  Eigen::VectorXd t;
  Eigen::VectorXd topForce;         //!< force at the top element (computed or prescribed), N
  Eigen::VectorXd topVelocity;      //!< m/s
  Eigen::VectorXd topDisplacement;  //!< m
  Eigen::MatrixXd u, v, a;          //!< per element
  Eigen::MatrixXd springForce;      //!< (n-1) x steps, compression positive (A1.5 with sign)
  Eigen::MatrixXd staticSoil;       //!< S_i, n x steps
  Eigen::MatrixXd dampingSoil;      //!< D_i, n x steps
  long iterations = 0;              //!< total predictor-corrector iterations
  int unconvergedSteps = 0;

  [[nodiscard]] int steps() const { return static_cast<int>(t.size()); }
  //! Ready for a run of \p steps steps of \p dt on \p points mesh points (histories only when \p histories;
  //! the columns are written once by the solver, so nothing is zeroed).
  void start(int points, int steps, double dt, bool histories);
  //! Keeps the first \p steps steps (the last complete one after a stop).
  void truncate(int steps);
  [[nodiscard]] bool ok() const { return status == SolverStatus::Converged || status == SolverStatus::IterationLimit; }
};

}  // namespace dm
