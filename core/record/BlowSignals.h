#pragma once
//! \file BlowSignals.h
//! Conditioned pile-top signals of one blow: SI, averaged channels, t = 0 at impact.

#include <Eigen/Core>

#include "pile/PileModel.h"

namespace dm {

//! Output of Conditioning and the input of every analysis.
struct BlowSignals {
  Eigen::VectorXd t;             //!< s, 0 at impact (negative before)
  Eigen::VectorXd force;         //!< N, dynamic force: measured minus precompression S_p (App. B)
  Eigen::VectorXd acceleration;  //!< m/s^2, baseline corrected
  Eigen::VectorXd velocity;      //!< m/s, trapezoid integral of acceleration from the record start
  Eigen::VectorXd displacement;  //!< m, trapezoid integral of velocity
  PileModel pile;
  double impactTime_s = 0.0;        //!< impact on the record's own time axis
  double precompression_N = 0.0;    //!< S_p: force level at impact (App. B)
  double tMaxVelocity_s = 0.0;      //!< t_m, time of maximum velocity after impact (t axis)
  double impedance_Nspm = 0.0;      //!< EA/c at the gauges
  double travelTime_s = 0.0;        //!< L/c
  double timeShift_s = 0.0;         //!< force/velocity shift applied (App. B, Ch. IV.4)
  double zeroLineShift_mps2 = 0.0;  //!< acceleration offset removed after impact (ZeroLine), m/s^2
  double forceZero_N = 0.0;         //!< force zero subtracted before S_p (strainZeroAfterBlow), N

  [[nodiscard]] double twoLoverC() const { return 2.0 * travelTime_s; }
  [[nodiscard]] int size() const { return static_cast<int>(t.size()); }
  [[nodiscard]] double sampleInterval() const;  //!< mean dt, s
  //! Index of the first sample with t >= 0 (impact).
  [[nodiscard]] int impactIndex() const;
  //! Linear interpolation of a signal at time tt (clamped at the ends).
  [[nodiscard]] double interpolate(const Eigen::VectorXd& y, double tt) const;
};

}  // namespace dm
