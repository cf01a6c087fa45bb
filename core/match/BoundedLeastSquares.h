#pragma once
//! \file BoundedLeastSquares.h
//! The minimizer of method auto on its own (issue #17): bounded Levenberg-Marquardt on a residual function,
//! min 0.5 |r(x)|^2 subject to lower <= x <= upper, with a forward-difference Jacobian. Variables at a bound
//! whose gradient pushes outwards are frozen for the step, the step is projected onto the box, and the
//! damping adapts (decrease on success, increase on failure, after Nielsen). Options, Summary and the
//! termination types follow Ceres Solver's style.

#include <functional>
#include <string>

#include <Eigen/Core>

namespace dm {

struct LeastSquaresOptions {
  int maxIterations = 60;           //!< linearizations (Jacobians) at most
  double functionTolerance = 1e-6;  //!< stop when an accepted step lowers the cost by less than this, relative
  int maxStepTries = 12;            //!< damped steps tried per linearization before giving up
  double initialDamping = 1e-2;     //!< lambda, relative to the diagonal of J'J
  double dampingDecrease = 3.0;     //!< lambda /= this after an accepted step
  double dampingIncrease = 4.0;     //!< lambda *= this after a rejected one
  double minDamping = 1e-7;
  double differenceStep = 1e-3;  //!< forward-difference step: this x max(1, |x_k|), inwards at the upper bound
  int threads = 1;               //!< Jacobian columns in parallel (parallelFor)
  //! True when every option is usable; otherwise false and, if given, \p why names the first bad one.
  [[nodiscard]] bool isValid(std::string* why = nullptr) const;
};

enum class LeastSquaresTermination {
  FunctionTolerance,  //!< converged: an accepted step lowered the cost by less than functionTolerance
  NoDescentStep,      //!< converged as far as it can: no damped step lowered the cost in maxStepTries
  AllAtBounds,        //!< converged: every variable is held at a bound by the gradient
  MaxIterations,      //!< not converged: maxIterations linearizations done
  Stopped             //!< not converged: the caller's stop callback said so (time limit, cancel)
};
const char* toString(LeastSquaresTermination t);

struct LeastSquaresSummary {
  LeastSquaresTermination termination = LeastSquaresTermination::MaxIterations;
  std::string message;                   //!< the criterion that fired, with its numbers
  Eigen::VectorXd x;                     //!< the last accepted point (the start, clamped, if none was accepted)
  Eigen::VectorXd residual;              //!< r(x)
  Eigen::MatrixXd jacobian;              //!< at the last linearization point (empty if none was made)
  double initialCost = 0.0, cost = 0.0;  //!< 0.5 |r|^2 at the start and at x
  int iterations = 0;                    //!< the linearization of the last accepted step, 1-based (0: none)
  int residualEvaluations = 0;
  [[nodiscard]] bool converged() const {
    return termination == LeastSquaresTermination::FunctionTolerance ||
           termination == LeastSquaresTermination::NoDescentStep || termination == LeastSquaresTermination::AllAtBounds;
  }
};

//! r(x): resizes and fills \p r. Called from several threads at once when threads > 1 (Jacobian columns).
using ResidualFunction = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)>;

struct LeastSquaresCallbacks {
  std::function<bool()> stop;  //!< asked before each linearization, each column and each tried step
  //! After each accepted step: the new point, its residual and the 1-based iteration.
  std::function<void(const Eigen::VectorXd& x, const Eigen::VectorXd& r, int iteration)> accepted;
};

//! Minimizes 0.5 |r(x)|^2 over lower <= x <= upper from \p x0 (clamped into the box). Throws
//! std::invalid_argument for invalid options, mismatched sizes or lower > upper.
LeastSquaresSummary solveBoundedLeastSquares(const ResidualFunction& residual,
                                             const Eigen::Ref<const Eigen::VectorXd>& x0,
                                             const Eigen::Ref<const Eigen::VectorXd>& lower,
                                             const Eigen::Ref<const Eigen::VectorXd>& upper,
                                             const LeastSquaresOptions& options = {},
                                             const LeastSquaresCallbacks& callbacks = {});

}  // namespace dm
