#pragma once
//! \file SolutionSignals.h
//! Everything a report or a match view draws about one solution: the final lumped-mass analysis of
//! the solution with the measured signals next to it, and the resistance per soil element.

#include <Eigen/Core>

#include "match/ForwardModel.h"
#include "match/MatchWindows.h"
#include "match/Solution.h"
#include "record/BlowSignals.h"

namespace dm {

//! Histories on the matching window (t = 0 at impact) and per-element maxima. SI.
struct SolutionSignals {
  Eigen::VectorXd t;                //!< the forward model's samples, [0, t_m + 4L/c]
  Eigen::VectorXd measuredForce_N;  //!< F at the gauges (S_p removed, as matched)
  Eigen::VectorXd computedForce_N;  //!< F of the lumped-mass analysis of the solution
  Eigen::VectorXd measuredZv_N;     //!< Z v at the gauges
  //! Z v of the computed top mass. The measured motion drives the model (Ch. II.5), so it follows the
  //! measured Z v up to the integration; where the two part, the model did not take the input as measured.
  Eigen::VectorXd computedZv_N;
  Eigen::VectorXd topDisplacement_m;     //!< computed, top mass (Fig. 3.4)
  Eigen::VectorXd middleDisplacement_m;  //!< computed, mass nearest L/2
  Eigen::VectorXd toeDisplacement_m;     //!< computed, toe mass
  Eigen::VectorXd toeVelocity_mps;       //!< computed, toe mass
  Eigen::VectorXd elementDepth_m;        //!< lower end of each soil element below the gauges
  Eigen::VectorXd maxStatic_N;           //!< per soil element: max_t S_i(t)
  Eigen::VectorXd maxDamping_N;          //!< per soil element: max_t |D_i(t)|
  //! Max over time of the pile force (compression positive) at each element's lower end.
  Eigen::VectorXd maxCompression_N;
  //! Min over time of the pile force (tension negative, 0 if none) at each element's lower end.
  Eigen::VectorXd maxTension_N;
  MatchWindows windows;  //!< with t_f per (A3.75) for this analysis
  MatchQuality quality;  //!< of this analysis

  //! Measured WU = (F - Z v)/2 at the gauges on t (TravellingWaves.h).
  [[nodiscard]] Eigen::VectorXd measuredWaveUp_N() const;
  //! Computed WU = (F computed - Z v)/2: the upward wave of the solution for the measured input, so that it
  //! differs from the measured WU by half the force misfit.
  [[nodiscard]] Eigen::VectorXd computedWaveUp_N() const;
};

//! Runs the solution once more on the forward model of \p blow (as matched: \p params) and collects
//! SolutionSignals. Throws std::invalid_argument when the solution's size differs from params.elements.
SolutionSignals simulateSolution(const BlowSignals& blow, const Solution& solution,
                                 const ForwardModelParams& params = {});
//! The same on \p model (one solver run); with \p analysis the run's histories are handed out as well, for
//! a caller that draws more of them (the match view's pile force profile) without running the solver again.
SolutionSignals simulateSolution(const ForwardModel& model, const Solution& solution, SolverResult* analysis = nullptr);

}  // namespace dm
