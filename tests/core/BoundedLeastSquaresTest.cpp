// The minimizer of method auto on its own (issue #17, BoundedLeastSquares.h) on the classic test problems
// (More, Garbow and Hillstrom 1981): Rosenbrock and Powell's singular function, with and without active
// bounds, and every termination type, each with a message that names its criterion.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "match/BoundedLeastSquares.h"

namespace {

using dm::LeastSquaresOptions;
using dm::LeastSquaresSummary;
using dm::LeastSquaresTermination;
using Eigen::Vector2d;
using Eigen::Vector4d;
using Eigen::VectorXd;

// Rosenbrock as residuals: r = (10 (x2 - x1^2), 1 - x1); minimum 0 at (1, 1).
void rosenbrock(const VectorXd& x, VectorXd& r) {
  r.resize(2);
  r << 10.0 * (x(1) - x(0) * x(0)), 1.0 - x(0);
}

// Powell's singular function: minimum 0 at the origin, where J'J is singular (slow, linear convergence).
void powell(const VectorXd& x, VectorXd& r) {
  r.resize(4);
  r << x(0) + 10.0 * x(1), std::sqrt(5.0) * (x(2) - x(3)), (x(1) - 2.0 * x(2)) * (x(1) - 2.0 * x(2)),
      std::sqrt(10.0) * (x(0) - x(3)) * (x(0) - x(3));
}

VectorXd box(int n, double v) { return VectorXd::Constant(n, v); }

bool mentions(const LeastSquaresSummary& s, const std::string& what) {
  return s.message.find(what) != std::string::npos;
}

TEST(BoundedLeastSquares, RosenbrockFromTheStandardStartReachesTheMinimum) {
  LeastSquaresOptions o;
  o.maxIterations = 500;
  o.functionTolerance = 1e-12;
  o.differenceStep = 1e-7;
  const LeastSquaresSummary s =
      dm::solveBoundedLeastSquares(rosenbrock, Vector2d(-1.2, 1.0), box(2, -10), box(2, 10), o);
  EXPECT_TRUE(s.converged()) << s.message;
  EXPECT_NEAR(s.x(0), 1.0, 1e-4) << s.message;
  EXPECT_NEAR(s.x(1), 1.0, 2e-4) << s.message;
  EXPECT_LT(s.cost, 1e-8);
  EXPECT_NEAR(s.initialCost, 12.1, 1e-12);  // r = (-4.4, 2.2) at the start
  EXPECT_GT(s.residualEvaluations, s.iterations);
}

// The bound x1 <= 0.5 is active at the solution: min over x2 gives x2 = x1^2, so (0.5, 0.25), cost 0.125.
TEST(BoundedLeastSquares, RosenbrockWithAnActiveUpperBoundStopsOnTheBound) {
  LeastSquaresOptions o;
  o.maxIterations = 500;
  o.functionTolerance = 1e-12;
  o.differenceStep = 1e-7;
  const LeastSquaresSummary s =
      dm::solveBoundedLeastSquares(rosenbrock, Vector2d(-1.2, 1.0), Vector2d(-10, -10), Vector2d(0.5, 10), o);
  EXPECT_TRUE(s.converged()) << s.message;
  EXPECT_DOUBLE_EQ(s.x(0), 0.5);
  EXPECT_NEAR(s.x(1), 0.25, 1e-6);
  EXPECT_NEAR(s.cost, 0.125, 1e-9);
}

TEST(BoundedLeastSquares, PowellSingularFunctionApproachesTheOrigin) {
  LeastSquaresOptions o;
  o.maxIterations = 300;
  o.functionTolerance = 1e-14;
  o.differenceStep = 1e-8;
  const LeastSquaresSummary s =
      dm::solveBoundedLeastSquares(powell, Vector4d(3.0, -1.0, 0.0, 1.0), box(4, -10), box(4, 10), o);
  EXPECT_LT(s.cost, 1e-8 * s.initialCost) << s.message;
  EXPECT_LT(s.x.norm(), 0.05) << s.message;
}

// With x4 >= 0.5 the origin is cut off; the cost must still fall well below the start and x4 stays feasible.
TEST(BoundedLeastSquares, PowellWithALowerBoundKeepsTheVariableFeasible) {
  LeastSquaresOptions o;
  o.maxIterations = 300;
  o.differenceStep = 1e-8;
  VectorXd lo = box(4, -10);
  lo(3) = 0.5;
  const LeastSquaresSummary s = dm::solveBoundedLeastSquares(powell, Vector4d(3.0, -1.0, 0.0, 1.0), lo, box(4, 10), o);
  EXPECT_GE(s.x(3), 0.5);
  EXPECT_LT(s.cost, 0.05 * s.initialCost) << s.message;
  EXPECT_GT(s.cost, 0.0);
}

TEST(BoundedLeastSquares, EveryTerminationIsReachableAndNamesItsCriterion) {
  // FunctionTolerance: the default tolerance on the bounded Rosenbrock, whose minimum cost is 0.125 (on the
  // free problem the cost reaches 0 exactly, and then no step can lower it: NoDescentStep).
  {
    const LeastSquaresSummary s =
        dm::solveBoundedLeastSquares(rosenbrock, Vector2d(-1.2, 1.0), Vector2d(-10, -10), Vector2d(0.5, 10));
    EXPECT_EQ(s.termination, LeastSquaresTermination::FunctionTolerance) << s.message;
    EXPECT_TRUE(mentions(s, "relative cost decrease")) << s.message;
    EXPECT_TRUE(mentions(s, "function tolerance 1e-06")) << s.message;
  }
  // MaxIterations: one linearization.
  {
    LeastSquaresOptions o;
    o.maxIterations = 1;
    const LeastSquaresSummary s =
        dm::solveBoundedLeastSquares(rosenbrock, Vector2d(-1.2, 1.0), box(2, -10), box(2, 10), o);
    EXPECT_EQ(s.termination, LeastSquaresTermination::MaxIterations) << s.message;
    EXPECT_FALSE(s.converged());
    EXPECT_TRUE(mentions(s, "iteration limit of 1")) << s.message;
  }
  // AllAtBounds: in [0, 0.5] x [1, 2] from the corner (0.5, 1) the gradient pushes x1 up (g1 = -200 x1 (x2 -
  // x1^2) - (1 - x1) = -75.5) against its upper bound and x2 down (g2 = 100 (x2 - x1^2) = 75) against its lower.
  {
    const LeastSquaresSummary s =
        dm::solveBoundedLeastSquares(rosenbrock, Vector2d(0.5, 1.0), Vector2d(0.0, 1.0), Vector2d(0.5, 2.0));
    EXPECT_EQ(s.termination, LeastSquaresTermination::AllAtBounds) << s.message;
    EXPECT_TRUE(s.converged());
    EXPECT_TRUE(mentions(s, "all 2 variables are held at their bounds")) << s.message;
    EXPECT_DOUBLE_EQ(s.x(0), 0.5);
    EXPECT_DOUBLE_EQ(s.x(1), 1.0);
  }
  // NoDescentStep: a residual that is finite only at the start point, so no step is ever accepted.
  {
    const Vector2d start(0.3, 0.7);
    const auto onlyAtStart = [&](const VectorXd& x, VectorXd& r) {
      rosenbrock(x, r);
      if ((x - start).lpNorm<1>() > 2e-3) r(0) = std::numeric_limits<double>::quiet_NaN();
    };
    LeastSquaresOptions o;
    o.maxStepTries = 5;
    const LeastSquaresSummary s = dm::solveBoundedLeastSquares(onlyAtStart, start, box(2, -10), box(2, 10), o);
    EXPECT_EQ(s.termination, LeastSquaresTermination::NoDescentStep) << s.message;
    EXPECT_TRUE(mentions(s, "no damped step lowered the cost in 5 tries")) << s.message;
    EXPECT_EQ(s.iterations, 0);
    EXPECT_TRUE(s.x == start);
  }
  // Stopped: the caller stops after the first accepted step.
  {
    std::atomic<int> acceptedSteps{0};
    dm::LeastSquaresCallbacks cb;
    cb.accepted = [&](const VectorXd&, const VectorXd&, int) { ++acceptedSteps; };
    cb.stop = [&] { return acceptedSteps.load() >= 1; };
    LeastSquaresOptions o;
    o.functionTolerance = 0.0;
    const LeastSquaresSummary s =
        dm::solveBoundedLeastSquares(rosenbrock, Vector2d(-1.2, 1.0), box(2, -10), box(2, 10), o, cb);
    EXPECT_EQ(s.termination, LeastSquaresTermination::Stopped) << s.message;
    EXPECT_FALSE(s.converged());
    EXPECT_TRUE(mentions(s, "stopped by the caller")) << s.message;
    EXPECT_EQ(acceptedSteps.load(), 1);
    EXPECT_EQ(s.iterations, 1);
  }
}

// Parallel Jacobian columns give the serial result to the last bit (each column is one residual call).
TEST(BoundedLeastSquares, JacobianColumnsOnThreeThreadsGiveTheSerialResult) {
  LeastSquaresOptions o;
  o.maxIterations = 40;
  const LeastSquaresSummary a =
      dm::solveBoundedLeastSquares(powell, Vector4d(3.0, -1.0, 0.0, 1.0), box(4, -10), box(4, 10), o);
  o.threads = 3;
  const LeastSquaresSummary b =
      dm::solveBoundedLeastSquares(powell, Vector4d(3.0, -1.0, 0.0, 1.0), box(4, -10), box(4, 10), o);
  EXPECT_TRUE(a.x == b.x);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.termination, b.termination);
}

TEST(BoundedLeastSquares, BadOptionsAndSizesAreRejected) {
  LeastSquaresOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why));
  o.dampingIncrease = 1.0;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("dampingIncrease"), std::string::npos) << why;
  EXPECT_THROW(dm::solveBoundedLeastSquares(rosenbrock, Vector2d(0, 0), box(2, -1), box(2, 1), o),
               std::invalid_argument);
  EXPECT_THROW(dm::solveBoundedLeastSquares(rosenbrock, Vector2d(0, 0), box(3, -1), box(2, 1)), std::invalid_argument);
  EXPECT_THROW(dm::solveBoundedLeastSquares(rosenbrock, Vector2d(0, 0), box(2, 1), box(2, -1)), std::invalid_argument);
}

}  // namespace
