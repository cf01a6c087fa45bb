#pragma once
//! \file Optimizer.h
//! Method "auto": bounded Levenberg-Marquardt on the force misfit, multi-start, and the capacity
//! uncertainty by profiling (the thesis's uniqueness question, Ch. IV.2).

#include <string>

#include "common/Progress.h"
#include "match/BoundedLeastSquares.h"
#include "match/ForwardModel.h"
#include "match/MatchStatus.h"
#include "match/ModelExtension.h"
#include "match/SoilParameterization.h"
#include "match/Solution.h"

namespace dm {

struct OptimizerParams {
  ParameterizationOptions parameterization;
  int maxIterations = 60;  //!< LM iterations per start
  int restarts = 3;        //!< seeded restarts around the start point (in addition to the start)
  unsigned seed = 20261212u;
  double smoothness = 0.003;  //!< weight of the skin-S0 smoothness rows (light regularisation)
  //! Weight of the force residuals after t_m + 2L/c relative to those before: the later part carries the
  //! toe reflection and the shear/damping separation (Ch. II.5); 2 balances toe and skin on the test set.
  double lateWeight = 2.0;
  bool computeRanges = true;  //!< profile capacity, toe and shaft
  //! A solution is "near-equivalent" when its RMS force misfit is within (1 + tolerance) of the best.
  double rangeTolerance = 0.10;
  //! Weight of the row that holds the profiled quantity Q (total, toe or shaft shear) at its target in the
  //! constrained refits of the ranges (per max measured force F): missing the target by dQ costs as much as
  //! an RMS force misfit of profilePenalty x dQ. Stiff, so that a refit moves Q where the range asks and not
  //! back to the optimum; 30 keeps a miss of 1 % of F as costly as a 0.3 F misfit, many times a typical
  //! one, while the one row stays within a few orders of the force rows in J'J.
  double profilePenalty = 30.0;
  double timeLimit_s = 60.0;
  int threads = 0;        //!< Jacobian columns in parallel; 0 = hardware concurrency (at most 4)
  void validate() const;  //!< throws std::invalid_argument
};

enum class OptimizerStatus { Converged, IterationLimit, TimeLimit, Cancelled };
const char* toString(OptimizerStatus s);

//! Snapshot posted through Progress::optimizerSnapshot after every accepted LM step.
struct OptimizerSnapshot {
  SoilParameters soil;
  //! RMS over the matching window of w (F_m - F_c) / max F, with w = lateWeight after t_m + 2L/c and 1 before
  //! (the residual the optimizer minimizes, without its smoothness rows), not the plain RMS.
  double rmsMisfit = 0.0;
  int iteration = 0;
  int start = 0;
};

struct OptimizerResult {
  OptimizerStatus status = OptimizerStatus::Converged;
  //! The criterion that stopped the best start (Stopped when the time limit or a cancel stopped the fit).
  LeastSquaresTermination termination = LeastSquaresTermination::FunctionTolerance;
  std::string stopReason;  //!< the criterion with its numbers
  Solution solution;       //!< method "auto"
  double rmsMisfit = 0.0;  //!< of the best start, weighted as OptimizerSnapshot::rmsMisfit
  int forwardRuns = 0;
  int iterations = 0;
  Eigen::VectorXd extension;  //!< fitted extra unknowns (ModelExtension units); empty without one
  //! How the fit stopped, as MatchReport says it: status and, when converged, the termination.
  [[nodiscard]] MatchStatus matchStatus() const;
};

class Optimizer {
 public:
  //! \p extension (optional, not owned, must outlive the optimizer) adds unknowns to the fit.
  Optimizer(const ForwardModel& model, OptimizerParams params = {}, const ModelExtension* extension = nullptr);
  //! Fits from \p start (e.g. the thesis routine's result or the previous blow's solution).
  [[nodiscard]] OptimizerResult run(const SoilParameters& start, const Progress* progress = nullptr) const;
  //! Fits soil and the extension's unknowns from (\p start, \p extensionStart).
  [[nodiscard]] OptimizerResult run(const SoilParameters& start, const Eigen::VectorXd& extensionStart,
                                    const Progress* progress = nullptr) const;

 private:
  const ForwardModel& m_model;
  OptimizerParams m_params;
  const ModelExtension* m_extension = nullptr;
};

}  // namespace dm
