#include "match/BoundedLeastSquares.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Cholesky>

#include "common/ParallelFor.h"

namespace dm {

bool LeastSquaresOptions::isValid(std::string* why) const {
  const auto bad = [&](const char* what) {
    if (why) *why = what;
    return false;
  };
  if (maxIterations < 1 || maxIterations > 100000) return bad("maxIterations must be in [1, 100000]");
  if (!(functionTolerance >= 0.0) || !(functionTolerance < 1.0)) return bad("functionTolerance must be in [0, 1)");
  if (maxStepTries < 1 || maxStepTries > 1000) return bad("maxStepTries must be in [1, 1000]");
  if (!(initialDamping > 0.0) || !std::isfinite(initialDamping)) return bad("initialDamping must be > 0");
  if (!(dampingDecrease > 1.0) || !std::isfinite(dampingDecrease)) return bad("dampingDecrease must be > 1");
  if (!(dampingIncrease > 1.0) || !std::isfinite(dampingIncrease)) return bad("dampingIncrease must be > 1");
  if (!(minDamping > 0.0) || !(minDamping <= initialDamping)) return bad("minDamping must be in (0, initialDamping]");
  if (!(differenceStep > 0.0) || !(differenceStep < 1.0)) return bad("differenceStep must be in (0, 1)");
  if (threads < 1 || threads > 64) return bad("threads must be in [1, 64]");
  return true;
}

const char* toString(LeastSquaresTermination t) {
  switch (t) {
    case LeastSquaresTermination::FunctionTolerance:
      return "function_tolerance";
    case LeastSquaresTermination::NoDescentStep:
      return "no_descent_step";
    case LeastSquaresTermination::AllAtBounds:
      return "all_at_bounds";
    case LeastSquaresTermination::MaxIterations:
      return "max_iterations";
    case LeastSquaresTermination::Stopped:
      return "stopped";
  }
  return "unknown";
}

namespace {

// One stopping criterion each: the summary's termination and a message with the numbers that decided it.
void finish(LeastSquaresSummary& s, LeastSquaresTermination t, const std::string& why) {
  std::ostringstream m;
  m.precision(3);
  m << why << " (cost " << s.cost << " from " << s.initialCost << ", " << s.iterations << " accepted iterations, "
    << s.residualEvaluations << " residual evaluations)";
  s.termination = t;
  s.message = m.str();
}

void stopFunctionTolerance(LeastSquaresSummary& s, double gain, double tolerance) {
  std::ostringstream m;
  m.precision(3);
  m << "relative cost decrease " << gain << " below the function tolerance " << tolerance;
  finish(s, LeastSquaresTermination::FunctionTolerance, m.str());
}

void stopNoDescent(LeastSquaresSummary& s, int tries, double lambda) {
  std::ostringstream m;
  m.precision(3);
  m << "no damped step lowered the cost in " << tries << " tries (damping " << lambda << ")";
  finish(s, LeastSquaresTermination::NoDescentStep, m.str());
}

void stopAllAtBounds(LeastSquaresSummary& s, int variables) {
  finish(s, LeastSquaresTermination::AllAtBounds,
         "all " + std::to_string(variables) + " variables are held at their bounds by the gradient");
}

void stopMaxIterations(LeastSquaresSummary& s, int maxIterations) {
  finish(s, LeastSquaresTermination::MaxIterations,
         "iteration limit of " + std::to_string(maxIterations) + " linearizations reached before convergence");
}

void stopByCaller(LeastSquaresSummary& s, int iteration) {
  finish(s, LeastSquaresTermination::Stopped,
         "stopped by the caller (time limit or cancel) in linearization " + std::to_string(iteration + 1));
}

}  // namespace

LeastSquaresSummary solveBoundedLeastSquares(const ResidualFunction& residual,
                                             const Eigen::Ref<const Eigen::VectorXd>& x0,
                                             const Eigen::Ref<const Eigen::VectorXd>& lower,
                                             const Eigen::Ref<const Eigen::VectorXd>& upper,
                                             const LeastSquaresOptions& options,
                                             const LeastSquaresCallbacks& callbacks) {
  std::string why;
  if (!options.isValid(&why)) throw std::invalid_argument("bounded least squares: " + why);
  if (!residual) throw std::invalid_argument("bounded least squares: no residual function");
  if (x0.size() < 1 || lower.size() != x0.size() || upper.size() != x0.size())
    throw std::invalid_argument("bounded least squares: x0, lower and upper must have the same, non-zero size");
  if (!(lower.array() <= upper.array()).all()) throw std::invalid_argument("bounded least squares: lower > upper");
  const auto stop = [&] { return callbacks.stop && callbacks.stop(); };
  const Eigen::VectorXd lo = lower, hi = upper;
  const int p = static_cast<int>(x0.size());

  LeastSquaresSummary s;
  Eigen::VectorXd theta = x0.cwiseMax(lo).cwiseMin(hi);
  Eigen::VectorXd r, rTrial;
  residual(theta, r);
  ++s.residualEvaluations;
  s.x = theta;
  s.residual = r;
  s.cost = s.initialCost = 0.5 * r.squaredNorm();
  double lambda = options.initialDamping;
  Eigen::MatrixXd J(r.size(), p);
  for (int it = 0; it < options.maxIterations; ++it) {
    if (stop()) {
      stopByCaller(s, it);
      return s;
    }
    // Forward-difference Jacobian, columns on options.threads threads; the step goes inwards at the upper bound.
    const std::vector<unsigned char> done = parallelFor(
        p, options.threads,
        [&](int k) {
          const double h = options.differenceStep * std::max(1.0, std::fabs(theta(k)));
          Eigen::VectorXd tk = theta, rk;
          const double sign = (theta(k) + h > hi(k)) ? -1.0 : 1.0;
          tk(k) += sign * h;
          residual(tk, rk);
          J.col(k) = (rk - r) / (sign * h);
        },
        stop);
    for (unsigned char d : done) s.residualEvaluations += d;
    if (stop()) {
      stopByCaller(s, it);
      return s;
    }
    s.jacobian = J;
    const Eigen::VectorXd g = J.transpose() * r;
    const Eigen::MatrixXd A = J.transpose() * J;
    std::vector<int> freeIdx;
    for (int k = 0; k < p; ++k) {
      const bool atLo = theta(k) <= lo(k) + 1e-12 && g(k) > 0.0;
      const bool atHi = theta(k) >= hi(k) - 1e-12 && g(k) < 0.0;
      if (!atLo && !atHi) freeIdx.push_back(k);
    }
    if (freeIdx.empty()) {
      stopAllAtBounds(s, p);
      return s;
    }
    const int f = static_cast<int>(freeIdx.size());
    Eigen::MatrixXd Af(f, f);
    Eigen::VectorXd gf(f);
    for (int a = 0; a < f; ++a) {
      gf(a) = g(freeIdx[a]);
      for (int b = 0; b < f; ++b) Af(a, b) = A(freeIdx[a], freeIdx[b]);
    }
    bool accepted = false;
    for (int attempt = 0; attempt < options.maxStepTries && !accepted; ++attempt) {
      Eigen::MatrixXd M = Af;
      // 1e-12: keeps M positive definite where a column of J vanishes (an unknown without effect).
      for (int a = 0; a < f; ++a) M(a, a) += lambda * std::max(Af(a, a), 1e-12) + 1e-12;
      const Eigen::VectorXd df = M.ldlt().solve(-gf);
      Eigen::VectorXd trial = theta;
      for (int a = 0; a < f; ++a) trial(freeIdx[a]) += df(a);
      trial = trial.cwiseMax(lo).cwiseMin(hi);
      residual(trial, rTrial);
      ++s.residualEvaluations;
      const double cost = 0.5 * rTrial.squaredNorm();
      if (std::isfinite(cost) && cost < s.cost) {
        const double gain = (s.cost - cost) / std::max(s.cost, 1e-300);
        theta = trial;
        r = rTrial;
        s.x = theta;
        s.residual = r;
        s.cost = cost;
        s.iterations = it + 1;
        lambda = std::max(lambda / options.dampingDecrease, options.minDamping);
        accepted = true;
        if (callbacks.accepted) callbacks.accepted(theta, r, it + 1);
        if (gain < options.functionTolerance) {
          stopFunctionTolerance(s, gain, options.functionTolerance);
          return s;
        }
      } else {
        lambda *= options.dampingIncrease;
      }
      if (stop()) {
        stopByCaller(s, it);
        return s;
      }
    }
    if (!accepted) {
      stopNoDescent(s, options.maxStepTries, lambda);
      return s;
    }
  }
  stopMaxIterations(s, options.maxIterations);
  return s;
}

}  // namespace dm
