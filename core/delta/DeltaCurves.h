#pragma once
//! \file DeltaCurves.h
//! Measured, Resistance and closed-form Delta curves (Ch. II.2-4, App. A3.5).

#include <Eigen/Core>

#include "record/BlowSignals.h"
#include "soil/SoilModel.h"
#include "solver/PileSolver.h"

namespace dm {

//! Measured Delta curve Delta(t) = F_measured(t) - F_free(t), with F_free from (A3.18).
struct MeasuredDelta {
  Eigen::VectorXd t;
  Eigen::VectorXd force;      //!< F (dynamic, S_p removed)
  Eigen::VectorXd zv;         //!< Z v
  Eigen::VectorXd freeForce;  //!< F_free (A3.18)
  Eigen::VectorXd delta;      //!< Delta(t)
};

//! Computes the Measured Delta curve of a conditioned blow.
MeasuredDelta measuredDelta(const BlowSignals& blow);

//! Closed-form Resistance Delta curve for a given resistance history R_i(t) acting at depth x_i
//! on a pile with fixed top and free bottom (A3.45):
//! sum_j { R(t - x/c - j4L/c) + R(t - (2L - x)/c - j4L/c) - R(t - (2L + x)/c - j4L/c) - R(t - (4L - x)/c - j4L/c) }.
Eigen::VectorXd resistanceDeltaClosedForm(const Eigen::Ref<const Eigen::VectorXd>& t,
                                          const Eigen::Ref<const Eigen::VectorXd>& resistance, double depth_m,
                                          double length_m, double waveSpeed_mps);

//! Step-shear Resistance Delta (A3.47, with the third term corrected to H(t - (2L + 2x)/c - j4L/c)):
//! S0 from 2x/c, 2 S0 from 2L/c, back to S0 from 2(x+L)/c, 0 from 4L/c, repeating every 4L/c.
double stepShearDelta(double t, double ultimate_N, double depth_m, double length_m, double waveSpeed_mps);

//! A Resistance Delta curve on the solver's time grid.
struct ResistanceDelta {
  Eigen::VectorXd t;
  Eigen::VectorXd delta;  //!< F_top(with soil) - F_top(free), N (Ch. II.4)
  SolverStatus status = SolverStatus::Converged;
};

//! Resistance Delta curve of \p soil by simulation: the top force with the prescribed top
//! acceleration and the soil, minus the same run without soil (Ch. II.4).
ResistanceDelta simulatedResistanceDelta(const PileSolver& solver, const Eigen::Ref<const Eigen::VectorXd>& t,
                                         const Eigen::Ref<const Eigen::VectorXd>& topAcceleration,
                                         const SoilModel& soil);

}  // namespace dm
